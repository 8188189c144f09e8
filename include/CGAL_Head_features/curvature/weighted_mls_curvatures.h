// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_WEIGHTED_MLS_CURVATURES_H
#define CGAL_HEAD_FEATURES_WEIGHTED_MLS_CURVATURES_H

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/curvature/internal/fitting.h>
#include <CGAL_Head_features/curvature/internal/scale_selection.h>
#include <CGAL_Head_features/curvature/jet_fitting_curvatures.h>
#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>
#include <CGAL_Head_features/neighborhoods.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Named_function_parameters.h>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_curvature
/// options of `compute_weighted_mls_curvatures()`.
struct Weighted_mls_options {
  /// the k of the k-neighbourhood; 0 (the default): chosen from the mesh's noise level
  /// (`internal::automatic_mls_rings`; 2 rings on clean meshes, more with noise). The seed used 3.
  unsigned rings = 0;
  unsigned max_rings = 6;       ///< the ring grows up to this when it has too few points
  unsigned degree = 3;          ///< polynomial degree: 3 in the seed; 2 and 4 are offered too
  unsigned extra_points = 3;    ///< require (d+1)(d+2)/2 + extra_points points (10 + 3 for d = 3)
  /// h = this times the radius of the neighbourhood (the largest distance of its points from the
  /// vertex), so that the Gaussian widens with the ring; 0 (the default): chosen from the noise
  /// level (`internal::automatic_mls_width`, 0.3 clean to 1 at noise 0.2 mean edge)
  double radius_bandwidth_factor = 0;
  /// `true`: the seed's fixed width instead, h = `bandwidth_factor` times the mean 1-ring edge length
  bool edge_bandwidth = false;
  double bandwidth_factor = 1;  ///< with `edge_bandwidth`: h = this times the mean 1-ring edge length (1 in the seed)
  /// fits whose weighted design matrix has a larger (estimated) condition number are rejected
  double max_condition_number = 1e7;
  bool skip_boundary = false;   ///< `true`: border vertices get status `boundary` and NaN
  unsigned threads = 1;         ///< per-vertex loop on this many threads (same results)
};

namespace internal {

template <class TriangleMesh, class NamedParameters>
struct Weighted_mls_fitter {
  using Geometry = Mesh_geometry<TriangleMesh, NamedParameters>;
  using GT = typename Geometry::Geom_traits;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;

  struct State {
    Ring_scratch<TriangleMesh> scratch;
    std::vector<vertex_descriptor> ring;
  };

  const TriangleMesh& tm;
  Weighted_mls_options options;
  const NamedParameters& np;
  typename Geometry::Vertex_point_map vpm;

  Weighted_mls_fitter(const TriangleMesh& tm, const Weighted_mls_options& options, const NamedParameters& np)
    : tm(tm), options(options), np(np), vpm(Geometry::vertex_point_map(tm, np)) {}

  /// `per_vertex_stamps = false` for one-off queries: no O(V) set-up, quadratic in the ring size.
  State make_state(bool per_vertex_stamps = true) const
  {
    return State{Ring_scratch<TriangleMesh>(tm, per_vertex_stamps), {}};
  }

  Curvature_estimate<GT> operator()(vertex_descriptor v, State& state) const
  {
    switch(options.degree) {
    case 2: return estimate<2>(v, state);
    case 4: return estimate<4>(v, state);
    default: return estimate<3>(v, state);
    }
  }

