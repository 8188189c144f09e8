// Error statistics of an estimate against exact curvature, over chosen vertices.
#ifndef CGAL_HEAD_FEATURES_TEST_SUPPORT_CURVATURE_ERRORS_H
#define CGAL_HEAD_FEATURES_TEST_SUPPORT_CURVATURE_ERRORS_H

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace hf_test {

struct Error_summary {
  double median = 0, p95 = 0, max = 0, l1 = 0;  // absolute errors; l1 = sum|e| / sum|true|
  std::size_t n = 0, n_invalid = 0;
};

inline double percentile(std::vector<double> v, double p)
{
  if(v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(p / 100.0 * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

/// vertices that are not on the border and have no border neighbour (the seed's exclusion).
template <class Mesh>
std::vector<bool> interior_vertices(const Mesh& mesh)
{
  std::vector<bool> keep(num_vertices(mesh), true);
  for(auto v : vertices(mesh))
    if(CGAL::is_border(v, mesh)) {
      keep[v.idx()] = false;
      for(auto w : CGAL::vertices_around_target(v, mesh)) keep[w.idx()] = false;
    }
  return keep;
}

/// error of `field(estimate)` against `field(exact)` over the vertices with keep[v] = true.
template <class Mesh, class Map>
Error_summary curvature_error(const Mesh& mesh, const Map& estimates,
                              const std::vector<CGAL_Head_features::study::Exact_curvature>& exact,
                              const std::vector<bool>& keep,
                              const std::function<double(double, double, double, double)>& pick)
{
  Error_summary s;
  std::vector<double> errors;
  double sum_true = 0, sum_err = 0;
  for(auto v : vertices(mesh)) {
    if(!keep[v.idx()]) continue;
    const auto& e = estimates[v];
    if(!e.is_valid()) { ++s.n_invalid; continue; }
    const auto& x = exact[v.idx()];
    const double est = pick(e.k1, e.k2, e.mean, e.gauss), tru = pick(x.k1, x.k2, x.mean, x.gauss);
    const double err = std::abs(est - tru);
    errors.push_back(err);
    sum_err += err;
    sum_true += std::abs(tru);
  }
  s.n = errors.size();
  if(!errors.empty()) {
    s.median = percentile(errors, 50);
    s.p95 = percentile(errors, 95);
    s.max = *std::max_element(errors.begin(), errors.end());
    s.l1 = sum_true > 0 ? sum_err / sum_true : sum_err;
  }
  return s;
}

inline double pick_mean(double, double, double h, double) { return h; }
inline double pick_gauss(double, double, double, double k) { return k; }
inline double pick_k1(double k1, double, double, double) { return k1; }
inline double pick_k2(double, double k2, double, double) { return k2; }

template <class Mesh>
double mean_edge_length(const Mesh& mesh)
{
  double sum = 0;
  std::size_t n = 0;
  for(auto e : edges(mesh)) {
    sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(source(e, mesh)), mesh.point(target(e, mesh)))));
    ++n;
  }
  return n ? sum / n : 0;
}

} // namespace hf_test

#endif
