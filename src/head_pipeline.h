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

/// options of `run_head_pipeline()`.
struct Head_pipeline_options {
  Head_frame_options frame;             ///< `frame.up` / `frame.forward` set = method "given"
  Important_area_options areas;         ///< `Area_mode::automatic` by default: the seed recipe unless the head is detailed
  Area_separation_options separation;
  Control_point_options control_points;
  bool find_landmarks = true;
  bool find_features = true;             ///< the per-area features of seed 000 §4.5 (head_features_step.h, seed recipes)
  /// the landmark constellation the detections are checked against (empty: no check, no face score).
  Face_shape_model face_model = default_face_shape_model();
  Face_model_check_options face_check;
  /// with an estimated frame, also try it upside down (up and right negated); and try the nose
  /// root within each of `root_reaches` head sizes above the tip, as the deepest valley and as the
  /// corner of the profile. Of these hypotheses the one whose landmarks fit the face model best
  /// (lowest `Face_shape_fit::cost`) is kept; the default frame and profile win ties.
  bool try_hypotheses = true;
  std::vector<double> root_reaches{0.45, 0.3, 0.2};
};

/// what `run_head_pipeline()` computed; `areas_of_vertex` and landmark vertices are mesh indices
/// until `translate_to_file_vertices()`.
struct Head_pipeline_result {
  Head_frame_estimate frame;
  std::size_t nose_tip_vertex = Face_profile::no_vertex;
  Important_area_report areas;
  Area_separation_report separation;
  std::vector<std::int32_t> area_of_vertex;  ///< `Head_area` per mesh vertex index
  std::vector<double> evaluation;            ///< the important-area evaluation per mesh vertex index (NaN where unknown)
  std::vector<std::uint8_t> thresholded;     ///< evaluation >= areas.threshold, before the morphology
  std::vector<std::uint8_t> selected;        ///< the important-area selection per mesh vertex index
  // further per-step results: add one field per step here
  std::vector<std::uint8_t> features;        ///< the per-area feature mask per mesh vertex index (empty without find_features)
  std::vector<double> feature_evaluation;    ///< the evaluation each area's recipe thresholded (NaN outside the areas)
  Landmark_set landmarks;                    ///< vertex = mesh vertex index
  Face_model_check_report face_check;        ///< the face model's fit, face score and replacements
  bool frame_flipped = false;                ///< the estimated frame was turned upside down (more face-like)
  std::string hypothesis = "default";        ///< the frame and nose-root hypothesis kept
  std::size_t n_hypotheses = 1;              ///< hypotheses whose landmarks were scored
  std::vector<std::pair<std::string, double>> timings;  ///< step name, seconds
};

/// runs frame estimation, Meyer curvature, important areas, separation and control points. When
/// no head is found, returns after the frame step with `frame.found == false`.
Head_pipeline_result run_head_pipeline(const Mesh& mesh, const Head_pipeline_options& options = {});

/// finds the primary (`find_control_points()`) and secondary (`find_secondary_control_points()`)
/// control points of a head whose frame, profile and areas are known; `mean_curvature` is the
/// signed H per mesh vertex index (NaN where unknown), whose magnitude picks each area's feature
/// vertices (those at least the area's mean), unless `feature_mask` (0/1 per vertex, e.g. the
/// per-area features of seed 000 §4.5) is given: then an area's feature vertices are its masked
/// ones. `evaluation` guides the lid and lip lines. Appends a timing per step to `timings`.
Landmark_set find_head_landmarks(const Mesh& mesh, const Head_frame& frame, const Face_profile& profile,
                                 const std::vector<std::int32_t>& area_of_vertex, const std::vector<double>& mean_curvature,
                                 const std::vector<double>& evaluation, const Control_point_options& options,
                                 const std::vector<std::uint8_t>* feature_mask,
                                 std::vector<std::pair<std::string, double>>& timings);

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
