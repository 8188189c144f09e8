// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_SECONDARY_CONTROL_POINTS_H
#define CGAL_HEAD_FEATURES_SECONDARY_CONTROL_POINTS_H

// The secondary control points of seed 000 §3.4: 8 lid points per eye, 12 lip points besides the
// mouth corners, 6 nose points besides the tip and root, and 3 ear points besides the top and
// bottom. They are placed relative to the primary points (control_points.h), so a point whose
// primary points are missing is reported missing too. doc/landmarks.md defines every name.

#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/head/area_separation.h>
#include <CGAL_Head_features/head/control_points.h>
#include <CGAL_Head_features/head/head_frame.h>
#include <CGAL_Head_features/head/landmarks.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_head
/// options of `find_secondary_control_points()`; lengths are fractions of the distance between
/// the two corners the points hang from (eye corners, mouth corners) unless stated otherwise.
struct Secondary_control_point_options {
  /// a margin vertex lies at most this far from the corner-to-corner line: an eye's opening is
  /// about a third as high as it is wide, a mouth's opening less, so half the width keeps the
  /// brow and the nose out.
  double margin_search_width = 0.5;
  /// a border loop is an eye or mouth opening when its perimeter is at most this many corner
  /// distances (an ellipse as wide as the corners and a third as high has perimeter ~2.2).
  double max_opening_perimeter = 4.0;
  /// the weight of a non-feature vertex relative to the strongest feature vertices in the lid
  /// and lip line path: cost = length / (floor + min(evaluation / mean, 3)).
  double feature_floor = 0.1;
  /// the second lid margin keeps at least this far from the first, tapering to 0 at the corners as
  /// 4 s (1 - s) at fraction s along the corner line: two margins of an opening are distinct lines,
  /// and a path a vertex row beside the first is the same crease's other flank (an open eye's
  /// margins lie ~0.3 corner distances apart at its middle, Farkas 1994).
  double lid_margin_separation = 0.15;
  /// how far below the lip line the lower lip search reaches, and above it the upper lip search.
  double lip_search_height = 0.8;
  /// on a closed mouth the stomion lies within this many mouth widths above or below the line
  /// between the mouth corners at each fraction t: the lip line bends by about a tenth of the mouth
  /// width in a smile or a pout.
  double stomion_search_height = 0.25;
  /// the ear rim points v3, v4 lie within this fraction of the ear height from the top / bottom
  /// (seed 000 §3.4: "in the first quarter of the distance").
  double ear_rim_fraction = 0.25;
  /// the lower back point lies on the auricle's outline, where the ear area stands out of the skull
  /// envelope (`Ear_points::protrusion`) by this share of its largest protrusion, and at least by
  /// `ear_shape.min_protrusion`.
  double ear_outline_share = 0.5;
  /// an area with fewer vertices than this is treated as not found (as in `Control_point_options`).
  std::size_t min_area_vertices = 10;
  /// without inner eye corners (whose distance from the midline bounds the ala by the orbitonasal canon), a
  /// nostril point lies at most this many nose lengths L from the midline: the alar width is ~32-35 mm
  /// and the sellion-to-tip height ~35 mm (Farkas 1994), so the ala ends ~0.5 L to each side.
  double nostril_max_lateral = 0.5;
  /// the canon holds within about a quarter (Farkas, Hreczko, Kolar and Munro 1985), and the feature vertex
  /// farthest lateral plus down lies on the alar crease beyond the alar base: one up to this multiple of
  /// the half width out is still taken for the nostril. On copies of a sculpted head it lies up to 1.5 times
  /// out, and a smaller tolerance sent some of them to the alar-base fallback below, a nostril farther off
  /// the ground truth (measured: doc/head_pipeline.md).
  double nostril_lateral_tolerance = 1.5;
  /// a nostril point lies at least this share of the nose's half width (above) from the midline: the
  /// nostril's lateral end is beyond the columella and the nostril's inner half; the annotated
  /// points of the three sample heads lie at 0.50-0.89 of the inner corners' half distance.
  double nostril_min_lateral = 0.3;
  /// a nostril point lies at most this many nose lengths L behind the subnasale: the alar base joins the
  /// upper lip about at the subnasale's depth (the annotated points of the three sample heads lie 0.03 L
  /// in front of it to 0.12 L behind it), and a feature vertex farther back is on the cheek.
  double nostril_max_depth_behind_base = 0.15;
  /// the ear-shape rule's options (`find_ear_points()`), as the primary points used them
  /// (`Control_point_options::ear_shape`).
  Ear_point_options ear_shape;
};

