// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_TAUBIN_CURVATURES_H
#define CGAL_HEAD_FEATURES_TAUBIN_CURVATURES_H

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/curvature/internal/vertex_frame.h>

#include <CGAL/Named_function_parameters.h>

namespace CGAL_Head_features {

/// \ingroup HF_curvature
/// options of `compute_taubin_curvatures()`; the method as in seed 001 Method 4 has none.
struct Taubin_options {};

namespace internal {
template <class GT>
struct Taubin_evaluation {
  static constexpr bool needs_angles = false;

  template <class V>
  void operator()(V, const Vertex_fan& fan, const Eigen::Vector3d& n, Curvature_estimate<GT>& e) const
  {
    const Tangent_frame frame(n);
    Tangent_tensor m;
    for(std::size_t k = 0; k < fan.size(); ++k) {
      // rho_k: the area of the two faces at edge k; they sum to twice the fan area
      const double rho = fan.left_face(k).area + fan.right_face(k).area;
      if(!m.add(rho * edge_normal_curvature(n, fan.edges[k]), fan.edges[k], frame)) {
        e.status = Estimate_status::degenerate_neighborhood;  // an edge along the normal
        return;
      }
    }
    // with sum rho = 1, M approximates 1/(2 pi) int kappa(phi) t t^T dphi, whose eigenvalues are
    // (3 k1 + k2)/8 and (k1 + 3 k2)/8 (Taubin 1995, Euler's theorem); invert that linear map
    const Symmetric_2x2_eigen eigen = m.eigen(1.0 / (2.0 * fan.area));
    set_principal_with_directions(3.0 * eigen.lambda - eigen.mu, 3.0 * eigen.mu - eigen.lambda,
                                  eigen.first_direction, frame, e);
  }
};
} // namespace internal

/// \ingroup HF_curvature
/// computes principal curvatures and directions from Taubin's tensor of the normal curvatures
/// along the edges of the one-ring (seed 001 Method 4, "TA").
///
/// Method: Taubin, "Estimating the tensor of curvature of a surface from a polyhedral
/// approximation", ICCV 1995. With n the area-weighted vertex normal, `kappa_i = -2 <n, v_i - v> / |v_i - v|^2`
/// (convex positive), t_i the unit projection of v_i - v on the plane orthogonal to n and rho_i the
/// area of the two faces at edge i over twice the area of the one-ring (sum rho_i = 1),
/// `M = sum rho_i kappa_i t_i t_i^T`; with lambda >= mu its eigenvalues in the tangent plane,
/// `k1 = 3 lambda - mu`, `k2 = 3 mu - lambda`, and d1, d2 the eigenvectors. Native: k1, k2, d1, d2.
/// Derived: H = (k1 + k2)/2, K = k1 k2. Boundary vertices: status `boundary`, NaN. A degenerate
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
Estimation_report compute_taubin_curvatures(const TriangleMesh& tm, VertexCurvatureMap curvatures,
                                            const Taubin_options& = {},
                                            const NamedParameters& np = CGAL::parameters::default_values())
{
  using GT = typename internal::Mesh_geometry<TriangleMesh, NamedParameters>::Geom_traits;
  internal::require_triangle_mesh(tm, "compute_taubin_curvatures");
  return internal::run_vertex_fan_estimator<GT>(tm, curvatures, np, internal::Taubin_evaluation<GT>{});
}

/// \ingroup HF_curvature
/// computes the Taubin estimate at the single vertex `v`.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
auto taubin_curvatures_at(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                          const TriangleMesh& tm, const Taubin_options& = {},
                          const NamedParameters& np = CGAL::parameters::default_values())
{
  using GT = typename internal::Mesh_geometry<TriangleMesh, NamedParameters>::Geom_traits;
  return internal::vertex_fan_estimate_at<GT>(v, tm, np, internal::Taubin_evaluation<GT>{});
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_TAUBIN_CURVATURES_H
