// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_MEYER_CURVATURES_H
#define CGAL_HEAD_FEATURES_MEYER_CURVATURES_H

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/curvature/internal/one_ring_measures.h>

#include <CGAL/Named_function_parameters.h>

namespace CGAL_Head_features {

/// \ingroup HF_curvature
/// options of `compute_meyer_curvatures()`.
struct Meyer_options {
  /// clamp cotangents to |cot| <= cot(3 deg), as pmp-library does; guards skinny triangles.
  bool clamp_cotangents = true;
  /// `true`: H = 1/2 Kvec . n (the tangential part of Kvec is discretisation error);
  /// `false`: H = 1/2 |Kvec| signed by Kvec . n, the magnitude of seed 000 Eq. 3.
  bool project_on_normal = true;
};

namespace internal {
template <class GT>
struct Meyer_evaluation {
  Meyer_options options;
  template <class V>
  void operator()(V, const One_ring_measures& m, const Eigen::Vector3d& n, Curvature_estimate<GT>& e) const
  {
    const Eigen::Vector3d k_vec = m.cotangent_sum / (2.0 * m.area_mixed);  // = 2 H n
    const double along = k_vec.dot(n);
    e.mean = options.project_on_normal ? 0.5 * along : std::copysign(0.5 * k_vec.norm(), along);
    e.gauss = m.angle_deficit() / m.area_mixed;
    set_principal_from_mean_and_gauss(e);
  }
};
} // namespace internal

/// \ingroup HF_curvature
/// computes the discrete mean and Gaussian curvatures of Meyer et al. at every vertex
/// (seed 000 §3.1.1; seed 001 Method 2, "GB2").
///
/// Method: Meyer, Desbrun, Schröder, Barr, "Discrete Differential-Geometry Operators for
/// Triangulated 2-Manifolds", VisMath 2002. With A_mixed the mixed (Voronoi, obtuse-safe) area,
/// `Kvec = 1/(2 A_mixed) sum_j (cot a_ij + cot b_ij)(x_i - x_j) = 2 H n`, `H = 1/2 Kvec . n`,
/// `K = (2 pi - sum theta_j) / A_mixed`, and `k1,2 = H +- sqrt(max(0, H^2 - K))` (seed 000 Eq. 5,
/// flag `clamped_discriminant` when clamped). Native: H, K. Derived: k1, k2. Directions: no.
/// Boundary vertices: status `boundary`, values NaN. Vertices next to a degenerate face:
/// status `degenerate_neighborhood`, values NaN. One pass over the faces: O(F).
///
/// \tparam TriangleMesh a model of `FaceListGraph` (triangulated)
/// \tparam VertexCurvatureMap a `WritablePropertyMap`, vertex_descriptor -> `Curvature_estimate<GT>`
/// \param tm the input mesh; non-triangle faces throw `Invalid_input`
/// \param np optional: `vertex_point_map`, `geom_traits`, `vertex_normal_map` (orientation
///        reference; default: the area-weighted normal of the incident faces)
/// \returns counts per status
template <class TriangleMesh, class VertexCurvatureMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Estimation_report compute_meyer_curvatures(const TriangleMesh& tm, VertexCurvatureMap curvatures,
                                           const Meyer_options& options = {},
                                           const NamedParameters& np = CGAL::parameters::default_values())
{
  using GT = typename internal::Mesh_geometry<TriangleMesh, NamedParameters>::Geom_traits;
  internal::require_triangle_mesh(tm, "compute_meyer_curvatures");
  return internal::run_one_ring_estimator<GT>(tm, curvatures, options.clamp_cotangents, np,
                                              internal::Meyer_evaluation<GT>{options});
}

/// \ingroup HF_curvature
/// computes the Meyer estimate at the single vertex `v` (the terms of `compute_meyer_curvatures()`).
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
auto meyer_curvatures_at(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                         const TriangleMesh& tm, const Meyer_options& options = {},
                         const NamedParameters& np = CGAL::parameters::default_values())
{
  using GT = typename internal::Mesh_geometry<TriangleMesh, NamedParameters>::Geom_traits;
  return internal::one_ring_estimate_at<GT>(v, tm, options.clamp_cotangents, np,
                                            internal::Meyer_evaluation<GT>{options});
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_MEYER_CURVATURES_H
