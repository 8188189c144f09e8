// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_TEST_SUPPORT_LANDMARK_TRUTH_H
#define CGAL_HEAD_FEATURES_TEST_SUPPORT_LANDMARK_TRUTH_H

// The ground-truth landmarks of the sample heads (HF_SHARED_DATA_DIR/NAME.landmarks.json) and the
// per-landmark error the head tests assert on.

#include <CGAL_Head_features/head/landmark_scoring.h>
#include <CGAL_Head_features/io/landmark_io.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace hf_test {

inline std::filesystem::path ground_truth_path(const std::string& stem)
{
  return std::filesystem::path(HF_SHARED_DATA_DIR) / (stem + ".landmarks.json");
}

inline bool ground_truth_present(const std::string& stem) { return std::filesystem::exists(ground_truth_path(stem)); }

// the whole ground-truth document (landmarks, frame, notes)
inline CGAL_Head_features::Json_value ground_truth_document(const std::string& stem)
{
  std::ifstream in(ground_truth_path(stem), std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return CGAL_Head_features::parse_json(text.str());
}

inline CGAL_Head_features::Landmark_set ground_truth(const std::string& stem)
{
  return CGAL_Head_features::landmarks_from_json(ground_truth_document(stem));
}

// the error of `name` in IOD, infinite when it is missing (so that any bound fails)
inline double nme_of(const CGAL_Head_features::Landmark_score& score, const std::string& name)
{
  const CGAL_Head_features::Landmark_error* e = score.find(name);
  return e && !e->missing ? e->nme : std::numeric_limits<double>::infinity();
}

} // namespace hf_test

#endif // CGAL_HEAD_FEATURES_TEST_SUPPORT_LANDMARK_TRUTH_H
