// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_HEAD_STEP_PICTURES_H
#define CGAL_HEAD_FEATURES_HEAD_STEP_PICTURES_H

// Pictures of every step of the head pipeline (seed 000 §3.3-§3.5), front and side views, so
// that a user can see where a landmark went wrong: the curvature evaluation, the vertices at or
// above its average, the selection after the morphology, the separated areas, the landmarks.

#include "head_pipeline.h"

#include <filesystem>
#include <string>
#include <vector>

namespace CGAL_Head_features {

/// options of `write_head_step_pictures()`.
struct Head_step_picture_options {
  int view_size = 600;             ///< width and height of one view, in pixels
  std::string head_name;           ///< shown in the titles; empty = no name
  std::string evaluation_name = "|H| (Meyer)";  ///< what `Head_pipeline_result::evaluation` holds
};

/// the file names `write_head_step_pictures()` writes, in step order.
const std::vector<std::string>& head_step_picture_names();

/// writes OUT_DIR/steps_1_curvature.png, steps_2_thresholded.png, steps_3_morphology.png,
/// steps_4_areas.png and steps_5_landmarks.png (front and side views of `mesh`, the mesh that
/// `run_head_pipeline()` got) and returns their paths. Throws `Invalid_input` when `result` has
/// no head frame or its per-vertex vectors do not match `mesh`, `Io_error` when a file cannot be written.
std::vector<std::filesystem::path> write_head_step_pictures(const std::filesystem::path& out_dir, const Mesh& mesh,
                                                            const Head_pipeline_result& result,
                                                            const Head_step_picture_options& options = {});

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_HEAD_STEP_PICTURES_H
