// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_COTANGENT_LAPLACIAN_CURVATURES_H
#define CGAL_HEAD_FEATURES_COTANGENT_LAPLACIAN_CURVATURES_H

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/curvature/internal/one_ring_measures.h>

#include <CGAL/Named_function_parameters.h>

namespace CGAL_Head_features {

/// \ingroup HF_curvature
/// options of `compute_cotangent_laplacian_curvatures()`.
struct Cotangent_laplacian_options {
  bool clamp_cotangents = true;  ///< |cot| <= cot(3 deg)
};

namespace internal {
template <class GT>
struct Cotangent_laplacian_evaluation {
  template <class V>
  void operator()(V, const One_ring_measures& m, const Eigen::Vector3d& n, Curvature_estimate<GT>& e) const
  {
    // delta_i = 1/d_i sum_j w_ij (x_j - x_i), w_ij = (cot a + cot b)/2, d_i = S_i/3
    const Eigen::Vector3d delta = -0.5 * m.cotangent_sum / m.area_third;
    e.laplacian = delta.norm();
    e.mean = -0.5 * delta.dot(n);  // delta = -2 H n
    e.gauss = m.angle_deficit() / m.area_third;
    set_principal_from_mean_and_gauss(e);
  }
};
} // namespace internal

/// \ingroup HF_curvature
/// computes the modified cotangent Laplace-Beltrami operator of seed 000 §3.1.3 at every vertex.
///
/// Method: seed 000 Eq. 8-9, after Meyer et al. 2002 and Sorkine 2005:
/// `delta_i = 1/d_i sum_j w_ij (x_j - x_i)` with `w_ij = (cot a_ij + cot b_ij)/2` and
/// `d_i = S_i/3` (a third of the incident face areas). The evaluation is `laplacian = |delta_i|`
/// (= 2|H| on a smooth surface). Also: `H = -1/2 delta_i . n` (signed), `K = (2 pi - sum theta)/d_i`
/// and k1, k2 derived (seed 000 Eq. 5). Directions: no. Boundary vertices: status `boundary`, NaN.
/// The seed's truncation of the top p % is `truncate_top_percent()` in `selection/vertex_evaluation.h`.
///
/// \param np optional: `vertex_point_map`, `geom_traits`, `vertex_normal_map`
template <class TriangleMesh, class VertexCurvatureMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Estimation_report compute_cotangent_laplacian_curvatures(
  const TriangleMesh& tm, VertexCurvatureMap curvatures, const Cotangent_laplacian_options& options = {},
  const NamedParameters& np = CGAL::parameters::default_values())
{
  using GT = typename internal::Mesh_geometry<TriangleMesh, NamedParameters>::Geom_traits;
  internal::require_triangle_mesh(tm, "compute_cotangent_laplacian_curvatures");
  return internal::run_one_ring_estimator<GT>(tm, curvatures, options.clamp_cotangents, np,
                                              internal::Cotangent_laplacian_evaluation<GT>{});
}

/// \ingroup HF_curvature
/// computes the cotangent Laplace-Beltrami estimate at the single vertex `v`.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
auto cotangent_laplacian_curvatures_at(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                       const TriangleMesh& tm, const Cotangent_laplacian_options& options = {},
                                       const NamedParameters& np = CGAL::parameters::default_values())
{
  using GT = typename internal::Mesh_geometry<TriangleMesh, NamedParameters>::Geom_traits;
  return internal::one_ring_estimate_at<GT>(v, tm, options.clamp_cotangents, np,
                                            internal::Cotangent_laplacian_evaluation<GT>{});
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_COTANGENT_LAPLACIAN_CURVATURES_H