namespace internal {

/// one lid or lip point: its name suffix and its fraction of the way from the first corner.
struct Margin_point {
  const char* suffix;
  double t;
};

// 4 points per lid, the same fractions on both lids; outer corner -> inner corner
inline const std::array<Margin_point, 4>& lid_points()
{
  static const std::array<Margin_point, 4> points{{{"outer_sixth", 1.0 / 6}, {"outer", 1.0 / 3}, {"inner", 2.0 / 3}, {"inner_sixth", 5.0 / 6}}};
  return points;
}

// 3 points per lip line and border; right mouth corner -> left mouth corner
inline const std::array<Margin_point, 3>& lip_points()
{
  static const std::array<Margin_point, 3> points{{{"right", 0.25}, {"mid", 0.5}, {"left", 0.75}}};
  return points;
}

/// the mesh as index arrays, in canonical coordinates, with its border loops.
struct Secondary_mesh {
  std::vector<Eigen::Vector3d> input, canonical;
  std::vector<std::vector<std::size_t>> neighbours;
  std::vector<std::vector<std::size_t>> border_loops;  ///< vertex cycles, in halfedge order
  std::vector<std::array<std::size_t, 3>> triangles;
  double mean_edge = 0;
};

template <class TriangleMesh, class VertexPointMap>
Secondary_mesh make_secondary_mesh(const TriangleMesh& tm, VertexPointMap vpm, const Head_frame& frame)
{
  const auto index = get(CGAL::vertex_index, tm);
  Secondary_mesh m;
  const std::size_t n = num_vertices(tm);
  m.input.resize(n);
  m.canonical.resize(n);
  m.neighbours.resize(n);
  for(auto v : vertices(tm)) {
    const std::size_t i = get(index, v);
    m.input[i] = to_eigen(get(vpm, v));
    m.canonical[i] = frame.to_canonical(m.input[i]);
  }
  double sum = 0;
  std::size_t count = 0;
  for(auto e : edges(tm)) {
    const std::size_t a = get(index, source(e, tm)), b = get(index, target(e, tm));
    m.neighbours[a].push_back(b);
    m.neighbours[b].push_back(a);
    sum += (m.canonical[a] - m.canonical[b]).norm();
    ++count;
  }
  m.mean_edge = count ? sum / double(count) : 0;
  std::vector<bool> visited(num_halfedges(tm), false);
  const auto hindex = get(CGAL::halfedge_index, tm);
  for(auto h : halfedges(tm)) {
    if(!CGAL::is_border(h, tm) || visited[get(hindex, h)]) continue;
    std::vector<std::size_t> loop;
    for(auto g : CGAL::halfedges_around_face(h, tm)) {
      visited[get(hindex, g)] = true;
      loop.push_back(get(index, target(g, tm)));
    }
    m.border_loops.push_back(std::move(loop));
  }
  m.triangles = triangle_indices(tm);
  return m;
}

/// a point on the surface (canonical) and the mesh vertex nearest it among its triangle's corners.
struct Surface_hit {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  std::size_t vertex = Face_profile::no_vertex;  ///< `no_vertex` when there is no such point
};

/// the corner of triangle `t` nearest the point `p` (canonical).
inline std::size_t nearest_corner(const Secondary_mesh& m, const std::array<std::size_t, 3>& t, const Eigen::Vector3d& p)
{
  std::size_t nearest = t[0];
  for(std::size_t corner : t)
    if((m.canonical[corner] - p).squaredNorm() < (m.canonical[nearest] - p).squaredNorm()) nearest = corner;
  return nearest;
}

/// the frontmost (largest canonical y) surface point at height z within `band` of x = `x`: where the
/// plane z = const cuts the triangles, clipped to the band.
inline Surface_hit frontmost_point_at_height(const Secondary_mesh& m, double x, double band, double z)
{
  Surface_hit hit;
  auto offer = [&](const Eigen::Vector3d& p, const std::array<std::size_t, 3>& t) {
    if(std::abs(p.x() - x) > band || (hit.vertex != Face_profile::no_vertex && p.y() <= hit.point.y())) return;
    hit.point = p;
    hit.vertex = nearest_corner(m, t, p);
  };
  for(const auto& t : m.triangles) {
    // the cut is a segment between two edge crossings; y is linear along it, so its frontmost point
    // within the band is an end of the clipped segment
    std::array<Eigen::Vector3d, 2> ends;
    std::size_t found = 0;
    for(std::size_t k = 0; k < 3 && found < 2; ++k) {
      const Eigen::Vector3d &a = m.canonical[t[k]], &b = m.canonical[t[(k + 1) % 3]];
      if((a.z() < z) == (b.z() < z)) continue;
      ends[found++] = a + (z - a.z()) / (b.z() - a.z()) * (b - a);
    }
    if(found < 2) continue;
    const Eigen::Vector3d d = ends[1] - ends[0];
    for(const double bound : {x - band, x + band})
      if(std::abs(d.x()) > 0) {
        const double s = (bound - ends[0].x()) / d.x();
        if(s > 0 && s < 1) offer(ends[0] + s * d, t);
      }
    offer(ends[0], t);
    offer(ends[1], t);
  }
  return hit;
}

/// the outermost surface point (largest `sign` * canonical x) on the lateral line through canonical
/// (y, z): where that line pierces the triangles seen along x, and the corner nearest it;
/// `no_vertex` when the line meets none.
inline Surface_hit outermost_point_on_lateral_line(const Secondary_mesh& m, double sign, double y, double z)
{
  Surface_hit hit;
  for(const auto& t : m.triangles) {
    const Eigen::Vector3d &a = m.canonical[t[0]], &b = m.canonical[t[1]], &c = m.canonical[t[2]];
    // (y, z) in barycentric coordinates of the triangle seen along x
    const double det = (b.y() - a.y()) * (c.z() - a.z()) - (c.y() - a.y()) * (b.z() - a.z());
    if(!(std::abs(det) > 0)) continue;
    const double wb = ((y - a.y()) * (c.z() - a.z()) - (c.y() - a.y()) * (z - a.z())) / det;
    const double wc = ((b.y() - a.y()) * (z - a.z()) - (y - a.y()) * (b.z() - a.z())) / det;
    if(wb < 0 || wc < 0 || wb + wc > 1) continue;
    const Eigen::Vector3d p = a + wb * (b - a) + wc * (c - a);
    if(hit.vertex != Face_profile::no_vertex && sign * p.x() <= sign * hit.point.x()) continue;
    hit.point = p;
    hit.vertex = nearest_corner(m, t, p);
  }
  return hit;
}

/// the backmost (smallest canonical y) surface point between the heights `z_low` and `z_high` where
/// `level` >= 0, over the triangles with a corner in `region` (per vertex index): each such triangle
/// clipped by the three constraints, with `level` linear over it, and the backmost corner of what is
/// left. A point between vertices, so that it moves continuously with the sampling.
inline Surface_hit backmost_point_in_slab(const Secondary_mesh& m, const std::vector<char>& region, const std::vector<double>& level,
                                          double z_low, double z_high)
{
  struct Corner {
    Eigen::Vector3d point;
    double level;
  };
  std::vector<Corner> polygon, clipped;
  // Sutherland-Hodgman against one linear constraint value(corner) >= 0
  auto keep_where = [&](auto value) {
    clipped.clear();
    for(std::size_t k = 0; k < polygon.size(); ++k) {
      const Corner &a = polygon[k], &b = polygon[(k + 1) % polygon.size()];
      const double va = value(a), vb = value(b);
      if(va >= 0) clipped.push_back(a);
      if((va >= 0) != (vb >= 0)) {
        const double s = va / (va - vb);
        clipped.push_back({a.point + s * (b.point - a.point), a.level + s * (b.level - a.level)});
      }
    }
    polygon.swap(clipped);
  };
  Surface_hit hit;
  for(const auto& t : m.triangles) {
    if(!region[t[0]] && !region[t[1]] && !region[t[2]]) continue;
    polygon.clear();
    for(std::size_t corner : t) polygon.push_back({m.canonical[corner], level[corner]});
    keep_where([&](const Corner& c) { return c.point.z() - z_low; });
    keep_where([&](const Corner& c) { return z_high - c.point.z(); });
    keep_where([](const Corner& c) { return c.level; });
    for(const Corner& c : polygon)
      if(hit.vertex == Face_profile::no_vertex || c.point.y() < hit.point.y()) hit.point = c.point, hit.vertex = nearest_corner(m, t, c.point);
  }
  return hit;
}

/// the corner-to-corner line of a margin: points are parameterised by their distance along it.
struct Corner_line {
  Eigen::Vector3d first, direction;  ///< canonical; unit direction
  double length = 0;
  Eigen::Vector3d height_axis;       ///< canonical up made orthogonal to the line
  double along(const Eigen::Vector3d& c) const { return (c - first).dot(direction); }
  double height(const Eigen::Vector3d& c) const { return (c - first).dot(height_axis); }
  double off_line(const Eigen::Vector3d& c) const
  {
    const Eigen::Vector3d d = c - first;
    return (d - d.dot(direction) * direction).norm();
  }
};

inline Corner_line make_corner_line(const Eigen::Vector3d& first, const Eigen::Vector3d& second)
{
  Corner_line line;
  line.first = first;
  line.length = (second - first).norm();
  line.direction = line.length > 0 ? Eigen::Vector3d((second - first) / line.length) : Eigen::Vector3d::UnitX();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ() - line.direction.z() * line.direction;
  if(up.norm() < 1e-9) up = Eigen::Vector3d::UnitY() - line.direction.y() * line.direction;
  line.height_axis = up.normalized();
  return line;
}

/// the two margins of an opening between two corners: the upper and the lower vertex path.
struct Margins {
  std::vector<std::size_t> upper, lower;  ///< corner to corner, corners included
  Corner_line line;                       ///< the line the fractions are measured on
  std::string source;                     ///< "hole boundary" or "feature line"
  std::string problem;                    ///< why there are none (empty when found)
};

inline double mean_height(const Secondary_mesh& m, const Corner_line& line, const std::vector<std::size_t>& path)
{
  double sum = 0;
  for(std::size_t v : path) sum += line.height(m.canonical[v]);
  return path.empty() ? 0 : sum / double(path.size());
}

// the cheapest path from a to b through `allowed` vertices, edge cost = length x the mean weight
// of its ends; empty when b cannot be reached
inline std::vector<std::size_t> cheapest_path(const Secondary_mesh& m, std::size_t a, std::size_t b,
                                              const std::vector<char>& allowed, const std::vector<double>& weight)
{
  const std::size_t n = m.canonical.size();
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> previous(n, Face_profile::no_vertex);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  cost[a] = 0;
  queue.push({0, a});
  while(!queue.empty()) {
    const auto [c, v] = queue.top();
    queue.pop();
    if(c > cost[v]) continue;
    if(v == b) break;
    for(std::size_t w : m.neighbours[v]) {
      if(!allowed[w]) continue;
      const double next = c + (m.canonical[v] - m.canonical[w]).norm() * 0.5 * (weight[v] + weight[w]);
      if(next < cost[w]) {
        cost[w] = next;
        previous[w] = v;
        queue.push({next, w});
      }
    }
  }
  std::vector<std::size_t> path;
  if(!std::isfinite(cost[b])) return path;
  for(std::size_t v = b; v != Face_profile::no_vertex; v = previous[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

inline double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

/// finds the upper and lower margin between corner vertices `a` and `b`: the halves of a border
/// loop (an open eye or mouth) passing near the corners, or else two vertex-disjoint cheapest
/// paths through the strip around the corner line that favour high `evaluation` (the feature line
/// of the area, seed 000 §3.4: "by the feature detection we get the border of the lips, eyes"),
/// the second at least `separation` x 4 s (1 - s) corner distances from the first at fraction s.
inline Margins find_margins(const Secondary_mesh& m, std::size_t a, std::size_t b, const Eigen::Vector3d& ca, const Eigen::Vector3d& cb,
                            const std::vector<double>& evaluation, const Secondary_control_point_options& options, double separation = 0)
{
  Margins margins;
  const double width = (cb - ca).norm();
  if(!(width > 0)) {
    margins.problem = "the two corners coincide";
    return margins;
  }

  // an opening: the shortest nearby loop that is small enough
  const std::vector<std::size_t>* opening = nullptr;
  double best_distance = options.margin_search_width * width;
  for(const auto& loop : m.border_loops) {
    double perimeter = 0, distance = std::numeric_limits<double>::infinity();
    for(std::size_t k = 0; k < loop.size(); ++k) {
      perimeter += (m.canonical[loop[k]] - m.canonical[loop[(k + 1) % loop.size()]]).norm();
      distance = std::min(distance, distance_to_segment(m.canonical[loop[k]], ca, cb));
    }
    if(loop.size() < 4 || perimeter > options.max_opening_perimeter * width) continue;
    if(distance <= best_distance) best_distance = distance, opening = &loop;
  }
  if(opening) {
    // the fissure ends are the loop vertices nearest the given corners
    const auto& loop = *opening;
    std::size_t ia = 0, ib = 0;
    for(std::size_t k = 0; k < loop.size(); ++k) {
      if((m.canonical[loop[k]] - ca).norm() < (m.canonical[loop[ia]] - ca).norm()) ia = k;
      if((m.canonical[loop[k]] - cb).norm() < (m.canonical[loop[ib]] - cb).norm()) ib = k;
    }
    if(ia != ib) {
      std::vector<std::size_t> forward_arc, backward_arc;
      for(std::size_t k = ia;; k = (k + 1) % loop.size()) {
        forward_arc.push_back(loop[k]);
        if(k == ib) break;
      }
      for(std::size_t k = ia;; k = (k + loop.size() - 1) % loop.size()) {
        backward_arc.push_back(loop[k]);
        if(k == ib) break;
      }
      // the fractions run between the corners themselves: a mouth corner can lie beyond the rim's end
      // (`find_control_points()`), and is the rim vertex nearest it otherwise
      margins.line = make_corner_line(ca, cb);
      margins.source = "hole boundary";
      const bool forward_is_upper = mean_height(m, margins.line, forward_arc) >= mean_height(m, margins.line, backward_arc);
      margins.upper = forward_is_upper ? forward_arc : backward_arc;
      margins.lower = forward_is_upper ? backward_arc : forward_arc;
      return margins;
    }
  }

  // the feature line: the strip around the corner line
  margins.line = make_corner_line(ca, cb);
  margins.source = "feature line";
  const std::size_t n = m.canonical.size();
  std::vector<char> allowed(n, 0);
  double sum = 0;
  std::size_t count = 0;
  for(std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& c = m.canonical[i];
    const double s = margins.line.along(c) / width;
    if(s < -0.15 || s > 1.15 || margins.line.off_line(c) > options.margin_search_width * width) continue;
    allowed[i] = 1;
    if(std::isfinite(evaluation[i])) sum += evaluation[i], ++count;
  }
  allowed[a] = allowed[b] = 1;
  const double mean = count ? sum / double(count) : 0;
  std::vector<double> weight(n, 1 / options.feature_floor);
  for(std::size_t i = 0; i < n; ++i)
    if(allowed[i] && std::isfinite(evaluation[i]) && mean > 0)
      weight[i] = 1 / (options.feature_floor + std::clamp(evaluation[i] / mean, 0.0, 3.0));
  std::vector<std::size_t> first = cheapest_path(m, a, b, allowed, weight);
  if(first.empty()) {
    margins.problem = "the corners are not connected within the strip around their line";
    return margins;
  }
  for(std::size_t k = 1; k + 1 < first.size(); ++k) allowed[first[k]] = 0;
  std::vector<std::size_t> second;
  if(separation > 0) {
    // the margins meet at the corners, so the distance kept shrinks toward them
    std::vector<char> apart = allowed;
    for(std::size_t i = 0; i < n; ++i) {
      if(!apart[i] || i == a || i == b) continue;
      const double s = std::clamp(margins.line.along(m.canonical[i]) / width, 0.0, 1.0);
      const double keep = separation * width * 4 * s * (1 - s);
      for(std::size_t k = 0; k + 1 < first.size() && apart[i]; ++k)
        if(distance_to_segment(m.canonical[i], m.canonical[first[k]], m.canonical[first[k + 1]]) < keep) apart[i] = 0;
    }
    second = cheapest_path(m, a, b, apart, weight);
  }
  // a strip too narrow for a second line apart: the path beside the first
  if(second.empty()) second = cheapest_path(m, a, b, allowed, weight);
  // a direct edge between the corners leaves no margin vertex: the second path must differ
  if(second.size() <= 2) second = first;
  const bool first_is_upper = mean_height(m, margins.line, first) >= mean_height(m, margins.line, second);
  margins.upper = first_is_upper ? first : second;
  margins.lower = first_is_upper ? second : first;
  return margins;
}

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

/// the deepest dip of a front profile that starts at a lip line (the most forward vertex per height
/// bin from there, `no_vertex` where empty; `deepest_valley_bin()`) behind the lip. On a closed mouth
/// (`from_groove`) the first filled bin is the groove between the lips, and a dip whose side toward
/// the lip line it is would be the groove's own wall. `front.size()` when there is none.
inline std::size_t deepest_dip_beyond_lip(const std::vector<Eigen::Vector3d>& canonical, const std::vector<std::size_t>& front,
                                          bool from_groove)
{
  std::vector<double> forward(front.size(), -std::numeric_limits<double>::infinity());
  bool groove = from_groove;
  for(std::size_t k = 0; k < front.size(); ++k)
    if(front[k] != Face_profile::no_vertex) {
      if(!groove) forward[k] = canonical[front[k]].y();
      groove = false;
    }
  return deepest_valley_bin(forward);
}

/// where the margin crosses the plane orthogonal to the corner line at fraction t: a point on one of
/// its edges, so that it does not move by up to half an edge with the sampling; of several crossings
/// (a margin path may zigzag), the one nearest the line's point at t. The margin's ends are the
/// corner line's ends. `vertex` is the nearer end of that edge other than a corner; `no_vertex` when
/// the margin has no vertex besides the corners.
inline Surface_hit margin_point_at(const Secondary_mesh& m, const Margins& margins, const std::vector<std::size_t>& path, double t)
{
  Surface_hit hit;
  if(path.size() < 3) return hit;
  const double target = t * margins.line.length;
  const Eigen::Vector3d on_line = margins.line.first + target * margins.line.direction;
  // the margin runs from the corner points themselves, which may lie between vertices, on an edge of
  // the path's end vertex
  auto point_of = [&](std::size_t k) -> Eigen::Vector3d {
    if(k == 0) return margins.line.first;
    if(k + 1 == path.size()) return margins.line.first + margins.line.length * margins.line.direction;
    return m.canonical[path[k]];
  };
  double best_distance = std::numeric_limits<double>::infinity();
  for(std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Eigen::Vector3d a = point_of(k), b = point_of(k + 1);
    const double sa = margins.line.along(a) - target, sb = margins.line.along(b) - target;
    if((sa < 0) == (sb < 0) || sa == sb) continue;
    const Eigen::Vector3d p = a + sa / (sa - sb) * (b - a);
    if(const double d = (p - on_line).squaredNorm(); d < best_distance) {
      best_distance = d;
      hit.point = p;
      const bool a_is_corner = k == 0, b_is_corner = k + 2 == path.size();
      hit.vertex = b_is_corner || (!a_is_corner && (a - p).squaredNorm() <= (b - p).squaredNorm()) ? path[k] : path[k + 1];
    }
  }
  return hit;
}

} // namespace internal

/// \ingroup HF_head
/// returns the names `find_secondary_control_points()` looks for, in the order it reports them.
inline std::vector<std::string> secondary_control_point_names()
{
  std::vector<std::string> names;
  for(const char* side : {"right", "left"})
    for(const char* lid : {"upper", "lower"})
      for(const auto& p : internal::lid_points()) names.push_back(std::string(side) + "_eye_" + lid + "_lid_" + p.suffix);
  for(const char* line : {"upper_lip_top", "upper_lip_bottom", "lower_lip_top", "lower_lip_bottom"})
    for(const auto& p : internal::lip_points()) names.push_back(std::string(line) + "_" + p.suffix);
  for(const char* name : {"nose_bridge", "nose_middle", "columella", "subnasale", "right_nostril", "left_nostril"}) names.push_back(name);
  for(const char* side : {"right", "left"})
    for(const char* what : {"_ear_upper_back", "_ear_lower_back", "_ear_middle"}) names.push_back(std::string(side) + what);
  return names;
}

/// \ingroup HF_head
/// finds the secondary control points of seed 000 §3.4 from the primary ones already in
/// `landmarks` (from `find_control_points()`) and appends them to `landmarks.landmarks`, or to
/// `landmarks.missing` with a reason; earlier entries with the same names are replaced. Points are
/// in input coordinates; `vertex` is a mesh vertex index, the point itself where not said otherwise.
///
/// - Lids (per eye, between its outer and inner corner): the upper and lower lid margin is the
///   boundary loop of the eye opening when the eye is a hole, else two vertex-disjoint cheapest
///   paths between the corners that follow the high values of `evaluation` (the feature line), the
///   second kept `lid_margin_separation` corner distances from the first (tapering at the corners);
///   the point at fraction t is where the margin crosses the plane orthogonal to the corner line
///   at t (`margin_point_at()`, a point on a margin edge), t = 1/6, 1/3, 2/3, 5/6 from the outer corner.
/// - Lips (between the mouth corners, t = 1/4, 1/2, 3/4 from the right one): the lip line (the
///   upper lip's lower edge and the lower lip's upper edge) is the halves of the opening's rim on
///   an open mouth (crossed by the plane at t as on the lids); on a closed one both are the
///   stomion, the bottom of the deepest dip of the front profile of the plane at t (its cut points
///   with the mesh edges, the most forward per height bin) within `stomion_search_height` of the
///   corner line (the lid-style margin paths where the profile has no dip). The upper vermilion
///   border is the profile point farthest in front of the chord from the lip's edge to the
///   profile's end below the nose base; the lower one the most forward profile point between the
///   lip line and the deepest dip below it, the labiomental fold. These are surface points; their
///   `vertex` is the nearer end of the edge they lie on.
/// - Nose: the subnasale is the midline profile's corner seen from in front and below
///   (`subnasale_seen_from_below()`); nose_middle and nose_bridge are the most forward
///   surface points of the midline band (`frontmost_point_at_height()`; their `vertex` is the
///   nearest mesh vertex) at the heights half way from the tip to the root and of the upper lids'
///   1/3 and 2/3 points; the columella is the most forward midline vertex within half an edge of
///   the height half way from the tip to the subnasale; these four are then moved to the nearest
///   point of the midline plane's cut through the surface (`internal::Midline_cut`); a nostril
///   modelled as a hole (an opening, neither eye nor mouth, wholly within half a nose length of the
///   midline) is its rim's vertex
///   farthest lateral plus down from the tip; otherwise the nostrils are the
///   nose-area feature vertices farthest lateral plus down from the tip, at least `nostril_min_lateral` of the
///   nose's half width from the midline and at most `nostril_max_depth_behind_base` L behind the
///   subnasale; when that vertex lies farther from the
///   midline than the inner eye corners (or `nostril_max_lateral` L without them), i.e. on the
///   cheek (beyond `nostril_lateral_tolerance` times it), the most lateral vertex within that half
///   width that is concave seen from the front (behind the mean of its neighbours), between the
///   tip and subnasale heights: the alar base.
/// - Ears (seed's v3, v4, v5): within the auricle's box (between the ear top and bottom heights,
///   from 0.25 ear heights in front of them to 0.6 behind, lateral of the nearer one to the
///   midline), the ear-area feature vertex farthest back within the top quarter of the ear height;
///   within the bottom quarter the backmost point of the auricle's outline, where the area stands
///   out of the skull envelope by `ear_outline_share` of its largest protrusion
///   (`backmost_point_in_slab()`; the feature vertex farthest back when no envelope was fitted);
///   and the outermost surface point on the lateral line through the middle of the ear top and
///   bottom (`outermost_point_on_lateral_line()`): the ear's middle seen from the side, where the
///   auricle stands out of the head. When the top or bottom is no vertex of the ear area (it came
///   from the ear's shape), the ear's part standing out of the skull (`find_ear_points()` with
///   `ear_shape`) is the area.
///
/// \param areas `Head_area` per vertex index
/// \param evaluation the important-area evaluation per vertex index (|H| by default), NaN where unknown
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
void find_secondary_control_points(const TriangleMesh& tm, const Head_frame& frame, const Face_profile& profile,
                                   const std::vector<std::int32_t>& areas, const std::vector<double>& evaluation,
                                   Landmark_set& landmarks, const Secondary_control_point_options& options = {},
                                   const NamedParameters& np = CGAL::parameters::default_values())
{
  using Geometry = internal::Mesh_geometry<TriangleMesh, NamedParameters>;
  const std::size_t n = num_vertices(tm);
  if(areas.size() != n || evaluation.size() != n)
    throw Invalid_input("find_secondary_control_points: one area and one evaluation per vertex expected");
  if(!(options.margin_search_width > 0) || !(options.max_opening_perimeter > 0) || !(options.feature_floor > 0) ||
     !(options.lip_search_height > 0) || !(options.stomion_search_height > 0) || !(options.nostril_min_lateral >= 0) || !(options.nostril_max_depth_behind_base > 0) || !(options.ear_rim_fraction > 0 && options.ear_rim_fraction <= 1) ||
     !(options.lid_margin_separation >= 0))
    throw Invalid_input("find_secondary_control_points: the options must be positive (ear_rim_fraction at most 1, lid_margin_separation at least 0)");
  const internal::Secondary_mesh m = internal::make_secondary_mesh(tm, Geometry::vertex_point_map(tm, np), frame);
  const auto& c = m.canonical;
  constexpr std::size_t none = Face_profile::no_vertex;

  const std::vector<std::string> names = secondary_control_point_names();
  auto is_ours = [&](const std::string& name) { return std::find(names.begin(), names.end(), name) != names.end(); };
  landmarks.landmarks.erase(std::remove_if(landmarks.landmarks.begin(), landmarks.landmarks.end(),
                                           [&](const Landmark& l) { return is_ours(l.name); }),
                            landmarks.landmarks.end());
  landmarks.missing.erase(std::remove_if(landmarks.missing.begin(), landmarks.missing.end(),
                                         [&](const Missing_landmark& l) { return is_ours(l.name); }),
                          landmarks.missing.end());
  // the primary set, before anything is appended
  const Landmark_set primary = landmarks;

  auto add = [&](const std::string& name, std::size_t vertex, const std::string& area, const std::string& why_not) {
    if(vertex == none) landmarks.missing.push_back({name, why_not});
    else landmarks.landmarks.push_back({name, m.input[vertex], std::int64_t(vertex), area});
  };
  auto add_surface_point = [&](const std::string& name, const internal::Surface_hit& hit, const std::string& area, const std::string& why_not) {
    if(hit.vertex == none) landmarks.missing.push_back({name, why_not});
    else landmarks.landmarks.push_back({name, frame.from_canonical(hit.point), std::int64_t(hit.vertex), area});
  };
  // a primary point as a mesh vertex (the given vertex, or the one nearest its position)
  auto primary_vertex = [&](const std::string& name) {
    const Landmark* l = primary.find(name);
    if(!l) return none;
    if(l->vertex >= 0 && std::size_t(l->vertex) < n) return std::size_t(l->vertex);
    std::size_t best = none;
    double best_distance = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < n; ++i)
      if(const double d = (m.input[i] - l->position).squaredNorm(); d < best_distance) best_distance = d, best = i;
    return best;
  };
  // a found primary point's position (canonical), which may lie between vertices
  auto primary_point = [&](const std::string& name) { return frame.to_canonical(primary.find(name)->position); };
  auto why_missing = [&](const std::string& name) {
    for(const auto& mis : primary.missing)
      if(mis.name == name) return name + " is missing (" + mis.reason + ")";
    return name + " is missing";
  };
  auto members_of = [&](int area) { return internal::vertices_of_area(areas, area); };
  auto features_of = [&](const std::vector<std::size_t>& members) { return internal::members_at_least_mean(members, evaluation); };

  // eyes
  std::vector<double> upper_lid_heights;
  for(const char* side : {"right", "left"}) {
    const std::string eye = std::string(side) + "_eye";
    const std::size_t outer = primary_vertex(eye + "_outer"), inner = primary_vertex(eye + "_inner");
    std::string problem;
    internal::Margins margins;
    if(outer == none) problem = why_missing(eye + "_outer");
    else if(inner == none) problem = why_missing(eye + "_inner");
    else {
      margins = internal::find_margins(m, outer, inner, primary_point(eye + "_outer"), primary_point(eye + "_inner"), evaluation, options,
                                      options.lid_margin_separation);
      if(!margins.problem.empty()) problem = "no lid margin between the " + eye + " corners: " + margins.problem;
    }
    for(const char* lid : {"upper", "lower"})
      for(const auto& p : internal::lid_points()) {
        const std::string name = eye + "_" + lid + "_lid_" + p.suffix;
        if(!problem.empty()) {
          landmarks.missing.push_back({name, problem});
          continue;
        }
        const internal::Surface_hit hit = internal::margin_point_at(m, margins, lid == std::string("upper") ? margins.upper : margins.lower, p.t);
        add_surface_point(name, hit, eye, "the " + std::string(lid) + " lid margin (" + margins.source + ") has no vertex between the corners");
        if(hit.vertex != none && lid == std::string("upper") && (p.t == 1.0 / 3 || p.t == 2.0 / 3)) upper_lid_heights.push_back(hit.point.z());
      }
  }

  // the midline band of the nose's points, and the subnasale, which also ends the upper lip's profile
  const double midline_band = std::max(0.02 * frame.scale, m.mean_edge);
  const internal::Surface_hit subnasale =
      profile.nose_tip != none && profile.nose_base != none ? internal::subnasale_seen_from_below(c, profile, midline_band) : internal::Surface_hit{};
  // lips
  {
    const std::size_t right = primary_vertex("right_mouth_corner"), left = primary_vertex("left_mouth_corner");
    std::string problem;
    internal::Margins margins;
    if(right == none) problem = why_missing("right_mouth_corner");
    else if(left == none) problem = why_missing("left_mouth_corner");
    else {
      margins = internal::find_margins(m, right, left, primary_point("right_mouth_corner"), primary_point("left_mouth_corner"), evaluation, options);
      if(!margins.problem.empty()) problem = "no lip line between the mouth corners: " + margins.problem;
    }
    const bool open_mouth = margins.source == "hole boundary";
    const double width = margins.line.length;
    const double bin = std::max(m.mean_edge, 0.02 * width);
    // the lips and the chin lie in front of the mouth corners: a bin with no vertex on the face
    // must not take one from the back of the head
    const double behind = right == none || left == none ? 0 : std::min(c[right].y(), c[left].y()) - options.lip_search_height * width;
    // the profile of the plane at t: where it cuts the mesh edges (in front of `behind`). The cut points
    // follow the vertices in `at`, so that profile points and mesh vertices share one index space; a
    // cut point's vertex is the nearer end of its edge. A slab of vertices around the plane instead
    // scattered the points by up to its half width along the lip line.
    std::vector<Eigen::Vector3d> at(c);
    std::vector<std::size_t> in_plane, nearer_end;
    // each vertex's position along the corner line, shared by the three planes
    std::vector<double> along_line(problem.empty() ? n : 0);
    for(std::size_t i = 0; i < along_line.size(); ++i) along_line[i] = margins.line.along(c[i]);
    for(const auto& p : internal::lip_points()) {
      if(!problem.empty()) {
        for(const char* line : {"upper_lip_top_", "upper_lip_bottom_", "lower_lip_top_", "lower_lip_bottom_"})
          landmarks.missing.push_back({line + std::string(p.suffix), problem});
        continue;
      }
      at.resize(n);
      in_plane.clear();
      nearer_end.clear();
      for(std::size_t i = 0; i < n; ++i)
        for(std::size_t j : m.neighbours[i]) {
          if(j < i) continue;
          const double si = along_line[i] - p.t * width, sj = along_line[j] - p.t * width;
          if((si < 0) == (sj < 0) || si == sj) continue;
          const Eigen::Vector3d point = c[i] + si / (si - sj) * (c[j] - c[i]);
          if(!(point.y() > behind)) continue;
          in_plane.push_back(at.size());
          at.push_back(point);
          nearer_end.push_back(std::abs(si) <= std::abs(sj) ? i : j);
        }
      auto hit_of = [&](std::size_t k) {
        internal::Surface_hit hit;
        if(k == none) return hit;
        hit.point = at[k];
        hit.vertex = k < n ? k : nearer_end[k - n];
        return hit;
      };
      // per height bin, going from height `from` toward `to`, the most forward profile point
      auto front_profile = [&](double from, double to) {
        const double extent = std::abs(to - from), direction = to < from ? -1 : 1;
        std::vector<std::size_t> front(std::max<std::size_t>(1, std::size_t(std::ceil(extent / bin))), none);
        for(std::size_t i : in_plane) {
          const double d = direction * (at[i].z() - from);
          if(d > 0 && d < extent)
            if(std::size_t& f = front[std::min(front.size() - 1, std::size_t(d / bin))]; f == none || at[i].y() > at[f].y()) f = i;
        }
        return front;
      };
      const double nose_base = profile.nose_base != none ? profile.base.z() : std::numeric_limits<double>::infinity();

      // the lip line: the margins of an open mouth; on a closed one the stomion, the deepest dip of
      // the profile within stomion_search_height of the corner line, where both lips meet (the
      // margin paths would take any two lines of the lips' curvature, which ones depending on the
      // sampling)
      internal::Surface_hit upper_hit, lower_hit;
      if(!open_mouth) {
        const double line_height = (margins.line.first + p.t * width * margins.line.direction).z();
        const double reach = (options.stomion_search_height + options.lip_search_height) * width;
        const double top = std::max(std::min(line_height + reach, nose_base), line_height + bin);
        // bins count up from the profile's bottom here, and the stomion is the profile point nearest the
        // bottom of the parabola through the dip's bin and its neighbours (`valley_bottom_vertex()`,
        // as for the nose root): a bin's front point sits on the groove's wall when the groove is
        // narrower than a bin
        const double bottom = line_height - reach, window = options.stomion_search_height * width;
        const internal::Front_profile across = internal::front_profile(at, in_plane, bottom, top, bin);
        auto bin_of = [&](double z) { return std::size_t(std::max(0.0, (z - bottom) / bin)); };
        const std::size_t dip = internal::deepest_valley_bin(across.front, 0, bin_of(line_height - window), bin_of(line_height + window) + 1);
        if(dip != across.front.size()) {
          // the groove's bottom: its deepest profile point within a bin of the dip's. A closed mouth's
          // groove is narrower than a bin where the upper lip overhangs: its bins' fronts lie on the
          // overhang's underside, and the parabola through them put a sculpted head's stomion on the
          // lower lip below the groove on one sampling and at it on another
          const double low = across.z0 + (double(dip) - 1) * across.bin, high = across.z0 + (double(dip) + 2) * across.bin;
          std::size_t deepest = none;
          for(std::size_t k : in_plane)
            if(at[k].z() >= low && at[k].z() < high && (deepest == none || at[k].y() < at[deepest].y())) deepest = k;
          upper_hit = lower_hit = hit_of(deepest);
        }
      }
      if(upper_hit.vertex == none) {
        upper_hit = internal::margin_point_at(m, margins, margins.upper, p.t);
        lower_hit = internal::margin_point_at(m, margins, margins.lower, p.t);
      }
      const std::string no_line = "the lip line (" + margins.source + ") has no vertex between the corners";
      add_surface_point(std::string("upper_lip_bottom_") + p.suffix, upper_hit, "lips", no_line);
      add_surface_point(std::string("lower_lip_top_") + p.suffix, lower_hit, "lips", no_line);

      // the vermilion borders. Below the lip line: the most forward point before the labiomental fold,
      // so that a protruding chin is not taken. Above it: the point farthest in front of the chord
      // from the profile's first point above the lip line to its end at the nose base or, on the
      // middle plane (t = 1/2) and where higher, the subnasale. The upper lips of the sample heads are
      // nearly upright, so their most forward vertex was any of several along them; and stopping at
      // the deepest dip (the superior labial sulcus) took sampling noise where the profile ends at the
      // sulcus, which is a sculpted head's nose base: a shallow dip on a finer copy. The chord does not
      // start at the rim of an open mouth: where the lip curls inward, the rim lies well behind the
      // lip's front, and the chord from there was steep enough to take the curl, which each refinement
      // rounded lower. Nor does the middle one end at the nose base alone: on an open mouth whose lip
      // curls inward it can be a shallow dip on the upper lip, on the vermilion's upper slope on one
      // sampling, above the sulcus on another. The subnasale is the midline's corner: up to its height
      // the side planes' points climbed above the input's on other samplings of the same head
      // (measured: doc/head_pipeline.md).
      auto upper_vermilion = [&](const std::vector<std::size_t>& front) {
        const auto filled = [](std::size_t f) { return f != none; };
        const auto first = std::find_if(front.begin(), front.end(), filled);
        const auto last = std::find_if(front.rbegin(), front.rend(), filled);
        if(first == front.end()) return none;
        const Eigen::Vector3d &a = at[*first], &e = at[*last];
        std::size_t best = none;
        double best_gap = -std::numeric_limits<double>::infinity();
        for(std::size_t f : front) {
          if(f == none) continue;
          const double s = e.z() != a.z() ? (at[f].z() - a.z()) / (e.z() - a.z()) : 0;
          if(const double gap = at[f].y() - (a.y() + s * (e.y() - a.y())); gap > best_gap) best_gap = gap, best = f;
        }
        return best;
      };
      auto lower_vermilion = [&](const std::vector<std::size_t>& front) {
        const std::size_t fold = internal::deepest_dip_beyond_lip(at, front, !open_mouth);
        // on a closed mouth the first filled bin is the groove, whose front can be the upper lip's
        // overhang level with the groove's bottom
        std::size_t first = 0;
        if(!open_mouth) {
          while(first < front.size() && front[first] == none) ++first;
          ++first;
        }
        std::size_t best = none;
        for(std::size_t k = first; k < fold; ++k)
          if(front[k] != none && (best == none || at[front[k]].y() > at[best].y())) best = front[k];
        return best;
      };
      const bool have_upper = upper_hit.vertex != none, have_lower = lower_hit.vertex != none;
      const double upper_z = upper_hit.point.z(), lower_z = lower_hit.point.z();
      const bool middle_plane = p.t == 0.5;  // half way between the corners, through the philtrum
      const double upper_top = subnasale.vertex != none && middle_plane ? std::max(nose_base, subnasale.point.z()) : nose_base;
      const double upper_end = std::max(std::min(upper_z + options.lip_search_height * width, upper_top), upper_z + bin);
      const std::size_t top = have_upper ? upper_vermilion(front_profile(upper_z, upper_end)) : none;
      const std::size_t bottom = have_lower ? lower_vermilion(front_profile(lower_z, lower_z - options.lip_search_height * width)) : none;
      add_surface_point(std::string("upper_lip_top_") + p.suffix, hit_of(top), "lips", have_upper ? "no profile point above the lip line" : no_line);
      add_surface_point(std::string("lower_lip_bottom_") + p.suffix, hit_of(bottom), "lips", have_lower ? "no profile point below the lip line" : no_line);
    }
  }

  // nose
  {
    const std::size_t tip = profile.nose_tip;
    // the frontmost surface point of the midline band at height z on the nose's ridge, which faces
    // forward: a point between vertices, so that it does not move by up to half an edge with the
    // sampling, then moved onto the midline plane (`internal::Midline_cut`) as the columella and the
    // subnasale are (`vertex` is the mesh vertex nearest the frontmost point)
    const internal::Midline_cut midline(c, m.triangles);
    auto on_midline = [&](const Eigen::Vector3d& p) { return midline.nearest(p, 3 * m.mean_edge); };
    auto add_midline_point = [&](const std::string& name, double z, const std::string& why_not) {
      const internal::Surface_hit hit = internal::frontmost_point_at_height(m, profile.tip.x(), midline_band, z);
      if(hit.vertex == none) landmarks.missing.push_back({name, why_not});
      else landmarks.landmarks.push_back({name, frame.from_canonical(on_midline(hit.point)), std::int64_t(hit.vertex), "nose"});
    };
    const std::string no_tip = "no nose tip in the face profile";
    const std::string no_root = profile.problems.empty() ? std::string("no nose root") : profile.problems.front();
    if(tip == none || profile.nose_root == none) {
      landmarks.missing.push_back({"nose_middle", tip == none ? no_tip : no_root});
    } else {
      add_midline_point("nose_middle", 0.5 * (profile.tip.z() + profile.root.z()), "the midline meets no face half way between the nose tip and root");
    }
    if(tip == none || upper_lid_heights.empty()) {
      landmarks.missing.push_back({"nose_bridge", tip == none ? no_tip : "no upper lid point was found (the level of the nose bridge)"});
    } else {
      double level = 0;
      for(double z : upper_lid_heights) level += z;
      add_midline_point("nose_bridge", level / double(upper_lid_heights.size()), "the midline meets no face at the level of the upper lids");
    }
    const std::string no_base = tip == none ? no_tip : "no nose base in the face profile (" + (profile.problems.empty() ? std::string("unknown") : profile.problems.front()) + ")";
    if(tip == none || profile.nose_base == none) {
      landmarks.missing.push_back({"columella", no_base});
      landmarks.missing.push_back({"subnasale", no_base});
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
      add_surface_point("columella", {columella == none ? Eigen::Vector3d::Zero() : on_midline(c[columella]), columella}, "nose",
                        "no midline vertex half way between the nose tip and the subnasale");
      add_surface_point("subnasale", {on_midline(subnasale.point), subnasale.vertex}, "nose", "");
    }
    const std::vector<std::size_t> nose_members = members_of(nose);
    const std::vector<std::size_t> features = features_of(nose_members);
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
      if(const std::size_t v = primary_vertex(side); v != none) inner_corner_offsets.push_back(std::abs(c[v].x() - profile.tip.x()));
    for(const char* side : {"right", "left"}) {
      const std::string name = std::string(side) + "_nostril";
      const double sign = side == std::string("right") ? 1 : -1;
      if(tip == none || profile.nose_base == none) {
        landmarks.missing.push_back({name, no_base});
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
        add(name, best, "nose", "");
        continue;
      }
      if(nose_members.size() < options.min_area_vertices) {
        landmarks.missing.push_back({name, "the nose area was not found (" + std::to_string(nose_members.size()) + " vertices)"});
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
      add(name, best, "nose", "no nose feature vertex below the tip within the nose's half width on the " + std::string(side) + " side");
    }
  }

  // ears
  for(const int ear : {int(right_ear), int(left_ear)}) {
    const std::string side = ear == right_ear ? "right" : "left";
    const std::size_t top = primary_vertex(side + "_ear_top"), bottom = primary_vertex(side + "_ear_bottom");
    std::vector<std::size_t> members = members_of(ear);
    Ear_points shape;  // the auricle standing out of the skull (`find_ear_points()`)
    if(top != none && bottom != none) {
      // the auricle's box: between its top and bottom, about half as wide as tall and reaching back
      // from the lobe (Farkas 1994: ~33 mm by ~62 mm), outside the lower of the two points. An ear
      // area that merged with the hair reaches beyond it; without an area or shape part the head
      // side's vertices in the box stand in.
      const double sign = ear == right_ear ? 1 : -1, height = c[top].z() - c[bottom].z();
      const double inner = std::min(sign * c[top].x(), sign * c[bottom].x());
      const double front = std::max(c[top].y(), c[bottom].y()) + 0.25 * height, back = std::min(c[top].y(), c[bottom].y()) - 0.6 * height;
      auto in_box = [&](std::size_t i) {
        return c[i].z() >= c[bottom].z() && c[i].z() <= c[top].z() && sign * c[i].x() >= inner && c[i].y() <= front && c[i].y() >= back;
      };
      // a top or bottom outside the ear area came from the ear's shape (`find_control_points()` takes
      // it when the area merged with the hair or missed the ear): the part standing out of the skull
      // is then the ear's area here too, rather than the hair the area reaches into
      auto in_area = [&](std::size_t v) { return std::find(members.begin(), members.end(), v) != members.end(); };
      shape = internal::ear_points_from_canonical(c, profile, sign, m.mean_edge, options.ear_shape);
      if((!in_area(top) || !in_area(bottom)) && shape.found()) members = shape.part;
      if(members.size() < options.min_area_vertices) {
        members.clear();
        for(std::size_t i = 0; i < n; ++i)
          if(in_box(i)) members.push_back(i);
      } else {
        members.erase(std::remove_if(members.begin(), members.end(), [&](std::size_t i) { return !in_box(i); }), members.end());
      }
    }
    std::string problem;
    if(top == none) problem = why_missing(side + "_ear_top");
    else if(bottom == none) problem = why_missing(side + "_ear_bottom");
    else if(members.size() < options.min_area_vertices) problem = "the " + side + " ear area was not found";
    if(!problem.empty()) {
      for(const char* what : {"_ear_upper_back", "_ear_lower_back", "_ear_middle"}) landmarks.missing.push_back({side + what, problem});
      continue;
    }
    const std::vector<std::size_t> features = features_of(members);
    const double height = c[top].z() - c[bottom].z();
    auto farthest_back = [&](double low, double high) {
      std::size_t best = none;
      for(std::size_t i : features)
        if(c[i].z() >= low && c[i].z() <= high && (best == none || c[i].y() < c[best].y())) best = i;
      return best;
    };
    const double quarter = options.ear_rim_fraction * height;
    add(side + "_ear_upper_back", farthest_back(c[top].z() - quarter, c[top].z()), head_area_name(ear), "no ear feature vertex in the top quarter");
    // the lower back as the auricle's outline, not as a feature vertex: behind the lobe the
    // cephaloauricular sulcus is a crease as strong as the helix rim, and the feature vertex farthest
    // back jumped from the rim to the head behind it from one resolution of a head with hair to the next;
    // the outline at half the area's largest protrusion follows the rim wherever the sampling is
    double peak = 0;
    if(!shape.protrusion.empty())
      for(std::size_t i : members) peak = std::max(peak, shape.protrusion[i]);
    if(peak > options.ear_shape.min_protrusion) {
      const double rim_level = std::max(options.ear_shape.min_protrusion, options.ear_outline_share * peak);
      std::vector<char> is_member(n, 0);
      for(std::size_t i : members) is_member[i] = 1;
      std::vector<double> level(n);
      for(std::size_t i = 0; i < n; ++i) level[i] = shape.protrusion[i] - rim_level;
      add_surface_point(side + "_ear_lower_back", internal::backmost_point_in_slab(m, is_member, level, c[bottom].z(), c[bottom].z() + quarter),
                        head_area_name(ear), "the auricle has no point in the bottom quarter");
    } else {
      add(side + "_ear_lower_back", farthest_back(c[bottom].z(), c[bottom].z() + quarter), head_area_name(ear), "no ear feature vertex in the bottom quarter");
    }
    // seen from the side, not as the area's point nearest the midpoint: the area's extent changes with
    // the sampling (on a head with hair it merges with the hair), and its nearest point moved with it
    // between resolutions; the area vertex nearest the midpoint where the line meets no triangle
    const Eigen::Vector3d midpoint = 0.5 * (c[top] + c[bottom]);
    internal::Surface_hit middle = internal::outermost_point_on_lateral_line(m, ear == right_ear ? 1 : -1, midpoint.y(), midpoint.z());
    if(middle.vertex == none)
      for(std::size_t i : members)
        if(middle.vertex == none || (c[i] - midpoint).squaredNorm() < (middle.point - midpoint).squaredNorm()) middle.vertex = i, middle.point = c[i];
    add_surface_point(side + "_ear_middle", middle, head_area_name(ear), "");
  }
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_SECONDARY_CONTROL_POINTS_H
