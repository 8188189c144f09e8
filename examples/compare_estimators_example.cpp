// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
// Compares every registered curvature estimator with the exact curvature of analytic surfaces
// (seed 001, Approach 1) and prints the observed convergence orders.
//
//   compare_estimators_example [OUTDIR] [--full]
//
// Without arguments it runs the quick study into ./compare_estimators_output; --full runs the
// study of doc/estimator_comparison.md (about a minute). The same engine is behind
// `head_features compare`.
#include "estimator_study.h"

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
  for(int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if(arg == "--full") options.quick = false;
    else output = arg;
  }

  try {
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
