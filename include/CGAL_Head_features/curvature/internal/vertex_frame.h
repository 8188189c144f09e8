// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_CURVATURE_INTERNAL_VERTEX_FRAME_H
#define CGAL_HEAD_FEATURES_CURVATURE_INTERNAL_VERTEX_FRAME_H

// What the edge-based one-ring estimators (Watanabe-Belyaev, Taubin, paraboloid fitting,
// Hildebrandt-Polthier) share: the fan of faces and edges around a vertex with the area-weighted
// normal, the tangent frame of that normal, the normal curvature along an edge, the symmetric 2x2
// eigenproblem of a tangent tensor, and the per-vertex loop.
//
// The fan is gathered per vertex from the positions, without a face pass: these methods need only
// the normal, the area and (Watanabe-Belyaev) the angle at v of each incident face, never the
// cotangents and mixed areas of `corner_terms()`, and on a 1M-vertex mesh the temporary per-face
// and per-vertex maps of a face pass cost more (fresh pages) than the cross products they save.

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/curvature/internal/one_ring_measures.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>
#include <CGAL_Head_features/internal/triangle_geometry.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/graph/graph_traits.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL_Head_features {
namespace internal {

/// one face of the fan around v, seen from its corner at v.
struct Fan_face {
  Eigen::Vector3d unit_normal = Eigen::Vector3d::Zero();
  double area = 0;
  double angle = 0;  ///< the corner angle at v, atan2(|e1 x e2|, e1 . e2) as in `corner_terms()`
};

/// the faces and edges around an interior vertex v in the order of `halfedges_around_target`:
/// edge k runs from v to its k-th neighbour and has face k on its right and face k-1 (cyclically)
/// on its left, the left face being the one in which the edge runs from v to the neighbour.
struct Vertex_fan {
  std::vector<Eigen::Vector3d> edges;  ///< neighbour - v
  std::vector<Fan_face> faces;
  Eigen::Vector3d area_normal = Eigen::Vector3d::Zero();  ///< sum of 2 area n of the faces
  double area = 0;        ///< the area of the incident faces
  double angle_sum = 0;   ///< filled only when collected `with_angles`
  bool degenerate = false;

  std::size_t size() const { return edges.size(); }
  const Fan_face& right_face(std::size_t k) const { return faces[k]; }
  const Fan_face& left_face(std::size_t k) const { return faces[k == 0 ? faces.size() - 1 : k - 1]; }

  /// gathers the fan of v; `with_angles` adds the corner angles (an atan2 per face).
  template <class TriangleMesh, class VertexPointMap>
  void collect(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v, const TriangleMesh& tm,
               VertexPointMap vpm, bool with_angles)
  {
    edges.clear();
    faces.clear();
    area_normal.setZero();
    area = angle_sum = 0;
    degenerate = false;
    const Eigen::Vector3d p = to_eigen(get(vpm, v));
    for(auto h : CGAL::halfedges_around_target(v, tm)) {
      // face(h) has the corners v, target(next(h)) and source(h), counter-clockwise
      const Eigen::Vector3d to_previous = to_eigen(get(vpm, source(h, tm))) - p;
      const Eigen::Vector3d to_next = to_eigen(get(vpm, target(next(h, tm), tm))) - p;
      const Eigen::Vector3d twice_area_normal = to_next.cross(to_previous);
      const double twice_area = twice_area_normal.norm();
      Fan_face f;
      if(is_degenerate_triangle(twice_area, to_previous.squaredNorm(), to_next.squaredNorm(),
                                (to_next - to_previous).squaredNorm()))
        degenerate = true;
      else {
        f.unit_normal = twice_area_normal / twice_area;
        f.area = 0.5 * twice_area;
        if(with_angles) f.angle = std::atan2(twice_area, to_next.dot(to_previous));
      }
      edges.push_back(to_previous);
      faces.push_back(f);
      area_normal += twice_area_normal;
      area += f.area;
      angle_sum += f.angle;
    }
  }

