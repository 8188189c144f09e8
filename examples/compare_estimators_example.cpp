// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
// Compares every registered curvature estimator with the exact curvature of analytic surfaces
// (seed 001, Approach 1) and prints the observed convergence orders.
//
//   compare_estimators_example [OUTDIR] [--full]
//   compare_estimators_example [OUTDIR] --terrain POINTS
//
// Without arguments it runs the quick study into ./compare_estimators_output; --full runs the
// study of doc/estimator_comparison.md (about a minute). The same engine is behind
// `head_features compare`. With --terrain it runs the smoothing study of seed 001 (approach 2) on
// a point cloud instead: TIN against grid of the cell means (doc/terrain.md).
#include "estimator_study.h"
#include "terrain_study.h"

#include <CGAL_Head_features/terrain/point_cloud_io.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <iomanip>
#include <iostream>
#include <string>

namespace HF = CGAL_Head_features;

int main(int argc, char** argv)
{
  std::string output = "compare_estimators_output";
  HF::study::Study_options options;
  options.quick = true;
  // the quick run keeps a small noise part (two levels, no sweep); --full runs all of it
  options.noise_levels = {0, 0.1};
  options.bandwidth_sweep = false;
  std::string terrain;
  for(int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if(arg == "--full") {
      options.quick = false;
      options.noise_levels = HF::study::Study_options().noise_levels;
      options.bandwidth_sweep = true;
    }
    else if(arg == "--terrain" && i + 1 < argc) terrain = argv[++i];
    else output = arg;
  }

  try {
    if(!terrain.empty()) {
      const HF::Terrain_point_cloud cloud = HF::read_point_cloud(terrain);
      const HF::study::Smoothing_study_result result = HF::study::run_smoothing_study(cloud.points, {}, terrain);
      const HF::study::Smoothing_study_files files = HF::study::write_smoothing_study_outputs(result, output, {terrain});
      for(const HF::study::Smoothing_resolution& s : result.resolutions)
        std::cout << "cell " << s.cell_size << ": " << (s.used ? "used, " + std::to_string(s.n_compared) + " cells compared"
                                                               : "dropped, " + s.dropped_because) << "\n";
      std::cout << result.rows.size() << " rows in " << files.csv.string() << ", tables in " << files.markdown.string()
                << " (" << result.seconds << " s)\n";
      for(const std::string& failure : result.failures) std::cerr << "failed: " << failure << "\n";
      return result.failures.empty() ? EXIT_SUCCESS : EXIT_FAILURE;
    }
    const HF::study::Study_result result = HF::study::run_estimator_study(options);
    const HF::study::Study_files files = HF::study::write_study_outputs(result, output);

    // observed order p in error ~ h^p: about 2 for a consistent second-order scheme on a regular
    // mesh, about 1 for a quadratic fit on irregular samples, about 0 where a scheme does not converge
    for(const std::string& quantity : HF::study::study_quantities()) {
      std::cout << "\nobserved order of the L1 error of " << (quantity == "mean" ? "H" : "K") << "\n"
                << std::setw(12) << "method";
      for(const std::string& surface : result.surfaces) std::cout << std::setw(16) << surface;
      std::cout << "\n";
      for(const std::string& method : result.methods) {
        std::cout << std::setw(12) << method;
        for(const std::string& surface : result.surfaces)
          for(const HF::study::Convergence_row& c : result.convergence)
            if(c.method == method && c.surface == surface && c.quantity == quantity) {
              if(std::isnan(c.order)) std::cout << std::setw(16) << "-";
              else std::cout << std::setw(16) << std::fixed << std::setprecision(2) << c.order;
            }
        std::cout << "\n";
      }
    }
    std::cout << "\n" << result.rows.size() << " rows in " << files.csv.string() << ", tables in "
              << files.markdown.string() << " (" << std::defaultfloat << result.seconds << " s)\n";
    for(const std::string& failure : result.failures) std::cerr << "failed: " << failure << "\n";
    return result.failures.empty() ? EXIT_SUCCESS : EXIT_FAILURE;
  } catch(const std::exception& e) {
    std::cerr << "compare_estimators_example: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
