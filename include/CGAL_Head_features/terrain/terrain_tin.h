// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_TERRAIN_TIN_H
#define CGAL_HEAD_FEATURES_TERRAIN_TIN_H

// The triangulated irregular network (TIN) of an airborne point cloud: a 2.5D Delaunay
// triangulation of the points projected on the xy plane, lifted to their z, as a triangle mesh.
// The convex hull of a survey is bordered by long, thin triangles that describe no terrain (they
// bridge the gaps between flight lines and the empty corners of the bounding box), so they can be
// trimmed away from the outside in.

#include <CGAL_Head_features/exceptions.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Projection_traits_xy_3.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <deque>
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_terrain
/// options of `build_terrain_tin`.
struct Tin_options {
  /// faces reached from the outside whose longest edge is longer than this are trimmed; 0 keeps
  /// the whole convex hull. In the units of the points (metres for LiDAR).
  double max_edge_length = 0;
};

/// \ingroup HF_terrain
/// what `build_terrain_tin` did: `n_input == n_vertices + n_duplicate_xy + (vertices left
/// isolated by trimming)`.
struct Tin_report {
  std::size_t n_input = 0, n_duplicate_xy = 0, n_vertices = 0, n_faces = 0, n_trimmed_faces = 0;
};

namespace internal {

// The kernel of the triangulation is fixed (Epick): its predicates are exact, so the Delaunay
// triangulation is valid whatever kernel the output mesh uses.
using Tin_kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Tin_traits = CGAL::Projection_traits_xy_3<Tin_kernel>;
using Tin_vertex_base = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Tin_traits>;
// the face info is "trimmed"
using Tin_face_base = CGAL::Triangulation_face_base_with_info_2<bool, Tin_traits>;
using Tin_data_structure = CGAL::Triangulation_data_structure_2<Tin_vertex_base, Tin_face_base>;
using Tin_triangulation = CGAL::Delaunay_triangulation_2<Tin_traits, Tin_data_structure>;

inline void check_tin_input(const std::vector<Eigen::Vector3d>& points, const Tin_options& options)
{
  if(!(std::isfinite(options.max_edge_length) && options.max_edge_length >= 0))
    throw Invalid_input("build_terrain_tin: max_edge_length must be finite and >= 0 (0 = no trimming), got " +
                        std::to_string(options.max_edge_length));
  if(points.size() < 3)
    throw Invalid_input("build_terrain_tin: a TIN needs at least 3 points, got " + std::to_string(points.size()));
  for(std::size_t i = 0; i < points.size(); ++i)
    if(!points[i].allFinite())
      throw Invalid_input("build_terrain_tin: point " + std::to_string(i) + " has a non-finite coordinate");
}

// Indices of the points kept, one per distinct (x, y): the lowest z, and among equal z the first
// in input order. The lowest return is the one nearest to the ground, which is what a terrain
// model wants (a higher point on the same vertical is vegetation or noise above it).
inline std::vector<std::size_t> points_with_distinct_xy(const std::vector<Eigen::Vector3d>& points)
{
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&points](std::size_t a, std::size_t b) {
    const Eigen::Vector3d &p = points[a], &q = points[b];
    if(p.x() != q.x()) return p.x() < q.x();
    if(p.y() != q.y()) return p.y() < q.y();
    if(p.z() != q.z()) return p.z() < q.z();
    return a < b;
  });
  std::vector<std::size_t> kept;
  kept.reserve(points.size());
  for(std::size_t i = 0; i < order.size(); ++i)
    if(i == 0 || points[order[i]].x() != points[order[i - 1]].x() || points[order[i]].y() != points[order[i - 1]].y())
      kept.push_back(order[i]);
  std::sort(kept.begin(), kept.end());
  return kept;
}

inline double tin_edge_length(const Tin_triangulation::Face_handle& f, int i)
{
  const auto& p = f->vertex(Tin_triangulation::cw(i))->point();
  const auto& q = f->vertex(Tin_triangulation::ccw(i))->point();
  return std::sqrt(CGAL::to_double(CGAL::squared_distance(p, q)));
}

inline double tin_longest_edge(const Tin_triangulation::Face_handle& f)
{
  return std::max({tin_edge_length(f, 0), tin_edge_length(f, 1), tin_edge_length(f, 2)});
}

// Trims from the outside in: a finite face sharing an edge with the outside (an infinite face or
// an already trimmed face) is trimmed when its longest edge exceeds `max_edge_length`, and its
// neighbours are examined in turn. Faces not reachable this way stay, so a hole inside the data
// (a pond without returns) is bridged by its long triangles: the outer border is the only one
// this rule moves. Returns the number of trimmed faces; the face info says "trimmed".
inline std::size_t trim_long_border_faces(const Tin_triangulation& dt, double max_edge_length)
{
  std::deque<Tin_triangulation::Face_handle> queue;
  for(auto f = dt.all_faces_begin(); f != dt.all_faces_end(); ++f)
    if(f->info()) queue.push_back(f);
  std::size_t count = 0;
  while(!queue.empty()) {
    const Tin_triangulation::Face_handle outside = queue.front();
    queue.pop_front();
    for(int i = 0; i < 3; ++i) {
      const Tin_triangulation::Face_handle f = outside->neighbor(i);
      if(f->info() || !(tin_longest_edge(f) > max_edge_length)) continue;
      f->info() = true;
      ++count;
      queue.push_back(f);
    }
  }
  return count;
}

