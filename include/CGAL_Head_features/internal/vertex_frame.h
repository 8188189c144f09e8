// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_INTERNAL_VERTEX_FRAME_H
#define CGAL_HEAD_FEATURES_INTERNAL_VERTEX_FRAME_H

// What the edge-based one-ring estimators (Watanabe-Belyaev, Taubin, paraboloid fitting,
// Hildebrandt-Polthier) share beyond the one-ring measures: per-face terms kept from the face pass,
// the walk over the edges incident to a vertex with their two faces, the tangent frame of the vertex
// normal, the normal curvature along an edge and the symmetric 2x2 eigenproblem of a tangent tensor.

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>
#include <CGAL_Head_features/internal/one_ring_measures.h>
#include <CGAL_Head_features/internal/triangle_geometry.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>

namespace CGAL_Head_features {
namespace internal {

/// the terms of one face that the edge-based estimators read: unit normal, area, corner angles.
/// Corner i is vertex i of the face in the order source(h), target(h), target(next(h)) with
/// h = halfedge(f, tm), the order `face_corner_index()` relies on.
struct Face_frame {
  Eigen::Vector3d unit_normal = Eigen::Vector3d::Zero();
  double area = 0;
  std::array<double, 3> angle{};
  bool degenerate = true;
};

inline Face_frame face_frame(const Triangle_terms& t)
{
  Face_frame f;
  f.degenerate = t.degenerate;
  if(!t.degenerate) {
    f.unit_normal = t.area_normal / (2.0 * t.area);
    f.area = t.area;
    f.angle = t.angle;
  }
  return f;
}

/// the corner of face(h) at target(h), in the corner order of `Face_frame`.
template <class TriangleMesh>
int face_corner_index(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h, const TriangleMesh& tm)
{
  const auto h0 = halfedge(face(h, tm), tm);
  if(h == h0) return 1;
  if(h == next(h0, tm)) return 2;
  return 0;
}

/// the triangle terms of face f with its corners in `Face_frame` order.
template <class TriangleMesh, class VertexPointMap>
Triangle_terms face_triangle_terms(typename boost::graph_traits<TriangleMesh>::face_descriptor f,
                                   const TriangleMesh& tm, VertexPointMap vpm)
{
  const auto h = halfedge(f, tm);
  return triangle_terms(to_eigen(get(vpm, source(h, tm))), to_eigen(get(vpm, target(h, tm))),
                        to_eigen(get(vpm, target(next(h, tm), tm))), /* clamp_cotangents */ true);
}

/// face terms read from a map filled by one pass over all faces (`compute_*_curvatures`).
template <class FaceFrameMap>
struct Stored_face_frames {
  FaceFrameMap map;
  template <class FaceDescriptor>
  const Face_frame& operator()(FaceDescriptor f) const { return get(map, f); }
};

/// face terms computed when asked for (`*_curvatures_at`, which visits one vertex).
template <class TriangleMesh, class VertexPointMap>
struct Computed_face_frames {
  const TriangleMesh& tm;
  VertexPointMap vpm;
  template <class FaceDescriptor>
  Face_frame operator()(FaceDescriptor f) const { return face_frame(face_triangle_terms(f, tm, vpm)); }
};

/// an edge from the vertex v to a neighbour, with the faces on both sides of it.
struct Ring_edge {
  Eigen::Vector3d vector;   ///< neighbour - v
  Face_frame left, right;   ///< left: the face in which the edge runs from v to the neighbour
  int left_corner = 0, right_corner = 0;  ///< the corner of v in each face

  double angle_left() const { return left.angle[left_corner]; }
  double angle_right() const { return right.angle[right_corner]; }
};

/// calls `visit(const Ring_edge&)` for every edge incident to the interior vertex `v`.
template <class TriangleMesh, class VertexPointMap, class FaceFrames, class Visit>
void for_each_ring_edge(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                        const TriangleMesh& tm, VertexPointMap vpm, const FaceFrames& face_frames,
                        Visit&& visit)
{
  const Eigen::Vector3d p = to_eigen(get(vpm, v));
  Ring_edge edge;
  for(auto h : CGAL::halfedges_around_target(v, tm)) {
    // h runs neighbour -> v, so its opposite runs v -> neighbour and has the left face
    const auto out = opposite(h, tm);
    edge.vector = to_eigen(get(vpm, source(h, tm))) - p;
    edge.left = face_frames(face(out, tm));
    edge.right = face_frames(face(h, tm));
    edge.left_corner = face_corner_index(prev(out, tm), tm);
    edge.right_corner = face_corner_index(h, tm);
    visit(static_cast<const Ring_edge&>(edge));
  }
}

/// an orthonormal tangent basis (u, w) of the unit normal n with (u, w, n) right-handed.
struct Tangent_frame {
  Eigen::Vector3d u, w, n;

  explicit Tangent_frame(const Eigen::Vector3d& unit_normal) : n(unit_normal)
  {
    // cross with the axis least aligned with n, so that |n x axis| >= sqrt(2/3)
    const Eigen::Vector3d a = n.cwiseAbs();
    const Eigen::Vector3d axis = (a.x() <= a.y() && a.x() <= a.z()) ? Eigen::Vector3d::UnitX()
                               : (a.y() <= a.z()) ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
    u = n.cross(axis).normalized();
    w = n.cross(u);
  }

