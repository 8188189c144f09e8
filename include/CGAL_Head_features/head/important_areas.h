// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_IMPORTANT_AREAS_H
#define CGAL_HEAD_FEATURES_IMPORTANT_AREAS_H

// Important areas of a head (seed 000 §3.3, §4.4): the parts that hold the eyes, ears, nose and
// lips, found by thresholding the mean curvature at its average and cleaning the selection with
// k-ring morphology (close, open, close, dilate).

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>
#include <CGAL_Head_features/selection/selection_morphology.h>
#include <CGAL_Head_features/selection/vertex_evaluation.h>
#include <CGAL_Head_features/selection/vertex_regions.h>
#include <CGAL_Head_features/selection/vertex_selection.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_head
/// how `detect_important_areas()` chooses the ring count k of its morphology.
enum class Area_neighbourhood {
  automatic,   ///< `seed_table` inside the seed's tested range (`seed_range_min`-`seed_range_max` vertices) unless its areas form one component, `radius` otherwise
  seed_table,  ///< seed 000 §3.3: N <= 13,000 -> 5; N <= 20,000 -> 10; N > 20,000 -> 15
  radius       ///< k = round(radius * head size / mean edge length): the same surface distance at every resolution
};

/// \ingroup HF_head
/// which threshold `detect_important_areas()` applies to the evaluation.
enum class Area_mode {
  automatic,  ///< `seed`, unless its average threshold keeps more than `seed_max_share` of the vertices: then `detailed`
  seed,       ///< seed 000 §3.3 exactly: the vertex evaluation at or above its average
  detailed    ///< the evaluation averaged over `detailed_smoothing_rings` rings, at or above its (1 - `detailed_share`) quantile
};

/// \ingroup HF_head
/// returns "automatic", "seed" or "detailed".
inline const char* area_mode_name(Area_mode mode)
{
  return mode == Area_mode::seed ? "seed" : mode == Area_mode::detailed ? "detailed" : "automatic";
}

/// \ingroup HF_head
/// options of `detect_important_areas()`; with `mode = Area_mode::seed` they are the seed's recipe.
struct Important_area_options {
  Area_mode mode = Area_mode::automatic;
  /// the share of vertices the seed's average threshold may keep before `automatic` calls the
  /// head "detailed": a seed-like sculpted head stays well below it; a scan with hair and wrinkles
  /// lies far above it, and the areas then merge into one component (measured: doc/head_pipeline.md).
  double seed_max_share = 0.25;
  /// the share of vertices the detailed threshold keeps (what the seed's average keeps on the
  /// seed-like head, 14 %, rounded up).
  double detailed_share = 0.15;
  /// rings of the averaging of the detailed mode; 0 derives them from `detailed_smoothing_radius`.
  /// The averaging turns single-vertex spikes of fine detail (hair strands, wrinkles) into low
  /// values, while feature-scale curvature (eyes, ears, lips) survives it.
  unsigned detailed_smoothing_rings = 0;
  /// the radius of that averaging as a fraction of `head_scale`: the 2 rings it was tuned with on a
  /// head with hair (mean edge 0.050 head sizes), so that a finer copy of the head averages
  /// over the same surface patch rather than over a smaller one.
  double detailed_smoothing_radius = 0.10;
  /// whether the detailed share is a share of the surface area rather than of the vertices. Off:
  /// on an unevenly sampled head with hair it merged all areas into one component.
  bool share_of_area = false;
  Area_neighbourhood neighbourhood = Area_neighbourhood::automatic;
  /// an explicit k for the close/open/close steps; 0 derives it from `neighbourhood`.
  unsigned k = 0;
  /// the radius of `Area_neighbourhood::radius`, as a fraction of `head_scale`: what the seed's
  /// k = 5 means on the sculpted head it was tested on (5 mean edges = 0.166 head sizes), so both
  /// rules agree where the seed tested its table. A smaller radius finds "ears" away from the real ones
  /// on a coarser copy; a larger one merges the areas of a finer copy of a head with hair (measured:
  /// doc/head_pipeline.md).
  double radius = 0.17;
  /// with the radius rule, `automatic` in its seed mode keeps this share of the surface instead of the
  /// vertices at or above their average, which depends on where the mesh is finer (0, or the mode
  /// `seed` asked for explicitly, keeps the average): on a sculpted head whose small triangles sit on
  /// its detail the average keeps a far smaller share of the surface than of the vertices, and one that
  /// changes from copy to copy. 0.08 lies inside the ranges of shares that did best on its finer and
  /// coarser copies (measured: doc/head_pipeline.md).
  double radius_surface_share = 0.08;
  /// vertex counts where `automatic` keeps the seed's table: its k = 5 row, the only one whose
  /// radius agrees with the 0.17 head sizes above (5 rings of 0.033-0.050 head sizes on the 8k-13k
  /// sample heads; the table's 10 and 15 rings at 1.2x and 1.5x finer edges reach 1.6-2x farther).
  /// Below it, a 13k head remeshed to 6.9k kept k = 5 with 1.4x longer edges and its areas merged.
  /// Inside it the table is kept only when its areas form more than one component: on an evenly
  /// remeshed copy of a sculpted head the seed's average keeps a larger share, and the whole head merged
  /// into one.
  std::size_t seed_range_min = 8000, seed_range_max = 13000;
  /// the seed's final dilation; the user may turn it off or choose its k (0: the same k).
  bool final_dilation = true;
  unsigned final_dilation_k = 0;
  /// the evaluated quantity. The seed's mean curvature of §3.1.1 is unsigned (|Kvec| / 2, "unlike
  /// [MLS], now we can get also negative values"), so the default is `abs_mean`.
  Quantity quantity = Quantity::abs_mean;
};

