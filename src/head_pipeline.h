// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_SRC_HEAD_PIPELINE_H
#define CGAL_HEAD_FEATURES_SRC_HEAD_PIPELINE_H

// The automatic head pipeline on the concrete mesh type: frame, important areas (seed recipe),
// area separation, control points, and the files of `head_features auto` / `areas`.

#include "mesh_template_instances.h"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_Head_features {

/// options of `run_head_pipeline()`: those of the landmark method and the per-area features.
struct Head_pipeline_options : Facial_landmark_options {
  bool find_features = true;  ///< the per-area features of seed 000 §4.5 (head_features_step.h, seed recipes)
};

/// what `run_head_pipeline()` computed: the landmark method's result and the per-area features;
/// per-vertex vectors and landmark vertices are mesh indices until `translate_to_file_vertices()`.
struct Head_pipeline_result : Facial_landmark_result {
  std::vector<std::uint8_t> thresholded;     ///< evaluation >= areas.threshold, before the morphology
  std::vector<std::uint8_t> features;        ///< the per-area feature mask per mesh vertex index (empty without find_features)
  std::vector<double> feature_evaluation;    ///< the evaluation each area's recipe thresholded (NaN outside the areas)
};

/// runs `detect_facial_landmarks()` and the per-area features. When no head is found, returns
/// after the frame step with `frame.found == false`.
Head_pipeline_result run_head_pipeline(const Mesh& mesh, const Head_pipeline_options& options = {});

/// the file vertex index of mesh vertex `v` (`mesh_to_file`, or `v` itself when it is empty).
std::int64_t file_vertex_of(const Read_report& read, std::int64_t v);

/// writes OUTDIR/regions.ply, regions.png, report.json and (when landmarks were looked for)
/// landmarks.json, landmarks.pp, landmarks.csv and landmarks.png; `extra_timings` (e.g. reading)
/// go first in report.json.
void write_head_outputs(const std::filesystem::path& output_directory, const std::filesystem::path& input_path,
                        const Mesh& mesh, const Read_report& read, const Head_pipeline_result& result,
                        const std::vector<std::pair<std::string, double>>& extra_timings, bool write_landmarks);

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_SRC_HEAD_PIPELINE_H
