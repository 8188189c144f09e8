// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_AREA_FEATURES_H
#define CGAL_HEAD_FEATURES_AREA_FEATURES_H

// Automatic feature detection per important area (seed 000 §4.5): each area of the head gets the
// evaluation that works best there, thresholded by its own average. The estimators themselves run
// elsewhere (the registry in src/ for the tools, any estimator for library users); this header
// takes one evaluation per area group and does the per-area truncation, thresholding and morphology.

#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/head/area_separation.h>
#include <CGAL_Head_features/selection/selection_morphology.h>
#include <CGAL_Head_features/selection/vertex_evaluation.h>
#include <CGAL_Head_features/selection/vertex_selection.h>

#include <CGAL/boost/graph/properties.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_head
/// the groups of `Head_area` labels that share one feature recipe (both eyes, both ears).
enum class Feature_area { eyes, ears, lips, nose };
constexpr int number_of_feature_areas = 4;

/// \ingroup HF_head
/// every feature area, in declaration order.
inline constexpr std::array<Feature_area, number_of_feature_areas> all_feature_areas{
    Feature_area::eyes, Feature_area::ears, Feature_area::lips, Feature_area::nose};

/// \ingroup HF_head
/// returns "eyes", "ears", "lips" or "nose".
inline const char* feature_area_name(Feature_area group)
{
  switch(group) {
  case Feature_area::eyes: return "eyes";
  case Feature_area::ears: return "ears";
  case Feature_area::lips: return "lips";
  case Feature_area::nose: return "nose";
  }
  return "unknown";
}

/// \ingroup HF_head
/// returns the feature area called `name`; throws `Invalid_input` naming the valid names otherwise.
inline Feature_area parse_feature_area(std::string_view name)
{
  for(Feature_area group : all_feature_areas)
    if(name == feature_area_name(group)) return group;
  throw Invalid_input("unknown area \"" + std::string(name) + "\"; expected one of: eyes, ears, lips, nose");
}

/// \ingroup HF_head
/// returns the group of a `Head_area` label; false for `no_area` and invalid labels.
inline bool feature_area_of(int head_area, Feature_area& group)
{
  switch(head_area) {
  case right_eye: case left_eye: group = Feature_area::eyes; return true;
  case right_ear: case left_ear: group = Feature_area::ears; return true;
  case lips: group = Feature_area::lips; return true;
  case nose: group = Feature_area::nose; return true;
  default: return false;
  }
}

/// \ingroup HF_head
/// how the features of one area group are found: evaluation, truncation, threshold, morphology.
struct Area_feature_recipe {
  std::string method = "meyer";                   ///< an estimator of the registry ("meyer", "mls", "jet", ...)
  std::map<std::string, std::string> parameters;  ///< the estimator's "key" -> "value" parameters
  Quantity quantity = Quantity::mean;
  /// the top `truncate_percent` % of the area's values are clamped to the next value below them
  /// before thresholding (`truncate_top_percent()`, seed 000 §3.1.3); in [0, 100).
  double truncate_percent = 0;
  /// statistics of the relative modes (average, percentile, z-score) are taken within each area.
  Threshold threshold = Threshold::average();
  /// applied to each area's features; growth is cut back to the area.
  std::vector<Morphology_op> ops;

  friend bool operator==(const Area_feature_recipe& a, const Area_feature_recipe& b)
  {
    return a.method == b.method && a.parameters == b.parameters && a.quantity == b.quantity &&
           a.truncate_percent == b.truncate_percent && a.threshold.mode == b.threshold.mode &&
           a.threshold.lower == b.threshold.lower && a.threshold.upper == b.threshold.upper && a.ops == b.ops;
  }
  friend bool operator!=(const Area_feature_recipe& a, const Area_feature_recipe& b) { return !(a == b); }
};

/// \ingroup HF_head
/// one recipe per feature area; the default is the automatic detection of seed 000 §4.5: eyes by
/// k_max from MLS, ears by H from MLS, lips by Meyer's H with the top 5 % truncated, the nose by
/// Meyer's k_max, each thresholded at the average of its evaluation within the area.
struct Area_feature_configuration {
  std::array<Area_feature_recipe, number_of_feature_areas> recipes = seed_recipes();

  Area_feature_recipe& recipe(Feature_area group) { return recipes[std::size_t(group)]; }
  const Area_feature_recipe& recipe(Feature_area group) const { return recipes[std::size_t(group)]; }

  static std::array<Area_feature_recipe, number_of_feature_areas> seed_recipes()
  {
    std::array<Area_feature_recipe, number_of_feature_areas> r;
    r[std::size_t(Feature_area::eyes)].method = "mls";
    r[std::size_t(Feature_area::eyes)].quantity = Quantity::kmax;
    r[std::size_t(Feature_area::ears)].method = "mls";
    r[std::size_t(Feature_area::ears)].quantity = Quantity::mean;
    r[std::size_t(Feature_area::lips)].method = "meyer";
    r[std::size_t(Feature_area::lips)].quantity = Quantity::mean;
    r[std::size_t(Feature_area::lips)].truncate_percent = 5;
    r[std::size_t(Feature_area::nose)].method = "meyer";
    r[std::size_t(Feature_area::nose)].quantity = Quantity::kmax;
    return r;
  }

  friend bool operator==(const Area_feature_configuration& a, const Area_feature_configuration& b)
  {
    return a.recipes == b.recipes;
  }
};

