// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include "head_features_step.h"

#include "atomic_output.h"
#include "colour_maps.h"
#include "head_config.h"
#include "mesh_render.h"

#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/io/landmark_io.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>
#include <CGAL_Head_features/io/scalar_export.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh/IO/PLY.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace CGAL_Head_features {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// one run per distinct estimator: the canonical name (aliases run once too) and its parameters
std::string estimator_run_key(const Area_feature_recipe& recipe)
{
  const Estimator_info* info = find_estimator(recipe.method);
  std::string key = info ? std::string(info->name) : recipe.method;
  for(const auto& [name, value] : recipe.parameters) key += " " + name + "=" + value;
  return key;
}

render::Rgb area_colour(int area)
{
  return area == no_area ? render::unlabelled_colour : render::categorical_colour(area);
}

constexpr render::Rgb feature_colour{220, 30, 30};

Mesh read_companion_ply(const std::filesystem::path& path, const Mesh& mesh, const char* what)
{
  std::error_code ec;
  if(!std::filesystem::is_regular_file(path, ec)) throw Io_error(path.string() + ": no such file");
  std::ifstream in(path, std::ios::binary);
  if(!in) throw Io_error(path.string() + ": cannot open");
  Mesh companion;
  std::string comments;
  if(!CGAL::IO::read_PLY(in, companion, comments, false)) throw Io_error(path.string() + ": not a readable PLY mesh");
  if(companion.number_of_vertices() != mesh.number_of_vertices())
    throw Invalid_input(path.string() + ": has " + std::to_string(companion.number_of_vertices()) + " vertices, the mesh has " +
                        std::to_string(mesh.number_of_vertices()) + " (" + what + " must be written for this mesh)");
  // the same count is not enough: another head of equal size would silently give wrong labels
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double tolerance = 1e-9 * std::max({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin(), 1e-300});
  for(auto v : mesh.vertices()) {
    const Mesh::Vertex_index w(v.idx());
    if((internal::to_eigen(companion.point(w)) - internal::to_eigen(mesh.point(v))).norm() > tolerance)
      throw Invalid_input(path.string() + ": vertex " + std::to_string(v.idx()) + " lies elsewhere than in the mesh (" + what +
                          " must be written for this mesh)");
  }
  return companion;
}

template <class T>
std::vector<T> read_vertex_property(const std::filesystem::path& path, const Mesh& mesh, const char* name, const char* what)
{
  const Mesh companion = read_companion_ply(path, mesh, what);
  const auto [map, found] = companion.property_map<Mesh::Vertex_index, T>(std::string("v:") + name);
  if(!found) throw Invalid_input(path.string() + ": no vertex property \"" + name + "\" of the expected type (" + what + ")");
  std::vector<T> values(mesh.number_of_vertices());
  for(auto v : companion.vertices()) values[v.idx()] = map[v];
  return values;
}

} // namespace

Area_feature_step_result run_area_feature_step(const Mesh& mesh, const std::vector<std::int32_t>& area_of_vertex,
                                               const Area_feature_configuration& configuration)
{
  const std::size_t n = mesh.number_of_vertices();
  if(n != mesh.num_vertices()) throw Invalid_input("run_area_feature_step: the mesh has removed vertices (collect garbage first)");
  if(area_of_vertex.size() != n)
    throw Invalid_input("run_area_feature_step: " + std::to_string(area_of_vertex.size()) + " area labels for " +
                        std::to_string(n) + " vertices");
  Area_feature_step_result result;
  result.configuration = configuration;

  std::array<bool, number_of_feature_areas> needed{};
  for(std::int32_t label : area_of_vertex) {
    Feature_area group = Feature_area::eyes;
    if(feature_area_of(label, group)) needed[std::size_t(group)] = true;
  }

  Mesh work = mesh;  // the estimators' maps must not show up in the caller's mesh
  auto labels = work.add_property_map<Mesh::Vertex_index, std::int32_t>("v:hf_feature_area", 0).first;
  for(auto v : work.vertices()) labels[v] = area_of_vertex[v.idx()];
  std::map<std::string, Estimate_map> estimates;
  std::array<Mesh::Property_map<Mesh::Vertex_index, double>, number_of_feature_areas> evaluations;
  for(Feature_area group : all_feature_areas) {
    const Area_feature_recipe& recipe = configuration.recipe(group);
    evaluations[std::size_t(group)] =
        work.add_property_map<Mesh::Vertex_index, double>(std::string("v:hf_feature_evaluation_") + feature_area_name(group),
                                                          std::numeric_limits<double>::quiet_NaN()).first;
    if(!needed[std::size_t(group)]) continue;
    const std::string key = estimator_run_key(recipe);
    auto found = estimates.find(key);
    if(found == estimates.end()) {
      const auto start = Clock::now();
      Estimate_map map = work.add_property_map<Mesh::Vertex_index, Estimate>("v:hf_feature_curvature " + key).first;
      run_estimator(recipe.method, work, map, recipe.parameters);
      result.timings.emplace_back("curvature " + key, seconds_since(start));
      result.estimator_runs.push_back(key);
      found = estimates.emplace(key, map).first;
    }
    evaluate_quantity(work, found->second, recipe.quantity, evaluations[std::size_t(group)]);
  }

  const auto start = Clock::now();
  auto feature = work.add_property_map<Mesh::Vertex_index, std::uint8_t>("v:hf_feature", 0).first;
  auto used = work.add_property_map<Mesh::Vertex_index, double>("v:hf_feature_used_evaluation").first;
  result.report = detect_area_features(work, labels, configuration,
                                       [&](Feature_area group) { return evaluations[std::size_t(group)]; }, feature, used);
  result.feature.resize(n);
  result.evaluation.resize(n);
  for(auto v : work.vertices()) {
    result.feature[v.idx()] = feature[v];
    result.evaluation[v.idx()] = used[v];
  }
  result.timings.emplace_back("area_features", seconds_since(start));
  return result;
}

