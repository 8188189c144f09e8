// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_AREA_SEPARATION_H
#define CGAL_HEAD_FEATURES_AREA_SEPARATION_H

// Separation of the important areas of a head into eyes, nose, lips and ears (seed 000 §3.3):
// the ears are the selected components far out to the side, the rest of the face selection is
// cut by heights taken from the midline profile (nose root, nose tip, nose base) and by the
// symmetry plane. All rules work in the head frame and in multiples of the head size.

#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/head/head_frame.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>
#include <CGAL_Head_features/selection/vertex_regions.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_head
/// the per-vertex area labels written to regions.ply.
enum Head_area : std::int32_t { no_area = 0, right_eye = 1, left_eye = 2, nose = 3, lips = 4, right_ear = 5, left_ear = 6 };
constexpr int number_of_head_areas = 7;

/// \ingroup HF_head
/// returns "none", "right_eye", ... for a `Head_area` value.
inline const char* head_area_name(int area)
{
  static const char* names[number_of_head_areas] = {"none", "right_eye", "left_eye", "nose", "lips", "right_ear", "left_ear"};
  return area >= 0 && area < number_of_head_areas ? names[area] : "invalid";
}

/// \ingroup HF_head
/// how the face selection is cut into eyes, nose and lips (seed 000 §3.3).
enum class Area_separation_method {
  distances,   ///< method 1: eye/nose boundary half way from the tip up to the top of the face selection, nose/lips boundary two thirds of the way down to its bottom
  nose_region  ///< method 2: the nose is the box from the nose root down to the nose base and the nose width
};

/// \ingroup HF_head
/// options of `separate_head_areas()`; lengths are fractions of the head size or of the nose length.
struct Area_separation_options {
  Area_separation_method method = Area_separation_method::nose_region;
  /// an ear component's centroid lies farther than this from the symmetry plane (head sizes):
  /// ears sit at ~0.75, the face parts within 0.3 (measured on a sculpted head).
  double ear_min_lateral = 0.5;
  /// the nose half width as a fraction of the nose length (root to tip height): adult noses are
  /// ~35 mm wide and ~50 mm long (Farkas' anthropometric norms), so ~0.35; a little more keeps the alae.
  double nose_half_width = 0.45;
  /// the eye areas reach this many nose lengths above the nose root (the brow is not an eye).
  double eye_above_root = 0.6;
  /// the face parts lie within this many head sizes of the symmetry plane.
  double face_max_lateral = 0.55;
  /// ... and at most this many head sizes behind the nose tip (the outer eye corners of the
  /// sample heads lie 0.4-0.65 behind it, the cheeks and ears farther back).
  double face_depth = 0.7;
  /// the nose root is looked for from the tip up to this many head sizes above it; 0: the
  /// default, 0.65 (1.0 where that window has no valley). A head size is the RMS radius of the
  /// whole mesh, so a bust's shoulders or a crown stretch it: a smaller reach is one hypothesis
  /// of the nose's place among several (`run_head_pipeline()` lets the face model choose).
  double root_reach = 0;
  /// the nose root is the point deepest behind the profile's front hull in the window (the
  /// corner of a straight nose-forehead line) rather than the deepest valley.
  bool root_at_corner = false;
};

/// \ingroup HF_head
/// the midline profile points, vertex indices (`no_vertex` when not found) and canonical positions.
struct Face_profile {
  static constexpr std::size_t no_vertex = std::numeric_limits<std::size_t>::max();
  std::size_t nose_tip = no_vertex, nose_root = no_vertex, nose_base = no_vertex, chin = no_vertex;
  Eigen::Vector3d tip, root, base, chin_point;   ///< canonical coordinates (x right, y forward, z up)
  double nose_length = 0;                        ///< root height - tip height
  std::vector<std::string> problems;             ///< why a point is missing
};

/// \ingroup HF_head
/// what `separate_head_areas()` found.
struct Area_separation_report {
  Face_profile profile;
  std::array<std::size_t, number_of_head_areas> vertex_count{};
  std::size_t n_components = 0;
  int right_ear_component = -1, left_ear_component = -1;
  double eye_nose_boundary = 0, nose_lips_boundary = 0;  ///< heights (canonical z) used for the cuts
  double nose_half_width = 0;
};

