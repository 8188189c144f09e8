// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include "head_pipeline.h"

#include "atomic_output.h"
#include "colour_maps.h"
#include "head_features_step.h"
#include "mesh_render.h"

#include <CGAL_Head_features/io/landmark_io.h>
#include <CGAL_Head_features/io/scalar_export.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace CGAL_Head_features {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string vector_json(const Eigen::Vector3d& v)
{
  return "[" + internal::json_number(v.x()) + ", " + internal::json_number(v.y()) + ", " + internal::json_number(v.z()) + "]";
}

std::string frame_json(const Head_frame_estimate& f)
{
  std::ostringstream os;
  os << "{\"found\": " << (f.found ? "true" : "false") << ", \"method\": \"" << f.method << "\", \"confidence\": "
     << internal::json_number(f.confidence) << ", \"reason\": \"" << internal::json_escape(f.reason)
     << "\", \"origin\": " << vector_json(f.frame.origin) << ", \"right\": " << vector_json(f.frame.right)
     << ", \"forward\": " << vector_json(f.frame.forward) << ", \"up\": " << vector_json(f.frame.up)
     << ", \"scale\": " << internal::json_number(f.frame.scale)
     << ", \"symmetry_residual\": " << internal::json_number(f.symmetry_residual)
     << ", \"nose_protrusion\": " << internal::json_number(f.nose_protrusion) << "}";
  return os.str();
}

std::string names_json(const std::vector<std::string>& names)
{
  std::string out = "[";
  for(std::size_t i = 0; i < names.size(); ++i) out += (i ? ", \"" : "\"") + internal::json_escape(names[i]) + "\"";
  return out + "]";
}

std::string face_check_json(const Head_pipeline_result& r)
{
  const Face_model_check_report& c = r.face_check;
  std::ostringstream os;
  os << "{\"face_score\": " << internal::json_number(c.face_score) << ", \"fit_valid\": " << (c.fit.valid ? "true" : "false")
     << ", \"model_landmarks\": " << c.fit.n_model << ", \"detected\": " << c.fit.n_detected << ", \"inliers\": " << c.fit.n_inliers
     << ", \"rotation_degrees\": " << internal::json_number(c.fit.valid ? c.fit.transform.rotation_degrees() : NAN)
     << ", \"fitted_iod\": " << internal::json_number(c.fit.valid ? c.fit.transform.scale : NAN)
     << ", \"frame_flipped\": " << (r.frame_flipped ? "true" : "false") << ", \"hypothesis\": \"" << internal::json_escape(r.hypothesis)
     << "\", \"hypotheses_scored\": " << r.n_hypotheses << ", \"cost\": " << internal::json_number(c.fit.cost) << ", \"replaced\": " << names_json(c.replaced)
     << ", \"predicted\": " << names_json(c.predicted) << ", \"removed\": " << names_json(c.removed) << "}";
  return os.str();
}

render::Rgb area_colour(int area)
{
  return area == no_area ? render::unlabelled_colour : render::categorical_colour(area);
}

const render::Rgb detected_colour{220, 30, 30}, predicted_colour{255, 160, 0};

// the part of `mesh` within `radius` of `centre` (faces with all corners inside), with the
// colours of its vertices: the face at a scale where 53 points can be told apart
std::pair<Mesh, std::vector<render::Rgb>> mesh_part_near(const Mesh& mesh, const std::vector<render::Rgb>& colours,
                                                        const Eigen::Vector3d& centre, double radius)
{
  Mesh part;
  std::vector<render::Rgb> part_colours;
  std::vector<Mesh::Vertex_index> copy(mesh.number_of_vertices(), Mesh::null_vertex());
  auto inside = [&](Mesh::Vertex_index v) { return (internal::to_eigen(mesh.point(v)) - centre).norm() <= radius; };
  for(auto f : mesh.faces()) {
    std::vector<Mesh::Vertex_index> corners;
    bool keep = true;
    for(auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) keep = keep && inside(v), corners.push_back(v);
    if(!keep) continue;
    for(auto& v : corners) {
      if(copy[v.idx()] == Mesh::null_vertex()) {
        copy[v.idx()] = part.add_vertex(mesh.point(v));
        part_colours.push_back(colours[v.idx()]);
      }
      v = copy[v.idx()];
    }
    part.add_face(corners);  // a face that would make the part non-manifold is left out (null face)
  }
  return {std::move(part), std::move(part_colours)};
}

