// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
// `head_features compare`: the estimator comparison study (doc/estimator_comparison.md).
#include "cli_commands.h"
#include "cli_common.h"
#include "estimator_study.h"
#include "terrain_study.h"
#if CGAL_HEAD_FEATURES_WITH_TERRAIN
#include "crown_study.h"
#endif

#include "estimator_registry.h"
#include <CGAL_Head_features/terrain/point_cloud_io.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <cmath>
#include <iostream>
#include <limits>

namespace CGAL_Head_features {
namespace cli {
namespace {

const std::vector<Flag>& compare_flags()
{
  static const std::vector<Flag> flags{
    {"o", true, false, "output directory (created): study.csv, convergence.csv, study.md, error_*.png"},
    {"quick", false, false, "small meshes, a few seconds (what the test suite runs)"},
    {"methods", true, false, "comma-separated estimator ids (default: every registered estimator)"},
    {"surfaces", true, false, "comma-separated surfaces (default: all; see the summary below)"},
    {"seed", true, false, "seed of the jittered sampling (default 2017)"},
    {"quiet", false, false, "no progress on stderr"},
    {"noise", true, false, "noise levels s, comma-separated, or none: every vertex moved along its normal by "
                           "N(0, (s * mean edge)^2), seeded (default 0,0.02,0.05,0.1,0.2); writes noise.csv, noise_*.png"},
    {"noise-surfaces", true, false, "surfaces of the noise part (default: torus and franke among --surfaces)"},
    {"noise-resolution", true, false, "resolution index of the noise part, 0 (coarsest) to 3 (finest, default)"},
    {"no-sweep", false, false, "no bandwidth sweep of the fitting estimators in the noise part (bandwidth_*.png)"},
    {"terrain", true, false, "run the smoothing study (seed 001, approach 2) on this point cloud instead: TIN vs grid of "
                             "the cell means at cell sizes 0.5-16 (doc/terrain.md)"},
    {"crowns", true, false, "run the crown detection study on this point cloud instead: every --crown-method at several "
                            "cell sizes, scored against --reference, beside the synthetic forest (doc/terrain.md)"},
    {"reference", true, false, "--crowns: the reference trees (CSV with centre_x, centre_y, crown_radius_area, height)"},
    {"hull", true, false, "--crowns: JSON with the \"polygon\" outside which detections are not scored (default: "
                          "<scene>_hull.json beside the reference when it exists, else the convex hull of the points)"},
    {"cells", true, false, "--crowns: comma-separated cell sizes (default 0.25,0.5,1)"},
    {"crown-methods", true, false, "--crowns: comma-separated methods (default watershed,local-max,hough,hough-tin)"},
    {"densities", true, false, "--crowns: synthetic forest densities in points/m2, comma-separated, or none (default 2,5,15)"},
  };
  return flags;
}

std::vector<std::string> split_list(const std::string& text)
{
  std::vector<std::string> items;
  std::string item;
  for(char c : text + ",") {
    if(c == ',') {
      if(!item.empty()) items.push_back(item);
      item.clear();
    } else if(c != ' ') {
      item += c;
    }
  }
  return items;
}

/// the smoothing study of a point cloud (`--terrain IN`).
int run_terrain_comparison(const std::string& input, const std::string& output, const std::vector<std::string>& methods,
                           Progress& progress)
{
  progress.step("reading " + input);
  const Terrain_point_cloud cloud = read_point_cloud(input);
  study::Smoothing_study_options options;
  options.methods = methods;
  options.progress = [&progress](const std::string& what) { progress.step(what); };
  const study::Smoothing_study_result result = study::run_smoothing_study(cloud.points, options, input);
  progress.done();
  const study::Smoothing_study_files files = study::write_smoothing_study_outputs(result, output, {input});
  for(const std::string& failure : result.failures) std::cerr << "head_features compare: " << failure << "\n";
  std::cout << "smoothing study of " << result.methods.size() << " estimators on " << cloud.size() << " points in "
            << result.seconds << " s; cell sizes:";
  for(const study::Smoothing_resolution& s : result.resolutions)
    std::cout << " " << s.cell_size << (s.used ? "" : " (dropped: " + s.dropped_because + ")");
  std::cout << "\nwrote " << files.csv.string() << ", " << files.markdown.string();
  for(const auto& plot : files.plots) std::cout << ", " << plot.string();
  std::cout << "\n";
  if(!result.failures.empty()) throw std::runtime_error(std::to_string(result.failures.size()) + " estimator runs failed");
  return exit_ok;
}

#if CGAL_HEAD_FEATURES_WITH_TERRAIN
std::vector<double> number_list(const std::string& text, const char* option)
{
  std::vector<double> values;
  for(const std::string& item : split_list(text)) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if(end == item.c_str() || *end != '\0' || !(x > 0) || !std::isfinite(x))
      throw Usage_error(std::string("--") + option + " expects positive numbers separated by commas");
    values.push_back(x);
  }
  if(values.empty()) throw Usage_error(std::string("--") + option + " needs at least one value");
  return values;
}

/// the crown detection study (`--crowns IN --reference TREES`).
int run_crown_comparison(const Arguments& arguments, const std::string& input, const std::string& output, Progress& progress)
{
  const auto reference = arguments.get("reference");
  if(!reference || reference->empty()) throw Usage_error("compare --crowns needs --reference TREES.csv");
  study::Crown_study_options options;
  if(const auto cells = arguments.get("cells")) options.cell_sizes = number_list(*cells, "cells");
  if(const auto methods = arguments.get("crown-methods")) {
    options.methods.clear();
    for(const std::string& m : split_list(*methods)) {
      try {
        options.methods.push_back(crown_method_from_name(m));
      } catch(const Invalid_input& e) {
        throw Usage_error(std::string("--crown-methods: ") + e.what());
      }
    }
    if(options.methods.empty()) throw Usage_error("--crown-methods needs at least one method");
  }
  if(const auto densities = arguments.get("densities"))
    options.synthetic_densities = *densities == "none" ? std::vector<double>{} : number_list(*densities, "densities");
  options.progress = [&progress](const std::string& what) { progress.step(what); };

  progress.step("reading " + input);
  study::Crown_study_input data;
  data.name = std::filesystem::path(input).stem().string();
  data.cloud = read_point_cloud(input);
  data.trees = study::read_reference_trees(*reference);
  std::vector<std::filesystem::path> inputs{input, *reference};
  std::filesystem::path hull;
  if(const auto given = arguments.get("hull")) {
    hull = *given;
  } else {
    // the scorer's convention: <scene>_trees.csv beside <scene>_hull.json
    std::string scene = std::filesystem::path(*reference).filename().string();
    const std::string suffix = "_trees.csv";
    if(scene.size() > suffix.size() && scene.compare(scene.size() - suffix.size(), suffix.size(), suffix) == 0) {
      scene.resize(scene.size() - suffix.size());
      const std::filesystem::path candidate = std::filesystem::path(*reference).parent_path() / (scene + "_hull.json");
      if(std::filesystem::exists(candidate)) hull = candidate;
    }
  }
  if(!hull.empty()) {
    data.hull = study::read_hull_polygon(hull);
    inputs.push_back(hull);
  }
  const study::Crown_study_result result = study::run_crown_study(&data, options);
  progress.done();
  const study::Crown_study_files files = study::write_crown_study_outputs(result, output, inputs);
  for(const std::string& failure : result.failures) std::cerr << "head_features compare: " << failure << "\n";
  std::cout << "crown study: " << result.rows.size() << " runs on " << result.datasets.size() << " datasets ("
            << data.trees.size() << " reference trees, hull " << (hull.empty() ? std::string("of the points") : hull.string())
            << ") in " << result.seconds << " s\nwrote " << files.csv.string() << ", " << files.markdown.string();
  if(!files.plot.empty()) std::cout << ", " << files.plot.string();
  std::cout << "\n";
  if(!result.failures.empty()) throw std::runtime_error(std::to_string(result.failures.size()) + " detector runs failed");
  return exit_ok;
}
#endif // CGAL_HEAD_FEATURES_WITH_TERRAIN

} // namespace

int run_compare(const std::vector<std::string>& args)
{
  const std::string usage = "head_features compare [--quick] [--methods a,b] [--surfaces s,t] [--seed N] "
                            "[--noise 0,0.1|none] [--noise-surfaces s,t] [--noise-resolution 0-3] [--no-sweep] -o OUTDIR\n"
                            "       head_features compare --terrain POINTS [--methods a,b] -o OUTDIR\n"
                            "       head_features compare --crowns POINTS --reference TREES.csv [--hull HULL.json] "
                            "[--cells 0.25,0.5,1] [--crown-methods a,b] [--densities 2,5,15|none] -o OUTDIR";
  std::string surfaces_help = "Compares every curvature estimator with the exact curvature of analytic surfaces ("
                              "surfaces:";
  for(const std::string& s : study::study_surface_names()) surfaces_help += " " + s;
  surfaces_help += ") at four resolutions: normalised L1 error, correlation, outliers, observed convergence order.";
  const Arguments arguments(args, compare_flags());
  if(arguments.help_requested()) {
    std::cout << help_text(usage, surfaces_help, compare_flags());
    return exit_ok;
  }
  if(!arguments.positional().empty())
    throw Usage_error("unexpected argument '" + arguments.positional().front() + "' (see --help)");
  const auto output = arguments.get("o");
  if(!output || output->empty()) throw Usage_error("missing -o OUTDIR (see --help)");

  if(const auto crowns = arguments.get("crowns")) {
    if(arguments.has("terrain")) throw Usage_error("--crowns and --terrain are two studies: choose one");
#if CGAL_HEAD_FEATURES_WITH_TERRAIN
    Progress progress(arguments.has("quiet"));
    return run_crown_comparison(arguments, *crowns, *output, progress);
#else
    throw Usage_error(std::string("--crowns: ") + without_terrain_support);
#endif
  }
  for(const char* flag : {"reference", "hull", "cells", "crown-methods", "densities"})
    if(arguments.has(flag)) throw Usage_error(std::string("--") + flag + " belongs to compare --crowns");

  study::Study_options options;
  options.quick = arguments.has("quick");
  const double seed = arguments.get_number("seed", options.seed);
  if(seed < 0 || seed > std::numeric_limits<unsigned>::max() || seed != std::floor(seed))
    throw Usage_error("option --seed expects a non-negative integer");
  options.seed = static_cast<unsigned>(seed);
  if(const auto methods = arguments.get("methods")) {
    options.methods = split_list(*methods);
    for(const std::string& m : options.methods)
      if(!find_estimator(m)) {
        std::string known;
        for(const Estimator_info& e : estimator_registry()) known += (known.empty() ? "" : ", ") + std::string(e.name);
        throw Usage_error("unknown estimator '" + m + "' in --methods (known: " + known + ")");
      }
    if(options.methods.empty()) throw Usage_error("--methods needs at least one estimator");
  }
  if(const auto surfaces = arguments.get("surfaces")) {
    options.surfaces = split_list(*surfaces);
    const auto& all = study::study_surface_names();
    for(const std::string& s : options.surfaces)
      if(std::find(all.begin(), all.end(), s) == all.end())
        throw Usage_error("unknown surface '" + s + "' in --surfaces (see --help)");
    if(options.surfaces.empty()) throw Usage_error("--surfaces needs at least one surface");
  }
  if(const auto noise = arguments.get("noise")) {
    options.noise_levels.clear();
    if(*noise != "none")
      for(const std::string& item : split_list(*noise)) {
        char* end = nullptr;
        const double x = std::strtod(item.c_str(), &end);
        if(end == item.c_str() || *end != '\0' || !(x >= 0) || !std::isfinite(x))
          throw Usage_error("--noise expects non-negative numbers separated by commas, or none");
        options.noise_levels.push_back(x);
      }
  }
  if(const auto surfaces = arguments.get("noise-surfaces")) {
    options.noise_surfaces = split_list(*surfaces);
    const auto& all = study::study_surface_names();
    for(const std::string& s : options.noise_surfaces)
      if(std::find(all.begin(), all.end(), s) == all.end())
        throw Usage_error("unknown surface '" + s + "' in --noise-surfaces (see --help)");
  }
  const double noise_resolution = arguments.get_number("noise-resolution", options.noise_resolution);
  if(!(noise_resolution >= 0 && noise_resolution <= 3) || noise_resolution != std::floor(noise_resolution))
    throw Usage_error("option --noise-resolution expects 0, 1, 2 or 3");
  options.noise_resolution = static_cast<unsigned>(noise_resolution);
  options.bandwidth_sweep = !arguments.has("no-sweep");
  Progress progress(arguments.has("quiet"));
  if(const auto terrain = arguments.get("terrain"))
    return run_terrain_comparison(*terrain, *output, options.methods, progress);
  options.progress = [&progress](const std::string& what) { progress.step(what); };

  const study::Study_result result = study::run_estimator_study(options);
  progress.done();
  const study::Study_files files = study::write_study_outputs(result, *output);
  for(const std::string& failure : result.failures) std::cerr << "head_features compare: " << failure << "\n";
  std::cout << "compared " << result.methods.size() << " estimators on " << result.surfaces.size()
            << " surfaces in " << result.seconds << " s\n"
            << "wrote " << files.csv.string() << ", " << files.convergence.string() << ", "
            << files.markdown.string();
  if(!files.noise.empty()) std::cout << ", " << files.noise.string();
  for(const auto& plot : files.plots) std::cout << ", " << plot.string();
  std::cout << "\n";
  if(!result.failures.empty()) throw std::runtime_error(std::to_string(result.failures.size()) + " estimator runs failed");
  return exit_ok;
}

} // namespace cli
} // namespace CGAL_Head_features