namespace internal {

/// the first three corner vertex indices of each face of `tm` (a triangle mesh's corners); faces
/// with fewer are skipped
template <class TriangleMesh>
std::vector<std::array<std::size_t, 3>> triangle_indices(const TriangleMesh& tm)
{
  const auto index = get(CGAL::vertex_index, tm);
  std::vector<std::array<std::size_t, 3>> triangles;
  triangles.reserve(num_faces(tm));
  for(auto f : faces(tm)) {
    std::array<std::size_t, 3> corners{};
    std::size_t k = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
      if(k < 3) corners[k++] = get(index, v);
    if(k == 3) triangles.push_back(corners);
  }
  return triangles;
}

/// where the midline plane x = 0 (canonical: through the head's centroid, orthogonal to the frame's
/// right axis, which an estimated frame takes from the symmetry plane) cuts a surface: one segment
/// per triangle crossing it. A midline landmark taken from a band
/// of vertices around the nose tip's x lies anywhere across that band, and the tip vertex's own x
/// moves with the sampling; `nearest()` moves it onto the plane.
struct Midline_cut {
  std::vector<std::array<Eigen::Vector3d, 2>> segments;

  /// the cut of `triangles` (corner indices into `canonical`)
  Midline_cut(const std::vector<Eigen::Vector3d>& canonical, const std::vector<std::array<std::size_t, 3>>& triangles)
  {
    for(const auto& t : triangles) add_triangle(canonical[t[0]], canonical[t[1]], canonical[t[2]]);
  }

