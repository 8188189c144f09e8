// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_SRC_HEAD_FEATURES_STEP_H
#define CGAL_HEAD_FEATURES_SRC_HEAD_FEATURES_STEP_H

// The per-area feature step of the head pipeline on the concrete mesh type (seed 000 §4.5): runs
// each distinct estimator of the configuration once through the registry, then
// `detect_area_features()`; and the files of `head_features features`.

#include "estimator_registry.h"
#include <CGAL_Head_features/head/area_features.h>
#include <CGAL_Head_features/head/head_frame.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_Head_features {

/// what `run_area_feature_step()` computed; vectors are indexed by mesh vertex index.
struct Area_feature_step_result {
  Area_feature_configuration configuration;
  Area_feature_report report;
  std::vector<std::uint8_t> feature;  ///< 1 = feature vertex
  std::vector<double> evaluation;     ///< the (truncated) evaluation its area thresholded; NaN elsewhere
  std::vector<std::string> estimator_runs;              ///< "mls", "meyer clamp_cotangents=false", ... each run once
  std::vector<std::pair<std::string, double>> timings;  ///< step name, seconds
};

/// finds the features of every area of `area_of_vertex` (`Head_area` per mesh vertex index) with
/// `configuration`; estimators no area needs are not run. Throws `Invalid_input` for an unknown
/// estimator or parameter and for an `area_of_vertex` of the wrong size.
Area_feature_step_result run_area_feature_step(const Mesh& mesh, const std::vector<std::int32_t>& area_of_vertex,
                                               const Area_feature_configuration& configuration = {});

/// reads the "label" vertex property of a regions.ply written by `head_features areas` / `auto`
/// for `mesh`: `Head_area` per mesh vertex index. Throws `Io_error` when the file cannot be read
/// and `Invalid_input` when it has no label property, another vertex count or other positions.
std::vector<std::int32_t> read_region_labels(const std::filesystem::path& path, const Mesh& mesh);

/// reads the "feature" vertex property of a features.ply written by `head_features features` for
/// `mesh`, with the checks of `read_region_labels()`.
std::vector<std::uint8_t> read_feature_mask(const std::filesystem::path& path, const Mesh& mesh);

/// writes OUTDIR/features.ply (label, feature, evaluation, colours: features red on the area
/// colours), features.png (front and side view) and, when `step` is given, features.json; atomic,
/// never over `input_path`.
void write_feature_outputs(const std::filesystem::path& output_directory, const std::filesystem::path& input_path,
                           const Mesh& mesh, const Head_frame& frame, const std::vector<std::int32_t>& area_of_vertex,
                           const std::vector<std::uint8_t>& feature, const std::vector<double>& evaluation,
                           const Area_feature_step_result* step);

/// the per-area report as JSON: for each area its recipe, threshold interval and counts.
std::string area_features_json(const Area_feature_step_result& step, const std::string& input_name);

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_SRC_HEAD_FEATURES_STEP_H