/// \ingroup HF_head
/// what `detect_important_areas()` did.
struct Important_area_report {
  Area_mode mode = Area_mode::seed;  ///< the mode that ran (never `automatic`)
  double seed_share = 0;             ///< share of vertices at or above the average of the raw evaluation
  double seed_surface_share = 0;     ///< share of the surface (barycentric vertex areas) at or above it
  unsigned k = 0;                 ///< ring count of close/open/close
  unsigned final_dilation_k = 0;  ///< 0 when the dilation was off
  unsigned smoothing_rings = 0;   ///< rings of the detailed mode's averaging (0 in the seed mode)
  std::string k_rule;             ///< "explicit", "seed_table" or "radius"
  bool seed_table_merged = false; ///< the automatic rule ran the seed's table, got one component and took the radius rule
  double mean_edge_length = 0;
  double threshold = 0;           ///< the threshold applied to the (seed: raw, detailed: averaged) evaluation
  std::size_t n_evaluated = 0;    ///< vertices with a finite evaluation
  std::size_t n_thresholded = 0;  ///< vertices at or above the average
  std::size_t n_selected = 0;     ///< after the morphology
};

/// \ingroup HF_head
/// returns the seed's ring count for a head of `n_vertices` vertices (seed 000 §3.3).
inline unsigned seed_neighbourhood_k(std::size_t n_vertices)
{
  if(n_vertices <= 13000) return 5;
  if(n_vertices <= 20000) return 10;
  return 15;
}

/// \ingroup HF_head
/// returns the mean edge length of `tm`.
template <class TriangleMesh, class VertexPointMap>
double mean_edge_length(const TriangleMesh& tm, VertexPointMap vpm)
{
  double sum = 0;
  std::size_t n = 0;
  for(auto e : edges(tm)) {
    sum += (internal::to_eigen(get(vpm, source(e, tm))) - internal::to_eigen(get(vpm, target(e, tm)))).norm();
    ++n;
  }
  return n ? sum / double(n) : 0;
}

namespace internal {

// the average of the finite values over the k-ring of each vertex (breadth-first over edges)
template <class TriangleMesh, class VertexScalarMap, class VertexOutputMap>
void average_over_rings(const TriangleMesh& tm, VertexScalarMap values, unsigned rings, VertexOutputMap averaged)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  auto stamp = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  for(vertex_descriptor v : vertices(tm)) put(stamp, v, 0);
  std::size_t visit = 0;
  std::vector<vertex_descriptor> frontier, next;
  for(vertex_descriptor v : vertices(tm)) {
    ++visit;
    frontier.assign(1, v);
    put(stamp, v, visit);
    double sum = 0;
    std::size_t count = 0;
    for(unsigned ring = 0;; ++ring) {
      for(vertex_descriptor u : frontier)
        if(const double x = get(values, u); std::isfinite(x)) sum += x, ++count;
      if(ring == rings) break;
      next.clear();
      for(vertex_descriptor u : frontier) {
        if(halfedge(u, tm) == boost::graph_traits<TriangleMesh>::null_halfedge()) continue;
        for(auto h : CGAL::halfedges_around_target(halfedge(u, tm), tm)) {
          const vertex_descriptor w = source(h, tm);
          if(get(stamp, w) != visit) put(stamp, w, visit), next.push_back(w);
        }
      }
      frontier.swap(next);
    }
    put(averaged, v, count ? sum / double(count) : std::numeric_limits<double>::quiet_NaN());
  }
}