  /// the status of v before any method-specific check (the rules of `One_ring_measures::status`).
  Estimate_status status(bool on_border) const
  {
    if(faces.empty()) return Estimate_status::isolated;
    if(on_border) return Estimate_status::boundary;
    if(degenerate || !(area > 0) || !(area_normal.squaredNorm() > 0)) return Estimate_status::degenerate_neighborhood;
    return Estimate_status::ok;
  }
};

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
  Eigen::Vector3d to_local(const Eigen::Vector3d& d) const { return {u.dot(d), w.dot(d), n.dot(d)}; }
  Eigen::Vector3d to_world(const Eigen::Vector3d& l) const { return l.x() * u + l.y() * w + l.z() * n; }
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
    const double radius = std::sqrt(half_gap * half_gap + xy * xy);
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

/// accumulates the tangent tensor sum_i weight_i t_i t_i^T of tangent directions t_i.
struct Tangent_tensor {
  double xx = 0, xy = 0, yy = 0;

  /// adds `weight` along the projection of x on the tangent plane; false if that projection is 0.
  bool add(double weight, const Eigen::Vector3d& x, const Tangent_frame& frame)
  {
    const Eigen::Vector2d t = frame.tangent_coordinates(x);
    const double squared_length = t.squaredNorm();
    if(!(squared_length > 0)) return false;
    const double w = weight / squared_length;
    xx += w * t.x() * t.x();
    xy += w * t.x() * t.y();
    yy += w * t.y() * t.y();
    return true;
  }

  Symmetric_2x2_eigen eigen(double scale) const { return {scale * xx, scale * xy, scale * yy}; }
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

/// the estimate at one vertex (GUIDE §3.4): fan, status checks, unit normal (the user's
/// `vertex_normal_map` or the area-weighted one), then `evaluate(v, fan, unit_normal, estimate)`
/// where the vertex is valid. `fan` is a reused buffer.
template <class GeomTraits, class TriangleMesh, class NamedParameters, class Evaluate>
Curvature_estimate<GeomTraits>
vertex_fan_estimate(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v, const TriangleMesh& tm,
                    const NamedParameters& np, const Evaluate& evaluate, Vertex_fan& fan)
{
  const auto vpm = Mesh_geometry<TriangleMesh, NamedParameters>::vertex_point_map(tm, np);
  Curvature_estimate<GeomTraits> e;
  fan.collect(v, tm, vpm, Evaluate::needs_angles);
  e.status = fan.status(static_cast<bool>(CGAL::is_border(v, tm)));
  if(e.status != Estimate_status::ok) return e;
  Eigen::Vector3d n = fan.area_normal;
  if constexpr(Reference_normal<TriangleMesh, NamedParameters>::given)
    n = to_eigen(get(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_normal_map), v));
  const double n_norm = n.norm();
  if(n_norm > 0 && std::isfinite(n_norm))
    evaluate(v, fan, Eigen::Vector3d(n / n_norm), e);
  else
    e.status = Estimate_status::degenerate_neighborhood;
  return e;
}

/// the loop of the edge-based estimators: every vertex is evaluated and written, failures included.
template <class GeomTraits, class TriangleMesh, class VertexCurvatureMap, class NamedParameters,
          class Evaluate>
Estimation_report run_vertex_fan_estimator(const TriangleMesh& tm, VertexCurvatureMap out,
                                           const NamedParameters& np, const Evaluate& evaluate)
{
  Vertex_fan fan;
  Estimation_report report;
  for(auto v : vertices(tm)) {
    const auto e = vertex_fan_estimate<GeomTraits>(v, tm, np, evaluate, fan);
    put(out, v, e);
    report.add(e.status);
  }
  return report;
}

/// the same estimate at the single vertex `v`.
template <class GeomTraits, class TriangleMesh, class NamedParameters, class Evaluate>
Curvature_estimate<GeomTraits>
vertex_fan_estimate_at(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v, const TriangleMesh& tm,
                       const NamedParameters& np, const Evaluate& evaluate)
{
  Vertex_fan fan;
  return vertex_fan_estimate<GeomTraits>(v, tm, np, evaluate, fan);
}

} // namespace internal
} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_CURVATURE_INTERNAL_VERTEX_FRAME_H
