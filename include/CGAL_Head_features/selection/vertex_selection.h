// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_VERTEX_SELECTION_H
#define CGAL_HEAD_FEATURES_VERTEX_SELECTION_H

// Thresholding of a vertex evaluation into a binary feature vector (seed 000 §3.2):
// Omega_i = 1 for w_i in [a, b], 0 otherwise.

#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/selection/vertex_evaluation.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_selection
/// a threshold on a vertex evaluation; every mode ignores NaN values, which are never selected.
///
/// - `interval`: select `lower <= w <= upper` (seed 000 §3.2; "negative thresholding" is `at_most`).
/// - `average`: select `mean + lower <= w <= mean + upper`, with `mean` the average of the finite
///   values (seed 000 §3.3); `average()` is `lower = 0, upper = +inf`.
/// - `percentile`: `lower`, `upper` are percentile ranks in [0, 100]; select `q(lower) <= w <= q(upper)`
///   with `q` the linearly interpolated quantile of the finite values (so `percentile(90)` keeps about
///   the top 10 %).
/// - `z_score`: select `lower <= (w - mean) / sigma <= upper` with the population standard deviation
///   sigma; when sigma = 0 every finite value has z = 0.
///
/// The statistics (mean, quantiles, sigma) are taken over the finite values of the vertices that
/// `select_vertices()` may select, that is over its `restrict_to` subset when one is given.
struct Threshold {
  enum class Mode { interval, average, percentile, z_score };

  Mode mode = Mode::interval;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();

  /// selects `a <= w <= b`.
  static Threshold interval(double a, double b) { return {Mode::interval, a, b}; }
  /// selects `w >= a`, the user's minimal weight of seed 000 §3.2.
  static Threshold at_least(double a) { return {Mode::interval, a, std::numeric_limits<double>::infinity()}; }
  /// selects `w <= b`, the negative thresholding of seed 000 §3.2 (a maximal weight).
  static Threshold at_most(double b) { return {Mode::interval, -std::numeric_limits<double>::infinity(), b}; }
  /// selects `w >= mean of the finite values`, the automatic threshold of seed 000 §3.3.
  static Threshold average() { return {Mode::average, 0, std::numeric_limits<double>::infinity()}; }
  /// selects `w <= mean of the finite values`, the average threshold for negative evaluations.
  static Threshold below_average() { return {Mode::average, -std::numeric_limits<double>::infinity(), 0}; }
  /// selects the values whose percentile rank lies in [lower_rank, upper_rank] (percent).
  static Threshold percentile(double lower_rank, double upper_rank = 100) { return {Mode::percentile, lower_rank, upper_rank}; }
  /// selects the values with a z-score in [lower_z, upper_z].
  static Threshold z_score(double lower_z, double upper_z = std::numeric_limits<double>::infinity())
  {
    return {Mode::z_score, lower_z, upper_z};
  }
};

