// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_CURVATURE_INTERNAL_FITTING_H
#define CGAL_HEAD_FEATURES_CURVATURE_INTERNAL_FITTING_H

// The pieces shared by the fitting estimators (jet fitting, weighted MLS, corrected curvature
// measures): the orientation reference normal, a tangent frame, a weighted least-squares
// polynomial height fit with fixed-size Eigen matrices, the curvature of a graph z = p(x, y) from
// its derivatives, and the per-vertex loop (optionally on several threads).

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/curvature/internal/vertex_frame.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/graph/graph_traits.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <thread>
#include <vector>

namespace CGAL_Head_features {
namespace internal {

/// whether the caller passed a `vertex_normal_map` (the orientation reference) in `np`.
template <class NamedParameters>
constexpr bool has_vertex_normal_map()
{
  return !CGAL::parameters::is_default_parameter<NamedParameters,
                                                 CGAL::internal_np::vertex_normal_map_t>::value;
}

/// the sum of (p1 - p0) x (p2 - p0) over the faces incident to `v`: twice the area-weighted
/// normal; zero for an isolated vertex or an all-degenerate fan.
template <class TriangleMesh, class VertexPointMap>
Eigen::Vector3d area_weighted_normal(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                     const TriangleMesh& tm, VertexPointMap vpm)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const Eigen::Vector3d p = to_eigen(get(vpm, v));
  for(auto h : CGAL::halfedges_around_target(v, tm)) {
    if(CGAL::is_border(h, tm)) continue;
    // h ends at v, so (v, target(next(h)), source(h)) is the face's orientation
    const Eigen::Vector3d a = to_eigen(get(vpm, target(next(h, tm), tm))) - p;
    const Eigen::Vector3d b = to_eigen(get(vpm, source(h, tm))) - p;
    sum += a.cross(b);
  }
  return sum;
}

/// the orientation reference at `v`: the user's `vertex_normal_map`, else the area-weighted
/// normal of the incident faces; not normalised, zero when there is none.
template <class TriangleMesh, class VertexPointMap, class NamedParameters>
Eigen::Vector3d reference_normal(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                 const TriangleMesh& tm, VertexPointMap vpm, const NamedParameters& np)
{
  if constexpr(has_vertex_normal_map<NamedParameters>()) {
    (void)tm; (void)vpm;
    return to_eigen(get(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_normal_map), v));
  } else {
    (void)np;
    return area_weighted_normal(v, tm, vpm);
  }
}

/// the mean length of the edges incident to `v` (0 for an isolated vertex).
template <class TriangleMesh, class VertexPointMap>
double mean_incident_edge_length(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                 const TriangleMesh& tm, VertexPointMap vpm)
{
  const Eigen::Vector3d p = to_eigen(get(vpm, v));
  double sum = 0;
  std::size_t count = 0;
  for(auto h : CGAL::halfedges_around_target(v, tm)) {
    sum += (to_eigen(get(vpm, source(h, tm))) - p).norm();
    ++count;
  }
  return count > 0 ? sum / double(count) : 0.0;
}

// Tangent_frame (u, w, n), to_local() and to_world() come from internal/vertex_frame.h, shared with
// the one-ring estimators.

/// the number of monomials x^a y^b with a + b <= degree.
constexpr int number_of_monomials(int degree) { return (degree + 1) * (degree + 2) / 2; }

/// the monomials x^(k-i) y^i, k = 0..Degree, i = 0..k (order: 1, x, y, x^2, xy, y^2, x^3, ...).
template <int Degree>
Eigen::Matrix<double, number_of_monomials(Degree), 1> monomials(double x, double y)
{
  Eigen::Matrix<double, number_of_monomials(Degree), 1> b;
  b[0] = 1;
  int index = 1;
  for(int k = 1; k <= Degree; ++k) {
    // the degree-k block is x times the degree-(k-1) block, then y times its last entry
    const int previous = index - k;
    for(int i = 0; i < k; ++i) b[index + i] = x * b[previous + i];
    b[index + k] = y * b[previous + k - 1];
    index += k + 1;
  }
  return b;
}

