// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_JET_FITTING_CURVATURES_H
#define CGAL_HEAD_FEATURES_JET_FITTING_CURVATURES_H

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/curvature/internal/fitting.h>
#include <CGAL_Head_features/curvature/internal/scale_selection.h>
#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>
#include <CGAL_Head_features/neighborhoods.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Eigen_matrix.h>
#include <CGAL/Eigen_svd.h>
#include <CGAL/Eigen_vector.h>

#include <Eigen/QR>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_curvature
/// options of `compute_jet_fitting_curvatures()`.
struct Jet_fitting_options {
  /// the k-ring that is fitted; 0 (the default): chosen from the mesh's noise level
  /// (`internal::automatic_jet_rings`: 2 on clean meshes, up to 6 at noise 0.2 mean edge)
  unsigned rings = 0;
  unsigned max_rings = 6;       ///< the ring grows up to this when it has too few points
  unsigned degree_fitting = 3;  ///< d, 1..4: degree of the fitted jet
  unsigned degree_monge = 2;    ///< d', 2..4, <= d: degree of the Monge form (2 gives k1, k2, d1, d2)
  unsigned extra_points = 3;    ///< require (d+1)(d+2)/2 + extra_points points
  double max_condition_number = 1e8;  ///< of CGAL's preconditioned least-squares system
  /// `true`: solve with CGAL's default JacobiSVD (exact condition number, slower); `false`:
  /// pivoted Householder QR, whose condition number is the |r_11| / |r_mm| estimate
  bool exact_condition_number = false;
  bool skip_boundary = false;   ///< `true`: border vertices get status `boundary` and NaN
  unsigned threads = 1;         ///< per-vertex loop on this many threads (same results)
};

namespace internal {

/// a `SvdTraits` for `Monge_via_jet_fitting` that solves the least-squares system by Householder
/// QR with column pivoting instead of JacobiSVD (several times faster on the small systems of
/// k-ring fits). The returned condition number is the rank-revealing estimate |r_11| / |r_mm| of
/// the pivoted R, which is within a small factor of sigma_max / sigma_min on these systems.
struct Pivoted_qr_least_squares {
  using FT = double;
  using Vector = CGAL::Eigen_vector<double>;
  using Matrix = CGAL::Eigen_matrix<double>;

  static FT solve(const Matrix& M, Vector& B)
  {
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(M.eigen_object());
    const Eigen::Index m = M.eigen_object().cols();
    const double largest = std::abs(qr.matrixR()(0, 0));
    const double smallest = std::abs(qr.matrixR()(m - 1, m - 1));
    if(!(smallest > 0) || !std::isfinite(largest)) return std::numeric_limits<double>::infinity();
    const Eigen::VectorXd solution = qr.solve(B.eigen_object());
    B.eigen_object() = solution;
    return largest / smallest;
  }
};

/// what a jet fit at one vertex gives: the estimate and the fitted unit normal (outward).
template <class GT>
struct Jet_fit_result {
  Curvature_estimate<GT> estimate;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

template <class TriangleMesh, class NamedParameters>
struct Jet_fitter {
  using Geometry = Mesh_geometry<TriangleMesh, NamedParameters>;
  using GT = typename Geometry::Geom_traits;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using Local_kernel = CGAL::Simple_cartesian<double>;

  struct State {
    Ring_scratch<TriangleMesh> scratch;
    std::vector<vertex_descriptor> ring;
    std::vector<Local_kernel::Point_3> points;
  };

  const TriangleMesh& tm;
  Jet_fitting_options options;
  const NamedParameters& np;
  typename Geometry::Vertex_point_map vpm;

  Jet_fitter(const TriangleMesh& tm, const Jet_fitting_options& options, const NamedParameters& np)
    : tm(tm), options(options), np(np), vpm(Geometry::vertex_point_map(tm, np)) {}

  /// `per_vertex_stamps = false` for one-off queries: no O(V) set-up.
  State make_state(bool per_vertex_stamps = true) const
  {
    return State{Ring_scratch<TriangleMesh>(tm, per_vertex_stamps), {}, {}};
  }

  Curvature_estimate<GT> operator()(vertex_descriptor v, State& state) const { return fit(v, state).estimate; }

  struct Oriented_jet {
    double k1 = 0, k2 = 0;
    Eigen::Vector3d d1 = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
    double condition = std::numeric_limits<double>::infinity();
  };