// landmarks.png: numbered dots on the whole head (front) and on the face at a larger scale
// (front and right side), and a legend of the numbers; red = detected, orange = placed by the
// face shape model, the missing ones listed under the legend
render::Image landmark_picture(const Mesh& mesh, const std::vector<render::Rgb>& colours, const Head_frame& frame,
                               const Landmark_set& landmarks, const std::string& title)
{
  // the enlarged face leaves the ears out
  std::vector<render::Labelled_point> numbered, on_face;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < landmarks.landmarks.size(); ++i) {
    const Landmark& l = landmarks.landmarks[i];
    numbered.push_back({l.position, std::to_string(i + 1), l.source == "face_model" ? predicted_colour : detected_colour});
    const std::string unit = anatomical_unit_of(l.name);
    if(unit != "right_ear" && unit != "left_ear") centre += l.position, on_face.push_back(numbered.back());
  }
  render::Render_options options;
  options.width = options.height = 600;
  options.point_radius_pixels = 4;
  const std::vector<render::View> front{render::front_view(frame.forward, frame.up)};
  render::Image whole = render::render_views(mesh, colours, front, numbered, options);
  std::vector<render::Image> panels{whole};
  if(!on_face.empty()) {
    centre /= double(on_face.size());
    double reach = 0;
    for(const auto& p : on_face) reach = std::max(reach, (p.position - centre).norm());
    const auto [part, part_colours] = mesh_part_near(mesh, colours, centre, 1.3 * reach + 1e-9 * frame.scale);
    if(part.number_of_faces() > 0) {
      render::Render_options zoomed = options;
      zoomed.point_radius_pixels = 5;
      for(const render::View& view : {front[0], render::side_view(frame.forward, frame.up, true)})
        panels.push_back(render::render_views(part, part_colours, {view}, on_face, zoomed));
    }
  }
  // the legend, in as many columns as the panels' height needs
  const int scale = 2, line = 12 * scale;
  std::vector<std::pair<std::string, render::Rgb>> lines;
  for(std::size_t i = 0; i < landmarks.landmarks.size(); ++i) {
    const Landmark& l = landmarks.landmarks[i];
    lines.emplace_back(std::to_string(i + 1) + " " + l.name, l.source == "face_model" ? predicted_colour : detected_colour);
  }
  if(!landmarks.missing.empty()) lines.emplace_back("missing:", render::Rgb{20, 20, 20});
  for(const auto& m : landmarks.missing) lines.emplace_back("- " + m.name, render::Rgb{90, 90, 90});
  const int height = whole.height();
  int column_width = 0;
  for(const auto& [text, colour] : lines) column_width = std::max(column_width, whole.text_width(text, scale) + 24);
  const int per_column = std::max(1, (height - 4 * line) / line);
  const int columns = int((lines.size() + std::size_t(per_column) - 1) / std::size_t(per_column));
  render::Image legend(std::max(1, columns) * column_width, height);
  legend.draw_text(10, line / 2, "red: detected", detected_colour, scale);
  legend.draw_text(10, line / 2 + line, "orange: face model", predicted_colour, scale);
  for(std::size_t k = 0; k < lines.size(); ++k) {
    const int col = int(k) / per_column, row = int(k) % per_column;
    legend.draw_text(10 + col * column_width, 3 * line + row * line, lines[k].first, lines[k].second, scale);
  }
  panels.push_back(legend);
  int total_width = 0;
  for(const auto& p : panels) total_width += p.width();
  const int band = 30;
  render::Image picture(total_width, height + band);
  picture.draw_text(std::max(2, (total_width - picture.text_width(title, scale)) / 2), 6, title, render::Rgb{20, 20, 20}, scale);
  int x = 0;
  for(const auto& p : panels) picture.blit(p, x, band), x += p.width();
  return picture;
}

} // namespace