  template <int Degree>
  Curvature_estimate<GT> estimate(vertex_descriptor v, State& state) const
  {
    Curvature_estimate<GT> e;
    if(halfedge(v, tm) == boost::graph_traits<TriangleMesh>::null_halfedge()) {
      e.status = Estimate_status::isolated;
      return e;
    }
    if(options.skip_boundary && CGAL::is_border(v, tm)) {
      e.status = Estimate_status::boundary;
      return e;
    }
    // seed 000 §3.1.2: the reference plane H through v_i, orthogonal to the averaged normal
    const Eigen::Vector3d n = reference_normal(v, tm, vpm, np);
    const double n_norm = n.norm();
    const bool width_from_radius = !options.edge_bandwidth;
    double h = width_from_radius ? 1.0 : options.bandwidth_factor * mean_incident_edge_length(v, tm, vpm);
    if(!(n_norm > 0) || !std::isfinite(n_norm) || !(h > 0) || !std::isfinite(h)) {
      e.status = Estimate_status::degenerate_neighborhood;
      return e;
    }
    const Tangent_frame frame(n / n_norm);

    const std::size_t n_min = std::size_t(number_of_monomials(Degree)) + options.extra_points;
    const unsigned max_rings = std::max(options.rings, options.max_rings);
    const Eigen::Vector3d origin = to_eigen(get(vpm, v));
    Polynomial_height_fit<Degree> fit;
    // an ill-conditioned fit is retried with one more ring and twice the bandwidth while max_rings
    // allows it: a vertex with one very short edge (near-duplicate samples of a jittered TIN) has an
    // h so small that theta leaves too few points with weight
    unsigned min_rings = options.rings;
    for(;;) {
      const unsigned k = state.scratch.collect(v, min_rings, n_min, max_rings, state.ring);
      if(state.ring.size() < n_min) {
        e.status = Estimate_status::insufficient_points;
        return e;
      }
      if(width_from_radius) {
        double radius2 = 0;
        for(vertex_descriptor w : state.ring) radius2 = std::max(radius2, (to_eigen(get(vpm, w)) - origin).squaredNorm());
        h = options.radius_bandwidth_factor * std::sqrt(radius2);
        if(!(h > 0) || !std::isfinite(h)) {
          e.status = Estimate_status::degenerate_neighborhood;
          return e;
        }
      }
      // coordinates and heights in units of h keep the normal matrix O(1); theta = exp(-d^2/h^2)
      const double inv_h = 1.0 / h;
      fit.reset();
      for(vertex_descriptor w : state.ring) {
        const Eigen::Vector3d d = (to_eigen(get(vpm, w)) - origin) * inv_h;
        const Eigen::Vector3d local = frame.to_local(d);
        fit.add(local.x(), local.y(), local.z(), std::exp(-d.squaredNorm()));
      }
      const double condition = fit.solve();
      if(condition <= options.max_condition_number) {  // false for inf and NaN too
        if(k > options.rings) e.flags |= grown_neighborhood;
        break;
      }
      if(k < min_rings || k >= max_rings) {
        e.status = Estimate_status::ill_conditioned;
        return e;
      }
      min_rings = k + 1;
      if(!width_from_radius) h *= 2;  // the radius grows with the ring by itself
    }
    // F = z - p(x, y) at the origin: p's derivatives there are its low-order coefficients
    const auto& c = fit.coefficients();
    const Local_curvature curvature = graph_curvature(c[1], c[2], 2 * c[3], c[4], 2 * c[5]);
    set_estimate(curvature, frame, h, e);
    if(!all_finite(e)) {
      e = Curvature_estimate<GT>();
      e.status = Estimate_status::ill_conditioned;
    }
    return e;
  }
};

inline void check_weighted_mls_options(const Weighted_mls_options& o, const char* function)
{
  if(o.degree < 2 || o.degree > 4)
    throw Invalid_input(std::string(function) + ": degree must be 2, 3 or 4");
  if(!(o.radius_bandwidth_factor >= 0) || !std::isfinite(o.radius_bandwidth_factor))
    throw Invalid_input(std::string(function) + ": radius_bandwidth_factor must be >= 0");
  if(!(o.bandwidth_factor > 0) || !std::isfinite(o.bandwidth_factor))
    throw Invalid_input(std::string(function) + ": bandwidth_factor must be positive");
  if(!(o.max_condition_number >= 1))
    throw Invalid_input(std::string(function) + ": max_condition_number must be >= 1");
}

/// the ring count that `rings = 0` chooses: the jet's rule (`automatic_jet_rings`), which is also
/// the best of the study's sweep for the MLS with its automatic width.
inline unsigned automatic_mls_rings(double rho, double t) { return automatic_jet_rings(rho, t); }

/// the Gaussian width per neighbourhood radius that `radius_bandwidth_factor = 0` chooses:
/// `scale_for_noise(rho, 0.3, 0.5, 0.5)`, at most 1: 0.3 clean (a narrow weight keeps the
/// low-order fit local), 0.8 at rho = 0.1, 1 from 0.2 on (wide weights average the noise).
inline double automatic_mls_width(double rho) { return std::min(1.0, scale_for_noise(rho, 0.3, 0.5, 0.5)); }

/// `options` with `rings = 0` resolved (see `resolve_jet_scale`).
template <class TriangleMesh, class NamedParameters>
Weighted_mls_options resolve_mls_scale(
  const Weighted_mls_options& options, const TriangleMesh& tm, const NamedParameters& np,
  const typename boost::graph_traits<TriangleMesh>::vertex_descriptor* near = nullptr)
{
  if(options.rings > 0 && (options.radius_bandwidth_factor > 0 || options.edge_bandwidth)) return options;
  Weighted_mls_options resolved = options;
  const Noise_and_curvature_scale s = estimate_noise_and_curvature_scale(tm, np, near);
  if(options.rings == 0) resolved.rings = automatic_mls_rings(s.rho, s.t);
  if(options.radius_bandwidth_factor == 0) resolved.radius_bandwidth_factor = automatic_mls_width(s.rho);
  return resolved;
}

} // namespace internal