  /// the jet's curvature, oriented so that convex is positive with respect to `n_out`
  template <class LeastSquares>
  Oriented_jet fit_jet(const std::vector<Local_kernel::Point_3>& points, const Eigen::Vector3d& n_out) const
  {
    CGAL::Monge_via_jet_fitting<Local_kernel, Local_kernel, LeastSquares> fitter;
    auto monge = fitter(points.begin(), points.end(), options.degree_fitting, options.degree_monge);
    Oriented_jet jet;
    jet.condition = fitter.condition_number();  // describes the last call only (GUIDE §11)
    if(!(jet.condition <= options.max_condition_number)) return jet;
    // Facts §2: complying with the inward normal makes CGAL's k1 >= k2 convex-positive
    monge.comply_wrt_given_normal(Local_kernel::Vector_3(-n_out.x(), -n_out.y(), -n_out.z()));
    const auto nd = monge.normal_direction();
    const auto d1 = monge.maximal_principal_direction();
    jet.k1 = monge.principal_curvatures(0);
    jet.k2 = monge.principal_curvatures(1);
    jet.d1 = Eigen::Vector3d(d1.x(), d1.y(), d1.z());
    jet.normal = -Eigen::Vector3d(nd.x(), nd.y(), nd.z());
    return jet;
  }