  /// the cut's point nearest `p`; `p` itself when the cut passes no closer than `reach`
  Eigen::Vector3d nearest(const Eigen::Vector3d& p, double reach) const
  {
    Eigen::Vector3d best = p;
    double best_distance = reach;
    for(const auto& [a, b] : segments) {
      const Eigen::Vector3d d = b - a;
      const double s = std::clamp((p - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
      const Eigen::Vector3d q = a + s * d;
      if(const double distance = (q - p).norm(); distance < best_distance) best_distance = distance, best = q;
    }
    return best;
  }

private:
  // adds the cut of triangle (a, b, c), if it crosses the plane
  void add_triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
  {
    const std::array<const Eigen::Vector3d*, 3> corners{&a, &b, &c};
    std::array<Eigen::Vector3d, 2> ends;
    std::size_t found = 0;
    for(std::size_t k = 0; k < 3 && found < 2; ++k) {
      const Eigen::Vector3d &p = *corners[k], &q = *corners[(k + 1) % 3];
      if((p.x() < 0) == (q.x() < 0)) continue;
      ends[found++] = p - p.x() / (q.x() - p.x()) * (q - p);
    }
    if(found == 2) segments.push_back(ends);
  }
};

// a bin index per height; the front of the profile in a bin is its most forward vertex
struct Front_profile {
  double z0 = 0, bin = 1;
  std::vector<double> front;
  std::vector<std::size_t> vertex;
};

inline Front_profile front_profile(const std::vector<Eigen::Vector3d>& canonical, const std::vector<std::size_t>& midline,
                                   double z_lo, double z_hi, double bin)
{
  Front_profile p;
  p.z0 = z_lo;
  p.bin = bin;
  const std::size_t n = std::size_t(std::max(1.0, std::ceil((z_hi - z_lo) / bin)));
  p.front.assign(n, -std::numeric_limits<double>::infinity());
  p.vertex.assign(n, Face_profile::no_vertex);
  for(std::size_t m : midline) {
    const Eigen::Vector3d& c = canonical[m];
    if(c.z() < z_lo || c.z() >= z_hi) continue;
    const std::size_t b = std::min(n - 1, std::size_t((c.z() - z_lo) / bin));
    if(c.y() > p.front[b]) {
      p.front[b] = c.y();
      p.vertex[b] = m;
    }
  }
  return p;
}

// the deepest concavity of a profile given as its front per bin (-infinity where a bin is empty):
// among the filled bins in [window_first, window_last), the one whose front lies farthest behind the
// lower of the highest fronts on either side of it (a valley between two ridges, e.g. the sellion
// between the nose and the forehead), deeper than `min_depth`; `front.size()` when there is none
inline std::size_t deepest_valley_bin(const std::vector<double>& front, double min_depth = 0, std::size_t window_first = 0,
                                      std::size_t window_last = std::numeric_limits<std::size_t>::max())
{
  const std::size_t n = front.size();
  if(n == 0) return n;
  const double empty = -std::numeric_limits<double>::infinity();
  std::vector<double> left(n, empty), right(n, empty);
  for(std::size_t b = 1; b < n; ++b) left[b] = std::max(left[b - 1], front[b - 1]);
  for(std::size_t b = n - 1; b-- > 0;) right[b] = std::max(right[b + 1], front[b + 1]);
  double best = min_depth;
  std::size_t valley = n;
  for(std::size_t b = window_first; b < std::min(n, window_last); ++b) {
    if(front[b] == empty) continue;
    const double depth = std::min(left[b], right[b]) - front[b];
    if(std::isfinite(depth) && depth > best) best = depth, valley = b;
  }
  return valley;
}

// the vertex of the deepest valley of a midline profile (see `deepest_valley_bin()`); bins without
// vertices (holes) are skipped
inline std::size_t deepest_valley(const Front_profile& p)
{
  const std::size_t b = deepest_valley_bin(p.front);
  return b == p.front.size() ? Face_profile::no_vertex : p.vertex[b];
}

// the midline vertex nearest to the bottom of the valley whose deepest bin holds `vertex`: the vertex
// of the parabola through that bin's front and its neighbours' (where both are filled), so that the
// bottom does not jump by a bin when the sampling changes; `vertex` itself otherwise
inline std::size_t valley_bottom_vertex(const Front_profile& p, std::size_t vertex, const std::vector<Eigen::Vector3d>& canonical,
                                        const std::vector<std::size_t>& midline)
{
  const auto found = std::find(p.vertex.begin(), p.vertex.end(), vertex);
  if(found == p.vertex.end()) return vertex;
  const std::size_t b = std::size_t(found - p.vertex.begin());
  if(b == 0 || b + 1 >= p.front.size() || p.vertex[b - 1] == Face_profile::no_vertex || p.vertex[b + 1] == Face_profile::no_vertex)
    return vertex;
  const double below = p.front[b - 1], at = p.front[b], above = p.front[b + 1], curvature = below - 2 * at + above;
  if(!(curvature > 0)) return vertex;
  const double offset = std::clamp(0.5 * (below - above) / curvature, -0.5, 0.5);
  const Eigen::Vector2d bottom(p.z0 + (double(b) + 0.5 + offset) * p.bin, at - 0.125 * (below - above) * (below - above) / curvature);
  std::size_t nearest = vertex;
  double best = std::numeric_limits<double>::infinity();
  for(std::size_t m : midline)
    if(const double d = (Eigen::Vector2d(canonical[m].z(), canonical[m].y()) - bottom).squaredNorm(); d < best) best = d, nearest = m;
  return nearest;
}

// the profile with the bins at and below its highest gap (an empty bin between filled ones) emptied
inline Front_profile above_highest_gap(Front_profile p)
{
  std::size_t top = p.front.size();
  while(top > 0 && p.vertex[top - 1] == Face_profile::no_vertex) --top;  // one past the highest filled bin
  std::size_t filled_below = 0;
  while(filled_below < top && p.vertex[filled_below] == Face_profile::no_vertex) ++filled_below;  // the lowest filled bin
  for(std::size_t b = top; b-- > filled_below + 1;)
    if(p.vertex[b] == Face_profile::no_vertex) {
      for(std::size_t k = 0; k < b; ++k) p.vertex[k] = Face_profile::no_vertex, p.front[k] = -std::numeric_limits<double>::infinity();
      break;
    }
  return p;
}

// a profile's filled bins as (height, front) points, in increasing height, with their vertices and
// their depths behind the front hull, the upper convex hull of the points (0 on the hull)
struct Profile_hull_depths {
  std::vector<Eigen::Vector2d> points;
  std::vector<std::size_t> vertex;
  std::vector<double> depth;
};

inline Profile_hull_depths depths_behind_front_hull(const Front_profile& p, const std::vector<Eigen::Vector3d>& canonical)
{
  Profile_hull_depths d;
  for(std::size_t b = 0; b < p.front.size(); ++b)
    if(p.vertex[b] != Face_profile::no_vertex) d.points.emplace_back(canonical[p.vertex[b]].z(), p.front[b]), d.vertex.push_back(p.vertex[b]);
  std::vector<std::size_t> hull;
  for(std::size_t k = 0; k < d.points.size(); ++k) {
    // drop the last hull point while it is not strictly in front of the chord from the one before it to this one
    while(hull.size() >= 2) {
      const Eigen::Vector2d a = d.points[hull[hull.size() - 2]], b = d.points[hull.back()], c = d.points[k];
      if((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()) >= 0) hull.pop_back();
      else break;
    }
    hull.push_back(k);
  }
  d.depth.assign(d.points.size(), 0);
  for(std::size_t h = 0; h + 1 < hull.size(); ++h) {
    const Eigen::Vector2d a = d.points[hull[h]], b = d.points[hull[h + 1]];
    for(std::size_t k = hull[h] + 1; k < hull[h + 1]; ++k) {
      const double t = b.x() > a.x() ? (d.points[k].x() - a.x()) / (b.x() - a.x()) : 0;
      d.depth[k] = a.y() + t * (b.y() - a.y()) - d.points[k].y();
    }
  }
  return d;
}

// the deepest point of a profile behind its front hull: the bottom of a valley between two ridges,
// or the corner where a steep receding slope meets a flatter one, which a valley needs a rise
// beyond it to show
inline std::size_t deepest_behind_front_hull(const Front_profile& p, const std::vector<Eigen::Vector3d>& canonical)
{
  const Profile_hull_depths d = depths_behind_front_hull(p, canonical);
  const auto deepest = std::max_element(d.depth.begin(), d.depth.end());
  return deepest == d.depth.end() || !(*deepest > 0) ? Face_profile::no_vertex : d.vertex[std::size_t(deepest - d.depth.begin())];
}

// the mean edge length of the mesh in canonical coordinates (0 without edges)
template <class TriangleMesh>
double mean_canonical_edge(const TriangleMesh& tm, const std::vector<Eigen::Vector3d>& canonical)
{
  const auto index = get(CGAL::vertex_index, tm);
  double sum = 0;
  std::size_t count = 0;
  for(auto e : edges(tm)) sum += (canonical[get(index, source(e, tm))] - canonical[get(index, target(e, tm))]).norm(), ++count;
  return count ? sum / double(count) : 0;
}

/// the indices of the vertices labelled `area`.
inline std::vector<std::size_t> vertices_of_area(const std::vector<std::int32_t>& areas, int area)
{
  std::vector<std::size_t> members;
  for(std::size_t i = 0; i < areas.size(); ++i)
    if(areas[i] == area) members.push_back(i);
  return members;
}

/// the `members` whose `value` is at least `factor` times the members' mean value (NaN values
/// take no part); the seed's per-area "average of the evaluations" threshold.
inline std::vector<std::size_t> members_at_least_mean(const std::vector<std::size_t>& members, const std::vector<double>& value,
                                                      double factor = 1)
{
  double sum = 0;
  std::size_t count = 0;
  for(std::size_t i : members)
    if(std::isfinite(value[i])) sum += value[i], ++count;
  std::vector<std::size_t> selected;
  if(!count) return selected;
  const double threshold = factor * sum / double(count);
  for(std::size_t i : members)
    if(std::isfinite(value[i]) && value[i] >= threshold) selected.push_back(i);
  return selected;
}

} // namespace internal

/// \ingroup HF_head
/// finds the midline profile points of a face given in canonical coordinates: the nose root
/// (the deepest valley of the front profile from the tip up to 0.65 head sizes above it; the
/// sellion lies 0.43-0.46 above it on the sample heads, the brow and horns farther up), the nose
/// base (the point deepest behind the profile's front hull within 0.7 nose lengths below the tip:
/// the corner where the receding columella meets the upper lip) and the chin (the gnathion:
/// the midline vertex farthest out in the forward-down diagonal within half a nose length below
/// and behind the pogonion, the most forward midline vertex 0.9 to 2.2 nose lengths below the nose base).
inline Face_profile find_face_profile(const std::vector<Eigen::Vector3d>& canonical, std::size_t nose_tip,
                                      double scale, double midline_band, double root_reach = 0, bool root_at_corner = false)
{
  Face_profile profile;
  if(nose_tip >= canonical.size()) {
    profile.problems.push_back("no nose tip");
    return profile;
  }
  profile.nose_tip = nose_tip;
  profile.tip = canonical[nose_tip];
  // the front half of the midline only: a height bin without a face vertex must stay empty
  // rather than take the back of the head as its "front"
  std::vector<std::size_t> midline;
  for(std::size_t i = 0; i < canonical.size(); ++i)
    if(std::abs(canonical[i].x() - canonical[nose_tip].x()) <= midline_band && canonical[i].y() > canonical[nose_tip].y() - 0.8 * scale)
      midline.push_back(i);
  const double bin = std::max(0.01 * scale, midline_band);
  const Eigen::Vector3d& t = profile.tip;

  // a face-only scan may end at the brow, with the forehead's rise beyond 0.65: look farther then
  const std::vector<double> reaches = root_reach > 0 ? std::vector<double>{root_reach} : std::vector<double>{0.65, 1.0};
  for(const double reach : reaches) {
    const internal::Front_profile above_tip = internal::front_profile(canonical, midline, t.z(), t.z() + reach * scale, bin);
    profile.nose_root = root_at_corner ? internal::deepest_behind_front_hull(above_tip, canonical) : internal::deepest_valley(above_tip);
    if(profile.nose_root == Face_profile::no_vertex) continue;
    profile.nose_root = internal::valley_bottom_vertex(above_tip, profile.nose_root, canonical, midline);
    break;
  }
  if(profile.nose_root == Face_profile::no_vertex) {
    profile.problems.push_back("nose_root: the midline profile above the nose tip has no valley");
    return profile;
  }
  profile.root = canonical[profile.nose_root];
  profile.nose_length = profile.root.z() - t.z();
  const double L = profile.nose_length;

  // the nose base lies above the mouth: an open mouth leaves a gap in the profile, and the deepest
  // point below it is the mouth's inside. The deepest valley instead of the corner behind the front hull
  // was a dent in a nearly upright upper lip wherever the sampling put it: on a sculpted head it moved
  // between finer and coarser copies of the same head, while the corner stays put (measured:
  // doc/head_pipeline.md).
  const internal::Front_profile below_tip = internal::above_highest_gap(internal::front_profile(canonical, midline, t.z() - 0.7 * L, t.z(), bin));
  profile.nose_base = internal::deepest_behind_front_hull(below_tip, canonical);
  if(profile.nose_base == Face_profile::no_vertex) {
    profile.problems.push_back("nose_base: the midline profile below the nose tip has no point behind its front hull (no corner under the nose)");
    return profile;
  }
  profile.base = canonical[profile.nose_base];

  // the pogonion first (most forward below the lower lip), then the gnathion near it
  std::size_t pogonion = Face_profile::no_vertex;
  double best = -std::numeric_limits<double>::infinity();
  for(std::size_t m : midline) {
    const Eigen::Vector3d& c = canonical[m];
    if(c.z() > profile.base.z() - 0.9 * L || c.z() < profile.base.z() - 2.2 * L) continue;
    if(c.y() > best) best = c.y(), pogonion = m;
  }
  best = -std::numeric_limits<double>::infinity();
  if(pogonion != Face_profile::no_vertex)
    for(std::size_t m : midline) {
      const Eigen::Vector3d& c = canonical[m];
      const Eigen::Vector3d& g = canonical[pogonion];
      if(c.z() > g.z() || c.z() < g.z() - 0.5 * L || c.y() < g.y() - 0.5 * L) continue;
      if(const double diagonal = c.y() - c.z(); diagonal > best) best = diagonal, profile.chin = m;
    }
  if(profile.chin == Face_profile::no_vertex)
    profile.problems.push_back("chin: no midline vertex in front below the mouth");
  else
    profile.chin_point = canonical[profile.chin];
  return profile;
}

/// \ingroup HF_head
/// labels the important areas (`selection`, from `detect_important_areas()`) of a head with
/// `Head_area` values in `areas`: components whose centroid lies beyond `ear_min_lateral` head
/// sizes from the symmetry plane are the ears (the largest on each side); the remaining selected
/// vertices in front of the head centre and within `face_max_lateral` are the face, cut by
/// `options.method` (seed 000 §3.3) with the eyes right and left of the symmetry plane.
///
/// \tparam VertexSelectionMap a `ReadablePropertyMap`, vertex -> `bool` or an integer type
/// \tparam VertexAreaMap a `ReadWritePropertyMap`, vertex -> `std::int32_t`
template <class TriangleMesh, class VertexSelectionMap, class VertexAreaMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Area_separation_report separate_head_areas(const TriangleMesh& tm, const Head_frame& frame, std::size_t nose_tip,
                                           VertexSelectionMap selection, VertexAreaMap areas,
                                           const Area_separation_options& options = {},
                                           const NamedParameters& np = CGAL::parameters::default_values())
{
  using Geometry = internal::Mesh_geometry<TriangleMesh, NamedParameters>;
  const auto vpm = Geometry::vertex_point_map(tm, np);
  const auto index = get(CGAL::vertex_index, tm);
  const std::size_t n = num_vertices(tm);
  std::vector<Eigen::Vector3d> canonical(n);
  for(auto v : vertices(tm)) canonical[get(index, v)] = frame.to_canonical(internal::to_eigen(get(vpm, v)));

  Area_separation_report report;
  const double mean_edge = internal::mean_canonical_edge(tm, canonical);
  // a vertex in nearly every height bin, narrow next to the nose
  report.profile = find_face_profile(canonical, nose_tip, frame.scale, std::max(0.02 * frame.scale, mean_edge), options.root_reach,
                                     options.root_at_corner);

  auto component = get(CGAL::dynamic_vertex_property_t<std::int32_t>(), tm);
  report.n_components = label_vertex_regions(tm, selection, component);
  std::vector<Eigen::Vector3d> centre(report.n_components, Eigen::Vector3d::Zero());
  std::vector<std::size_t> size(report.n_components, 0);
  for(auto v : vertices(tm)) {
    const std::int32_t c = get(component, v);
    if(c < 0) continue;
    centre[c] += canonical[get(index, v)];
    ++size[c];
  }
  for(std::size_t c = 0; c < report.n_components; ++c) {
    centre[c] /= double(size[c]);
    const double lateral = centre[c].x() / frame.scale;
    // components come sorted by size, so the first on each side is the largest
    if(lateral > options.ear_min_lateral && report.right_ear_component < 0) report.right_ear_component = int(c);
    if(lateral < -options.ear_min_lateral && report.left_ear_component < 0) report.left_ear_component = int(c);
  }

  const Face_profile& p = report.profile;
  const bool have_nose = p.nose_root != Face_profile::no_vertex && p.nose_base != Face_profile::no_vertex;
  double z_top = -std::numeric_limits<double>::infinity(), z_bottom = std::numeric_limits<double>::infinity();
  auto in_face = [&](std::size_t i, std::int32_t c) {
    const Eigen::Vector3d& q = canonical[i];
    return c >= 0 && c != report.right_ear_component && c != report.left_ear_component && q.y() > p.tip.y() - options.face_depth * frame.scale &&
           std::abs(q.x()) < options.face_max_lateral * frame.scale;
  };
  for(auto v : vertices(tm)) {
    const std::size_t i = get(index, v);
    if(!in_face(i, get(component, v))) continue;
    z_top = std::max(z_top, canonical[i].z());
    z_bottom = std::min(z_bottom, canonical[i].z());
  }
  const double z_tip = p.tip.z();
  double eye_top = std::numeric_limits<double>::infinity();
  if(options.method == Area_separation_method::distances || !have_nose) {
    report.eye_nose_boundary = z_tip + 0.5 * (z_top - z_tip);
    report.nose_lips_boundary = z_tip - 2.0 / 3.0 * (z_tip - z_bottom);
    report.nose_half_width = std::numeric_limits<double>::infinity();
  } else {
    report.eye_nose_boundary = p.root.z();
    report.nose_lips_boundary = p.base.z();
    report.nose_half_width = options.nose_half_width * p.nose_length;
    eye_top = p.root.z() + options.eye_above_root * p.nose_length;
  }

  for(auto v : vertices(tm)) {
    const std::size_t i = get(index, v);
    const std::int32_t c = get(component, v);
    std::int32_t area = no_area;
    if(c >= 0 && c == report.right_ear_component) area = right_ear;
    else if(c >= 0 && c == report.left_ear_component) area = left_ear;
    else if(in_face(i, c)) {
      const Eigen::Vector3d& q = canonical[i];
      const bool nose_wide = std::abs(q.x()) <= report.nose_half_width;
      if(q.z() < report.nose_lips_boundary) area = lips;
      else if(options.method == Area_separation_method::nose_region && have_nose) {
        if(nose_wide && q.z() <= report.eye_nose_boundary) area = nose;
        else if(q.z() <= eye_top && q.z() >= report.nose_lips_boundary + 0.5 * (z_tip - report.nose_lips_boundary))
          area = q.x() > 0 ? right_eye : left_eye;
      } else if(q.z() < report.eye_nose_boundary) area = nose;
      else area = q.x() > 0 ? right_eye : left_eye;
    }
    put(areas, v, area);
    ++report.vertex_count[area];
  }
  return report;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_AREA_SEPARATION_H