/// a weighted least-squares height fit z = p(x, y) of total degree `Degree` (Degree >= 2), from
/// the normal equations (sum_j w_j b_j b_j^T) c = sum_j w_j f_j b_j solved by LDLT. Coordinates
/// should be pre-scaled to O(1) by the caller, so that the normal matrix is well scaled.
template <int Degree>
class Polynomial_height_fit {
public:
  static constexpr int size = number_of_monomials(Degree);
  using Vector = Eigen::Matrix<double, size, 1>;
  using Matrix = Eigen::Matrix<double, size, size>;

  void reset()
  {
    normal_matrix_.setZero();
    right_side_.setZero();
    n_points_ = 0;
  }

  void add(double x, double y, double f, double weight)
  {
    const Vector b = monomials<Degree>(x, y);
    normal_matrix_.template selfadjointView<Eigen::Lower>().rankUpdate(b, weight);
    right_side_ += (weight * f) * b;
    ++n_points_;
  }

  std::size_t number_of_points() const { return n_points_; }

  /// solves for the coefficients; returns the estimated condition number of the weighted design
  /// matrix: the square root of the normal matrix's, estimated by the smaller of LDLT::rcond()
  /// (1-norm) and the ratio of the smallest to the largest LDLT pivot; infinity when singular.
  double solve()
  {
    ldlt_.compute(normal_matrix_);  // LDLT<Matrix, Lower> reads only the lower triangle
    if(ldlt_.info() != Eigen::Success || !ldlt_.isPositive())
      return std::numeric_limits<double>::infinity();
    // rcond() alone misses exactly singular systems (LDLT solves zero pivots as zero), so the
    // pivot ratio bounds the estimate from below
    const auto& pivots = ldlt_.vectorD();
    const double largest = pivots.cwiseAbs().maxCoeff(), smallest = pivots.cwiseAbs().minCoeff();
    const double rcond = std::min(ldlt_.rcond(), smallest / largest);
    if(!(rcond > 0)) return std::numeric_limits<double>::infinity();
    coefficients_ = ldlt_.solve(right_side_);
    if(!coefficients_.allFinite()) return std::numeric_limits<double>::infinity();
    return std::sqrt(1.0 / rcond);
  }

  const Vector& coefficients() const { return coefficients_; }

private:
  Matrix normal_matrix_ = Matrix::Zero();
  Vector right_side_ = Vector::Zero();
  Vector coefficients_ = Vector::Zero();
  Eigen::LDLT<Matrix> ldlt_;
  std::size_t n_points_ = 0;
};

/// principal curvatures and directions of a surface at a point, in a local frame.
struct Local_curvature {
  double k1 = 0, k2 = 0, mean = 0, gauss = 0;
  Eigen::Vector3d d1 = Eigen::Vector3d::Zero(), d2 = Eigen::Vector3d::Zero();  ///< local coordinates
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();                          ///< local coordinates
};

/// computes the curvature of the graph z = p(x, y) at a point from p's first and second
/// derivatives, convex-positive with respect to the +z side (a cap z = -(x^2 + y^2)/(2R) has
/// k1 = k2 = 1/R).
///
/// Classical differential geometry of a Monge patch (do Carmo §3.3): first fundamental form
/// I = [1 + px^2, px py; px py, 1 + py^2], second form II = -[pxx, pxy; pxy, pyy] / W with
/// W = sqrt(1 + px^2 + py^2) (sign flipped for convex-positive), K = det II / det I,
/// H = tr(I^-1 II) / 2, k1,2 = H +- sqrt(H^2 - K); the principal directions are the I-orthogonal
/// eigenvectors (a, b) of I^-1 II, mapped to 3D as a (1, 0, px) + b (0, 1, py). The full form is
/// used, not the small-slope approximation, because a fit around a non-tangent plane has px, py != 0.
inline Local_curvature graph_curvature(double px, double py, double pxx, double pxy, double pyy)
{
  Local_curvature c;
  const double E = 1 + px * px, F = px * py, G = 1 + py * py;
  const double W = std::sqrt(1 + px * px + py * py);
  const double L = -pxx / W, M = -pxy / W, N = -pyy / W;
  const double det_I = E * G - F * F;  // = W^2 >= 1
  c.gauss = (L * N - M * M) / det_I;
  c.mean = (E * N - 2 * F * M + G * L) / (2 * det_I);
  const double root = std::sqrt(std::max(0.0, c.mean * c.mean - c.gauss));
  c.k1 = c.mean + root;
  c.k2 = c.mean - root;
  c.normal = Eigen::Vector3d(-px, -py, 1) / W;
  // (II - k1 I) v = 0: v is orthogonal to the larger row of the (rank <= 1) matrix
  const double r00 = L - c.k1 * E, r01 = M - c.k1 * F, r11 = N - c.k1 * G;
  Eigen::Vector2d v;
  if(r00 * r00 + r01 * r01 >= r01 * r01 + r11 * r11) v = Eigen::Vector2d(-r01, r00);
  else v = Eigen::Vector2d(-r11, r01);
  if(!(v.squaredNorm() > 1e-24 * (1 + L * L + M * M + N * N))) v = Eigen::Vector2d(1, 0);  // umbilic
  c.d1 = (Eigen::Vector3d(v.x(), v.y(), v.x() * px + v.y() * py)).normalized();
  c.d2 = c.normal.cross(c.d1);
  return c;
}