Head_pipeline_result run_head_pipeline(const Mesh& mesh, const Head_pipeline_options& options)
{
  if(mesh.number_of_vertices() != mesh.num_vertices())
    throw Invalid_input("run_head_pipeline: the mesh has removed vertices (collect garbage first)");
  Head_pipeline_result result;
  static_cast<Facial_landmark_result&>(result) = detect_facial_landmarks(mesh, options);
  if(!result.frame.found) return result;
  result.thresholded.resize(result.evaluation.size());
  for(std::size_t i = 0; i < result.evaluation.size(); ++i) result.thresholded[i] = result.evaluation[i] >= result.areas.threshold;
  // further pipeline steps: add one call per step here
  if(options.find_features) {
    Area_feature_step_result features = run_area_feature_step(mesh, result.area_of_vertex);
    result.features = std::move(features.feature);
    result.feature_evaluation = std::move(features.evaluation);
    result.timings.insert(result.timings.end(), features.timings.begin(), features.timings.end());
  }
  return result;
}

std::int64_t file_vertex_of(const Read_report& read, std::int64_t v)
{
  return v < 0 ? v : internal::file_vertex_of(std::size_t(v), read.mesh_to_file);
}

void write_head_outputs(const std::filesystem::path& output_directory, const std::filesystem::path& input_path,
                        const Mesh& mesh, const Read_report& read, const Head_pipeline_result& result,
                        const std::vector<std::pair<std::string, double>>& extra_timings, bool write_landmarks)
{
  namespace fs = std::filesystem;
  const fs::path out = prepare_output_directory(output_directory, {input_path});
  const Head_frame& frame = result.frame.frame;
  std::vector<std::pair<std::string, double>> timings = extra_timings;

  auto start = Clock::now();
  {
    Mesh labelled = mesh;
    auto label = labelled.add_property_map<Mesh::Vertex_index, std::int32_t>("v:label", 0).first;
    for(auto v : labelled.vertices()) label[v] = result.area_of_vertex[v.idx()];
    export_colors(labelled, [&](Mesh::Vertex_index v) {
      const render::Rgb c = area_colour(result.area_of_vertex[v.idx()]);
      return CGAL::IO::Color(c.r, c.g, c.b);
    });
    write_file_atomically(out / "regions.ply", [&](std::ostream& os) {
      write_ply(os, labelled, true, "head areas: label 0 none, 1 right_eye, 2 left_eye, 3 nose, 4 lips, 5 right_ear, 6 left_ear");
    }, true, {input_path});
  }
  timings.emplace_back("write_regions_ply", seconds_since(start));

  start = Clock::now();
  std::vector<render::Rgb> colours(mesh.number_of_vertices());
  for(std::size_t i = 0; i < colours.size(); ++i) colours[i] = area_colour(result.area_of_vertex[i]);
  const std::vector<render::View> views{render::front_view(frame.forward, frame.up),
                                        render::side_view(frame.forward, frame.up, true)};
  render::Render_options render_options;
  render_options.width = render_options.height = 600;
  render_options.title = "important areas: " + input_path.filename().string();
  std::vector<render::Labelled_point> area_points;
  for(int a = 1; a < number_of_head_areas; ++a) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::size_t count = 0;
    for(auto v : mesh.vertices())
      if(result.area_of_vertex[v.idx()] == a) sum += internal::to_eigen(mesh.point(v)), ++count;
    if(count) area_points.push_back({sum / double(count), head_area_name(a), area_colour(a)});
  }
  render::save_png(out / "regions.png", render::render_views(mesh, colours, views, area_points, render_options));
  timings.emplace_back("write_regions_png", seconds_since(start));

  if(write_landmarks) {
    start = Clock::now();
    Landmark_set in_file = result.landmarks;
    for(auto& l : in_file.landmarks) l.vertex = file_vertex_of(read, l.vertex);
    const std::string units = "input units (head size " + internal::json_number(frame.scale) + ")";
    write_file_atomically(out / "landmarks.json", [&](std::ostream& os) {
      write_landmarks_json(os, in_file, {"\"frame\": " + frame_json(result.frame), "\"face_model\": " + face_check_json(result), "\"units\": \"" + internal::json_escape(units) + "\"",
                                         "\"mesh\": \"" + internal::json_escape(input_path.filename().string()) + "\""});
    }, false, {input_path});
    write_file_atomically(out / "landmarks.pp", [&](std::ostream& os) { write_landmarks_pp(os, in_file, input_path.filename().string()); },
                          false, {input_path});
    write_file_atomically(out / "landmarks.csv", [&](std::ostream& os) { write_landmarks_csv(os, in_file); }, false, {input_path});
    render::save_png(out / "landmarks.png", landmark_picture(mesh, colours, frame, in_file, "landmarks: " + input_path.filename().string()));
    timings.emplace_back("write_landmarks", seconds_since(start));
  }

  // further outputs: add one call per output here
  if(!result.features.empty()) {
    start = Clock::now();
    write_feature_outputs(out, input_path, mesh, frame, result.area_of_vertex, result.features, result.feature_evaluation, nullptr);
    timings.emplace_back("write_features", seconds_since(start));
  }

  write_file_atomically(out / "report.json", [&](std::ostream& os) {
    os << "{\n \"input\": \"" << internal::json_escape(input_path.string()) << "\",\n \"vertices\": " << mesh.number_of_vertices()
       << ",\n \"frame\": " << frame_json(result.frame)
       << ",\n \"face_model\": " << face_check_json(result) << ",\n \"important_areas\": {\"mode\": \"" << area_mode_name(result.areas.mode)
       << "\", \"seed_share\": " << internal::json_number(result.areas.seed_share)
       << ", \"seed_surface_share\": " << internal::json_number(result.areas.seed_surface_share) << ", \"k\": " << result.areas.k
       << ", \"k_rule\": \"" << result.areas.k_rule << "\", \"seed_table_merged\": " << (result.areas.seed_table_merged ? "true" : "false")
       << ", \"final_dilation_k\": " << result.areas.final_dilation_k
       << ", \"threshold\": " << internal::json_number(result.areas.threshold) << ", \"thresholded\": " << result.areas.n_thresholded
       << ", \"selected\": " << result.areas.n_selected << ", \"components\": " << result.separation.n_components << "},\n \"areas\": {";
    for(int a = 0; a < number_of_head_areas; ++a)
      os << (a ? ", " : "") << "\"" << head_area_name(a) << "\": " << result.separation.vertex_count[a];
    os << "},\n \"boundaries\": {\"eye_nose\": " << internal::json_number(result.separation.eye_nose_boundary)
       << ", \"nose_lips\": " << internal::json_number(result.separation.nose_lips_boundary)
       << ", \"nose_half_width\": " << internal::json_number(result.separation.nose_half_width) << ", \"units\": \"canonical z / x\"},\n";
    os << " \"landmarks_found\": " << result.landmarks.landmarks.size() << ",\n \"landmarks_missing\": " << result.landmarks.missing.size()
       << ",\n \"timings_seconds\": {";
    std::vector<std::pair<std::string, double>> all = result.timings;
    all.insert(all.begin(), extra_timings.begin(), extra_timings.end());
    all.insert(all.end(), timings.begin() + std::ptrdiff_t(extra_timings.size()), timings.end());
    for(std::size_t i = 0; i < all.size(); ++i) os << (i ? ", " : "") << "\"" << all[i].first << "\": " << internal::json_number(all[i].second);
    os << "}\n}\n";
  }, false, {input_path});
}

} // namespace CGAL_Head_features
