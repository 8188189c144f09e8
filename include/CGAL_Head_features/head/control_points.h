// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_CONTROL_POINTS_H
#define CGAL_HEAD_FEATURES_CONTROL_POINTS_H

// Control points of a head (seed 000 §3.4) found by plain geometric rules in the head frame:
// extreme points of the separated areas and of their feature vertices, and the valleys and
// corners of the midline profile. Where the mesh offers stronger evidence it is used first:
// an opening (a boundary loop) at eye height beside the symmetry plane is an eye and one across
// the midline below the nose is the mouth, their lateral ends being the corners; without a
// mouth opening, the concave crease between the lips gives the corners. A point without a rule
// that applies is reported missing.

#include <CGAL_Head_features/head/area_separation.h>
#include <CGAL_Head_features/head/eye_fissure.h>
#include <CGAL_Head_features/head/ear_points.h>
#include <CGAL_Head_features/landmarks.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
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
  /// use the mesh's openings (boundary loops) as eyes and mouth where they fit (see `classify_face_openings()`).
  bool use_openings = true;
  /// without an eye opening, take the corners from the palpebral fissure's crease (`find_eye_fissure()`)
  /// before the extremes of the eye area's feature vertices.
  bool use_eye_fissure = true;
  Eye_fissure_options eye_fissure;
  /// use the concave crease between the lips for the mouth corners when there is no mouth opening.
  bool use_lip_crease = true;
  /// a lip crease that does not reach half this many nose lengths to each side of the midline is not
  /// the lip line: the mouth is about as wide as the nose is long (Farkas 1994: ch-ch ~50 mm, n-sn
  /// ~50 mm; the sample heads 1.0-1.45 L).
  double lip_crease_min_width = 0.5;
  /// a mouth opening's rim can stop short of the commissures where the lips touch: its corners follow
  /// the lip crease on beyond the rim's lateral ends by at most this many nose lengths (0: the rim's ends).
  double mouth_corner_reach = 0.25;
  /// without a mouth opening or lip crease, the lip line ends where its valley in the front depth map is
  /// shallower than this share of its depth on the midline.
  double lip_line_end_depth = 0.1;
  /// look for each ear also as the part of the head side standing out of the skull (`find_ear_points()`),
  /// used when the ear area is missing and for its top or bottom where that lies off the part.
  bool use_ear_shape = true;
  Ear_point_options ear_shape;
  /// the ear area's top or bottom is kept when it lies within this many nose lengths of the standing-out part.
  double ear_shape_agreement = 0.05;
  /// the ear top is the highest point of the section y = apex through the plateau's triangles whose
  /// corners lie within this many nose lengths across (x) of the vertex nearest the apex (0: that vertex).
  /// On a head with hair the vertex nearest the apex can lie on the helix rim's inner flank, short of the crest;
  /// too far medially the section climbs onto the head at the auricle's attachment (measured: doc/head_pipeline.md).
  double ear_top_crest_reach = 0.15;
};

/// \ingroup HF_head
/// an opening of the mesh (a boundary loop) in canonical coordinates, and what it was taken for.
struct Face_opening {
  std::vector<std::size_t> vertices;      ///< vertex indices in loop order
  Eigen::Vector3d low, high, centre;      ///< canonical bounding box and vertex centroid
  int area = 0;                           ///< `right_eye`, `left_eye`, `lips` or `no_area`
};

