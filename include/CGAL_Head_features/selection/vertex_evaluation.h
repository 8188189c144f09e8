// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_VERTEX_EVALUATION_H
#define CGAL_HEAD_FEATURES_VERTEX_EVALUATION_H

// Vertex evaluation (seed 000 §3.1): one scalar per vertex taken from a curvature estimate, then
// optionally normalised to percent (Eq. 10) and truncated at the top (§3.1.3), ready for the
// thresholds of vertex_selection.h.

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/exceptions.h>

#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_selection
/// the scalar a vertex is evaluated by (seed 000 §3.1 and §4).
enum class Quantity {
  mean,       ///< H
  gaussian,   ///< K
  kmax,       ///< k1
  kmin,       ///< k2
  laplacian,  ///< |delta_i| of the cotangent Laplace-Beltrami operator (seed 000 Eq. 9)
  abs_mean    ///< |H|, the unsigned mean curvature of seed 000 Eq. 3
};

/// \ingroup HF_selection
/// every quantity, in declaration order (for listings and loops).
inline constexpr std::array<Quantity, 6> all_quantities{Quantity::mean, Quantity::gaussian, Quantity::kmax,
                                                        Quantity::kmin, Quantity::laplacian, Quantity::abs_mean};

/// \ingroup HF_selection
/// returns the stable name of `q`, the one used by the CLI and in CSV files ("mean", "gaussian", ...).
inline const char* quantity_name(Quantity q)
{
  switch(q) {
  case Quantity::mean: return "mean";
  case Quantity::gaussian: return "gaussian";
  case Quantity::kmax: return "kmax";
  case Quantity::kmin: return "kmin";
  case Quantity::laplacian: return "laplacian";
  case Quantity::abs_mean: return "abs_mean";
  }
  return "unknown";
}

/// \ingroup HF_selection
/// returns the quantity called `name`; throws `Invalid_input` naming the valid names otherwise.
inline Quantity parse_quantity(std::string_view name)
{
  std::string valid;
  for(Quantity q : all_quantities) {
    if(name == quantity_name(q)) return q;
    valid += valid.empty() ? "" : ", ";
    valid += quantity_name(q);
  }
  throw Invalid_input("unknown quantity \"" + std::string(name) + "\"; expected one of: " + valid);
}

/// \ingroup HF_selection
/// returns `q` of the estimate `e`, or NaN when `e` is not valid or does not hold that quantity.
template <class GeomTraits>
double quantity_value(const Curvature_estimate<GeomTraits>& e, Quantity q)
{
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if(!e.is_valid()) return nan;
  double value = nan;
  switch(q) {
  case Quantity::mean: value = CGAL::to_double(e.mean); break;
  case Quantity::gaussian: value = CGAL::to_double(e.gauss); break;
  case Quantity::kmax: value = CGAL::to_double(e.k1); break;
  case Quantity::kmin: value = CGAL::to_double(e.k2); break;
  case Quantity::laplacian: value = CGAL::to_double(e.laplacian); break;
  case Quantity::abs_mean: value = std::abs(CGAL::to_double(e.mean)); break;
  }
  // an estimator that does not provide a field leaves it NaN; an infinity is no evaluation either
  return std::isfinite(value) ? value : nan;
}

/// \ingroup HF_selection
/// writes the quantity `q` of every vertex's curvature estimate into `values` (NaN where the
/// estimate is not `ok` or the estimator does not provide `q`).
///
/// \tparam VertexCurvatureMap a `ReadablePropertyMap`, vertex_descriptor -> `Curvature_estimate<GT>`
/// \tparam VertexScalarMap a `WritablePropertyMap`, vertex_descriptor -> `double` (or `float`)
/// \returns the number of vertices that received a finite value
template <class TriangleMesh, class VertexCurvatureMap, class VertexScalarMap>
std::size_t evaluate_quantity(const TriangleMesh& tm, VertexCurvatureMap curvatures, Quantity q,
                              VertexScalarMap values)
{
  using Scalar = typename boost::property_traits<VertexScalarMap>::value_type;
  std::size_t n_finite = 0;
  for(auto v : vertices(tm)) {
    const double value = quantity_value(get(curvatures, v), q);
    put(values, v, static_cast<Scalar>(value));
    n_finite += std::isfinite(value) ? 1 : 0;
  }
  return n_finite;
}

/// \ingroup HF_selection
/// what `normalize_to_percent()` did.
struct Percent_normalization {
  bool applied = false;      ///< false: no finite non-zero value, so the map was left unchanged
  double max_abs_value = 0;  ///< |w_max|, the divisor; multiply a percent threshold by it / 100 to get units back
  std::size_t n_finite = 0;  ///< the number of finite values
};

