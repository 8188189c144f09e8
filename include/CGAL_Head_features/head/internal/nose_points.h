// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_HEAD_INTERNAL_NOSE_POINTS_H
#define CGAL_HEAD_FEATURES_HEAD_INTERNAL_NOSE_POINTS_H

// The nose points of the secondary control points.

#include <CGAL_Head_features/head/area_separation.h>
#include <CGAL_Head_features/head/control_points.h>
#include <CGAL_Head_features/head/internal/head_geometry.h>
#include <CGAL_Head_features/head/internal/secondary_context.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL_Head_features {

namespace internal {

/// the subnasale: the corner where the columella meets the upper lip, as the midline profile's point
/// deepest behind its front hull seen from in front and below (45 degrees down). Where the
/// columella's underside runs level, a profile binned by height sees only its front and hides the
/// corner (`Face_profile::nose_base` is then the lip's deepest point); from below, the underside
/// and the upper lip both face the viewer. The window reaches from 0.35 nose lengths below the nose
/// base to the tip, in front of a plane 0.25 nose lengths behind the base. The corner lies between
/// profile vertices, at the apex of the parabola through the deepest one's depth and its
/// neighbours'; `profile.nose_base` itself where that profile has no corner.
inline Surface_hit subnasale_seen_from_below(const std::vector<Eigen::Vector3d>& canonical, const Face_profile& profile, double band)
{
  const double L = profile.nose_length;
  const Eigen::Vector3d view = Eigen::Vector3d(0, 1, -1).normalized(), across = Eigen::Vector3d(0, 1, 1).normalized();
  std::vector<Eigen::Vector3d> seen(canonical.size(), Eigen::Vector3d::Zero());
  std::vector<std::size_t> window;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for(std::size_t i = 0; i < canonical.size(); ++i) {
    const Eigen::Vector3d& c = canonical[i];
    if(std::abs(c.x() - profile.tip.x()) > band || c.z() > profile.tip.z() || c.z() < profile.base.z() - 0.35 * L ||
       c.y() < profile.base.y() - 0.25 * L)
      continue;
    seen[i] = Eigen::Vector3d(c.x(), c.dot(view), c.dot(across));
    lo = std::min(lo, seen[i].z()), hi = std::max(hi, seen[i].z());
    window.push_back(i);
  }
  Surface_hit hit{profile.base, profile.nose_base};
  if(window.size() < 3) return hit;
  const Profile_hull_depths d = depths_behind_front_hull(front_profile(seen, window, lo, std::nextafter(hi, HUGE_VAL), band), seen);
  const std::size_t k = std::size_t(std::max_element(d.depth.begin(), d.depth.end()) - d.depth.begin());
  // depths at rounding level are a straight profile's, not a corner
  if(k == d.depth.size() || !(d.depth[k] > 1e-9 * L)) return hit;
  hit = {canonical[d.vertex[k]], d.vertex[k]};
  if(k == 0 || k + 1 == d.depth.size()) return hit;
  // the parabola's apex in the across coordinate, between the two neighbours
  const double u0 = d.points[k - 1].x(), u1 = d.points[k].x(), u2 = d.points[k + 1].x();
  const double s0 = (d.depth[k] - d.depth[k - 1]) / (u1 - u0), s1 = (d.depth[k + 1] - d.depth[k]) / (u2 - u1);
  if(!(s0 - s1 > 0)) return hit;
  const double apex = std::clamp(0.5 * (u0 + u1) + s0 * (u2 - u0) / (2 * (s0 - s1)), u0, u2);
  const std::size_t other = apex < u1 ? k - 1 : k + 1;
  const double f = (apex - u1) / (d.points[other].x() - u1);
  hit.point = (1 - f) * canonical[d.vertex[k]] + f * canonical[d.vertex[other]];
  return hit;
}

/// why the points below the nose tip are missing, when the profile has no tip or no base
inline std::string missing_nose_base_reason(const Face_profile& profile)
{
  if(profile.nose_tip == Face_profile::no_vertex) return "no nose tip in the face profile";
  return "no nose base in the face profile (" + (profile.problems.empty() ? std::string("unknown") : profile.problems.front()) + ")";
}

/// the nose's midline points (`find_secondary_control_points()`): nose_middle, nose_bridge (at the
/// upper lids' heights), columella and subnasale.
inline void find_nose_midline_points(Secondary_context& s, const Surface_hit& subnasale, const std::vector<double>& upper_lid_heights)
{
  const Head_geometry& m = s.m;
  const std::vector<Eigen::Vector3d>& c = s.m.canonical;
  const std::size_t n = s.m.canonical.size();
  const Head_frame& frame = s.frame;
  const Face_profile& profile = s.profile;
  constexpr std::size_t none = Face_profile::no_vertex;
  const double midline_band = s.midline_band();
  const std::size_t tip = profile.nose_tip;
  // the frontmost surface point of the midline band at height z on the nose's ridge, which faces
  // forward: a point between vertices, so that it does not move by up to half an edge with the
  // sampling, then moved onto the midline plane (`internal::Midline_cut`) as the columella and the
  // subnasale are (`vertex` is the mesh vertex nearest the frontmost point)
  const internal::Midline_cut midline(c, m.triangles);
  auto on_midline = [&](const Eigen::Vector3d& p) { return midline.nearest(p, 3 * m.mean_edge); };
  auto add_midline_point = [&](const std::string& name, double z, const std::string& why_not) {
    const internal::Surface_hit hit = internal::frontmost_point_at_height(m, profile.tip.x(), midline_band, z);
    if(hit.vertex == none) s.landmarks.missing.push_back({name, why_not});
    else s.landmarks.landmarks.push_back({name, frame.from_canonical(on_midline(hit.point)), std::int64_t(hit.vertex), "nose"});
  };
  const std::string no_tip = "no nose tip in the face profile";
  const std::string no_root = profile.problems.empty() ? std::string("no nose root") : profile.problems.front();
  if(tip == none || profile.nose_root == none) {
    s.landmarks.missing.push_back({"nose_middle", tip == none ? no_tip : no_root});
  } else {
    add_midline_point("nose_middle", 0.5 * (profile.tip.z() + profile.root.z()), "the midline meets no face half way between the nose tip and root");
  }
  if(tip == none || upper_lid_heights.empty()) {
    s.landmarks.missing.push_back({"nose_bridge", tip == none ? no_tip : "no upper lid point was found (the level of the nose bridge)"});
  } else {
    double level = 0;
    for(double z : upper_lid_heights) level += z;
    add_midline_point("nose_bridge", level / double(upper_lid_heights.size()), "the midline meets no face at the level of the upper lids");
  }
  const std::string no_base = missing_nose_base_reason(profile);
  if(tip == none || profile.nose_base == none) {
    s.landmarks.missing.push_back({"columella", no_base});
    s.landmarks.missing.push_back({"subnasale", no_base});
  } else {
    // the columella half way down to the subnasale (not to the nose base, which a level underside
    // hides). The underside can run almost level there, where a cut at one height is ill-conditioned
    // (on a scan it can run several mm back over a fraction of a mm of height): the frontmost vertex
    // within half an edge of it
    std::size_t columella = none;
    const double z = 0.5 * (profile.tip.z() + subnasale.point.z()), half = std::max(0.5 * m.mean_edge, 0.005 * frame.scale);
    for(std::size_t i = 0; i < n; ++i)
      if(std::abs(c[i].x() - profile.tip.x()) <= midline_band && std::abs(c[i].z() - z) <= half && (columella == none || c[i].y() > c[columella].y()))
        columella = i;
    s.add_surface_point("columella", {columella == none ? Eigen::Vector3d::Zero() : on_midline(c[columella]), columella}, "nose",
                      "no midline vertex half way between the nose tip and the subnasale");
    s.add_surface_point("subnasale", {on_midline(subnasale.point), subnasale.vertex}, "nose", "");
  }
}

/// the nostrils (`find_secondary_control_points()`): a modelled nostril hole's rim point, else the
/// nose-area feature vertex farthest lateral plus down within the nose's half width, else the alar
/// base.
inline void find_nostrils(Secondary_context& s)
{
  const Head_geometry& m = s.m;
  const std::vector<Eigen::Vector3d>& c = s.m.canonical;
  const std::size_t n = s.m.canonical.size();
  const Face_profile& profile = s.profile;
  const Secondary_control_point_options& options = s.options;
  constexpr std::size_t none = Face_profile::no_vertex;
  const std::size_t tip = profile.nose_tip;
  const std::string no_base = missing_nose_base_reason(profile);
  const std::vector<std::size_t> nose_members = s.members_of(nose);
  const std::vector<std::size_t> features = s.features_of(nose_members);
  // a modelled nostril is a hole: an opening that is neither an eye nor the mouth and lies wholly
  // within the nose's reach (not the rim of a face-only scan passing by). Its rim is the nostril
  // itself, whatever the area separation and the curvature (none on a rim) say.
  std::vector<std::size_t> nostril_rims;
  const double reach = 0.5 * std::max(profile.nose_length, m.mean_edge);
  auto near_nose = [&](std::size_t v) { return std::abs(c[v].x() - profile.tip.x()) <= reach && c[v].y() >= profile.tip.y() - 2 * reach; };
  if(tip != none)
    for(const Face_opening& opening : classify_face_openings(m.border_loops, c, profile))
      if(opening.area == no_area && std::all_of(opening.vertices.begin(), opening.vertices.end(), near_nose))
        nostril_rims.insert(nostril_rims.end(), opening.vertices.begin(), opening.vertices.end());
  // the orbitonasal canon: the nose is as wide as the eyes' inner corners are apart (Farkas,
  // Hreczko, Kolar and Munro 1985 found it within a few mm), so the inner corners bound the alae
  std::vector<double> inner_corner_offsets;
  for(const char* side : {"right_eye_inner", "left_eye_inner"})
    if(const std::size_t v = s.primary_vertex(side); v != none) inner_corner_offsets.push_back(std::abs(c[v].x() - profile.tip.x()));
  for(const char* side : {"right", "left"}) {
    const std::string name = std::string(side) + "_nostril";
    const double sign = side == std::string("right") ? 1 : -1;
    if(tip == none || profile.nose_base == none) {
      s.landmarks.missing.push_back({name, no_base});
      continue;
    }
    auto lateral_plus_down = [&](std::size_t i) { return sign * (c[i].x() - profile.tip.x()) - (c[i].z() - profile.tip.z()); };
    std::size_t best = none;
    double best_score = -std::numeric_limits<double>::infinity();
    // a nostril hole on this side: its rim's vertex farthest lateral plus down. Its rim may reach a
    // little above the tip's height or within the columella's reach (a scan's nostrils can lie level
    // with its tip, and a remesh leaves three-vertex holes), so the window below is not applied.
    for(std::size_t i : nostril_rims)
      if(sign * (c[i].x() - profile.tip.x()) > 0)
        if(const double score = lateral_plus_down(i); score > best_score) best_score = score, best = i;
    if(best != none) {
      s.add(name, best, "nose", "");
      continue;
    }
    if(nose_members.size() < options.min_area_vertices) {
      s.landmarks.missing.push_back({name, "the nose area was not found (" + std::to_string(nose_members.size()) + " vertices)"});
      continue;
    }
    double max_lateral = options.nostril_max_lateral * std::max(profile.nose_length, m.mean_edge);
    if(!inner_corner_offsets.empty()) {
      max_lateral = 0;
      for(double d : inner_corner_offsets) max_lateral += d / double(inner_corner_offsets.size());
    }
    // lateral-inferior: between the tip and a little below the base, on this side, and out of the
    // columella's reach (nostril_min_lateral), so that the upper lip below a low base is not taken
    const double length = std::max(profile.tip.z() - profile.base.z(), m.mean_edge);
    for(std::size_t i : features) {
      const double dx = sign * (c[i].x() - profile.tip.x());
      if(dx < options.nostril_min_lateral * max_lateral || c[i].z() > profile.tip.z() || c[i].z() < profile.base.z() - 0.5 * length ||
         c[i].y() < profile.base.y() - options.nostril_max_depth_behind_base * profile.nose_length)
        continue;
      if(const double score = lateral_plus_down(i); score > best_score) best_score = score, best = i;
    }
    // well beyond the nose's half width the feature vertex is on the cheek: the alar base is then
    // the lateral end of the concave crease around the ala between the tip and subnasale heights
    // (a vertex concave seen from the front lies behind the mean of its neighbours), within the half width
    if(best != none && sign * (c[best].x() - profile.tip.x()) > options.nostril_lateral_tolerance * max_lateral) {
      std::size_t crease = none;
      for(std::size_t i = 0; i < n; ++i) {
        const double dx = sign * (c[i].x() - profile.tip.x());
        if(dx <= 0.15 * max_lateral || dx > max_lateral || c[i].z() > profile.tip.z() || c[i].z() < profile.base.z() ||
           c[i].y() < profile.tip.y() - profile.nose_length || m.neighbours[i].empty())
          continue;
        double mean_y = 0;
        for(std::size_t w : m.neighbours[i]) mean_y += c[w].y();
        if(mean_y / double(m.neighbours[i].size()) <= c[i].y()) continue;
        if(crease == none || dx > sign * (c[crease].x() - profile.tip.x())) crease = i;
      }
      best = crease;
    }
    s.add(name, best, "nose", "no nose feature vertex below the tip within the nose's half width on the " + std::string(side) + " side");
  }
}

} // namespace internal

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_HEAD_INTERNAL_NOSE_POINTS_H