namespace internal {

// the boundary loops of a mesh as vertex-index lists
template <class TriangleMesh>
std::vector<std::vector<std::size_t>> boundary_loops(const TriangleMesh& tm)
{
  const auto index = get(CGAL::vertex_index, tm);
  auto visited = get(CGAL::dynamic_halfedge_property_t<bool>(), tm);
  for(auto h : halfedges(tm)) put(visited, h, false);
  std::vector<std::vector<std::size_t>> loops;
  for(auto h : halfedges(tm)) {
    if(!CGAL::is_border(h, tm) || get(visited, h)) continue;
    std::vector<std::size_t> loop;
    for(auto g : CGAL::halfedges_around_face(h, tm)) {
      put(visited, g, true);
      loop.push_back(get(index, target(g, tm)));
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

} // namespace internal

namespace internal {

// the mesh edges between flagged vertices, as neighbour lists per vertex index
template <class TriangleMesh>
std::vector<std::vector<std::size_t>> neighbours_among(const TriangleMesh& tm, const std::vector<char>& flagged)
{
  const auto index = get(CGAL::vertex_index, tm);
  std::vector<std::vector<std::size_t>> neighbours(flagged.size());
  for(auto e : edges(tm)) {
    const std::size_t a = get(index, source(e, tm)), b = get(index, target(e, tm));
    if(flagged[a] && flagged[b]) neighbours[a].push_back(b), neighbours[b].push_back(a);
  }
  return neighbours;
}

// the window of the lip crease (see `find_control_points()`): its vertices (flags per vertex index,
// empty when the profile lacks the nose base or the window holds no vertex with an H) and mean |H|
struct Lip_window {
  std::vector<char> in_window;
  double mean_abs_h = 0;
};

inline Lip_window lip_window(const std::vector<Eigen::Vector3d>& canonical, const Face_profile& profile,
                             const std::vector<double>& mean_curvature, double scale)
{
  if(profile.nose_base == Face_profile::no_vertex || !(profile.nose_length > 0)) return {};
  const double L = profile.nose_length;
  const double top = profile.base.z();
  // the lips fill the upper half between the nose base and the gnathion (Farkas: sn-sto ~ 22 mm,
  // sto-gn ~ 45 mm); without a chin, one nose length below the base
  const double bottom = profile.chin != Face_profile::no_vertex ? top - 0.5 * (top - profile.chin_point.z()) : top - L;
  const std::size_t n = canonical.size();
  std::vector<char> in_window(n, 0);
  double sum = 0;
  std::size_t count = 0;
  for(std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& c = canonical[i];
    if(c.z() > top || c.z() < bottom || std::abs(c.x() - profile.tip.x()) > L || c.y() < profile.tip.y() - 0.7 * scale ||
       !std::isfinite(mean_curvature[i]))
      continue;
    in_window[i] = 1;
    sum += std::abs(mean_curvature[i]);
    ++count;
  }
  if(!count) return {};
  return {std::move(in_window), sum / double(count)};
}

// the concave vertices of the lip window: H at most minus the window's mean |H|
inline std::vector<char> concave_in_lip_window(const Lip_window& window, const std::vector<double>& mean_curvature)
{
  std::vector<char> concave(window.in_window.size(), 0);
  for(std::size_t i = 0; i < concave.size(); ++i) concave[i] = window.in_window[i] && mean_curvature[i] <= -window.mean_abs_h;
  return concave;
}

// the lip crease: see `find_control_points()`; empty when the profile lacks the nose base
template <class TriangleMesh>
std::vector<std::size_t> lip_crease(const TriangleMesh& tm, const std::vector<Eigen::Vector3d>& canonical,
                                    const Face_profile& profile, const std::vector<double>& mean_curvature,
                                    const Lip_window& window, double scale, double min_width)
{
  if(window.in_window.empty()) return {};
  const double L = profile.nose_length;
  const std::size_t n = canonical.size();
  const std::vector<char> is_crease = concave_in_lip_window(window, mean_curvature);
  // components of the crease vertices over mesh edges
  const auto neighbours = neighbours_among(tm, is_crease);
  const double band = std::max(0.02 * scale, mean_canonical_edge(tm, canonical));
  std::vector<char> seen(n, 0);
  std::vector<std::size_t> best;
  double best_span = 0;
  for(std::size_t s = 0; s < n; ++s) {
    if(!is_crease[s] || seen[s]) continue;
    std::vector<std::size_t> component{s};
    seen[s] = 1;
    for(std::size_t k = 0; k < component.size(); ++k)
      for(std::size_t w : neighbours[component[k]])
        if(!seen[w]) seen[w] = 1, component.push_back(w);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    bool on_midline = false;
    for(std::size_t i : component) {
      lo = std::min(lo, canonical[i].x());
      hi = std::max(hi, canonical[i].x());
      on_midline = on_midline || std::abs(canonical[i].x() - profile.tip.x()) <= band;
    }
    // the mouth is about symmetric: each end at least half the least width from the midline
    const bool both_sides = hi - profile.tip.x() >= 0.5 * min_width * L && profile.tip.x() - lo >= 0.5 * min_width * L;
    if(on_midline && both_sides && hi - lo > best_span) best_span = hi - lo, best = std::move(component);
  }
  return best;
}

// the mouth corners of an opening whose rim stops short of the commissures, where the lips touch (a
// remesh collapses the tip of a slit an edge or two wide): from each lateral end of the rim, the
// concave vertices of the lip window (H <= -its mean |H|) reachable over mesh edges within 0.1 L of
// the end's height and `reach` L beyond it laterally; the most lateral one that rises or falls at
// most half as much as it lies beyond the end, or the end itself
template <class TriangleMesh>
std::array<std::size_t, 2> commissures_beyond_rim(const TriangleMesh& tm, const std::vector<Eigen::Vector3d>& canonical,
                                                  const Face_profile& profile, const std::vector<double>& mean_curvature,
                                                  const Lip_window& window, std::array<std::size_t, 2> ends, double reach)
{
  if(window.in_window.empty() || !(reach > 0)) return ends;
  const double L = profile.nose_length;
  const std::size_t n = canonical.size();
  std::vector<char> walkable = concave_in_lip_window(window, mean_curvature);
  for(std::size_t end : ends) walkable[end] = 1;
  const auto neighbours = neighbours_among(tm, walkable);
  for(std::size_t side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1 : -1;  // +x is the subject's right
    const Eigen::Vector3d& start = canonical[ends[side]];
    std::vector<std::size_t> reached{ends[side]};
    std::vector<char> seen(n, 0);
    seen[ends[side]] = 1;
    for(std::size_t k = 0; k < reached.size(); ++k)
      for(std::size_t w : neighbours[reached[k]]) {
        const double beyond = sign * (canonical[w].x() - start.x());
        if(seen[w] || std::abs(canonical[w].z() - start.z()) > 0.1 * L || beyond > reach * L) continue;
        seen[w] = 1;
        reached.push_back(w);
        // the lip line runs on about level; a crease falling away from it is the cheek's (a smooth,
        // coarse face-only mesh can have one at its commissures, falling steeply down)
        if(beyond > sign * (canonical[ends[side]].x() - start.x()) && std::abs(canonical[w].z() - start.z()) <= 0.5 * beyond) ends[side] = w;
      }
  }
  return ends;
}

// the lateral ends of the lip line: see `find_control_points()`; {no_vertex, no_vertex} when the
// profile lacks the nose base or the midline shows no valley between the lips
template <class TriangleMesh>
std::array<std::size_t, 2> lip_line_corners(const TriangleMesh& tm, const std::vector<Eigen::Vector3d>& canonical,
                                            const Face_profile& profile, double relative_depth, double scale)
{
  constexpr std::size_t none = Face_profile::no_vertex;
  if(profile.nose_base == Face_profile::no_vertex || !(profile.nose_length > 0)) return {none, none};
  const double L = profile.nose_length;
  const double top = profile.base.z();
  // the lower lip ends about 3/4 of the way from the subnasale to the gnathion (Farkas: sn-sto ~ 22 mm,
  // sto-sl ~ 18 mm, sl-gn ~ 27 mm, so sn-sl is ~ 60 % of sn-gn); without a chin, 1.5 nose lengths
  const double bottom = profile.chin != Face_profile::no_vertex ? top - 0.75 * (top - profile.chin_point.z()) : top - 1.5 * L;
  // a cell must hold vertices, and the lip line needs a dozen cells across the mouth (~ L wide)
  const double h = std::max(mean_canonical_edge(tm, canonical), L / 20);
  const int half_columns = int(L / h), rows = int((top - bottom) / h) + 1;
  if(half_columns < 2 || rows < 3) return {none, none};
  // the front depth map: the most forward canonical y per (column, row) cell, of the face only (as
  // in the crease's window), so that a cell the face leaves empty stays empty rather than take the
  // back of the head for a valley
  const double missing = -std::numeric_limits<double>::infinity();
  std::vector<double> front(std::size_t(2 * half_columns + 1) * std::size_t(rows), missing);
  auto cell = [&](int column, int row) -> double& { return front[std::size_t(column + half_columns) * std::size_t(rows) + std::size_t(row)]; };
  for(const Eigen::Vector3d& c : canonical) {
    if(c.z() > top || c.z() < bottom || c.y() < profile.tip.y() - 0.7 * scale) continue;
    const int column = int(std::lround((c.x() - profile.tip.x()) / h)), row = int((top - c.z()) / h);
    if(std::abs(column) > half_columns || row < 0 || row >= rows) continue;
    cell(column, row) = std::max(cell(column, row), c.y());
  }
  // the valley of a column: the row whose depth below the lower of the highest points above and below it is largest
  auto valley = [&](int column, int from, int to) {
    std::pair<double, int> best{-1, -1};
    for(int row = std::max(1, from); row <= std::min(rows - 2, to); ++row) {
      if(cell(column, row) == missing) continue;
      double above = missing, below = missing;
      for(int r = 0; r < row; ++r) above = std::max(above, cell(column, r));
      for(int r = row + 1; r < rows; ++r) below = std::max(below, cell(column, r));
      if(above == missing || below == missing) continue;
      const double depth = std::min(above, below) - cell(column, row);
      if(depth > best.first) best = {depth, row};
    }
    return best;
  };
  const auto [centre_depth, centre_row] = valley(0, 0, rows);
  // a lip line is a real fold: deeper than 5 % of the nose length on the midline
  if(centre_row < 0 || centre_depth < 0.05 * L) return {none, none};
  std::array<std::size_t, 2> corners{none, none};
  for(int side = 0; side < 2; ++side) {
    const int sign = side == 0 ? 1 : -1;  // +x is the subject's right
    int last_column = 0, row = centre_row;
    for(int k = 1; k <= half_columns; ++k) {
      // follow the valley to its neighbouring rows only: the lip line is continuous
      const auto [depth, next_row] = valley(sign * k, row - 2, row + 2);
      if(next_row < 0 || depth < relative_depth * centre_depth) break;
      last_column = sign * k, row = next_row;
    }
    const Eigen::Vector3d end(profile.tip.x() + last_column * h, cell(last_column, row), top - (row + 0.5) * h);
    double best = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < canonical.size(); ++i)
      if(const double d = (canonical[i] - end).squaredNorm(); d < best) best = d, corners[std::size_t(side)] = i;
  }
  return corners;
}

} // namespace internal

/// \ingroup HF_head
/// classifies the openings (boundary loops) of a face given in canonical coordinates, using the
/// midline profile (tip, root, base; nose length L): a loop wider than 1.6 L or taller than 0.8 L
/// is an outer border (neck cut, the rim of a face-only scan), not a feature. An eye is a loop
/// on one side of the symmetry plane, at least 0.15 L wide, centred between 0.3 L above the tip
/// and 0.5 L above the nose root and within 1.5 L of the midline (the palpebral fissure is
/// ~30 mm wide and lies near the height of the sellion, the nose ~50 mm long: Farkas,
/// "Anthropometry of the Head and Face", 1994). The mouth is a loop across the midline, at least
/// 0.3 L wide (the mouth is ~50 mm wide), centred below the nose base and at most 1.5 L below
/// it. The widest candidate of each kind wins. Nostrils (narrow, at the height of the tip) fit neither.
inline std::vector<Face_opening> classify_face_openings(const std::vector<std::vector<std::size_t>>& loops,
                                                        const std::vector<Eigen::Vector3d>& canonical,
                                                        const Face_profile& profile)
{
  std::vector<Face_opening> openings;
  for(const auto& loop : loops) {
    Face_opening o;
    o.vertices = loop;
    o.low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    o.high = -o.low;
    o.centre = Eigen::Vector3d::Zero();
    for(std::size_t i : loop) {
      o.low = o.low.cwiseMin(canonical[i]);
      o.high = o.high.cwiseMax(canonical[i]);
      o.centre += canonical[i];
    }
    if(!loop.empty()) o.centre /= double(loop.size());
    openings.push_back(std::move(o));
  }
  if(profile.nose_root == Face_profile::no_vertex || profile.nose_base == Face_profile::no_vertex || !(profile.nose_length > 0))
    return openings;
  const double L = profile.nose_length;
  std::map<int, std::pair<double, std::size_t>> widest;  // area -> (width, opening)
  for(std::size_t k = 0; k < openings.size(); ++k) {
    const Face_opening& o = openings[k];
    const double width = o.high.x() - o.low.x(), height = o.high.z() - o.low.z();
    if(o.vertices.size() < 5 || width > 1.6 * L || height > 0.8 * L) continue;
    int area = no_area;
    const bool one_side = o.low.x() > profile.tip.x() || o.high.x() < profile.tip.x();
    const double lateral = std::abs(o.centre.x() - profile.tip.x());
    if(one_side && width >= 0.15 * L && lateral <= 1.5 * L && o.centre.z() >= profile.tip.z() + 0.3 * L &&
       o.centre.z() <= profile.root.z() + 0.5 * L)
      area = o.centre.x() > profile.tip.x() ? right_eye : left_eye;
    else if(!one_side && width >= 0.3 * L && o.centre.z() < profile.base.z() && o.centre.z() >= profile.base.z() - 1.5 * L)
      area = lips;
    if(area == no_area) continue;
    auto it = widest.find(area);
    if(it == widest.end() || width > it->second.first) widest[area] = {width, k};
  }
  for(const auto& [area, pick] : widest) openings[pick.second].area = area;
  return openings;
}

/// \ingroup HF_head
/// finds the control points: nose_tip, nose_root and chin from `profile`, each moved to the nearest
/// point of the midline plane's cut through the surface (`internal::Midline_cut`); the outer and inner
/// corner of each eye as the feature vertices of the eye area farthest from and closest to the
/// symmetry plane; the mouth corners as the lips' feature vertices farthest right and left; the
/// top and bottom of each ear as the highest (at the apex of the helix's arc,
/// `Ear_point_options::extreme_plateau`) and lowest feature vertex of its area at ear height (at most
/// `Ear_point_options::max_lobe_behind_top` L behind the top),
/// each replaced by the highest or lowest vertex of the part of the head side standing out of the
/// skull (`find_ear_points()`) when it lies farther than `ear_shape_agreement` L from that part
/// (both when the area is missing); the ear top's position is then the highest point where the
/// plane through the apex, across y, cuts the plateau's surface within `ear_top_crest_reach` L
/// across of that vertex, the helix rim's crest (its `vertex` stays the vertex nearest the apex). Eye and
/// mouth openings (`classify_face_openings()`) take precedence: their lateral ends are the
/// corners; a mouth opening's end moves on along the concave lip crease (as below) by up to
/// `mouth_corner_reach` L, within 0.1 L of its height and at most half as high or low as it lies
/// beyond, where the rim stops short of the commissure. Without a mouth opening and with `signed_mean_curvature` given, the mouth corners
/// are the lateral ends of the lip crease: the concave vertices (H < 0, |H| at least the window's
/// mean |H|) in the window between the nose base and half way down to the chin, within one nose
/// length of the midline, forming the component that crosses the midline and spans widest; each
/// corner is where H, linear along the edges, crosses that threshold beyond the end vertex (the
/// `vertex` stays the end vertex). Without a crease, they are the lateral ends of the lip line: in the front depth map (most
/// forward canonical y per cell, of the vertices at most 0.7 head sizes behind the tip) between
/// the nose base and 3/4 of the way to the chin, the valley
/// between the lips is followed from the midline outwards until its depth falls below
/// `lip_line_end_depth` times the midline depth.
/// `vertex` is the mesh vertex index; positions are in input coordinates.
///
/// \param abs_mean_curvature |H| per vertex index (NaN where unknown)
/// \param signed_mean_curvature H per vertex index (NaN where unknown), or empty (no crease rule)
/// \param areas `Head_area` per vertex index
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Landmark_set find_control_points(const TriangleMesh& tm, const Head_frame& frame, const Face_profile& profile,
                                 const std::vector<std::int32_t>& areas, const std::vector<double>& abs_mean_curvature,
                                 const std::vector<double>& signed_mean_curvature, const Control_point_options& options,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using Geometry = internal::Mesh_geometry<TriangleMesh, NamedParameters>;
  const auto vpm = Geometry::vertex_point_map(tm, np);
  const auto index = get(CGAL::vertex_index, tm);
  const std::size_t n = num_vertices(tm);
  if(areas.size() != n || abs_mean_curvature.size() != n)
    throw Invalid_input("find_control_points: one area and one |H| per vertex expected");
  if(!signed_mean_curvature.empty() && signed_mean_curvature.size() != n)
    throw Invalid_input("find_control_points: one H per vertex (or none) expected");
  std::vector<Eigen::Vector3d> input(n), canonical(n);
  for(auto v : vertices(tm)) {
    const std::size_t i = get(index, v);
    input[i] = internal::to_eigen(get(vpm, v));
    canonical[i] = frame.to_canonical(input[i]);
  }

  std::vector<Face_opening> openings;
  if(options.use_openings) openings = classify_face_openings(internal::boundary_loops(tm), canonical, profile);
  auto opening_of = [&](int area) -> const Face_opening* {
    for(const auto& o : openings)
      if(o.area == area) return &o;
    return nullptr;
  };

  Landmark_set set;
  auto add = [&](const std::string& name, std::size_t vertex, const std::string& area) {
    set.landmarks.push_back({name, input[vertex], std::int64_t(vertex), area});
  };
  // the profile points on the midline plane (`internal::Midline_cut`), within three mean edges of their vertex
  const std::vector<std::array<std::size_t, 3>> triangles = internal::triangle_indices(tm);
  const internal::Midline_cut midline(canonical, triangles);
  const double midline_reach = 3 * internal::mean_canonical_edge(tm, canonical);
  auto add_profile = [&](const std::string& name, std::size_t vertex, const std::string& why) {
    if(vertex == Face_profile::no_vertex) set.missing.push_back({name, why});
    else
      set.landmarks.push_back({name, frame.from_canonical(midline.nearest(canonical[vertex], midline_reach)), std::int64_t(vertex),
                               name == "nose_tip" || name == "nose_root" ? "nose" : "midline"});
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
  auto area_members = [&](int area) { return internal::vertices_of_area(areas, area); };
  auto features_of = [&](const std::vector<std::size_t>& members) {
    return internal::members_at_least_mean(members, abs_mean_curvature, options.feature_factor);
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
    if(const Face_opening* o = opening_of(eye)) {
      add(side + "_eye_outer", extreme(o->vertices, [&](const Eigen::Vector3d& c) { return sign * c.x(); }), name);
      add(side + "_eye_inner", extreme(o->vertices, [&](const Eigen::Vector3d& c) { return -sign * c.x(); }), name);
      continue;
    }
    std::string no_fissure;
    if(options.use_eye_fissure) {
      const Eye_fissure fissure = find_eye_fissure(tm, canonical, profile, eye, options.eye_fissure, np);
      if(fissure.found()) {
        set.landmarks.push_back({side + "_eye_outer", frame.from_canonical(fissure.outer_point), std::int64_t(fissure.outer), name});
        add(side + "_eye_inner", fissure.inner, name);
        continue;
      }
      no_fissure = "; no palpebral fissure: " + fissure.problem;
    }
    if(members.size() < options.min_area_vertices) {
      for(const char* what : {"_eye_outer", "_eye_inner"})
        set.missing.push_back({side + what, "the " + name + " area was not found (" + std::to_string(members.size()) + " vertices)" + no_fissure});
      continue;
    }
    const std::vector<std::size_t> features = features_of(members);
    add(side + "_eye_outer", extreme(features, [&](const Eigen::Vector3d& c) { return sign * c.x(); }), name);
    add(side + "_eye_inner", extreme(features, [&](const Eigen::Vector3d& c) { return -sign * c.x(); }), name);
  }

  const internal::Lip_window window =
      signed_mean_curvature.empty() ? internal::Lip_window{} : internal::lip_window(canonical, profile, signed_mean_curvature, frame.scale);
  const Face_opening* mouth = opening_of(lips);
  const std::vector<std::size_t> crease =
      !mouth && options.use_lip_crease
          ? internal::lip_crease(tm, canonical, profile, signed_mean_curvature, window, frame.scale, options.lip_crease_min_width)
          : std::vector<std::size_t>{};
  if(const Face_opening* o = mouth) {
    std::array<std::size_t, 2> corners{extreme(o->vertices, [](const Eigen::Vector3d& c) { return c.x(); }),
                                       extreme(o->vertices, [](const Eigen::Vector3d& c) { return -c.x(); })};
    corners = internal::commissures_beyond_rim(tm, canonical, profile, signed_mean_curvature, window, corners, options.mouth_corner_reach);
    add("right_mouth_corner", corners[0], "lips");
    add("left_mouth_corner", corners[1], "lips");
  } else if(!crease.empty()) {
    // each corner where H crosses the crease's threshold beyond the crease's lateral end, as a closed
    // eye's outer corner: the end vertex stops up to an edge short with the sampling
    auto rightward = [](const Eigen::Vector3d& c) { return c.x(); };
    auto leftward = [](const Eigen::Vector3d& c) { return -c.x(); };
    const std::size_t right_end = extreme(crease, rightward), left_end = extreme(crease, leftward);
    Eigen::Vector3d right_corner = canonical[right_end], left_corner = canonical[left_end];
    for(auto v : vertices(tm)) {
      const std::size_t i = get(index, v);
      if(i == right_end) right_corner = internal::farthest_threshold_crossing(tm, v, canonical, signed_mean_curvature, -window.mean_abs_h, rightward);
      if(i == left_end) left_corner = internal::farthest_threshold_crossing(tm, v, canonical, signed_mean_curvature, -window.mean_abs_h, leftward);
    }
    set.landmarks.push_back({"right_mouth_corner", frame.from_canonical(right_corner), std::int64_t(right_end), "lips"});
    set.landmarks.push_back({"left_mouth_corner", frame.from_canonical(left_corner), std::int64_t(left_end), "lips"});
  } else if(const auto ends = internal::lip_line_corners(tm, canonical, profile, options.lip_line_end_depth, frame.scale);
            ends[0] != Face_profile::no_vertex) {
    add("right_mouth_corner", ends[0], "lips");
    add("left_mouth_corner", ends[1], "lips");
  } else {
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

  const double mean_edge = options.use_ear_shape ? internal::mean_canonical_edge(tm, canonical) : 0;
  // the helix top: on a flat arc the vertex nearest the fitted apex may lie on the rim's inner or
  // outer flank, a rim's width apart between samplings; the highest point of the section through the
  // apex, across the plateau's surface near that vertex, lies on the rim's crest
  auto add_ear_top = [&](const std::string& name, std::size_t vertex, const std::vector<std::size_t>& candidates, const std::string& area) {
    const internal::Extreme_apex fit = internal::fit_extreme_apex(canonical, candidates, 1, options.ear_shape.extreme_plateau * profile.nose_length);
    std::optional<Eigen::Vector3d> crest;
    if(fit.apex && options.ear_top_crest_reach > 0) {
      std::vector<char> near_vertex(canonical.size(), 0);
      for(std::size_t i : fit.plateau)
        near_vertex[i] = std::abs(canonical[i].x() - canonical[vertex].x()) <= options.ear_top_crest_reach * profile.nose_length;
      crest = internal::extreme_point_of_section(canonical, triangles, near_vertex, fit.apex->x(), 1);
    }
    if(crest) set.landmarks.push_back({name, frame.from_canonical(*crest), std::int64_t(vertex), area});
    else add(name, vertex, area);
  };
  for(const int ear : {int(right_ear), int(left_ear)}) {
    const std::string side = ear == right_ear ? "right" : "left";
    const std::vector<std::size_t> members = area_members(ear);
    // the area rule: the highest and lowest feature vertex at ear height (or why there is none)
    std::size_t top = Face_profile::no_vertex, bottom = Face_profile::no_vertex;
    std::vector<std::size_t> top_candidates;  // the set whose fitted apex gave `top`
    std::string problem;
    if(members.size() < options.min_area_vertices) {
      problem = "no " + side + " ear area: no important-area component is centred beyond half a head size to the " + side +
                " of the symmetry plane (no ear in the scan, or the ears merged with the face area)";
    } else {
      // the feature vertices trace the helix and the lobe; the dilated area reaches beyond them. By the
      // neoclassical canon the ear spans the nose's height, sellion to subnasale (Farkas, Hreczko, Kolar and
      // Munro, "Vertical and horizontal proportions of the face in young adult North American Caucasians",
      // 1985, found it longer by up to ~0.3 nose lengths), so feature vertices of the area beyond 0.3 L
      // above the root or below the base belong to the hair or the neck the area merged with
      std::vector<std::size_t> features = features_of(members);
      if(profile.nose_root != Face_profile::no_vertex && profile.nose_base != Face_profile::no_vertex && profile.nose_length > 0) {
        const double above = profile.root.z() + 0.3 * profile.nose_length, below = profile.base.z() - 0.3 * profile.nose_length;
        std::vector<std::size_t> at_ear_height;
        for(std::size_t i : features)
          if(canonical[i].z() <= above && canonical[i].z() >= below) at_ear_height.push_back(i);
        if(at_ear_height.empty()) problem = "the " + side + " ear area has no feature vertex between the nose root and base heights";
        features = std::move(at_ear_height);
      }
      if(problem.empty() && features.empty()) problem = "the " + side + " ear area has no feature vertex";
      if(problem.empty()) {
        top = internal::apex_of_extreme(canonical, features, 1, options.ear_shape.extreme_plateau * profile.nose_length);
        top_candidates = features;
        // the lobe is level with or in front of the helix top, as in the shape rule: lower feature
        // vertices farther back lie on the neck or the hair behind the ear
        const double lobe_behind = canonical[top].y() - options.ear_shape.max_lobe_behind_top * profile.nose_length;
        bottom = extreme(features, [&](const Eigen::Vector3d& c) { return c.y() >= lobe_behind ? -c.z() : -std::numeric_limits<double>::infinity(); });
      }
    }
    // the shape rule overrides an area that merged with hair or neck: its points then lie off the
    // part of the head side that stands out of the skull
    if(options.use_ear_shape) {
      const Ear_points shape = internal::ear_points_from_canonical(canonical, profile, ear == right_ear ? 1 : -1,
                                                                   mean_edge, options.ear_shape);
      if(shape.found()) {
        auto off_part = [&](std::size_t v) {
          double nearest = std::numeric_limits<double>::infinity();
          for(std::size_t i : shape.part) nearest = std::min(nearest, (canonical[i] - canonical[v]).squaredNorm());
          return std::sqrt(nearest) > options.ear_shape_agreement * profile.nose_length;
        };
        // each end is checked on its own: on coarse copies of a sculpted head the area's bottom strays onto
        // the jaw while its top is on the helix, and the part's top lies on the head side above it
        if(top == Face_profile::no_vertex) {
          top = shape.top, bottom = shape.bottom, top_candidates = shape.part;
        } else {
          if(off_part(top)) top = shape.top, top_candidates = shape.part;
          if(off_part(bottom)) bottom = shape.bottom;
        }
      } else if(top == Face_profile::no_vertex) {
        problem += "; " + shape.problem;
      }
    }
    if(top == Face_profile::no_vertex) {
      for(const char* what : {"_ear_top", "_ear_bottom"}) set.missing.push_back({side + what, problem});
      continue;
    }
    add_ear_top(side + "_ear_top", top, top_candidates, head_area_name(ear));
    add(side + "_ear_bottom", bottom, head_area_name(ear));
  }
  return set;
}

/// \ingroup HF_head
/// finds the control points as above without the lip-crease rule (no signed H).
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Landmark_set find_control_points(const TriangleMesh& tm, const Head_frame& frame, const Face_profile& profile,
                                 const std::vector<std::int32_t>& areas, const std::vector<double>& abs_mean_curvature,
                                 const Control_point_options& options = {},
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  return find_control_points(tm, frame, profile, areas, abs_mean_curvature, std::vector<double>{}, options, np);
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_CONTROL_POINTS_H