/// \ingroup HF_curvature
/// computes principal curvatures and directions at every vertex by the modified moving-least-squares
/// approximation of seed 000 §3.1.2 (a Gaussian-weighted cubic height fit over the k-ring).
///
/// Method: seed 000 §3.1.2 after Yoshizawa et al.'s local polynomial fitting. The reference plane
/// passes through v_i, orthogonal to the averaged normal n (area-weighted incident face normals, or
/// `vertex_normal_map`); the k-ring (k = `rings`, v_i included) is expressed in an orthonormal frame
/// on it with origin v_i, heights f_j = n . (v_j - v_i); p(x, y) = sum c_ab x^a y^b (a + b <= 3, 10
/// coefficients) minimises sum_j theta_j (p(x_j) - f_j)^2 with theta_j = exp(-|v_i - v_j|^2 / h^2),
/// h = mean length of the edges at v_i (Eq. 6, solved by LDLT on the normal equations in units of h).
/// Curvatures of F = z - p(x, y) at the origin by the full Monge-patch formulas (first and second
/// fundamental forms, `internal::graph_curvature`), convex-positive with respect to n.
/// Native: k1, k2, d1, d2. Derived: H, K. Boundary vertices: computed from the one-sided ring (status
/// ok) unless `skip_boundary`. Too few points after growing to `max_rings`: `insufficient_points`;
/// singular or ill-conditioned fit, even after growing the ring (and doubling h per retry): `ill_conditioned`. O(sum of ring sizes) per vertex.
///
/// \tparam TriangleMesh a model of `FaceListGraph` (triangulated)
/// \tparam VertexCurvatureMap a `WritablePropertyMap`, vertex_descriptor -> `Curvature_estimate<GT>`
/// \param tm the input mesh; non-triangle faces throw `Invalid_input`
/// \param options ranges are checked (throws `Invalid_input`)
/// \param np optional: `vertex_point_map`, `geom_traits`, `vertex_normal_map` (reference plane normal
///        and orientation; default: the area-weighted normal of the incident faces)
/// \returns counts per status
template <class TriangleMesh, class VertexCurvatureMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Estimation_report compute_weighted_mls_curvatures(const TriangleMesh& tm, VertexCurvatureMap curvatures,
                                                  const Weighted_mls_options& options = {},
                                                  const NamedParameters& np = CGAL::parameters::default_values())
{
  if(!CGAL::is_triangle_mesh(tm))
    throw Invalid_input("compute_weighted_mls_curvatures: the mesh has non-triangular faces");
  internal::check_weighted_mls_options(options, "compute_weighted_mls_curvatures");
  using Fitter = internal::Weighted_mls_fitter<TriangleMesh, NamedParameters>;
  const Fitter fitter(tm, internal::resolve_mls_scale(options, tm, np), np);
  return internal::for_each_vertex_estimate<typename Fitter::GT>(
    tm, curvatures, options.threads, [&] { return fitter.make_state(); },
    [&](typename Fitter::vertex_descriptor v, typename Fitter::State& s) { return fitter(v, s); });
}

/// \ingroup HF_curvature
/// computes the weighted MLS estimate at the single vertex `v` (see `compute_weighted_mls_curvatures()`).
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
auto weighted_mls_curvatures_at(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                const TriangleMesh& tm, const Weighted_mls_options& options = {},
                                const NamedParameters& np = CGAL::parameters::default_values())
{
  internal::check_weighted_mls_options(options, "weighted_mls_curvatures_at");
  const internal::Weighted_mls_fitter<TriangleMesh, NamedParameters> fitter(tm, internal::resolve_mls_scale(options, tm, np, &v), np);
  auto state = fitter.make_state(false);
  return fitter(v, state);
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_WEIGHTED_MLS_CURVATURES_H