/// \ingroup HF_head
/// what `select_area_features()` did in one `Head_area`.
struct Area_feature_result {
  std::size_t n_vertices = 0;     ///< vertices labelled with the area
  std::size_t n_evaluated = 0;    ///< ... with a finite evaluation
  Truncation truncation;          ///< within the area's finite values
  /// the interval the (truncated) evaluation had to lie in; NaN when the area has no finite value
  double threshold_lower = std::numeric_limits<double>::quiet_NaN();
  double threshold_upper = std::numeric_limits<double>::quiet_NaN();
  std::size_t n_thresholded = 0;  ///< features before the morphology
  std::size_t n_features = 0;     ///< features after the morphology
};

/// \ingroup HF_head
/// what `detect_area_features()` did, indexed by `Head_area` (`no_area` stays empty).
struct Area_feature_report {
  std::array<Area_feature_result, number_of_head_areas> areas{};
  std::size_t n_features = 0;
};

/// \ingroup HF_head
/// finds the features of the `Head_area` `area` (seed 000 §4.5): the area's finite values of
/// `evaluation` are truncated by `recipe.truncate_percent` (`truncate_top_percent()` over the
/// area's values only), thresholded by `recipe.threshold` with its statistics taken over the area
/// (`select_vertices()`), and changed by `recipe.ops`, whose result is intersected with the area
/// so that a dilation never claims vertices of another area.
///
/// Only the vertices labelled `area` are written, so calls for different areas compose into one
/// mask: `features` gets true / false, `used_evaluation` the truncated value (NaN where unknown).
/// `recipe.method`, `parameters` and `quantity` are not used here: they say how `evaluation` was made.
///
/// \tparam VertexAreaMap a `ReadablePropertyMap`, vertex -> integer `Head_area` label
/// \tparam VertexScalarMap a `ReadablePropertyMap`, vertex -> floating point (NaN = unknown)
/// \tparam VertexFeatureMap a `WritablePropertyMap`, vertex -> `bool` or an integer type
/// \tparam VertexUsedMap a `WritablePropertyMap`, vertex -> floating point
/// \throws Invalid_input for a truncation outside [0, 100) or an invalid threshold
template <class TriangleMesh, class VertexAreaMap, class VertexScalarMap, class VertexFeatureMap, class VertexUsedMap>
Area_feature_result select_area_features(const TriangleMesh& tm, VertexAreaMap areas, int area, VertexScalarMap evaluation,
                                         const Area_feature_recipe& recipe, VertexFeatureMap features,
                                         VertexUsedMap used_evaluation)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using Used = typename boost::property_traits<VertexUsedMap>::value_type;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  internal::check_threshold(recipe.threshold);

  // NaN outside the area lets the whole-mesh truncation and threshold statistics see the area only
  auto values = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  auto in_area = get(CGAL::dynamic_vertex_property_t<bool>(), tm);
  Area_feature_result result;
  for(vertex_descriptor v : vertices(tm)) {
    const bool inside = int(get(areas, v)) == area;
    put(in_area, v, inside);
    const double w = inside ? double(get(evaluation, v)) : nan;
    put(values, v, std::isfinite(w) ? w : nan);
    result.n_vertices += inside ? 1 : 0;
    result.n_evaluated += std::isfinite(w) ? 1 : 0;
  }
  result.truncation = truncate_top_percent(tm, values, recipe.truncate_percent);
  const auto bounds = internal::threshold_bounds(tm, values, recipe.threshold, in_area);
  result.threshold_lower = bounds.first;
  result.threshold_upper = bounds.second;

  auto selected = get(CGAL::dynamic_vertex_property_t<bool>(), tm);
  result.n_thresholded = select_vertices(tm, values, recipe.threshold, selected, in_area);
  if(!recipe.ops.empty()) apply_morphology(tm, selected, recipe.ops);
  for(vertex_descriptor v : vertices(tm)) {
    if(!get(in_area, v)) continue;
    const bool feature = get(selected, v);
    put(features, v, feature);
    put(used_evaluation, v, static_cast<Used>(get(values, v)));
    result.n_features += feature ? 1 : 0;
  }
  return result;
}

/// \ingroup HF_head
/// finds the features of every eye, ear, lips and nose area with the recipe of its group
/// (`select_area_features()` per `Head_area`, seed 000 §4.5); vertices of no area get `false` and NaN.
///
/// \param evaluation_of a callable `Feature_area -> VertexScalarMap`: the evaluation of that group's
///        recipe (several groups may return the same map when their recipes share it)
template <class TriangleMesh, class VertexAreaMap, class EvaluationOf, class VertexFeatureMap, class VertexUsedMap>
Area_feature_report detect_area_features(const TriangleMesh& tm, VertexAreaMap areas,
                                         const Area_feature_configuration& configuration, EvaluationOf evaluation_of,
                                         VertexFeatureMap features, VertexUsedMap used_evaluation)
{
  using Used = typename boost::property_traits<VertexUsedMap>::value_type;
  for(auto v : vertices(tm)) {
    put(features, v, false);
    put(used_evaluation, v, static_cast<Used>(std::numeric_limits<double>::quiet_NaN()));
  }
  Area_feature_report report;
  for(int area = 1; area < number_of_head_areas; ++area) {
    Feature_area group = Feature_area::eyes;
    if(!feature_area_of(area, group)) continue;
    report.areas[std::size_t(area)] = select_area_features(tm, areas, area, evaluation_of(group),
                                                           configuration.recipe(group), features, used_evaluation);
    report.n_features += report.areas[std::size_t(area)].n_features;
  }
  return report;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_AREA_FEATURES_H
