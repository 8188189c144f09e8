// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_LANDMARKS_H
#define CGAL_HEAD_FEATURES_LANDMARKS_H

// Named 3D landmarks (control points) of a head and the ones looked for but not found; their
// files are io/landmark_io.h's.

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_head
/// one found landmark, in input coordinates; `vertex` is the index in the file as read.
struct Landmark {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::int64_t vertex = -1;
  std::string area;  ///< the important area it was found in ("nose", "right_eye", "midline", ...)
  /// how well it fits the face shape model, in [0, 1] (`check_landmarks_with_face_model()`);
  /// NaN when it was not checked (a landmark the model does not hold).
  double confidence = std::numeric_limits<double>::quiet_NaN();
  std::string source = "detector";  ///< "detector", or "face_model" when placed by the model
};

/// \ingroup HF_head
/// a landmark that was looked for but not found, and why.
struct Missing_landmark {
  std::string name;
  std::string reason;
};

struct Landmark_set {
  std::vector<Landmark> landmarks;
  std::vector<Missing_landmark> missing;

  const Landmark* find(const std::string& name) const
  {
    for(const auto& l : landmarks)
      if(l.name == name) return &l;
    return nullptr;
  }
};

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_LANDMARKS_H