/// \ingroup HF_selection
/// rescales every finite value to percent of the largest absolute value, `w <- w / |w_max| * 100`
/// (seed 000 Eq. 10).
///
/// The seed calls |w_max| "the absolute value of maximum evaluation of all vertices". We take it as
/// the largest absolute finite value, `max_i |w_i|`, so that the result lies in [-100, 100] also for
/// signed evaluations (MLS curvature, seed 000 §3.1.2); for non-negative evaluations both readings
/// agree. NaN values stay NaN. When there is no finite non-zero value (all NaN, all zero, or an empty
/// mesh) nothing is changed and the result has `applied == false`. The normalisation is scale-free:
/// a curvature scaled by any factor gives the same percentages.
///
/// \tparam VertexScalarMap a `ReadWritePropertyMap`, vertex_descriptor -> floating point
template <class TriangleMesh, class VertexScalarMap>
Percent_normalization normalize_to_percent(const TriangleMesh& tm, VertexScalarMap values)
{
  using Scalar = typename boost::property_traits<VertexScalarMap>::value_type;
  Percent_normalization result;
  for(auto v : vertices(tm)) {
    const double w = get(values, v);
    if(!std::isfinite(w)) continue;
    ++result.n_finite;
    result.max_abs_value = (std::max)(result.max_abs_value, std::abs(w));
  }
  if(!(result.max_abs_value > 0)) return result;
  result.applied = true;
  const double factor = 100.0 / result.max_abs_value;
  for(auto v : vertices(tm)) {
    const double w = get(values, v);
    if(std::isfinite(w)) put(values, v, static_cast<Scalar>(w * factor));
  }
  return result;
}

/// \ingroup HF_selection
/// what `truncate_top_percent()` did.
struct Truncation {
  std::size_t n_top = 0;      ///< floor(p/100 * n_finite): the number of top-ranked values replaced
  std::size_t n_changed = 0;  ///< how many values actually decreased (less than `n_top` with ties)
  double cap = std::numeric_limits<double>::quiet_NaN();  ///< the new value, NaN without finite values
};

/// \ingroup HF_selection
/// gives the top `percent` % of the finite values (by count) the largest value below them
/// (truncation of the evaluation, seed 000 §3.1.3).
///
/// With n finite values sorted in decreasing order w_(0) >= w_(1) >= ..., the first
/// `n_top = floor(percent / 100 * n)` of them are replaced by `cap = w_(n_top)`, that is every value
/// is clamped to `min(w, cap)`. `percent = 0` changes nothing; since `percent < 100`, at least one
/// value stays below the cut. NaN values stay NaN. This removes the few spikes that would otherwise
/// dominate `normalize_to_percent()` (seed 000 §4.5 uses 5 % on the lips).
///
/// \param percent in [0, 100); other values, NaN included, throw `Invalid_input`
template <class TriangleMesh, class VertexScalarMap>
Truncation truncate_top_percent(const TriangleMesh& tm, VertexScalarMap values, double percent)
{
  using Scalar = typename boost::property_traits<VertexScalarMap>::value_type;
  if(!(percent >= 0 && percent < 100))
    throw Invalid_input("truncate_top_percent: the percentage must be in [0, 100), got " + std::to_string(percent));
  std::vector<double> finite;
  for(auto v : vertices(tm)) {
    const double w = get(values, v);
    if(std::isfinite(w)) finite.push_back(w);
  }
  Truncation result;
  if(finite.empty()) return result;
  result.n_top = static_cast<std::size_t>(std::floor(percent / 100.0 * static_cast<double>(finite.size())));
  // n_top < finite.size() because percent < 100, so the cap is an existing value
  std::nth_element(finite.begin(), finite.begin() + result.n_top, finite.end(), std::greater<double>());
  result.cap = finite[result.n_top];
  for(auto v : vertices(tm)) {
    const double w = get(values, v);
    if(std::isfinite(w) && w > result.cap) {
      put(values, v, static_cast<Scalar>(result.cap));
      ++result.n_changed;
    }
  }
  return result;
}

namespace internal {
/// a subset "map" that contains every vertex, so that the subset overloads have one implementation.
struct All_vertices_subset {
  template <class Key>
  friend bool get(All_vertices_subset, const Key&) { return true; }
};
} // namespace internal

/// \ingroup HF_selection
/// returns the mean of the finite values at the vertices where `subset` is true (NaN if there is none);
/// it is the automatic threshold of seed 000 §3.3 ("the minimal threshold is an average of evaluations").
///
/// \tparam VertexSubsetMap a `ReadablePropertyMap`, vertex_descriptor -> `bool` (or an integer, non-zero = in)
template <class TriangleMesh, class VertexScalarMap, class VertexSubsetMap>
double average_of_finite(const TriangleMesh& tm, VertexScalarMap values, VertexSubsetMap subset)
{
  double sum = 0;
  std::size_t n = 0;
  for(auto v : vertices(tm)) {
    if(!static_cast<bool>(get(subset, v))) continue;
    const double w = get(values, v);
    if(!std::isfinite(w)) continue;
    sum += w;
    ++n;
  }
  return n > 0 ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

/// \ingroup HF_selection
/// returns the mean of the finite values over all vertices (NaN if there is none).
template <class TriangleMesh, class VertexScalarMap>
double average_of_finite(const TriangleMesh& tm, VertexScalarMap values)
{
  return average_of_finite(tm, values, internal::All_vertices_subset());
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_VERTEX_EVALUATION_H
