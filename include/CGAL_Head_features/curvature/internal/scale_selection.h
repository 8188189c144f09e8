// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_INTERNAL_SCALE_SELECTION_H
#define CGAL_HEAD_FEATURES_INTERNAL_SCALE_SELECTION_H

// The automatic scale of the fitting estimators: a noise estimate from the residual of a small fit,
// and the rules that turn it into a ring count (jet, mls) or a ball radius (icc). The rules were
// calibrated on the bandwidth sweep of the estimator study (doc/estimator_comparison.md, "Noise
// and scale").

#include <CGAL_Head_features/internal/eigen_helpers.h>
#include <CGAL_Head_features/curvature/internal/fitting.h>
#include <CGAL_Head_features/neighborhoods.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL_Head_features {
namespace internal {

/// the leave-one-out residual at `v`: |z_v - p(0, 0)| / e_v, where p is the least-squares quadric
/// height fit to the 2-ring of `v` without `v` itself, in the frame of its area-weighted normal,
/// and e_v the mean length of its edges. On a smooth surface it is O(e^2 |grad k|) (the cubic terms
/// of a symmetric neighbourhood nearly cancel at the centre); with normal noise of standard deviation
/// sigma it is about sigma / e_v times a constant. NaN where the fit is not possible.
template <class TriangleMesh, class VertexPointMap>
double leave_one_out_residual(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v, const TriangleMesh& tm,
                              VertexPointMap vpm, Ring_scratch<TriangleMesh>& scratch,
                              std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& ring)
{
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if(halfedge(v, tm) == boost::graph_traits<TriangleMesh>::null_halfedge()) return nan;
  const Eigen::Vector3d n = area_weighted_normal(v, tm, vpm);
  const double e = mean_incident_edge_length(v, tm, vpm);
  if(!(n.norm() > 0) || !(e > 0) || !std::isfinite(e)) return nan;
  scratch.collect(v, 2, 0, 2, ring);
  if(ring.size() < 10) return nan;  // 6 coefficients and a margin, v excluded
  const Tangent_frame frame(n.normalized());
  const Eigen::Vector3d origin = to_eigen(get(vpm, v));
  Polynomial_height_fit<2> fit;
  fit.reset();
  for(std::size_t i = 1; i < ring.size(); ++i) {
    const Eigen::Vector3d local = frame.to_local((to_eigen(get(vpm, ring[i])) - origin) / e);
    fit.add(local.x(), local.y(), local.z(), 1.0);
  }
  if(!(fit.solve() < 1e6)) return nan;
  return std::fabs(fit.coefficients()[0]);
}

/// converts a median leave-one-out residual into sigma / e: 1.4826 (median |N(0, 1)| = 0.6745)
/// over sqrt(1 + leverage), the leverage of the centre in the 2-ring quadric being about 1/3; checked
/// on a noisy plane by test_fitting_curvatures.
constexpr double residual_to_noise_ratio = 1.4826 / 1.155;

/// the median of the finite values (NaN if none); reorders `values`.
inline double median_of(std::vector<double>& values)
{
  values.erase(std::remove_if(values.begin(), values.end(), [](double x) { return !std::isfinite(x); }), values.end());
  if(values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto middle = values.begin() + values.size() / 2;
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

/// the q-quantile (0 <= q <= 1, nearest rank) of the finite values (NaN if none); reorders `values`.
inline double quantile_of(std::vector<double>& values, double q)
{
  values.erase(std::remove_if(values.begin(), values.end(), [](double x) { return !std::isfinite(x); }), values.end());
  if(values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(std::min(1.0, std::max(0.0, q)) * double(values.size() - 1) + 0.5);
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

/// the mesh's noise level as sigma / (mean edge length): the median leave-one-out residual over
/// (at most about 20000, evenly strided) vertices, times `residual_to_noise_ratio`. It assumes one
/// noise level for the whole mesh; 0 on an empty mesh.
template <class TriangleMesh, class VertexPointMap>
double estimate_noise_ratio(const TriangleMesh& tm, VertexPointMap vpm)
{
  const std::size_t n = static_cast<std::size_t>(std::distance(vertices(tm).begin(), vertices(tm).end()));
  const std::size_t stride = std::max<std::size_t>(1, n / 20000);
  Ring_scratch<TriangleMesh> scratch(tm, true);
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> ring;
  std::vector<double> residuals;
  residuals.reserve(n / stride + 1);
  std::size_t i = 0;
  for(auto v : vertices(tm))
    if(i++ % stride == 0) residuals.push_back(leave_one_out_residual(v, tm, vpm, scratch, ring));
  const double median = median_of(residuals);
  return std::isfinite(median) ? residual_to_noise_ratio * median : 0.0;
}

/// the noise level around `v` alone (for the per-vertex queries): the median over the 2-ring of `v`.
template <class TriangleMesh, class VertexPointMap>
double estimate_noise_ratio_near(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                 const TriangleMesh& tm, VertexPointMap vpm)
{
  Ring_scratch<TriangleMesh> scratch(tm, false);
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> patch, ring;
  scratch.collect(v, 2, 0, 2, patch);
  std::vector<double> residuals;
  for(auto w : patch) residuals.push_back(leave_one_out_residual(w, tm, vpm, scratch, ring));
  const double median = median_of(residuals);
  return std::isfinite(median) ? residual_to_noise_ratio * median : 0.0;
}

/// the noise level below which a mesh counts as clean: the estimate's own floor on smooth meshes
/// (0.001 on the Franke TIN, 0.004 on the coarse jittered torus of the study, from the shape and
/// the irregular sampling, not from noise).
constexpr double clean_noise_ratio = 0.005;

/// a scale that grows from `clean` at rho <= `clean_noise_ratio` to `clean + gain` at rho = 0.1, as
/// (rho - clean_noise_ratio)^exponent (the noise-only rule of the pilot fits).
inline double scale_for_noise(double rho, double clean, double gain, double exponent)
{
  const double excess = std::max(0.0, rho - clean_noise_ratio) / (0.1 - clean_noise_ratio);
  return clean + gain * std::pow(excess, exponent);
}

/// the bias-variance rule: a fit over radius r = k e (k rings of edge e) on normal noise
/// sigma = rho e has a curvature standard deviation ~ sigma / (r^2 sqrt(N)) ~ rho / (e k^3) (N ~ k^2
/// points) and, for a cubic, a bias ~ kappa^3 r^2 = kappa (t k)^2 with t = e kappa the edge length
/// times the surface's curvature. Relative to kappa the sum rho / (t k^3) + (t k)^2 is smallest at
/// k ~ rho^(1/5) t^(-3/5): `constant` (rho - clean_noise_ratio)^(1/5) t^(-3/5), at least `clean`.
/// The constants of the callers come from the study's sweep (doc/estimator_comparison.md).
inline double scale_for_noise_and_curvature(double rho, double t, double clean, double constant)
{
  const double excess = std::max(0.0, rho - clean_noise_ratio);
  if(!(excess > 0) || !(t > 0) || !std::isfinite(t)) return clean;
  return std::max(clean, constant * std::pow(excess, 0.2) * std::pow(t, -0.6));
}

} // namespace internal
} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_INTERNAL_SCALE_SELECTION_H
