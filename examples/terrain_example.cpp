// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
// The terrain pipeline of seed 001 on a point cloud: TIN, slope, aspect, H (SO) and K (GB2)
// grids and tree crowns found on the mean-curvature grid.
//
//   terrain_example [POINTS.las|.xyz|.ply] [OUTDIR]
//
// Without arguments it generates a synthetic 100 m x 100 m forest (5 points per square metre),
// runs the pipeline into ./terrain_example_output and scores the crowns against the trees it
// planted. The same engine is behind `head_features terrain`.
#include <CGAL_Head_features/terrain/crown_matching.h>
#include <CGAL_Head_features/terrain/point_cloud_io.h>
#include <CGAL_Head_features/terrain/synthetic_forest.h>

#include "terrain_pipeline.h"

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

namespace HF = CGAL_Head_features;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : "";
  const std::string output = argc > 2 ? argv[2] : "terrain_example_output";
  try {
    HF::Terrain_point_cloud cloud;
    std::vector<HF::Tree_crown> truth;
    if(input.empty()) {
      const HF::Synthetic_forest forest = HF::make_synthetic_forest();
      cloud = forest.cloud;
      truth = forest.crowns;
    } else {
      cloud = HF::read_point_cloud(input);
    }
    HF::Terrain_pipeline_options options;
    options.crowns = true;
    options.cell_size = 0.5;  // crowns of 1.5 m radius need a few cells across
    const HF::Terrain_pipeline_result result = HF::run_terrain_pipeline(std::move(cloud), options);
    const auto files = HF::write_terrain_outputs(result, output, input.empty() ? std::vector<std::filesystem::path>{}
                                                                               : std::vector<std::filesystem::path>{input});

    std::cout << result.n_read << " points, TIN of " << result.tin_report.n_vertices << " vertices, median spacing "
              << result.median_spacing << ", grids of " << result.grids.front().columns << " x "
              << result.grids.front().rows << " cells of " << result.cell_size << "\n"
              << result.crowns.size() << " crowns found; " << files.size() << " files in " << output << " ("
              << result.seconds << " s)\n";
    for(const auto& [step, seconds] : result.timings) std::cout << "  " << step << ": " << seconds << " s\n";
    if(!truth.empty()) {
      // a detection matches a planted crown when its centre is within half the true radius (one cell at least)
      const HF::Crown_evaluation evaluation = HF::evaluate_tree_crowns(result.crowns, truth, result.cell_size);
      std::cout << "against the " << truth.size() << " planted crowns: precision " << evaluation.precision
                << ", recall " << evaluation.recall << ", mean centre error " << evaluation.mean_centre_error << "\n";
    }
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "terrain_example: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