// Trimming can pinch the mesh: two trimmed regions meeting at one vertex leave it with two fans
// of kept faces (a bow-tie, not a manifold). At such a vertex the fan with the most faces stays
// and the other fans are trimmed too; as this can pinch their other vertices, repeat until no
// vertex has more than one fan. Returns the number of faces trimmed here.
inline std::size_t trim_pinched_fans(const Tin_triangulation& dt)
{
  std::size_t count = 0;
  for(bool changed = true; changed;) {
    changed = false;
    for(auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
      std::vector<Tin_triangulation::Face_handle> ring;
      auto circulator = dt.incident_faces(v), done = circulator;
      do ring.push_back(circulator); while(++circulator != done);
      // fans = maximal circular runs of kept faces
      const std::size_t n = ring.size();
      std::size_t start = n;
      for(std::size_t i = 0; i < n; ++i)
        if(ring[i]->info()) { start = i; break; }
      if(start == n) continue;  // all faces kept: an interior vertex, one fan
      std::vector<std::vector<Tin_triangulation::Face_handle>> fans;
      for(std::size_t k = 1; k <= n; ++k) {
        const auto& f = ring[(start + k) % n];
        if(f->info()) continue;
        if(k == 1 || ring[(start + k - 1) % n]->info()) fans.emplace_back();
        fans.back().push_back(f);
      }
      if(fans.size() <= 1) continue;
      const auto largest = std::max_element(fans.begin(), fans.end(),
                                            [](const auto& a, const auto& b) { return a.size() < b.size(); });
      for(auto fan = fans.begin(); fan != fans.end(); ++fan) {
        if(fan == largest) continue;
        for(const auto& f : *fan) f->info() = true;
        count += fan->size();
      }
      changed = true;
    }
  }
  return count;
}

} // namespace internal

/// \ingroup HF_terrain
/// builds the 2.5D Delaunay TIN of `points` into `tm` (cleared first): the Delaunay triangulation
/// of their xy projection (`CGAL::Projection_traits_xy_3`), each vertex lifted to its z, faces
/// counter-clockwise seen from above so that normals point to +z.
///
/// Points with the same (x, y) are one vertex: the lowest z is kept (ties: the first in input
/// order) and the others are counted in `n_duplicate_xy`. With `options.max_edge_length > 0`,
/// faces are trimmed from the outside in: a face sharing an edge with the outside whose longest
/// edge (3D length, so steep walls count as long) is longer than the limit is removed, repeatedly, so the border moves inwards across the
/// long hull triangles; interior holes are not reached and stay bridged. A vertex that trimming
/// pinches into two fans keeps its largest fan (the smaller fans are trimmed as well, counted in
/// `n_trimmed_faces`), so `tm` is always a manifold mesh; vertices left without a face are not
/// added. Each connected component of the result is a disc.
///
/// \param point_of_vertex if not null, receives for each vertex of `tm` (in the order of
///        `vertices(tm)`, which for a `Surface_mesh` is its index) the index of its input point
/// \throws Invalid_input fewer than 3 points, a non-finite coordinate, all points collinear in xy
///         (or all at one xy), a negative or non-finite `max_edge_length`, or trimming that
///         removes every face
template <class TriangleMesh>
Tin_report build_terrain_tin(const std::vector<Eigen::Vector3d>& points, TriangleMesh& tm,
                             const Tin_options& options = {}, std::vector<std::size_t>* point_of_vertex = nullptr)
{
  using Triangulation = internal::Tin_triangulation;
  using Point_3 = typename internal::Tin_kernel::Point_3;
  internal::check_tin_input(points, options);

  Tin_report report;
  report.n_input = points.size();
  const std::vector<std::size_t> kept = internal::points_with_distinct_xy(points);
  report.n_duplicate_xy = points.size() - kept.size();

  std::vector<std::pair<Point_3, std::size_t>> located;
  located.reserve(kept.size());
  for(std::size_t i : kept) located.emplace_back(Point_3(points[i].x(), points[i].y(), points[i].z()), i);
  Triangulation dt(located.begin(), located.end());
  if(dt.dimension() < 2)
    throw Invalid_input("build_terrain_tin: the " + std::to_string(kept.size()) +
                        " distinct xy positions are collinear; a TIN needs points spanning an area");

  for(auto f = dt.all_faces_begin(); f != dt.all_faces_end(); ++f) f->info() = dt.is_infinite(f);
  if(options.max_edge_length > 0) {
    report.n_trimmed_faces = internal::trim_long_border_faces(dt, options.max_edge_length);
    report.n_trimmed_faces += internal::trim_pinched_fans(dt);
  }

  using Mesh_point = typename boost::property_traits<
      typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Mesh_point> mesh_points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::size_t> input_of_mesh_point;
  constexpr std::size_t unused = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> mesh_index_of_input(points.size(), unused);
  const auto index_of = [&](Triangulation::Vertex_handle v) {
    std::size_t& index = mesh_index_of_input[v->info()];
    if(index == unused) {
      index = mesh_points.size();
      const Eigen::Vector3d& p = points[v->info()];
      mesh_points.emplace_back(p.x(), p.y(), p.z());
      input_of_mesh_point.push_back(v->info());
    }
    return index;
  };
  for(auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    if(f->info()) continue;
    triangles.push_back({index_of(f->vertex(0)), index_of(f->vertex(1)), index_of(f->vertex(2))});
  }
  if(triangles.empty())
    throw Invalid_input("build_terrain_tin: max_edge_length " + std::to_string(options.max_edge_length) +
                        " trims every face; use a larger limit or 0 for the whole convex hull");

  CGAL::clear(tm);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(mesh_points, triangles, tm);
  report.n_vertices = mesh_points.size();
  report.n_faces = triangles.size();
  if(point_of_vertex) *point_of_vertex = std::move(input_of_mesh_point);
  return report;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_TERRAIN_TIN_H
