// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_HEAD_INTERNAL_HEAD_GEOMETRY_H
#define CGAL_HEAD_FEATURES_HEAD_INTERNAL_HEAD_GEOMETRY_H

// The head mesh as index arrays in the head frame's canonical coordinates (adjacency, border
// loops, triangles), built once per call, and the surface probes the landmark detectors share.

#include <CGAL_Head_features/head/area_separation.h>
#include <CGAL_Head_features/head/head_frame.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>
#include <CGAL_Head_features/internal/triangle_geometry.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL_Head_features {

namespace internal {

/// the mesh as index arrays, in canonical coordinates, with its border loops.
struct Head_geometry {
  std::vector<Eigen::Vector3d> input, canonical;
  std::vector<std::vector<std::size_t>> neighbours;
  std::vector<std::vector<std::size_t>> border_loops;  ///< vertex cycles, in halfedge order
  std::vector<std::array<std::size_t, 3>> triangles;
  double mean_edge = 0;
};

template <class TriangleMesh, class VertexPointMap>
Head_geometry make_head_geometry(const TriangleMesh& tm, VertexPointMap vpm, const Head_frame& frame)
{
  const auto index = get(CGAL::vertex_index, tm);
  Head_geometry m;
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
inline std::size_t nearest_corner(const Head_geometry& m, const std::array<std::size_t, 3>& t, const Eigen::Vector3d& p)
{
  std::size_t nearest = t[0];
  for(std::size_t corner : t)
    if((m.canonical[corner] - p).squaredNorm() < (m.canonical[nearest] - p).squaredNorm()) nearest = corner;
  return nearest;
}

/// the frontmost (largest canonical y) surface point at height z within `band` of x = `x`: where the
/// plane z = const cuts the triangles, clipped to the band.
inline Surface_hit frontmost_point_at_height(const Head_geometry& m, double x, double band, double z)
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
inline Surface_hit outermost_point_on_lateral_line(const Head_geometry& m, double sign, double y, double z)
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
inline Surface_hit backmost_point_in_slab(const Head_geometry& m, const std::vector<char>& region, const std::vector<double>& level,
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

} // namespace internal

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_HEAD_INTERNAL_HEAD_GEOMETRY_H
