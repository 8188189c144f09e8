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
#include <CGAL_Head_features/selection/vertex_selection.h>

#include <CGAL/boost/graph/properties.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_head
/// how `detect_important_areas()` chooses the ring count k of its morphology.
enum class Area_neighbourhood {
  automatic,   ///< `seed_table` inside the seed's tested range of vertex counts, `radius` outside it
  seed_table,  ///< seed 000 §3.3: N <= 13,000 -> 5; N <= 20,000 -> 10; N > 20,000 -> 15
  radius       ///< k = round(radius / mean edge length), the radius a fraction of the head size
};

/// \ingroup HF_head
/// options of `detect_important_areas()`; the defaults are the seed's recipe.
struct Important_area_options {
  Area_neighbourhood neighbourhood = Area_neighbourhood::automatic;
  /// an explicit k for the close/open/close steps; 0 derives it from `neighbourhood`.
  unsigned k = 0;
  /// the radius of `Area_neighbourhood::radius`, as a fraction of `head_scale`. The default is
  /// what the seed's k = 5 means on its 13k-vertex head (5 mean edges = 0.166 head sizes on
  /// mannequin-devil.off), so both rules agree where the seed tested its table.
  double radius = 0.17;
  /// vertex counts where the seed's table was tested (its models were 10k-25k-vertex identikit
  /// heads); outside them `automatic` uses the radius rule.
  std::size_t seed_range_min = 5000, seed_range_max = 30000;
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
  unsigned k = 0;                 ///< ring count of close/open/close
  unsigned final_dilation_k = 0;  ///< 0 when the dilation was off
  std::string k_rule;             ///< "explicit", "seed_table" or "radius"
  double mean_edge_length = 0;
  double threshold = 0;           ///< the average of the evaluations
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

/// \ingroup HF_head
/// selects the important areas of a head (seed 000 §3.3): evaluates `options.quantity` from the
/// curvature estimates (the seed uses Meyer's, `compute_meyer_curvatures()`), keeps the vertices
/// at or above the average of the evaluations, and applies close^k, open^k, close^k and, unless
/// turned off, dilate^k' (k' = `final_dilation_k` or k). `head_scale` is the length the radius
/// rule is relative to (`Head_frame::scale`).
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
  const std::size_t n = vertices(tm).size();
  const bool in_seed_range = n >= options.seed_range_min && n <= options.seed_range_max;
  if(options.k > 0) {
    report.k = options.k;
    report.k_rule = "explicit";
  } else if(options.neighbourhood == Area_neighbourhood::seed_table ||
            (options.neighbourhood == Area_neighbourhood::automatic && in_seed_range)) {
    report.k = seed_neighbourhood_k(n);
    report.k_rule = "seed_table";
  } else {
    const double rings = options.radius * head_scale / std::max(report.mean_edge_length, 1e-300);
    report.k = static_cast<unsigned>(std::clamp(std::lround(rings), 1L, 200L));
    report.k_rule = "radius";
  }
  report.final_dilation_k = options.final_dilation ? (options.final_dilation_k ? options.final_dilation_k : report.k) : 0;

  auto values = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  report.n_evaluated = evaluate_quantity(tm, curvatures, options.quantity, values);
  if(report.n_evaluated == 0) throw Invalid_input("detect_important_areas: no vertex has a valid curvature estimate");
  report.threshold = average_of_finite(tm, values);
  report.n_thresholded = select_vertices(tm, values, Threshold::average(), selection);

  const std::vector<Morphology_op> ops{{Morphology_kind::close, report.k},
                                       {Morphology_kind::open, report.k},
                                       {Morphology_kind::close, report.k}};
  report.n_selected = apply_morphology(tm, selection, ops);
  if(report.final_dilation_k > 0) report.n_selected = dilate_vertex_selection(tm, selection, report.final_dilation_k);
  return report;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_IMPORTANT_AREAS_H
