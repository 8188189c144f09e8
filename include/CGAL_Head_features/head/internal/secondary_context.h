// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_HEAD_INTERNAL_SECONDARY_CONTEXT_H
#define CGAL_HEAD_FEATURES_HEAD_INTERNAL_SECONDARY_CONTEXT_H

// What the per-area detectors of the secondary control points share.

#include <CGAL_Head_features/head/area_separation.h>
#include <CGAL_Head_features/head/internal/head_geometry.h>
#include <CGAL_Head_features/head/secondary_control_point_options.h>
#include <CGAL_Head_features/landmarks.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace CGAL_Head_features {

namespace internal {

/// what the per-area detectors of `find_secondary_control_points()` share: the mesh in canonical
/// coordinates, the primary points they hang from (as found before any was appended), and the
/// set they append to.
struct Secondary_context {
  static constexpr std::size_t none = Face_profile::no_vertex;
  const Head_geometry& m;
  const Head_frame& frame;
  const Face_profile& profile;
  const std::vector<std::int32_t>& areas;
  const std::vector<double>& evaluation;
  const Secondary_control_point_options& options;
  const Landmark_set primary;
  Landmark_set& landmarks;

  /// the half width of the midline band the nose's points are searched in
  double midline_band() const { return std::max(0.02 * frame.scale, m.mean_edge); }

  void add(const std::string& name, std::size_t vertex, const std::string& area, const std::string& why_not)
  {
    if(vertex == none) landmarks.missing.push_back({name, why_not});
    else landmarks.landmarks.push_back({name, m.input[vertex], std::int64_t(vertex), area});
  }
  void add_surface_point(const std::string& name, const Surface_hit& hit, const std::string& area, const std::string& why_not)
  {
    if(hit.vertex == none) landmarks.missing.push_back({name, why_not});
    else landmarks.landmarks.push_back({name, frame.from_canonical(hit.point), std::int64_t(hit.vertex), area});
  }
  /// a primary point as a mesh vertex (the given vertex, or the one nearest its position)
  std::size_t primary_vertex(const std::string& name) const
  {
    const Landmark* l = primary.find(name);
    if(!l) return none;
    const std::size_t n = m.input.size();
    if(l->vertex >= 0 && std::size_t(l->vertex) < n) return std::size_t(l->vertex);
    std::size_t best = none;
    double best_distance = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < n; ++i)
      if(const double d = (m.input[i] - l->position).squaredNorm(); d < best_distance) best_distance = d, best = i;
    return best;
  }
  /// a found primary point's position (canonical), which may lie between vertices
  Eigen::Vector3d primary_point(const std::string& name) const { return frame.to_canonical(primary.find(name)->position); }
  std::string why_missing(const std::string& name) const
  {
    for(const auto& mis : primary.missing)
      if(mis.name == name) return name + " is missing (" + mis.reason + ")";
    return name + " is missing";
  }
  std::vector<std::size_t> members_of(int area) const { return vertices_of_area(areas, area); }
  std::vector<std::size_t> features_of(const std::vector<std::size_t>& members) const { return members_at_least_mean(members, evaluation); }
};

} // namespace internal

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_HEAD_INTERNAL_SECONDARY_CONTEXT_H