// the value above which the finite values of `share` of the vertices lie
template <class TriangleMesh, class VertexScalarMap>
double upper_quantile(const TriangleMesh& tm, VertexScalarMap values, double share)
{
  std::vector<double> finite;
  for(auto v : vertices(tm))
    if(const double x = get(values, v); std::isfinite(x)) finite.push_back(x);
  const std::size_t rank = std::min(finite.size() - 1, std::size_t(double(finite.size()) * (1 - share)));
  std::nth_element(finite.begin(), finite.begin() + std::ptrdiff_t(rank), finite.end());
  return finite[rank];
}

// the area a vertex stands for: a third of each of its faces'
template <class TriangleMesh, class VertexPointMap>
auto barycentric_vertex_areas(const TriangleMesh& tm, VertexPointMap vpm)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  auto area = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  for(vertex_descriptor v : vertices(tm)) put(area, v, 0.0);
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const vertex_descriptor a = source(h, tm), b = target(h, tm), c = target(next(h, tm), tm);
    const Eigen::Vector3d pa = to_eigen(get(vpm, a));
    const double third = (to_eigen(get(vpm, b)) - pa).cross(to_eigen(get(vpm, c)) - pa).norm() / 6;
    for(vertex_descriptor v : {a, b, c}) put(area, v, get(area, v) + third);
  }
  return area;
}

// the value above which `share` of the surface lies, each vertex standing for its `area`: unlike a
// share of vertices, it does not change where the mesh is finer or coarser
template <class TriangleMesh, class VertexAreaMap, class VertexScalarMap>
double upper_quantile_of_area(const TriangleMesh& tm, const VertexAreaMap& area, VertexScalarMap values, double share)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  std::vector<std::pair<double, double>> weighted;  // value, area
  double total = 0;
  for(vertex_descriptor v : vertices(tm))
    if(const double x = get(values, v); std::isfinite(x)) weighted.emplace_back(x, get(area, v)), total += get(area, v);
  std::sort(weighted.begin(), weighted.end(), [](const auto& l, const auto& r) { return l.first > r.first; });
  double above = 0;
  for(const auto& [x, a] : weighted)
    if((above += a) >= share * total) return x;
  return weighted.back().first;
}

// ... with the barycentric vertex areas
template <class TriangleMesh, class VertexPointMap, class VertexScalarMap>
double area_weighted_upper_quantile(const TriangleMesh& tm, VertexPointMap vpm, VertexScalarMap values, double share)
{
  return upper_quantile_of_area(tm, barycentric_vertex_areas(tm, vpm), values, share);
}

} // namespace internal