namespace internal {

inline void check_threshold(const Threshold& t)
{
  if(std::isnan(t.lower) || std::isnan(t.upper))
    throw Invalid_input("select_vertices: a threshold bound is NaN");
  if(t.lower > t.upper)
    throw Invalid_input("select_vertices: the lower threshold " + std::to_string(t.lower) +
                        " is above the upper threshold " + std::to_string(t.upper));
  if(t.mode == Threshold::Mode::percentile && (t.lower < 0 || t.upper > 100))
    throw Invalid_input("select_vertices: percentile ranks must lie in [0, 100], got [" +
                        std::to_string(t.lower) + ", " + std::to_string(t.upper) + "]");
}

/// the quantile of sorted values at `rank` percent, linear between order statistics.
inline double interpolated_quantile(const std::vector<double>& sorted, double rank)
{
  const double position = rank / 100.0 * static_cast<double>(sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = (std::min)(below + 1, sorted.size() - 1);
  const double t = position - static_cast<double>(below);
  return t > 0 ? sorted[below] + t * (sorted[above] - sorted[below]) : sorted[below];
}

/// the threshold as an interval on the values: [lo, hi], or an empty interval (lo > hi).
template <class TriangleMesh, class VertexScalarMap, class VertexSubsetMap>
std::pair<double, double> threshold_bounds(const TriangleMesh& tm, VertexScalarMap values, const Threshold& t,
                                           VertexSubsetMap subset)
{
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if(t.mode == Threshold::Mode::interval) return {t.lower, t.upper};
  std::vector<double> finite;
  for(auto v : vertices(tm)) {
    if(!static_cast<bool>(get(subset, v))) continue;
    const double w = get(values, v);
    if(std::isfinite(w)) finite.push_back(w);
  }
  if(finite.empty()) return {nan, nan};  // nothing compares true with NaN, so nothing is selected
  double sum = 0;
  for(double w : finite) sum += w;
  const double mean = sum / static_cast<double>(finite.size());
  switch(t.mode) {
  case Threshold::Mode::average:
    return {mean + t.lower, mean + t.upper};
  case Threshold::Mode::percentile:
    std::sort(finite.begin(), finite.end());
    return {interpolated_quantile(finite, t.lower), interpolated_quantile(finite, t.upper)};
  case Threshold::Mode::z_score: {
    double squares = 0;
    for(double w : finite) squares += (w - mean) * (w - mean);
    const double sigma = std::sqrt(squares / static_cast<double>(finite.size()));
    if(!(sigma > 0)) {
      // all values equal the mean: z = 0 for each of them
      return (t.lower <= 0 && 0 <= t.upper) ? std::pair<double, double>{mean, mean}
                                            : std::pair<double, double>{nan, nan};
    }
    return {mean + t.lower * sigma, mean + t.upper * sigma};
  }
  case Threshold::Mode::interval:
    break;
  }
  return {t.lower, t.upper};
}

template <class TriangleMesh, class VertexScalarMap, class VertexSelectionMap, class VertexSubsetMap>
std::size_t select_vertices_in(const TriangleMesh& tm, VertexScalarMap values, const Threshold& threshold,
                               VertexSelectionMap selection, VertexSubsetMap subset)
{
  check_threshold(threshold);
  const auto [lo, hi] = threshold_bounds(tm, values, threshold, subset);
  std::size_t n_selected = 0;
  for(auto v : vertices(tm)) {
    const double w = get(values, v);
    // NaN fails both comparisons, so an unavailable value is never selected
    const bool in = static_cast<bool>(get(subset, v)) && w >= lo && w <= hi;
    put(selection, v, in);
    n_selected += in ? 1 : 0;
  }
  return n_selected;
}

} // namespace internal

/// \ingroup HF_selection
/// writes `threshold`'s decision for every vertex into `selection`: true where the value passes
/// (seed 000 §3.2, `Omega_i`), false elsewhere, NaN values included.
///
/// \tparam VertexScalarMap a `ReadablePropertyMap`, vertex_descriptor -> floating point
/// \tparam VertexSelectionMap a `WritablePropertyMap`, vertex_descriptor -> `bool` or an integer type
///         (a Surface_mesh `bool` or `std::uint8_t` map, `CGAL::dynamic_vertex_property_t<bool>`)
/// \param threshold checked: NaN bounds, `lower > upper` and percentile ranks outside [0, 100]
///        throw `Invalid_input`
/// \returns the number of selected vertices
template <class TriangleMesh, class VertexScalarMap, class VertexSelectionMap>
std::size_t select_vertices(const TriangleMesh& tm, VertexScalarMap values, const Threshold& threshold,
                            VertexSelectionMap selection)
{
  return internal::select_vertices_in(tm, values, threshold, selection, internal::All_vertices_subset());
}

/// \ingroup HF_selection
/// does what the other overload does, but only inside `restrict_to`: vertices outside it are set to
/// false, and the statistics of the `average`, `percentile` and `z_score` modes are taken inside it
/// (the per-area thresholds of seed 000 §3.3 and §4.5).
///
/// \tparam VertexSubsetMap a `ReadablePropertyMap`, vertex_descriptor -> `bool` or an integer type
template <class TriangleMesh, class VertexScalarMap, class VertexSelectionMap, class VertexSubsetMap>
std::size_t select_vertices(const TriangleMesh& tm, VertexScalarMap values, const Threshold& threshold,
                            VertexSelectionMap selection, VertexSubsetMap restrict_to)
{
  return internal::select_vertices_in(tm, values, threshold, selection, restrict_to);
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_VERTEX_SELECTION_H
