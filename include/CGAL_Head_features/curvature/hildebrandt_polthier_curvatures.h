// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_HILDEBRANDT_POLTHIER_CURVATURES_H
#define CGAL_HEAD_FEATURES_HILDEBRANDT_POLTHIER_CURVATURES_H

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/curvature/internal/vertex_frame.h>
#include <CGAL_Head_features/internal/triangle_geometry.h>

#include <CGAL/Named_function_parameters.h>

#include <cmath>

namespace CGAL_Head_features {

/// \ingroup HF_curvature
/// options of `compute_hildebrandt_polthier_curvatures()`; the method as in seed 001 Method 6 has none.
struct Hildebrandt_polthier_options {};

namespace internal {
template <class GT>
struct Hildebrandt_polthier_evaluation {
  static constexpr bool needs_angles = false;

  template <class V>
  void operator()(V, const Vertex_fan& fan, const Eigen::Vector3d& n, Curvature_estimate<GT>& e) const
  {
    const Tangent_frame frame(n);
    Tangent_tensor s;
    for(std::size_t k = 0; k < fan.size(); ++k) {
      const Eigen::Vector3d& edge = fan.edges[k];
      const Eigen::Vector3d& left = fan.left_face(k).unit_normal;
      const Eigen::Vector3d& right = fan.right_face(k).unit_normal;
      // H_e = 2 |e| cos(theta_e / 2) with the dihedral angle theta_e = pi - eta_e, i.e.
      // 2 |e| sin(eta_e / 2) = |e| |n_left - n_right| for unit normals, signed as
      // `signed_dihedral_angle()` (positive where convex); no atan2 and sin per edge
      const double convexity = left.cross(right).dot(edge);
      const double edge_mean = std::copysign(edge.norm() * (left - right).norm(), convexity);
      const Eigen::Vector3d normal_sum = left + right;
      const double normal_sum_length = normal_sum.norm();
      const Eigen::Vector3d edge_normal = normal_sum / normal_sum_length;
      if(!(normal_sum_length > 0)
         || !s.add(0.5 * n.dot(edge_normal) * edge_mean, edge.cross(edge_normal), frame)) {
        e.status = Estimate_status::degenerate_neighborhood;  // a folded edge, or one along n
        return;
      }
    }
    // S sums integrated edge operators over the half-diamonds of the edges at v, which tile the
    // barycentric cell of v exactly: divide by its area A/3 for a pointwise operator (1/length)
    const Symmetric_2x2_eigen eigen = s.eigen(3.0 / fan.area);
    set_principal_with_directions(eigen.lambda, eigen.mu, eigen.first_direction, frame, e);
  }
};
} // namespace internal

/// \ingroup HF_curvature
/// computes principal curvatures and directions from the discrete shape operator of Hildebrandt
/// and Polthier, a sum of edge shape operators over the edges at each vertex (seed 001 Method 6, "SO").
///
/// Method: Hildebrandt, Polthier, "Anisotropic filtering of non-linear surface features",
/// Eurographics 2004. Per edge e with signed normal angle eta_e (0 where flat, positive where
/// convex, i.e. pi minus the dihedral angle), `H_e = 2 |e| sin(eta_e / 2)`; n_e is the normalised
/// mean of its face normals and t_e the unit projection of e x n_e on the plane orthogonal to the
/// area-weighted vertex normal n. `S = 1/(2 A/3) sum_e <n, n_e> H_e t_e t_e^T`, where A/3 (a third
/// of the incident face areas) turns the integrated operator of seed 001 Eq. 7 into a pointwise one;
/// k1 >= k2 and d1, d2 are its eigenpairs in the tangent plane, `H = tr S / 2`, `K = det S`.
/// Native: k1, k2, d1, d2 (and H, K). Boundary vertices: status `boundary`, NaN. A degenerate
/// incident face: `degenerate_neighborhood`, NaN. O(V + F).
///
/// \tparam TriangleMesh a model of `FaceListGraph` (triangulated)
/// \tparam VertexCurvatureMap a `WritablePropertyMap`, vertex_descriptor -> `Curvature_estimate<GT>`
/// \param tm the input mesh; non-triangle faces throw `Invalid_input`
/// \param np optional: `vertex_point_map`, `geom_traits`, `vertex_normal_map` (replaces the
///        area-weighted normal)
/// \returns counts per status
template <class TriangleMesh, class VertexCurvatureMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Estimation_report compute_hildebrandt_polthier_curvatures(const TriangleMesh& tm, VertexCurvatureMap curvatures,
                                                          const Hildebrandt_polthier_options& = {},
                                                          const NamedParameters& np = CGAL::parameters::default_values())
{
  using GT = typename internal::Mesh_geometry<TriangleMesh, NamedParameters>::Geom_traits;
  internal::require_triangle_mesh(tm, "compute_hildebrandt_polthier_curvatures");
  return internal::run_vertex_fan_estimator<GT>(tm, curvatures, np, internal::Hildebrandt_polthier_evaluation<GT>{});
}

/// \ingroup HF_curvature
/// computes the Hildebrandt-Polthier estimate at the single vertex `v`.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
auto hildebrandt_polthier_curvatures_at(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                        const TriangleMesh& tm, const Hildebrandt_polthier_options& = {},
                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  using GT = typename internal::Mesh_geometry<TriangleMesh, NamedParameters>::Geom_traits;
  return internal::vertex_fan_estimate_at<GT>(v, tm, np, internal::Hildebrandt_polthier_evaluation<GT>{});
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_HILDEBRANDT_POLTHIER_CURVATURES_H
