// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_CONTROL_POINTS_H
#define CGAL_HEAD_FEATURES_CONTROL_POINTS_H

// Control points of a head (seed 000 §3.4) found by plain geometric rules in the head frame:
// extreme points of the separated areas and of their feature vertices, and the valleys and
// corners of the midline profile. A point without a rule that applies is reported missing.

#include <CGAL_Head_features/head/area_separation.h>
#include <CGAL_Head_features/head/landmarks.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_head
/// options of `find_control_points()`.
struct Control_point_options {
  /// a vertex of an eye or lips area is a feature vertex when its |H| reaches this multiple of
  /// the area's mean |H| (seed 000 §4.4 thresholds each area at its own average).
  double feature_factor = 1.0;
  /// an area with fewer vertices than this is treated as not found.
  std::size_t min_area_vertices = 10;
};

/// \ingroup HF_head
/// finds the control points: nose_tip, nose_root and chin from `profile`; the outer and inner
/// corner of each eye as the feature vertices of the eye area farthest from and closest to the
/// symmetry plane; the mouth corners as the lips' feature vertices farthest right and left; the
/// top and bottom of each ear as the highest and lowest feature vertex of its area. `vertex` is the mesh
/// vertex index; positions are in input coordinates.
///
/// \param abs_mean_curvature |H| per vertex index (NaN where unknown)
/// \param areas `Head_area` per vertex index
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Landmark_set find_control_points(const TriangleMesh& tm, const Head_frame& frame, const Face_profile& profile,
                                 const std::vector<std::int32_t>& areas, const std::vector<double>& abs_mean_curvature,
                                 const Control_point_options& options = {},
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using Geometry = internal::Mesh_geometry<TriangleMesh, NamedParameters>;
  const auto vpm = Geometry::vertex_point_map(tm, np);
  const auto index = get(CGAL::vertex_index, tm);
  const std::size_t n = num_vertices(tm);
  if(areas.size() != n || abs_mean_curvature.size() != n)
    throw Invalid_input("find_control_points: one area and one |H| per vertex expected");
  std::vector<Eigen::Vector3d> input(n), canonical(n);
  for(auto v : vertices(tm)) {
    const std::size_t i = get(index, v);
    input[i] = internal::to_eigen(get(vpm, v));
    canonical[i] = frame.to_canonical(input[i]);
  }

  Landmark_set set;
  auto add = [&](const std::string& name, std::size_t vertex, const std::string& area) {
    set.landmarks.push_back({name, input[vertex], std::int64_t(vertex), area});
  };
  auto add_profile = [&](const std::string& name, std::size_t vertex, const std::string& why) {
    if(vertex == Face_profile::no_vertex) set.missing.push_back({name, why});
    else add(name, vertex, name == "nose_tip" || name == "nose_root" ? "nose" : "midline");
  };
  auto problem_about = [&](const std::string& key) {
    for(const auto& p : profile.problems)
      if(p.rfind(key, 0) == 0 || p == "no nose tip") return p;
    return "an earlier profile point is missing (" + (profile.problems.empty() ? std::string("unknown") : profile.problems.front()) + ")";
  };
  add_profile("nose_tip", profile.nose_tip, "no nose tip");
  add_profile("nose_root", profile.nose_root, problem_about("nose_root"));
  add_profile("chin", profile.chin, problem_about("chin"));

  // the feature vertices of an area, then the one maximising `score` among them
  auto area_members = [&](int area) {
    std::vector<std::size_t> members;
    for(std::size_t i = 0; i < n; ++i)
      if(areas[i] == area) members.push_back(i);
    return members;
  };
  auto features_of = [&](const std::vector<std::size_t>& members) {
    double sum = 0;
    std::size_t count = 0;
    for(std::size_t i : members)
      if(std::isfinite(abs_mean_curvature[i])) sum += abs_mean_curvature[i], ++count;
    std::vector<std::size_t> features;
    if(!count) return features;
    const double threshold = options.feature_factor * sum / double(count);
    for(std::size_t i : members)
      if(std::isfinite(abs_mean_curvature[i]) && abs_mean_curvature[i] >= threshold) features.push_back(i);
    return features;
  };
  auto extreme = [&](const std::vector<std::size_t>& candidates, const std::function<double(const Eigen::Vector3d&)>& score) {
    std::size_t best = Face_profile::no_vertex;
    double best_score = -std::numeric_limits<double>::infinity();
    for(std::size_t i : candidates)
      if(const double s = score(canonical[i]); s > best_score) best_score = s, best = i;
    return best;
  };

  for(const int eye : {int(right_eye), int(left_eye)}) {
    const std::string side = eye == right_eye ? "right" : "left";
    const double sign = eye == right_eye ? 1 : -1;  // the subject's right is +x of the head frame
    const std::vector<std::size_t> members = area_members(eye);
    const std::string name = head_area_name(eye);
    if(members.size() < options.min_area_vertices) {
      for(const char* what : {"_eye_outer", "_eye_inner"})
        set.missing.push_back({side + what, "the " + name + " area was not found (" + std::to_string(members.size()) + " vertices)"});
      continue;
    }
    const std::vector<std::size_t> features = features_of(members);
    add(side + "_eye_outer", extreme(features, [&](const Eigen::Vector3d& c) { return sign * c.x(); }), name);
    add(side + "_eye_inner", extreme(features, [&](const Eigen::Vector3d& c) { return -sign * c.x(); }), name);
  }

  {
    const std::vector<std::size_t> members = area_members(lips);
    if(members.size() < options.min_area_vertices) {
      for(const char* side : {"right", "left"})
        set.missing.push_back({std::string(side) + "_mouth_corner", "the lips area was not found"});
    } else {
      const std::vector<std::size_t> features = features_of(members);
      add("right_mouth_corner", extreme(features, [](const Eigen::Vector3d& c) { return c.x(); }), "lips");
      add("left_mouth_corner", extreme(features, [](const Eigen::Vector3d& c) { return -c.x(); }), "lips");
    }
  }

  for(const int ear : {int(right_ear), int(left_ear)}) {
    const std::string side = ear == right_ear ? "right" : "left";
    const std::vector<std::size_t> members = area_members(ear);
    if(members.size() < options.min_area_vertices) {
      for(const char* what : {"_ear_top", "_ear_bottom"})
        set.missing.push_back({side + what, "no " + side + " ear area: no important-area component is centred beyond half a head size to the " +
                                                side + " of the symmetry plane (no ear in the scan, or the ears merged with the face area)"});
      continue;
    }
    // the feature vertices trace the helix and the lobe; the dilated area reaches beyond them
    const std::vector<std::size_t> features = features_of(members);
    add(side + "_ear_top", extreme(features, [](const Eigen::Vector3d& c) { return c.z(); }), head_area_name(ear));
    add(side + "_ear_bottom", extreme(features, [](const Eigen::Vector3d& c) { return -c.z(); }), head_area_name(ear));
  }
  return set;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_CONTROL_POINTS_H