  Eigen::Vector2d tangent_coordinates(const Eigen::Vector3d& x) const { return {x.dot(u), x.dot(w)}; }
  Eigen::Vector3d from_tangent(const Eigen::Vector2d& t) const { return t.x() * u + t.y() * w; }
};

/// the normal curvature along the edge e of the circle through both ends tangent to the plane
/// orthogonal to n: kappa = -2 <n, e> / |e|^2 (Watanabe-Belyaev 2001, Taubin 1995), with the
/// sign flipped from the papers' so that a convex surface with outward n is positive.
inline double edge_normal_curvature(const Eigen::Vector3d& n, const Eigen::Vector3d& e)
{
  return -2.0 * n.dot(e) / e.squaredNorm();
}

/// the eigenvalues lambda >= mu of the symmetric tensor [[xx, xy], [xy, yy]] and the unit
/// eigenvector of lambda, in closed form.
struct Symmetric_2x2_eigen {
  double lambda = 0, mu = 0;
  Eigen::Vector2d first_direction = Eigen::Vector2d::UnitX();

  Symmetric_2x2_eigen(double xx, double xy, double yy)
  {
    const double half_trace = 0.5 * (xx + yy), half_gap = 0.5 * (xx - yy);
    const double radius = std::hypot(half_gap, xy);
    lambda = half_trace + radius;
    mu = half_trace - radius;
    // (lambda - yy, xy) and (xy, lambda - xx) are both eigenvectors; take the longer one, which
    // only vanishes when the tensor is isotropic (any direction is then principal)
    const Eigen::Vector2d a(lambda - yy, xy), b(xy, lambda - xx);
    const Eigen::Vector2d d = a.squaredNorm() >= b.squaredNorm() ? a : b;
    const double length = d.norm();
    if(length > 0) first_direction = d / length;
  }
};

/// writes principal curvatures k1 >= k2 with the tangent direction of k1 (2D, in `frame`), and
/// H, K from them; d2 = n x d1 makes (d1, d2, n) right-handed.
template <class GeomTraits>
void set_principal_with_directions(double k1, double k2, const Eigen::Vector2d& first_direction,
                                   const Tangent_frame& frame, Curvature_estimate<GeomTraits>& e)
{
  using Vector_3 = typename GeomTraits::Vector_3;
  e.k1 = k1;
  e.k2 = k2;
  e.mean = 0.5 * (k1 + k2);
  e.gauss = k1 * k2;
  const Eigen::Vector3d d1 = frame.from_tangent(first_direction);
  e.d1 = to_cgal_vector<Vector_3>(d1);
  e.d2 = to_cgal_vector<Vector_3>(frame.n.cross(d1));
  e.flags |= has_directions;
}

/// the skeleton of the edge-based estimators: one face pass that fills both the one-ring measures
/// (status, area-weighted normal, areas) and the per-face terms, then every vertex is evaluated by
/// `evaluate(v, measures, unit_normal, face_frames, estimate)` and written, failures included.
template <class GeomTraits, class TriangleMesh, class VertexCurvatureMap, class NamedParameters,
          class Evaluate>
Estimation_report run_ring_edge_estimator(const TriangleMesh& tm, VertexCurvatureMap out,
                                          const NamedParameters& np, const Evaluate& evaluate)
{
  const auto vpm = Mesh_geometry<TriangleMesh, NamedParameters>::vertex_point_map(tm, np);
  auto measures = get(CGAL::dynamic_vertex_property_t<One_ring_measures>(), tm);
  auto frames = get(CGAL::dynamic_face_property_t<Face_frame>(), tm);
  for(auto v : vertices(tm))
    put(measures, v, One_ring_measures());
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const auto v0 = source(h, tm), v1 = target(h, tm), v2 = target(next(h, tm), tm);
    const Eigen::Vector3d p0 = to_eigen(get(vpm, v0)), p1 = to_eigen(get(vpm, v1)),
                          p2 = to_eigen(get(vpm, v2));
    const Triangle_terms t = triangle_terms(p0, p1, p2, /* clamp_cotangents */ true);
    put(frames, f, face_frame(t));
    // get() returns a reference for Surface_mesh but a value for some maps: read-modify-write
    One_ring_measures m0 = get(measures, v0), m1 = get(measures, v1), m2 = get(measures, v2);
    m0.add_corner(t, 0, p0, p1, p2);
    m1.add_corner(t, 1, p1, p2, p0);
    m2.add_corner(t, 2, p2, p0, p1);
    put(measures, v0, m0);
    put(measures, v1, m1);
    put(measures, v2, m2);
  }
  const Stored_face_frames<decltype(frames)> face_frames{frames};
  auto with_faces = [&](auto v, const One_ring_measures& m, const Eigen::Vector3d& n,
                        Curvature_estimate<GeomTraits>& e) { evaluate(v, m, n, face_frames, e); };
  Estimation_report report;
  for(auto v : vertices(tm)) {
    const auto e = one_ring_estimate<GeomTraits>(v, tm, get(measures, v), np, with_faces);
    put(out, v, e);
    report.add(e.status);
  }
  return report;
}

/// the same estimate at the single vertex `v`, from its incident faces only.
template <class GeomTraits, class TriangleMesh, class NamedParameters, class Evaluate>
Curvature_estimate<GeomTraits>
ring_edge_estimate_at(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                      const TriangleMesh& tm, const NamedParameters& np, const Evaluate& evaluate)
{
  const auto vpm = Mesh_geometry<TriangleMesh, NamedParameters>::vertex_point_map(tm, np);
  const Computed_face_frames<TriangleMesh, decltype(vpm)> face_frames{tm, vpm};
  auto with_faces = [&](auto w, const One_ring_measures& m, const Eigen::Vector3d& n,
                        Curvature_estimate<GeomTraits>& e) { evaluate(w, m, n, face_frames, e); };
  return one_ring_estimate<GeomTraits>(v, tm, one_ring_measures_at(v, tm, vpm, true), np, with_faces);
}

} // namespace internal
} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_INTERNAL_VERTEX_FRAME_H