/// writes a `Local_curvature` expressed in `frame` into an estimate (status ok, directions set).
template <class GeomTraits>
void set_estimate(const Local_curvature& c, const Tangent_frame& frame, double scale,
                  Curvature_estimate<GeomTraits>& e)
{
  using Vector_3 = typename GeomTraits::Vector_3;
  e.k1 = c.k1 / scale;
  e.k2 = c.k2 / scale;
  e.mean = c.mean / scale;
  e.gauss = c.gauss / (scale * scale);
  e.d1 = to_cgal_vector<Vector_3>(frame.to_world(c.d1));
  e.d2 = to_cgal_vector<Vector_3>(frame.to_world(c.d2));
  e.flags |= has_directions;
  e.status = Estimate_status::ok;
}

/// whether every value of an ok estimate is finite (the "never NaN on ok" guard).
template <class GeomTraits>
bool all_finite(const Curvature_estimate<GeomTraits>& e)
{
  using std::isfinite;
  const double values[] = {CGAL::to_double(e.k1), CGAL::to_double(e.k2), CGAL::to_double(e.mean),
                           CGAL::to_double(e.gauss), CGAL::to_double(e.d1.x()), CGAL::to_double(e.d1.y()),
                           CGAL::to_double(e.d1.z()), CGAL::to_double(e.d2.x()), CGAL::to_double(e.d2.y()),
                           CGAL::to_double(e.d2.z())};
  for(double x : values)
    if(!isfinite(x)) return false;
  return true;
}

/// runs `estimate_at(v, worker_state)` for every vertex and writes each result (failures
/// included) to `out`. With `threads > 1` the vertices are split into contiguous blocks, one per
/// thread, each with its own state from `make_state()`; results do not depend on the split.
/// Concurrent `put` on distinct vertices must be safe for `out` (it is for Surface_mesh maps).
template <class GeomTraits, class TriangleMesh, class VertexCurvatureMap, class MakeState, class EstimateAt>
Estimation_report for_each_vertex_estimate(const TriangleMesh& tm, VertexCurvatureMap out, unsigned threads,
                                           MakeState make_state, EstimateAt estimate_at)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  Estimation_report report;
  if(threads <= 1) {
    auto state = make_state();
    for(vertex_descriptor v : vertices(tm)) {
      const Curvature_estimate<GeomTraits> e = estimate_at(v, state);
      put(out, v, e);
      report.add(e.status);
    }
    return report;
  }
  const std::vector<vertex_descriptor> all(vertices(tm).begin(), vertices(tm).end());
  const std::size_t n_threads = std::min<std::size_t>(threads, std::max<std::size_t>(1, all.size()));
  std::vector<Estimation_report> partial(n_threads);
  std::vector<std::thread> pool;
  for(std::size_t t = 0; t < n_threads; ++t) {
    pool.emplace_back([&, t] {
      auto state = make_state();
      const std::size_t begin = all.size() * t / n_threads, end = all.size() * (t + 1) / n_threads;
      for(std::size_t i = begin; i < end; ++i) {
        const Curvature_estimate<GeomTraits> e = estimate_at(all[i], state);
        put(out, all[i], e);
        partial[t].add(e.status);
      }
    });
  }
  for(std::thread& th : pool) th.join();
  for(const Estimation_report& r : partial) {
    report.n_vertices += r.n_vertices;
    for(std::size_t s = 0; s < number_of_estimate_statuses; ++s) report.per_status[s] += r.per_status[s];
  }
  return report;
}

} // namespace internal
} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_CURVATURE_INTERNAL_FITTING_H
