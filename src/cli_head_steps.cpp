// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
// `head_features features` (per-area features, seed 000 §4.5) and `head_features landmarks`
// (control points from the features, §4.6): the steps of `auto` one at a time, each able to start
// from the files of the previous one (--regions, --features).

#include "cli_commands.h"
#include "cli_common.h"
#include "atomic_output.h"
#include "head_config.h"
#include "head_features_step.h"
#include "head_pipeline.h"
#include "mesh_render.h"

#include <CGAL_Head_features/curvature/meyer_curvatures.h>
#include <CGAL_Head_features/head/control_points.h>
#include <CGAL_Head_features/io/landmark_io.h>

#include <iostream>
#include <limits>

namespace CGAL_Head_features {
namespace cli {

namespace {

namespace fs = std::filesystem;

// the frame, areas and midline profile (and with `find_landmarks` the landmarks of `auto`),
// computed or taken from a regions.ply
struct Head_steps {
  Head_frame_estimate frame;
  std::vector<std::int32_t> area_of_vertex;
  Face_profile profile;
  Landmark_set landmarks;
};

Head_steps head_steps(const Mesh& mesh, const std::optional<std::string>& regions, bool need_profile, bool find_landmarks = false)
{
  Head_steps steps;
  if(!regions) {
    Head_pipeline_options options;
    options.find_landmarks = find_landmarks;
    options.find_features = false;
    Head_pipeline_result result = run_head_pipeline(mesh, options);
    if(!result.frame.found) throw Task_failed("no head found: " + result.frame.reason);
    steps.frame = result.frame;
    steps.area_of_vertex = std::move(result.area_of_vertex);
    steps.profile = result.separation.profile;
    steps.landmarks = std::move(result.landmarks);
    return steps;
  }
  steps.area_of_vertex = read_region_labels(*regions, mesh);
  steps.frame = estimate_head_frame(mesh);
  if(!steps.frame.found) {
    if(need_profile) throw Task_failed("no head found: " + steps.frame.reason);
    return steps;  // the default frame still gives pictures
  }
  if(need_profile) {
    // the profile that separate_head_areas() finds, without redoing the important areas
    std::vector<Eigen::Vector3d> canonical(mesh.number_of_vertices());
    for(auto v : mesh.vertices()) canonical[v.idx()] = steps.frame.frame.to_canonical(internal::to_eigen(mesh.point(v)));
    const double band = std::max(0.02 * steps.frame.frame.scale, mean_edge_length(mesh, mesh.points()));
    steps.profile = find_face_profile(canonical, steps.frame.nose_tip_vertex, steps.frame.frame.scale, band);
  }
  return steps;
}

Area_feature_configuration feature_configuration(const Arguments& args)
{
  Area_feature_configuration configuration;
  if(const auto file = args.get("config")) configuration = read_area_feature_config(*file);
  for(const std::string& text : args.get_all("area-feature")) {
    try {
      apply_area_feature_override(configuration, text);
    } catch(const Invalid_input& e) {
      throw Usage_error(e.what());
    }
  }
  return configuration;
}

const Flag feature_flags[] = {
    {"config", true, false, "JSON recipes per area: {\"areas\": {\"eyes\": {\"method\", \"quantity\", \"truncate\", "
                            "\"threshold\", \"ops\", \"params\"}, ...}}"},
    {"area-feature", true, true, "override one area's recipe: AREA:key=value,... with keys method, quantity, truncate, "
                                 "threshold, ops, param.NAME (e.g. eyes:method=jet,threshold=percentile:80,ops=open:1)"}};

int run_features(const std::vector<std::string>& raw)
{
  std::vector<Flag> flags{{"o", true, false, "output directory (created if needed)"},
                          {"regions", true, false, "regions.ply of `head_features areas` for this mesh (default: find the areas)"},
                          {"quiet", false, false, "no progress and no summary"}};
  flags.insert(flags.end(), std::begin(feature_flags), std::end(feature_flags));
  const Arguments args(raw, flags);
  if(args.help_requested()) {
    std::cout << help_text("head_features features IN -o OUTDIR [--regions REGIONS.ply] [--config FILE] "
                           "[--area-feature AREA:key=value,...]",
                           "Finds the features of each important area with its own recipe (seed 000 §4.5; default: "
                           "eyes kmax and ears mean from MLS, lips Meyer mean 5 % truncated, nose Meyer kmax, each "
                           "above its area's average); writes features.ply, features.png and features.json.",
                           flags);
    return exit_ok;
  }
  const std::string input = required_input(args, "features");
  const auto output = args.get("o");
  if(!output) throw Usage_error("features: missing -o OUTDIR");
  const Area_feature_configuration configuration = feature_configuration(args);

  Progress progress(args.has("quiet"));
  progress.step("reading");
  Mesh mesh;
  read_triangle_mesh(input, mesh);
  progress.step("areas");
  const Head_steps steps = head_steps(mesh, args.get("regions"), false);
  progress.step("features");
  const Area_feature_step_result step = run_area_feature_step(mesh, steps.area_of_vertex, configuration);
  progress.step("writing");
  write_feature_outputs(*output, input, mesh, steps.frame.frame, steps.area_of_vertex, step.feature, step.evaluation, &step);
  progress.done();
  if(!args.has("quiet")) {
    std::cout << "features: " << step.report.n_features << " feature vertices;";
    for(int a = 1; a < number_of_head_areas; ++a)
      std::cout << ' ' << head_area_name(a) << ' ' << step.report.areas[std::size_t(a)].n_features << '/'
                << step.report.areas[std::size_t(a)].n_vertices;
    std::cout << "\n";
  }
  return exit_ok;
}

int run_landmarks(const std::vector<std::string>& raw)
{
  std::vector<Flag> flags{{"o", true, false, "output directory (created if needed)"},
                          {"regions", true, false, "regions.ply of `head_features areas` for this mesh (default: find the areas)"},
                          {"features", true, false, "features.ply of `head_features features` for this mesh: its feature vertices pick the control points "
                                        "instead of |H| (as --config / --area-feature do with recipes)"},
                          {"quiet", false, false, "no progress and no summary"}};
  flags.insert(flags.end(), std::begin(feature_flags), std::end(feature_flags));
  const Arguments args(raw, flags);
  if(args.help_requested()) {
    std::cout << help_text("head_features landmarks IN -o OUTDIR [--regions REGIONS.ply] [--features FEATURES.ply] "
                           "[--config FILE] [--area-feature ...]",
                           "Finds the control points of a head (seed 000 §3.4) as `auto` does (each area's feature vertices: |H| at least "
                           "the area's mean), or from the per-area features of seed §4.5 with --features, --config or "
                           "--area-feature; writes landmarks.json, landmarks.pp, landmarks.csv and landmarks.png.",
                           flags);
    return exit_ok;
  }
  const std::string input = required_input(args, "landmarks");
  const auto output = args.get("o");
  if(!output) throw Usage_error("landmarks: missing -o OUTDIR");
  if(args.has("features") && (args.has("config") || args.has("area-feature")))
    throw Usage_error("landmarks: --config / --area-feature configure the features, which --features gives already");
  const Area_feature_configuration configuration = feature_configuration(args);

  Progress progress(args.has("quiet"));
  progress.step("reading");
  Mesh mesh;
  const Read_report read = read_triangle_mesh(input, mesh);
  std::vector<std::uint8_t> feature;
  if(const auto file = args.get("features")) feature = read_feature_mask(*file, mesh);  // checked before the slow steps
  // measured on the sample heads: the §4.5 recipes' feature vertices give worse corners than |H| (mannequin-devil's
  // inner eye corners 38-41 % IOD against 5-6 %), so they are used only when asked for
  const bool from_features = !feature.empty() || args.has("config") || args.has("area-feature");
  progress.step("areas");
  // without regions or features: the method of `auto`, its hypotheses and face model included
  const bool as_auto = !args.get("regions") && !from_features;
  Head_steps steps = head_steps(mesh, args.get("regions"), true, as_auto);
  Landmark_set landmarks = std::move(steps.landmarks);
  if(!as_auto) {
    if(from_features && feature.empty()) {
      progress.step("features");
      feature = run_area_feature_step(mesh, steps.area_of_vertex, configuration).feature;
    }
    progress.step("control points");
    Mesh::Property_map<Mesh::Vertex_index, Curvature_estimate<Kernel>> curvatures =
        mesh.add_property_map<Mesh::Vertex_index, Curvature_estimate<Kernel>>("v:hf_landmark_curvature").first;
    compute_meyer_curvatures(mesh, curvatures);
    std::vector<double> mean(mesh.number_of_vertices(), std::numeric_limits<double>::quiet_NaN()), evaluation = mean;
    for(auto v : mesh.vertices())
      if(curvatures[v].is_valid()) mean[v.idx()] = curvatures[v].mean, evaluation[v.idx()] = std::abs(curvatures[v].mean);
    mesh.remove_property_map(curvatures);
    landmarks = find_all_control_points(mesh, steps.frame.frame, steps.profile, steps.area_of_vertex, mean, evaluation,
                                        Control_point_options{}, from_features ? &feature : nullptr);
  }
  for(auto& l : landmarks.landmarks) l.vertex = file_vertex_of(read, l.vertex);

  progress.step("writing");
  const fs::path out = prepare_output_directory(*output, {input});
  const std::string mesh_name = fs::path(input).filename().string();
  const std::string units = "input units (head size " + internal::json_number(steps.frame.frame.scale) + ")";
  const std::string source = args.has("features") ? "features file" : from_features ? "area features" : "mean curvature";
  write_file_atomically(out / "landmarks.json", [&](std::ostream& os) {
    write_landmarks_json(os, landmarks, {"\"units\": \"" + internal::json_escape(units) + "\"",
                                         "\"mesh\": \"" + internal::json_escape(mesh_name) + "\"",
                                         "\"feature_source\": \"" + source + "\""});
  }, false, {input});
  write_file_atomically(out / "landmarks.pp", [&](std::ostream& os) { write_landmarks_pp(os, landmarks, mesh_name); }, false, {input});
  write_file_atomically(out / "landmarks.csv", [&](std::ostream& os) { write_landmarks_csv(os, landmarks); }, false, {input});
  std::vector<render::Rgb> colours(mesh.number_of_vertices());
  for(std::size_t i = 0; i < colours.size(); ++i)
    colours[i] = from_features && feature[i] ? render::Rgb{220, 30, 30}
                            : steps.area_of_vertex[i] == no_area ? render::unlabelled_colour
                                                                 : render::categorical_colour(steps.area_of_vertex[i]);
  std::vector<render::Labelled_point> points;
  for(const auto& l : landmarks.landmarks) points.push_back({l.position, l.name, render::Rgb{20, 20, 20}});
  const Head_frame& frame = steps.frame.frame;
  render::Render_options render_options;
  render_options.width = render_options.height = 600;
  render_options.point_radius_pixels = 4;
  render_options.title = "landmarks: " + mesh_name;
  render::save_png(out / "landmarks.png",
                   render::render_views(mesh, colours, {render::front_view(frame.forward, frame.up),
                                                        render::side_view(frame.forward, frame.up, true)},
                                        points, render_options));
  progress.done();
  if(!args.has("quiet"))
    std::cout << "landmarks: " << landmarks.landmarks.size() << " found, " << landmarks.missing.size() << " missing\n";
  return exit_ok;
}

} // namespace

int run_features_command(const std::vector<std::string>& args) { return run_features(args); }
int run_landmarks_command(const std::vector<std::string>& args) { return run_landmarks(args); }

} // namespace cli
} // namespace CGAL_Head_features
