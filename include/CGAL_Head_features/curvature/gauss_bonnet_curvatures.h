// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_GAUSS_BONNET_CURVATURES_H
#define CGAL_HEAD_FEATURES_GAUSS_BONNET_CURVATURES_H

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/curvature/internal/one_ring_measures.h>

#include <CGAL/Named_function_parameters.h>

namespace CGAL_Head_features {

/// \ingroup HF_curvature
/// options of `compute_gauss_bonnet_curvatures()`.
/// GB1 has no parameter: it uses angles, areas and dihedral angles, no cotangents.
struct Gauss_bonnet_options {};

namespace internal {

/// |e| eta_e for the edge of halfedge h: its length times the signed dihedral angle between its
/// two faces (positive where convex); 0 on a border edge or next to a degenerate face.
template <class TriangleMesh, class VertexPointMap>
double edge_bending(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                    const TriangleMesh& tm, VertexPointMap vpm)
{
  const auto o = opposite(h, tm);
  if(CGAL::is_border(h, tm) || CGAL::is_border(o, tm)) return 0;
  const Eigen::Vector3d a = to_eigen(get(vpm, source(h, tm))), b = to_eigen(get(vpm, target(h, tm)));
  const Eigen::Vector3d left = to_eigen(get(vpm, target(next(h, tm), tm)));
  const Eigen::Vector3d right = to_eigen(get(vpm, target(next(o, tm), tm)));
  const Eigen::Vector3d edge = b - a;
  const Eigen::Vector3d n_left = edge.cross(left - a), n_right = (right - a).cross(edge);
  const double length = edge.norm(), nl = n_left.norm(), nr = n_right.norm();
  if(!(length > 0) || !(nl > 0) || !(nr > 0)) return 0;
  return length * signed_dihedral_angle(n_left / nl, n_right / nr, edge / length);
}

template <class GT, class TriangleMesh, class VertexPointMap>
struct Gauss_bonnet_evaluation {
  const TriangleMesh& tm;
  VertexPointMap vpm;
  template <class V>
  void operator()(V v, const One_ring_measures& m, const Eigen::Vector3d&, Curvature_estimate<GT>& e) const
  {
    double bending = 0;
    for(auto h : CGAL::halfedges_around_target(v, tm))
      bending += edge_bending(h, tm, vpm);
    e.mean = 0.25 * bending / m.area_third;
    e.gauss = m.angle_deficit() / m.area_third;
    set_principal_from_mean_and_gauss(e);
  }
};

} // namespace internal

/// \ingroup HF_curvature
/// computes the Gauss-Bonnet curvatures with the barycentric area at every vertex
/// (seed 001 Method 1, "GB1").
///
/// Method: Dyn, Hormann, Kim, Levin, "Optimizing 3D triangulations using discrete curvature
/// analysis", 2001; Kim, Kim, Levin, Computers & Graphics 2002. With A the area of the incident
/// faces, `K = (2 pi - sum theta_j) / (A/3)` and `H = (1/4 sum_e |e| eta_e) / (A/3)` over the
/// incident edges, with eta_e the signed dihedral angle (positive where convex, so that a sphere
/// has H = 1/R). Native: H, K. Derived: k1, k2 (seed 000 Eq. 5). Directions: no.
/// Boundary vertices: status `boundary`, NaN. Known bias: the barycentric area is ~15 % off at
/// valence-5 vertices of a subdivided sphere; it does not converge on irregular meshes.
///
/// \param np optional: `vertex_point_map`, `geom_traits`
template <class TriangleMesh, class VertexCurvatureMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Estimation_report compute_gauss_bonnet_curvatures(const TriangleMesh& tm, VertexCurvatureMap curvatures,
                                                  const Gauss_bonnet_options& = {},
                                                  const NamedParameters& np = CGAL::parameters::default_values())
{
  using Geometry = internal::Mesh_geometry<TriangleMesh, NamedParameters>;
  using GT = typename Geometry::Geom_traits;
  using VPM = typename Geometry::Vertex_point_map;
  internal::require_triangle_mesh(tm, "compute_gauss_bonnet_curvatures");
  return internal::run_one_ring_estimator<GT>(
    tm, curvatures, /* cotangents unused */ true, np,
    internal::Gauss_bonnet_evaluation<GT, TriangleMesh, VPM>{tm, Geometry::vertex_point_map(tm, np)});
}

/// \ingroup HF_curvature
/// computes the GB1 estimate at the single vertex `v`.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
auto gauss_bonnet_curvatures_at(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                const TriangleMesh& tm, const Gauss_bonnet_options& = {},
                                const NamedParameters& np = CGAL::parameters::default_values())
{
  using Geometry = internal::Mesh_geometry<TriangleMesh, NamedParameters>;
  using GT = typename Geometry::Geom_traits;
  using VPM = typename Geometry::Vertex_point_map;
  return internal::one_ring_estimate_at<GT>(
    v, tm, /* cotangents unused */ true, np,
    internal::Gauss_bonnet_evaluation<GT, TriangleMesh, VPM>{tm, Geometry::vertex_point_map(tm, np)});
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_GAUSS_BONNET_CURVATURES_H
