// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_WATANABE_BELYAEV_CURVATURES_H
#define CGAL_HEAD_FEATURES_WATANABE_BELYAEV_CURVATURES_H

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/curvature/internal/vertex_frame.h>

#include <CGAL/Named_function_parameters.h>

namespace CGAL_Head_features {

/// \ingroup HF_curvature
/// options of `compute_watanabe_belyaev_curvatures()`.
struct Watanabe_belyaev_options {
  /// `true`: divide the angle-weighted sums by the vertex's angle sum instead of 2 pi, so that the
  /// weights are a partition of unity even where the angle sum is not 2 pi (every curved vertex);
  /// `false`: the literal 1/(2 pi) and 1/pi of seed 001 Method 3.
  bool normalize_angle_weights = true;
};

namespace internal {
template <class GT>
struct Watanabe_belyaev_evaluation {
  static constexpr bool needs_angles = true;
  Watanabe_belyaev_options options;

  template <class V>
  void operator()(V, const Vertex_fan& fan, const Eigen::Vector3d& n, Curvature_estimate<GT>& e) const
  {
    // kappa_k weighted by the angle (theta_{k-1} + theta_k)/2 that edge k stands for
    double weighted_kappa = 0, weighted_kappa_squared = 0;
    for(std::size_t k = 0; k < fan.size(); ++k) {
      const double kappa = edge_normal_curvature(n, fan.edges[k]);
      const double weight = 0.5 * (fan.left_face(k).angle + fan.right_face(k).angle);
      weighted_kappa += weight * kappa;
      weighted_kappa_squared += weight * kappa * kappa;
    }
    const double total_angle = options.normalize_angle_weights ? fan.angle_sum : 2.0 * M_PI;
    // H = 1/(2 pi) int kappa dphi and K = 3 H^2 - 1/pi int kappa^2 dphi, with 2 pi -> total_angle
    const double mean = weighted_kappa / total_angle;
    e.mean = mean;
    e.gauss = 3.0 * mean * mean - 2.0 * weighted_kappa_squared / total_angle;
    set_principal_from_mean_and_gauss(e);
  }
};
} // namespace internal

/// \ingroup HF_curvature
/// computes the mean and Gaussian curvatures of Watanabe and Belyaev from the normal curvatures
/// along the edges of the one-ring, by the integral formulas of Euler's theorem (seed 001 Method 3, "ET").
///
/// Method: Watanabe, Belyaev, "Detection of salient curvature features on polygonal surfaces",
/// Eurographics 2001. With n the area-weighted vertex normal, `kappa_i = -2 <n, v_i - v> / |v_i - v|^2`
/// (the papers' sign flipped, so that convex is positive with outward n), theta_i the corner angles
/// at v and `w_i = (theta_{i-1} + theta_i)/2` the angle of edge i, `H = sum w_i kappa_i / sum w_i` and
/// `K = 3 H^2 - 2 sum w_i kappa_i^2 / sum w_i` (`sum w_i` replaces 2 pi unless
/// `normalize_angle_weights` is false). Native: H, K. Derived: k1, k2 (seed 000 Eq. 5, flag
/// `clamped_discriminant` when clamped). Directions: no. Boundary vertices: status `boundary`,
/// NaN. A degenerate incident face: `degenerate_neighborhood`, NaN. O(V + F).
///
/// \tparam TriangleMesh a model of `FaceListGraph` (triangulated)
/// \tparam VertexCurvatureMap a `WritablePropertyMap`, vertex_descriptor -> `Curvature_estimate<GT>`
/// \param tm the input mesh; non-triangle faces throw `Invalid_input`
/// \param np optional: `vertex_point_map`, `geom_traits`, `vertex_normal_map` (replaces the
///        area-weighted normal)
/// \returns counts per status
template <class TriangleMesh, class VertexCurvatureMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Estimation_report compute_watanabe_belyaev_curvatures(const TriangleMesh& tm, VertexCurvatureMap curvatures,
                                                      const Watanabe_belyaev_options& options = {},
                                                      const NamedParameters& np = CGAL::parameters::default_values())
{
  using GT = typename internal::Mesh_geometry<TriangleMesh, NamedParameters>::Geom_traits;
  internal::require_triangle_mesh(tm, "compute_watanabe_belyaev_curvatures");
  return internal::run_vertex_fan_estimator<GT>(tm, curvatures, np, internal::Watanabe_belyaev_evaluation<GT>{options});
}

/// \ingroup HF_curvature
/// computes the Watanabe-Belyaev estimate at the single vertex `v`.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
auto watanabe_belyaev_curvatures_at(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                    const TriangleMesh& tm, const Watanabe_belyaev_options& options = {},
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  using GT = typename internal::Mesh_geometry<TriangleMesh, NamedParameters>::Geom_traits;
  return internal::vertex_fan_estimate_at<GT>(v, tm, np, internal::Watanabe_belyaev_evaluation<GT>{options});
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_WATANABE_BELYAEV_CURVATURES_H