  Jet_fit_result<GT> fit(vertex_descriptor v, State& state) const
  {
    Jet_fit_result<GT> result;
    Oriented_jet jet;
    Curvature_estimate<GT>& e = result.estimate;
    if(halfedge(v, tm) == boost::graph_traits<TriangleMesh>::null_halfedge()) {
      e.status = Estimate_status::isolated;
      return result;
    }
    if(options.skip_boundary && CGAL::is_border(v, tm)) {
      e.status = Estimate_status::boundary;
      return result;
    }
    const Eigen::Vector3d n = reference_normal(v, tm, vpm, np);
    const double n_norm = n.norm();
    if(!(n_norm > 0) || !std::isfinite(n_norm)) {
      e.status = Estimate_status::degenerate_neighborhood;
      return result;
    }
    const std::size_t d = options.degree_fitting;
    const std::size_t n_min = (d + 1) * (d + 2) / 2 + options.extra_points;
    const unsigned max_rings = std::max(options.rings, options.max_rings);
    const Eigen::Vector3d origin = to_eigen(get(vpm, v));
    const Eigen::Vector3d n_out = n / n_norm;
    // an ill-conditioned fit (points nearly on a curve, e.g. a sliver fan at a border) is retried
    // with one more ring while max_rings allows it
    unsigned min_rings = options.rings;
    for(;;) {
      const unsigned k = state.scratch.collect(v, min_rings, n_min, max_rings, state.ring);
      // Facts §2: below (d+1)(d+2)/2 points Release builds return silent garbage
      if(state.ring.size() < n_min) {
        e.status = Estimate_status::insufficient_points;
        return result;
      }
      // relative to v: CGAL's PCA sums raw coordinates, which loses digits far from the origin;
      // the first point is the point of interest (Facts §2)
      state.points.clear();
      for(vertex_descriptor w : state.ring) {
        const Eigen::Vector3d p = to_eigen(get(vpm, w)) - origin;
        state.points.emplace_back(p.x(), p.y(), p.z());
      }
      jet = options.exact_condition_number ? fit_jet<CGAL::Eigen_svd>(state.points, n_out)
                                           : fit_jet<Pivoted_qr_least_squares>(state.points, n_out);
      if(jet.condition <= options.max_condition_number) {  // false for inf and NaN too (Facts §2 table)
        if(k > options.rings) e.flags |= grown_neighborhood;
        break;
      }
      if(k < min_rings || k >= max_rings) {
        e.status = Estimate_status::ill_conditioned;
        return result;
      }
      min_rings = k + 1;
    }
    using Vector_3 = typename GT::Vector_3;
    e.k1 = jet.k1;
    e.k2 = jet.k2;
    e.mean = 0.5 * (jet.k1 + jet.k2);
    e.gauss = jet.k1 * jet.k2;
    e.d1 = to_cgal_vector<Vector_3>(jet.d1);
    // (d1, d2, n) right-handed with the outward normal; CGAL's frame uses the inward one
    e.d2 = to_cgal_vector<Vector_3>(jet.normal.cross(jet.d1));
    e.flags |= has_directions;
    e.status = Estimate_status::ok;
    result.normal = jet.normal;
    if(!all_finite(e) || !jet.normal.allFinite()) {
      result = Jet_fit_result<GT>();
      result.estimate.status = Estimate_status::ill_conditioned;
    }
    return result;
  }
};

inline void check_jet_fitting_options(const Jet_fitting_options& o, const char* function)
{
  if(o.degree_fitting < 1 || o.degree_fitting > 4)
    throw Invalid_input(std::string(function) + ": degree_fitting must be in 1..4");
  if(o.degree_monge < 2 || o.degree_monge > o.degree_fitting)
    throw Invalid_input(std::string(function) + ": degree_monge must be in 2..degree_fitting "
                        "(d' = 1 gives no curvature, Facts §2)");
  if(!(o.max_condition_number >= 1))
    throw Invalid_input(std::string(function) + ": max_condition_number must be >= 1");
}

/// the ring count of the pilot fits that measure the curvature scale: the noise-only rule
/// `scale_for_noise(rho, 2, 2.4, 0.5)` rounded (2 clean, 4 at rho = 0.1).
inline unsigned pilot_rings(double rho)
{
  return static_cast<unsigned>(std::clamp(std::round(scale_for_noise(rho, 2, 2.4, 0.5)), 2.0, 10.0));
}

/// the curvature scale t = e kappa of the surface: the 90th percentile over (at most about 2000,
/// evenly strided, or the given) vertices of e_v max(|k1|, |k2|) of a cubic jet on the
/// `pilot_rings(rho)`-ring, e_v the vertex's mean edge length; NaN when no fit succeeds. A high
/// quantile, because the bias of a wide fit comes from the most curved parts (the median of a
/// terrain with flat valleys would call for far too wide fits).
template <class TriangleMesh, class NamedParameters, class VertexRange>
double estimate_curvature_scale(const TriangleMesh& tm, const NamedParameters& np, double rho,
                                const VertexRange& sample, std::size_t n_sample)
{
  Jet_fitting_options pilot;
  pilot.rings = pilot_rings(rho);
  const Jet_fitter<TriangleMesh, NamedParameters> fitter(tm, pilot, np);
  auto state = fitter.make_state(false);
  const std::size_t stride = std::max<std::size_t>(1, n_sample / 2000);
  std::vector<double> scales;
  std::size_t i = 0;
  for(auto v : sample) {
    if(i++ % stride != 0) continue;
    const auto e = fitter(v, state);
    if(!e.is_valid()) continue;
    const double k1 = CGAL::to_double(e.k1), k2 = CGAL::to_double(e.k2);
    scales.push_back(mean_incident_edge_length(v, tm, fitter.vpm) * std::max(std::fabs(k1), std::fabs(k2)));
  }
  return quantile_of(scales, 0.97);
}

/// rho (sigma / mean edge length) and t (edge length times curvature) of the whole mesh, or of the
/// 2-ring around `*near` for a per-vertex query.
struct Noise_and_curvature_scale {
  double rho = 0, t = std::numeric_limits<double>::quiet_NaN();
};

template <class TriangleMesh, class NamedParameters>
Noise_and_curvature_scale estimate_noise_and_curvature_scale(
  const TriangleMesh& tm, const NamedParameters& np,
  const typename boost::graph_traits<TriangleMesh>::vertex_descriptor* near = nullptr)
{
  const auto vpm = Mesh_geometry<TriangleMesh, NamedParameters>::vertex_point_map(tm, np);
  Noise_and_curvature_scale s;
  if(near) {
    s.rho = estimate_noise_ratio_near(*near, tm, vpm);
    Ring_scratch<TriangleMesh> scratch(tm, false);
    std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> patch;
    scratch.collect(*near, 2, 0, 2, patch);
    s.t = estimate_curvature_scale(tm, np, s.rho, patch, patch.size());
  } else {
    s.rho = estimate_noise_ratio(tm, vpm);
    s.t = estimate_curvature_scale(tm, np, s.rho, vertices(tm), static_cast<std::size_t>(num_vertices(tm)));
  }
  return s;
}

/// the ring count that `rings = 0` chooses: `scale_for_noise_and_curvature(rho, t, 2, 3.3)`
/// rounded, at most 12: 2 rings on clean meshes (the best of the sweep on every clean mesh), and
/// under noise the bias-variance optimum, e.g. 4 / 5 / 6 / 6 rings at rho = 0.02 / 0.05 / 0.1 / 0.2 on
/// the study's finest torus (t ~ 0.2), 7 / 9 / 10 / 12 on its finest Franke TIN (t ~ 0.07).
inline unsigned automatic_jet_rings(double rho, double t)
{
  return static_cast<unsigned>(std::clamp(std::round(scale_for_noise_and_curvature(rho, t, 2, 3.3)), 2.0, 12.0));
}

/// `options` with `rings = 0` resolved, from the whole mesh's noise level and curvature scale, or
/// those around `*near` for a per-vertex query.
template <class TriangleMesh, class NamedParameters>
Jet_fitting_options resolve_jet_scale(
  const Jet_fitting_options& options, const TriangleMesh& tm, const NamedParameters& np,
  const typename boost::graph_traits<TriangleMesh>::vertex_descriptor* near = nullptr)
{
  if(options.rings > 0) return options;
  Jet_fitting_options resolved = options;
  const Noise_and_curvature_scale s = estimate_noise_and_curvature_scale(tm, np, near);
  resolved.rings = automatic_jet_rings(s.rho, s.t);
  return resolved;
}

} // namespace internal

/// \ingroup HF_curvature
/// computes principal curvatures and directions at every vertex by fitting a degree-d jet to its
/// k-ring with CGAL's `Monge_via_jet_fitting` (seed 000 §3.1.2 via CGAL, issue 3 item 5).
///
/// Method: Cazals, Pouget, "Estimating differential quantities using polynomial fitting of
/// osculating jets", CAGD 2005. The k-ring (k = `rings`, the vertex first, grown up to `max_rings`
/// until it has (d+1)(d+2)/2 + `extra_points` points, flag `grown_neighborhood`) is fitted in a PCA
/// frame by least squares (pivoted Householder QR, or CGAL's JacobiSVD with
/// `exact_condition_number`); an ill-conditioned fit is retried with one more ring up to `max_rings`; the Monge form z = 1/2 (k1 x^2 + k2 y^2) + ... is oriented by
/// `comply_wrt_given_normal(-n)` with n the outward reference normal, so that convex is positive.
/// Native: k1, k2, d1, d2. Derived: H = (k1 + k2)/2, K = k1 k2. Boundary vertices: the fit is
/// one-sided but defined, so they are computed (status ok) unless `skip_boundary`. Condition number
/// above `max_condition_number`, or a non-finite result: `ill_conditioned`.
/// O(N d^4) per vertex for N ring points.
///
/// \tparam TriangleMesh a model of `FaceListGraph` (triangulated)
/// \tparam VertexCurvatureMap a `WritablePropertyMap`, vertex_descriptor -> `Curvature_estimate<GT>`
/// \param tm the input mesh; non-triangle faces throw `Invalid_input`
/// \param options ranges are checked (throws `Invalid_input`)
/// \param np optional: `vertex_point_map`, `geom_traits`, `vertex_normal_map` (orientation
///        reference; default: the area-weighted normal of the incident faces)
/// \returns counts per status
template <class TriangleMesh, class VertexCurvatureMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Estimation_report compute_jet_fitting_curvatures(const TriangleMesh& tm, VertexCurvatureMap curvatures,
                                                 const Jet_fitting_options& options = {},
                                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  if(!CGAL::is_triangle_mesh(tm))
    throw Invalid_input("compute_jet_fitting_curvatures: the mesh has non-triangular faces");
  internal::check_jet_fitting_options(options, "compute_jet_fitting_curvatures");
  using Fitter = internal::Jet_fitter<TriangleMesh, NamedParameters>;
  const Fitter fitter(tm, internal::resolve_jet_scale(options, tm, np), np);
  return internal::for_each_vertex_estimate<typename Fitter::GT>(
    tm, curvatures, options.threads, [&] { return fitter.make_state(); },
    [&](typename Fitter::vertex_descriptor v, typename Fitter::State& s) { return fitter(v, s); });
}

/// \ingroup HF_curvature
/// computes the jet-fitting estimate at the single vertex `v` (see `compute_jet_fitting_curvatures()`).
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
auto jet_fitting_curvatures_at(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                               const TriangleMesh& tm, const Jet_fitting_options& options = {},
                               const NamedParameters& np = CGAL::parameters::default_values())
{
  internal::check_jet_fitting_options(options, "jet_fitting_curvatures_at");
  const internal::Jet_fitter<TriangleMesh, NamedParameters> fitter(tm, internal::resolve_jet_scale(options, tm, np, &v), np);
  auto state = fitter.make_state(false);
  return fitter(v, state);
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_JET_FITTING_CURVATURES_H
