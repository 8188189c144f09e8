// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
// `head_features auto` (areas and landmarks) and `head_features areas` (areas only).

#include "atomic_output.h"
#include "cli_commands.h"
#include "cli_common.h"
#include "head_pipeline.h"
#include "head_step_pictures.h"

#include <CGAL_Head_features/io/landmark_io.h>

#include <charconv>
#include <cstdio>
#include <chrono>
#include <iostream>

namespace CGAL_Head_features {
namespace cli {

namespace {

int head_command(const std::vector<std::string>& raw, const std::string& command, bool landmarks)
{
  const std::vector<Flag> flags{
      {"o", true, false, "output directory (created if needed)"},
      {"up", true, false, "the input's up axis (+x, -y, ...); with --forward, skips the frame estimate"},
      {"forward", true, false, "the input's forward axis (out of the face)"},
      {"frame", true, false, "auto (default): estimate the head frame"},
      {"separation", true, false, "nose_region (seed method 2, default) or distances (seed method 1)"},
      {"area-mode", true, false, "automatic (default: seed unless the head is detailed), seed (seed 000 §3.3's average threshold; with --k-rule seed_table its recipe exactly) or detailed"},
      {"k-rule", true, false, "rings of the area morphology: automatic (default: the seed's table inside 8,000-13,000 vertices "
                              "unless its areas form one component, else a radius of 0.17 head sizes), seed_table or radius"},
      {"k", true, false, "rings of the area morphology (overrides --k-rule)"},
      {"final-dilation", true, false, "rings of the final dilation, or off (default: the same k)"},
      {"step-pictures", false, false, "also write steps_1_curvature.png ... steps_5_landmarks.png, one per pipeline step"},
      {"face-model", true, false, "the face shape model (JSON of `head_features face-model`) the landmarks are checked "
                                  "against (default: the built-in model; off: no check and no face score)"},
      {"min-face-score", true, false, "below this face score (share of the model's landmarks found where a face has "
                                      "them) exit 3 'no head found' (default 0.5)"},
      {"hypotheses", true, false, "on (default): also score the frame upside down and other nose-root places with the "
                                  "face model and keep the most face-like; off: the first frame and profile only"},
      {"head-sizes", true, false, "the multiples of the head size tried as hypotheses, e.g. 0.7,0.5 (default none)"},
      {"root-reaches", true, false, "the nose-root windows tried as hypotheses, in head sizes above the tip (default 0.45,0.3,0.2; none)"},
      {"ear-bands", true, false, "the depths of the second pass's ear bands behind the nose tip, in fitted IOD (default 1.6,1.8,2.0; none)"},
      {"model-predictions", true, false, "on (default): a landmark the detectors miss or misplace is put where the face "
                                         "model predicts it (source face_model, confidence 0); off: reported missing"},
      {"force", false, false, "write the outputs even when the face score is below --min-face-score (exit 0, with a warning)"},
      {"quiet", false, false, "no progress and no summary"}};
  const Arguments args(raw, flags);
  if(args.help_requested()) {
    std::cout << help_text("head_features " + command + " IN -o OUTDIR [--up AXIS --forward AXIS] [--frame auto] "
                           "[--separation nose_region|distances] [--area-mode automatic|seed|detailed] "
                           "[--k-rule automatic|seed_table|radius] [--k N] [--final-dilation N|off] [--quiet]",
                           landmarks ? "Finds the important areas of a head (eyes, nose, lips, ears) and its control "
                                       "points; writes regions.ply/png, landmarks.json/pp/csv/png and report.json."
                                     : "Finds the important areas of a head (eyes, nose, lips, ears); writes "
                                       "regions.ply, regions.png and report.json.",
                           flags);
    return exit_ok;
  }
  const std::string input = required_input(args, command);
  const auto output = args.get("o");
  if(!output) throw Usage_error(command + ": missing -o OUTDIR");
  Head_pipeline_options options;
  if(args.has("up") != args.has("forward")) throw Usage_error(command + ": give both --up and --forward, or neither");
  const std::string frame_mode = args.get_or("frame", args.has("up") ? "given" : "auto");
  if(frame_mode != "auto" && frame_mode != "given") throw Usage_error(command + ": --frame must be auto");
  if(frame_mode == "auto" && args.has("up")) throw Usage_error(command + ": --frame auto contradicts --up/--forward");
  if(args.has("up")) {
    try {
      options.frame.up = parse_axis(*args.get("up"));
      options.frame.forward = parse_axis(*args.get("forward"));
    } catch(const Invalid_input& e) {
      throw Usage_error(e.what());
    }
    if(std::abs(options.frame.up->dot(*options.frame.forward)) > 1e-9)
      throw Usage_error(command + ": --up and --forward must be perpendicular axes");
  }
  const std::string separation = args.get_or("separation", "nose_region");
  if(separation == "distances") options.separation.method = Area_separation_method::distances;
  else if(separation != "nose_region") throw Usage_error(command + ": --separation must be nose_region or distances");
  const std::string area_mode = args.get_or("area-mode", "automatic");
  if(area_mode == "seed") options.areas.mode = Area_mode::seed;
  else if(area_mode == "detailed") options.areas.mode = Area_mode::detailed;
  else if(area_mode != "automatic") throw Usage_error(command + ": --area-mode must be automatic, seed or detailed");
  const std::string k_rule = args.get_or("k-rule", "automatic");
  if(k_rule == "seed_table") options.areas.neighbourhood = Area_neighbourhood::seed_table;
  else if(k_rule == "radius") options.areas.neighbourhood = Area_neighbourhood::radius;
  else if(k_rule != "automatic") throw Usage_error(command + ": --k-rule must be automatic, seed_table or radius");
  auto rings = [&](const std::string& flag, const std::string& text) {
    unsigned value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if(error != std::errc() || end != text.data() + text.size() || value == 0 || value > 1000)
      throw Usage_error(command + ": --" + flag + " must be a whole number of rings from 1 to 1000, not \"" + text + "\"");
    return value;
  };
  if(const auto k = args.get("k")) options.areas.k = rings("k", *k);
  if(const auto dilation = args.get("final-dilation")) {
    if(*dilation == "off") options.areas.final_dilation = false;
    else options.areas.final_dilation_k = rings("final-dilation", *dilation);
  }
  options.find_landmarks = landmarks;
  options.find_features = landmarks;
  if(const auto model = args.get("face-model"); model && *model == "off") {
    options.face_model = Face_shape_model{};
  } else if(model) {
    try {
      options.face_model = face_shape_model_from_json(parse_json(read_text_file(*model)));
    } catch(const Invalid_input& e) {
      throw Io_error(*model + ": " + e.what());
    }
  }
  auto on_off = [&](const std::string& flag) {
    const std::string value = args.get_or(flag, "on");
    if(value != "on" && value != "off") throw Usage_error(command + ": --" + flag + " must be on or off");
    return value == "on";
  };
  options.try_hypotheses = on_off("hypotheses");
  options.face_check.predict_from_model = on_off("model-predictions");
  auto number_list = [&](const std::string& flag, std::vector<double>& out) {
    const auto text = args.get(flag);
    if(!text) return;
    out.clear();
    if(*text == "none") return;
    std::size_t begin = 0;
    while(begin <= text->size()) {
      const std::size_t end = std::min(text->find(',', begin), text->size());
      const std::string item = text->substr(begin, end - begin);
      double value = 0;
      const auto [last, error] = std::from_chars(item.data(), item.data() + item.size(), value);
      if(error != std::errc() || last != item.data() + item.size() || !(value > 0) || value > 10)
        throw Usage_error(command + ": --" + flag + " takes numbers in (0, 10] separated by commas, or none");
      out.push_back(value);
      begin = end + 1;
    }
  };
  number_list("head-sizes", options.head_size_factors);
  number_list("root-reaches", options.root_reaches);
  number_list("ear-bands", options.ear_band_depths);
  const double min_face_score = args.get_number("min-face-score", 0.5);
  if(!(min_face_score >= 0 && min_face_score <= 1)) throw Usage_error(command + ": --min-face-score must lie in [0, 1]");

  Progress progress(args.has("quiet"));
  progress.step("reading");
  const auto start = std::chrono::steady_clock::now();
  Mesh mesh;
  const Read_report read = read_triangle_mesh(input, mesh);
  const double read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.step("finding the head");
  const Head_pipeline_result result = run_head_pipeline(mesh, options);
  if(!result.frame.found) {
    const std::string& r = result.frame.reason;
    throw Task_failed(r.rfind("no head found", 0) == 0 ? r : "no head found: " + r);
  }
  const double face_score = result.face_check.face_score;
  const bool face_like = !landmarks || options.face_model.empty() || face_score >= min_face_score;
  std::string face_message;
  if(!face_like) {
    char buffer[200];
    std::snprintf(buffer, sizeof buffer, "no head found: only %zu of the face model's %zu landmarks lie where a face has them "
                  "(face score %.2f < %.2f)", result.face_check.fit.n_inliers, result.face_check.fit.n_model, face_score,
                  min_face_score);
    face_message = buffer;
    if(!args.has("force")) throw Task_failed(face_message);
  }
  progress.step("writing");
  write_head_outputs(*output, input, mesh, read, result, {{"read", read_seconds}}, landmarks);
  if(args.has("step-pictures")) write_head_step_pictures(*output, mesh, result, {600, std::filesystem::path(input).stem().string()});
  progress.done();
  if(!face_like) std::cerr << "head_features " << command << ": warning: " << face_message << " (--force: outputs written)\n";
  if(!args.has("quiet")) {
    std::cout << command << ": frame " << result.frame.method << " (confidence " << result.frame.confidence << "), areas mode "
              << area_mode_name(result.areas.mode) << ", k "
              << result.areas.k << ", areas";
    for(int a = 1; a < number_of_head_areas; ++a) std::cout << ' ' << head_area_name(a) << ' ' << result.separation.vertex_count[a];
    if(landmarks) {
      std::cout << "; landmarks " << result.landmarks.landmarks.size() << " found, " << result.landmarks.missing.size() << " missing";
      if(!options.face_model.empty())
        std::cout << "; face score " << face_score << (result.frame_flipped ? " (frame turned upside down)" : "") << ", "
                  << result.face_check.replaced.size() + result.face_check.predicted.size() << " placed by the face model";
    }
    std::cout << "\n";
  }
  return exit_ok;
}

} // namespace

// `head_features face-model GT.json... -o MODEL.json`: the face shape model of annotated heads.
int face_model_command(const std::vector<std::string>& raw)
{
  const std::vector<Flag> flags{{"o", true, false, "output JSON file"},
                                {"min-spread", true, false, "the smallest spread of a landmark, in IOD (default 0.05)"},
                                {"shape-variation", true, false, "the population's coefficient of variation of facial "
                                                                 "distances, added to the examples' scatter (default 0.07)"}};
  const Arguments args(raw, flags);
  if(args.help_requested()) {
    std::cout << help_text("head_features face-model GT.landmarks.json... -o MODEL.json [--min-spread 0.05] [--shape-variation 0.07]",
                           "Builds the face shape model (mean landmark constellation and per-landmark spread, by "
                           "generalised Procrustes analysis) of annotated heads, for `auto --face-model`.",
                           flags);
    return exit_ok;
  }
  const auto output = args.get("o");
  if(!output) throw Usage_error("face-model: missing -o MODEL.json");
  if(args.positional().size() < 2) throw Usage_error("face-model: give at least two annotated heads");
  Face_shape_model_options model_options;
  model_options.min_spread = args.get_number("min-spread", model_options.min_spread);
  if(!(model_options.min_spread > 0)) throw Usage_error("face-model: --min-spread must be positive");
  model_options.shape_variation = args.get_number("shape-variation", model_options.shape_variation);
  if(!(model_options.shape_variation >= 0)) throw Usage_error("face-model: --shape-variation must not be negative");
  std::vector<Landmark_set> examples;
  std::vector<std::filesystem::path> inputs;
  for(const auto& path : args.positional()) {
    try {
      examples.push_back(annotated_head_in_canonical_coordinates(parse_json(read_text_file(path))));
    } catch(const Invalid_input& e) {
      throw Io_error(path + ": " + e.what());
    }
    inputs.emplace_back(path);
  }
  const Face_shape_model model = build_face_shape_model(examples, model_options);
  write_file_atomically(*output, [&](std::ostream& os) { write_face_shape_model_json(os, model); }, false, inputs);
  return exit_ok;
}

int run_auto_command(const std::vector<std::string>& args) { return head_command(args, "auto", true); }
int run_areas_command(const std::vector<std::string>& args) { return head_command(args, "areas", false); }
int run_face_model_command(const std::vector<std::string>& args) { return face_model_command(args); }

} // namespace cli
} // namespace CGAL_Head_features