std::vector<std::int32_t> read_region_labels(const std::filesystem::path& path, const Mesh& mesh)
{
  std::vector<std::int32_t> labels = read_vertex_property<std::int32_t>(path, mesh, "label", "a regions.ply of `head_features areas`");
  for(std::size_t i = 0; i < labels.size(); ++i)
    if(labels[i] < 0 || labels[i] >= number_of_head_areas)
      throw Invalid_input(path.string() + ": vertex " + std::to_string(i) + " has label " + std::to_string(labels[i]) +
                          ", not a head area (0..6)");
  return labels;
}

std::vector<std::uint8_t> read_feature_mask(const std::filesystem::path& path, const Mesh& mesh)
{
  return read_vertex_property<std::uint8_t>(path, mesh, "feature", "a features.ply of `head_features features`");
}

void write_feature_outputs(const std::filesystem::path& output_directory, const std::filesystem::path& input_path,
                           const Mesh& mesh, const Head_frame& frame, const std::vector<std::int32_t>& area_of_vertex,
                           const std::vector<std::uint8_t>& feature, const std::vector<double>& evaluation,
                           const Area_feature_step_result* step)
{
  const std::size_t n = mesh.number_of_vertices();
  if(area_of_vertex.size() != n || feature.size() != n || evaluation.size() != n)
    throw Invalid_input("write_feature_outputs: one label, feature and evaluation per vertex expected");
  const std::filesystem::path out = prepare_output_directory(output_directory, {input_path});
  auto colour_of = [&](std::size_t i) { return feature[i] ? feature_colour : area_colour(area_of_vertex[i]); };
  {
    Mesh labelled = mesh;
    auto label = labelled.add_property_map<Mesh::Vertex_index, std::int32_t>("v:label", 0).first;
    auto is_feature = labelled.add_property_map<Mesh::Vertex_index, std::uint8_t>("v:feature", 0).first;
    auto value = labelled.add_property_map<Mesh::Vertex_index, double>("v:evaluation").first;
    for(auto v : labelled.vertices()) {
      label[v] = area_of_vertex[v.idx()];
      is_feature[v] = feature[v.idx()];
      value[v] = evaluation[v.idx()];
    }
    export_colors(labelled, [&](Mesh::Vertex_index v) {
      const render::Rgb c = colour_of(v.idx());
      return CGAL::IO::Color(c.r, c.g, c.b);
    });
    write_file_atomically(out / "features.ply", [&](std::ostream& os) {
      write_ply(os, labelled, true, "head features (seed 000 §4.5): label = head area (0 none, 1 right_eye, 2 left_eye, "
                                    "3 nose, 4 lips, 5 right_ear, 6 left_ear), feature = 1 for a feature vertex, "
                                    "evaluation = the value its area's recipe thresholded");
    }, true, {input_path});
  }
  std::vector<render::Rgb> colours(n);
  for(std::size_t i = 0; i < n; ++i) colours[i] = colour_of(i);
  const std::vector<render::View> views{render::front_view(frame.forward, frame.up), render::side_view(frame.forward, frame.up, true)};
  render::Render_options options;
  options.width = options.height = 600;
  options.title = "features: " + input_path.filename().string();
  render::save_png(out / "features.png", render::render_views(mesh, colours, views, {}, options));
  if(step)
    write_file_atomically(out / "features.json", [&](std::ostream& os) { os << area_features_json(*step, input_path.filename().string()); },
                          false, {input_path});
}

std::string area_features_json(const Area_feature_step_result& step, const std::string& input_name)
{
  std::ostringstream os;
  os << "{\n \"mesh\": \"" << internal::json_escape(input_name) << "\",\n \"features\": " << step.report.n_features
     << ",\n \"areas\": {";
  bool first = true;
  for(int area = 1; area < number_of_head_areas; ++area) {
    Feature_area group = Feature_area::eyes;
    if(!feature_area_of(area, group)) continue;
    const Area_feature_result& r = step.report.areas[std::size_t(area)];
    os << (first ? "\n  \"" : ",\n  \"") << head_area_name(area) << "\": {\"group\": \"" << feature_area_name(group)
       << "\", \"recipe\": " << area_feature_recipe_json(step.configuration.recipe(group)) << ", \"vertices\": " << r.n_vertices
       << ", \"evaluated\": " << r.n_evaluated << ", \"truncated\": " << r.truncation.n_changed
       << ", \"truncation_cap\": " << internal::json_number(r.truncation.cap)
       << ", \"threshold\": [" << internal::json_number(r.threshold_lower) << ", " << internal::json_number(r.threshold_upper)
       << "], \"thresholded\": " << r.n_thresholded << ", \"features\": " << r.n_features << "}";
    first = false;
  }
  os << "\n },\n \"estimator_runs\": [";
  for(std::size_t i = 0; i < step.estimator_runs.size(); ++i)
    os << (i ? ", " : "") << "\"" << internal::json_escape(step.estimator_runs[i]) << "\"";
  os << "],\n \"timings_seconds\": {";
  for(std::size_t i = 0; i < step.timings.size(); ++i)
    os << (i ? ", " : "") << "\"" << internal::json_escape(step.timings[i].first) << "\": " << internal::json_number(step.timings[i].second);
  os << "}\n}\n";
  return os.str();
}

} // namespace CGAL_Head_features