/// \ingroup HF_head
/// selects the important areas of a head (seed 000 §3.3): evaluates `options.quantity` from the
/// curvature estimates (the seed uses Meyer's, `compute_meyer_curvatures()`), keeps the vertices
/// at or above the average of the evaluations (`Area_mode::seed`) or, on detailed heads, the
/// top `detailed_share` of the evaluation averaged over `detailed_smoothing_radius` (`Area_mode::detailed`), and applies
/// close^k, open^k, close^k and, unless turned off, dilate^k' (k' = `final_dilation_k` or k). `head_scale` is the length
/// the radii are relative to (`Head_frame::scale`).
///
/// \tparam VertexCurvatureMap a `ReadablePropertyMap`, vertex -> `Curvature_estimate<GT>`
/// \tparam VertexSelectionMap a `ReadWritePropertyMap`, vertex -> `bool` or an integer type
template <class TriangleMesh, class VertexCurvatureMap, class VertexSelectionMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Important_area_report detect_important_areas(const TriangleMesh& tm, VertexCurvatureMap curvatures,
                                             double head_scale, VertexSelectionMap selection,
                                             const Important_area_options& options = {},
                                             const NamedParameters& np = CGAL::parameters::default_values())
{
  if(!(head_scale > 0) || !std::isfinite(head_scale))
    throw Invalid_input("detect_important_areas: the head scale must be a positive length");
  if(!(options.radius > 0)) throw Invalid_input("detect_important_areas: the radius must be positive");
  using Geometry = internal::Mesh_geometry<TriangleMesh, NamedParameters>;
  const auto vpm = Geometry::vertex_point_map(tm, np);

  Important_area_report report;
  report.mean_edge_length = mean_edge_length(tm, vpm);
  const double edge = std::max(report.mean_edge_length, 1e-300);
  auto rings_of = [&](double radius) { return static_cast<unsigned>(std::clamp(std::lround(radius * head_scale / edge), 1L, 200L)); };

  auto values = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  report.n_evaluated = evaluate_quantity(tm, curvatures, options.quantity, values);
  if(report.n_evaluated == 0) throw Invalid_input("detect_important_areas: no vertex has a valid curvature estimate");
  // the average stays a vertex average even where it depends on the sampling: weighted by area
  // (the surface mean), it kept far more of a sculpted head whose small triangles sit on its detail,
  // and the head turned "detailed" with no eye, nose or ear area left
  report.threshold = average_of_finite(tm, values);
  report.n_thresholded = select_vertices(tm, values, Threshold::average(), selection);
  report.seed_share = double(report.n_thresholded) / double(report.n_evaluated);
  const auto area = internal::barycentric_vertex_areas(tm, vpm);
  {
    double above = 0, total = 0;
    for(auto v : vertices(tm))
      if(std::isfinite(get(values, v))) total += get(area, v), above += get(values, v) >= report.threshold ? get(area, v) : 0.0;
    report.seed_surface_share = total > 0 ? above / total : 0;
  }
  report.mode = options.mode == Area_mode::automatic ? (report.seed_share > options.seed_max_share ? Area_mode::detailed : Area_mode::seed)
                                                     : options.mode;

  const std::size_t n = vertices(tm).size();
  const bool in_seed_range = n >= options.seed_range_min && n <= options.seed_range_max;
  const double average = report.threshold;
  bool selection_is_average = true;  // `selection` holds the average threshold's vertices
  auto select_and_close = [&](bool seed_table) {
    if(options.k > 0) {
      report.k = options.k;
      report.k_rule = "explicit";
    } else if(seed_table) {
      report.k = seed_neighbourhood_k(n);
      report.k_rule = "seed_table";
    } else {
      report.k = rings_of(options.radius);
      report.k_rule = "radius";
    }
    report.threshold = average;
    if(options.mode == Area_mode::automatic && report.mode == Area_mode::seed && report.k_rule == "radius" &&
       options.radius_surface_share > 0)
      report.threshold = internal::upper_quantile_of_area(tm, area, values, options.radius_surface_share);
    if(report.threshold != average || !selection_is_average)
      report.n_thresholded = select_vertices(tm, values, Threshold::at_least(report.threshold), selection);
    selection_is_average = false;
    report.final_dilation_k = options.final_dilation ? (options.final_dilation_k ? options.final_dilation_k : report.k) : 0;

    if(report.mode == Area_mode::detailed) {
      if(!(options.detailed_share > 0 && options.detailed_share < 1))
        throw Invalid_input("detect_important_areas: the detailed share must lie in (0, 1)");
      if(!(options.detailed_smoothing_radius > 0)) throw Invalid_input("detect_important_areas: the smoothing radius must be positive");
      report.smoothing_rings = options.detailed_smoothing_rings ? options.detailed_smoothing_rings : rings_of(options.detailed_smoothing_radius);
      auto smoothed = get(CGAL::dynamic_vertex_property_t<double>(), tm);
      internal::average_over_rings(tm, values, report.smoothing_rings, smoothed);
      report.threshold = options.share_of_area ? internal::upper_quantile_of_area(tm, area, smoothed, options.detailed_share)
                                               : internal::upper_quantile(tm, smoothed, options.detailed_share);
      report.n_thresholded = select_vertices(tm, smoothed, Threshold::at_least(report.threshold), selection);
    }

    const std::vector<Morphology_op> ops{{Morphology_kind::close, report.k},
                                         {Morphology_kind::open, report.k},
                                         {Morphology_kind::close, report.k}};
    report.n_selected = apply_morphology(tm, selection, ops);
    if(report.final_dilation_k > 0) report.n_selected = dilate_vertex_selection(tm, selection, report.final_dilation_k);
  };
  const bool automatic_table = options.k == 0 && options.neighbourhood == Area_neighbourhood::automatic && in_seed_range;
  select_and_close(options.neighbourhood == Area_neighbourhood::seed_table || automatic_table);
  if(automatic_table) {
    auto regions = get(CGAL::dynamic_vertex_property_t<std::int32_t>(), tm);
    if(label_vertex_regions(tm, selection, regions) == 1) {
      report.seed_table_merged = true;
      select_and_close(false);
    }
  }
  return report;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_IMPORTANT_AREAS_H
