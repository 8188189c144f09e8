// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_EYE_FISSURE_H
#define CGAL_HEAD_FEATURES_EYE_FISSURE_H

// The palpebral fissure of a closed or nearly closed eye (no opening in the mesh): the crease
// between the lids is strongly concave across it, so its vertices have a strongly negative
// minimum principal curvature. The crease is looked for in a window placed by the midline
// profile with anthropometric proportions, and its medial and lateral ends are the eye corners.

#include <CGAL_Head_features/curvature/meyer_curvatures.h>
#include <CGAL_Head_features/head/area_separation.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>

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
/// options of `find_eye_fissure()`; lengths are multiples of the nose length L (sellion height
/// above the tip). Farkas ("Anthropometry of the Head and Face", 1994) gives an intercanthal
/// width of ~0.6-0.65 L, a biocular width of ~1.8 L and an eye fissure ~0.6 L wide, at about
/// the sellion's height; the sample heads measure 0.37-0.45 L (inner) and 1.0-1.16 L (outer)
/// from the midline, the corners 0.06-0.28 L below the sellion.
struct Eye_fissure_options {
  double window_medial = 0.3;        ///< the window starts this far from the midline, at half the intercanthal width (the nose's side wall is concave too; measured: 0.3 brings the inner corners 1-3 % IOD closer than 0.25)
  double window_lateral = 1.4;       ///< ... and ends this far from it
  double window_above_root = 0.3;    ///< ... from this far above the nose root
  double window_below_root = 0.6;    ///< ... down to this far below it
  double window_depth = 1.2;         ///< ... and at most this far behind the nose tip
  /// a crease vertex has k2 <= -crease_factor x the window's mean |H| (measured: 1.5 keeps the
  /// fissure of a sculpted head and of a smooth face-only mesh whole without merging it with the brow).
  double crease_factor = 1.5;
  /// the search starts at this factor and lowers it by `crease_factor_step` down to `crease_factor`,
  /// so the fissure is the most concave plausible crease: a low factor lets the crease run on past the
  /// outer canthus on a sculpted head, while a smooth face-only mesh may have a plausible crease only at
  /// the lowest factor (measured: doc/head_pipeline.md).
  double strongest_crease_factor = 3.0;
  double crease_factor_step = 0.5;
  /// a factor's crease is only taken when it spans at least this share of the widest plausible crease
  /// at any factor: on a coarse mesh the strongest factor can keep a fragment of the fissure, about half
  /// of it, while running on past the canthus widens the crease by less than a tenth (measured:
  /// doc/head_pipeline.md).
  double min_share_of_widest = 0.75;
  double link_distance = 0.15;       ///< crease vertices closer than this belong to one crease
  /// the corners are the lateral ends of the crease vertices within this height of the crease's
  /// median height (weighted by -k2): half the open eye's fissure height (Farkas: ~10 mm, 0.2 L).
  /// On a coarse face the crease also covers the nose's side wall below the inner canthus: on a smooth
  /// face-only mesh a wider band takes it for the inner corner, a narrower one misses the corner
  /// (measured: doc/head_pipeline.md). The canthal tilt, ~5 degrees, raises the ends of a 0.6 L fissure
  /// only ~0.03 L.
  double band_half_width = 0.1;
  /// the inner corner is the band's crease vertex that minimises its distance from the midline plus
  /// this times its height from the crease's median height: medially the crease can run on down the
  /// nose's side wall, steeper than 1 / 0.15 (about 81 degrees), and the corner is where the fissure
  /// turns into it, not where that run leaves the band. With 0 (the vertex nearest the midline) the
  /// inner corner on a finer copy of a sculpted head lay on that run at the band's lower edge; a smaller
  /// weight leaves it there, a larger one moves the corners of other heads (measured: doc/head_pipeline.md).
  double inner_corner_height_weight = 0.15;
  double min_length = 0.35;          ///< a plausible fissure spans at least this laterally ...
  double max_length = 1.2;           ///< ... and at most this
  double max_slope = 0.6;            ///< |dz / dx| of its end-to-end line (~31 degrees)
};

/// \ingroup HF_head
/// a palpebral fissure: its crease vertices and ends (vertex indices), or why none was found.
struct Eye_fissure {
  std::vector<std::size_t> crease;
  std::size_t inner = Face_profile::no_vertex, outer = Face_profile::no_vertex;
  /// the corners' positions (canonical): the inner one is the vertex `inner`'s; the outer one is where
  /// the crease's threshold is crossed on an edge from `outer` to a neighbour outside the crease,
  /// the crossing farthest from the midline (`outer`'s own position when there is none)
  Eigen::Vector3d inner_point = Eigen::Vector3d::Zero(), outer_point = Eigen::Vector3d::Zero();
  std::string problem;
  bool found() const { return inner != Face_profile::no_vertex && outer != Face_profile::no_vertex; }
};

namespace internal {

// the clusters of `points` (canonical indices) whose members are chained by gaps of at most `link`
inline std::vector<std::vector<std::size_t>> single_linkage_clusters(const std::vector<Eigen::Vector3d>& canonical,
                                                                     const std::vector<std::size_t>& points, double link)
{
  std::vector<char> taken(points.size(), 0);
  std::vector<std::vector<std::size_t>> clusters;
  const double link2 = link * link;
  for(std::size_t s = 0; s < points.size(); ++s) {
    if(taken[s]) continue;
    taken[s] = 1;
    std::vector<std::size_t> members{s};
    for(std::size_t k = 0; k < members.size(); ++k)
      for(std::size_t t = 0; t < points.size(); ++t)
        if(!taken[t] && (canonical[points[members[k]]] - canonical[points[t]]).squaredNorm() <= link2) taken[t] = 1, members.push_back(t);
    for(std::size_t& m : members) m = points[m];
    clusters.push_back(std::move(members));
  }
  return clusters;
}

/// where `values` (per vertex index), linear along the edges, crosses `threshold` on an edge from `v`
/// (at or below it) to a neighbour above it: the crossing with the highest `score` (canonical
/// position -> double), or `v`'s own position when none scores higher; so that a crease's end does
/// not stop up to an edge short with the sampling
template <class TriangleMesh, class Score>
Eigen::Vector3d farthest_threshold_crossing(const TriangleMesh& tm, typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                            const std::vector<Eigen::Vector3d>& canonical, const std::vector<double>& values,
                                            double threshold, const Score& score)
{
  const auto index = get(CGAL::vertex_index, tm);
  const std::size_t i = get(index, v);
  Eigen::Vector3d best = canonical[i];
  for(auto u : CGAL::vertices_around_target(halfedge(v, tm), tm)) {
    const std::size_t j = get(index, u);
    if(!(values[j] > threshold)) continue;
    const Eigen::Vector3d p = canonical[i] + (threshold - values[i]) / (values[j] - values[i]) * (canonical[j] - canonical[i]);
    if(score(p) > score(best)) best = p;
  }
  return best;
}

} // namespace internal

/// \ingroup HF_head
/// finds the palpebral fissure of the eye `eye` (`right_eye`, +x of the head frame, or
/// `left_eye`) as the widest plausible crease in the eye window: the window vertices with
/// k2 <= -f x mean |H| (Meyer et al. 2003 at each window vertex) are chained into creases by
/// gaps of at most `link_distance` L; a crease is plausible when its lateral span is within
/// [min_length, max_length] L and its end-to-end line is no steeper than `max_slope`. The factor
/// f falls from `strongest_crease_factor` to `crease_factor`; the first f whose widest plausible
/// crease spans at least `min_share_of_widest` of the widest at any f wins, unless a weaker f's
/// widest plausible crease lies higher, its ends' mean height more than `band_half_width` L above
/// the taken one's: then that one is taken (the fold below the lower lid
/// is concave too; on a coarse copy of a sculpted head it is the more concave one, and the outer corner
/// then lay far off the ground truth).
/// The corners are the crease vertices closest to (inner; `inner_corner_height_weight`) and farthest
/// from (outer) the midline among those within `band_half_width` L of the crease's concavity-weighted
/// median height; the outer corner's position is where k2, linear along the edges, crosses the
/// threshold beyond it (k2 counts as 0 outside the window).
///
/// \param canonical the canonical position per vertex index
/// \param profile the midline profile; without nose tip, root and length no window can be placed
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Eye_fissure find_eye_fissure(const TriangleMesh& tm, const std::vector<Eigen::Vector3d>& canonical, const Face_profile& profile,
                             int eye, const Eye_fissure_options& options = {},
                             const NamedParameters& np = CGAL::parameters::default_values())
{
  Eye_fissure fissure;
  if(eye != right_eye && eye != left_eye) throw Invalid_input("find_eye_fissure: the eye must be right_eye or left_eye");
  if(canonical.size() != num_vertices(tm)) throw Invalid_input("find_eye_fissure: one canonical position per vertex expected");
  if(!(options.window_lateral > options.window_medial) || !(options.crease_factor > 0) || !(options.link_distance > 0) ||
     !(options.band_half_width > 0) || !(options.inner_corner_height_weight >= 0) ||
     !(options.strongest_crease_factor >= options.crease_factor) || !(options.crease_factor_step > 0) ||
     !(options.min_share_of_widest >= 0 && options.min_share_of_widest <= 1) ||
     !(options.max_length > options.min_length) || !(options.max_slope > 0))
    throw Invalid_input("find_eye_fissure: inconsistent options");
  if(profile.nose_tip == Face_profile::no_vertex || profile.nose_root == Face_profile::no_vertex || !(profile.nose_length > 0)) {
    fissure.problem = "no eye window: the face profile lacks the nose tip or root";
    return fissure;
  }
  const double L = profile.nose_length;
  const double sign = eye == right_eye ? 1 : -1;
  auto lateral = [&](const Eigen::Vector3d& c) { return sign * (c.x() - profile.tip.x()); };
  const auto index = get(CGAL::vertex_index, tm);

  std::vector<std::size_t> window;
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> window_vertex;  // parallel to `window`
  std::vector<double> min_curvature;
  std::vector<double> min_curvature_of_vertex(canonical.size(), 0);
  double abs_mean_sum = 0;
  for(auto v : vertices(tm)) {
    const std::size_t i = get(index, v);
    const Eigen::Vector3d& c = canonical[i];
    const double d = lateral(c);
    if(d < options.window_medial * L || d > options.window_lateral * L || c.z() > profile.root.z() + options.window_above_root * L ||
       c.z() < profile.root.z() - options.window_below_root * L || c.y() < profile.tip.y() - options.window_depth * L)
      continue;
    const auto estimate = meyer_curvatures_at(v, tm, Meyer_options{}, np);
    if(!estimate.is_valid()) continue;
    window.push_back(i);
    window_vertex.push_back(v);
    min_curvature.push_back(CGAL::to_double(estimate.k2));
    min_curvature_of_vertex[i] = min_curvature.back();
    abs_mean_sum += std::abs(CGAL::to_double(estimate.mean));
  }
  if(window.empty()) {
    fissure.problem = "the eye window holds no vertex with a curvature estimate";
    return fissure;
  }
  // a crease flatter than a tenth of the inverse nose length is no fissure: without this floor a flat
  // window (mean |H| ~ 0) would call its round-off noise a crease
  const double scale_of_h = std::max(abs_mean_sum / double(window.size()), 0.1 / L);
  // the lateral ends of the crease vertices within the band around the crease's concavity-weighted
  // median height; a median, unlike a fitted line, is not tilted by a spur hanging off one end
  auto crease_ends = [&](const std::vector<std::size_t>& cluster) {
    std::vector<std::pair<double, double>> height_weight;
    double total = 0;
    for(std::size_t i : cluster) height_weight.emplace_back(canonical[i].z(), -min_curvature_of_vertex[i]), total += height_weight.back().second;
    std::sort(height_weight.begin(), height_weight.end());
    double median = height_weight.front().first, below = 0;
    for(const auto& [z, w] : height_weight)
      if((below += w) >= total / 2) {
        median = z;
        break;
      }
    std::size_t inner = Face_profile::no_vertex, outer = Face_profile::no_vertex;
    auto inner_score = [&](std::size_t i) {
      return lateral(canonical[i]) + options.inner_corner_height_weight * std::abs(canonical[i].z() - median);
    };
    for(std::size_t i : cluster) {
      if(std::abs(canonical[i].z() - median) > options.band_half_width * L) continue;
      const double d = lateral(canonical[i]);
      if(inner == Face_profile::no_vertex || inner_score(i) < inner_score(inner)) inner = i;
      if(outer == Face_profile::no_vertex || d > lateral(canonical[outer])) outer = i;
    }
    return std::pair{inner, outer};
  };
  std::string rejected;
  // the factors are counted, not accumulated, so that the weakest one is reached exactly
  const std::size_t steps = std::size_t(std::floor((options.strongest_crease_factor - options.crease_factor) / options.crease_factor_step + 1e-9));
  std::vector<std::pair<Eye_fissure, double>> widest_at_factor;  // with its threshold
  double widest_span = 0;
  for(std::size_t step = 0; step <= steps; ++step) {
    Eye_fissure widest;
    const double factor = step == steps ? options.crease_factor : options.strongest_crease_factor - double(step) * options.crease_factor_step;
    const double threshold = -factor * scale_of_h;
    std::vector<std::size_t> crease_vertices;
    for(std::size_t k = 0; k < window.size(); ++k)
      if(min_curvature[k] <= threshold) crease_vertices.push_back(window[k]);

    double best_span = 0, widest_rejected = -1;
    rejected = "no concave crease in the eye window";
    for(auto& cluster : internal::single_linkage_clusters(canonical, crease_vertices, options.link_distance * L)) {
      const auto [inner, outer] = crease_ends(cluster);
      if(inner == Face_profile::no_vertex) continue;
      const double span = lateral(canonical[outer]) - lateral(canonical[inner]);
      const double rise = std::abs(canonical[outer].z() - canonical[inner].z());
      if(span < options.min_length * L || span > options.max_length * L || rise > options.max_slope * span) {
        if(span <= widest_rejected) continue;
        widest_rejected = span;
        if(rise > options.max_slope * span) {
          rejected = "the widest concave crease in the eye window is too steep for a fissure";
          continue;
        }
        rejected = "the widest concave crease in the eye window spans " + std::to_string(span / L) + " nose lengths (" +
                   std::to_string(options.min_length) + " to " + std::to_string(options.max_length) + " expected)";
        continue;
      }
      if(span > best_span) {
        best_span = span;
        widest.inner = inner;
        widest.outer = outer;
        widest.crease = std::move(cluster);
      }
    }
    if(!widest.found()) continue;
    widest_span = std::max(widest_span, best_span);
    widest_at_factor.emplace_back(std::move(widest), threshold);
  }
  double fissure_height = 0, fissure_threshold = 0;
  for(auto& [widest, threshold] : widest_at_factor) {
    const double span = lateral(canonical[widest.outer]) - lateral(canonical[widest.inner]);
    if(span < options.min_share_of_widest * widest_span) continue;
    // the fold between the lower lid and the cheek is concave too, and on a coarse mesh it can be the
    // more concave one: a weaker crease lying above the band of the one taken is the fissure
    const double height = 0.5 * (canonical[widest.inner].z() + canonical[widest.outer].z());
    if(!fissure.found() || height > fissure_height + options.band_half_width * L)
      fissure = std::move(widest), fissure_height = height, fissure_threshold = threshold;
  }
  if(fissure.found()) {
    // with k2 linear along an edge the crease ends where k2 crosses the threshold, between its last
    // vertex and a neighbour outside it, so that the outer corner does not stop up to an edge short
    // with the sampling (measured: doc/head_pipeline.md). Medially the crease runs on down the nose's
    // side wall, and the same step took the inner corners of a smooth face-only mesh off the ground
    // truth: the inner one stays a vertex.
    fissure.inner_point = canonical[fissure.inner];
    const auto outer = window_vertex[std::size_t(std::find(window.begin(), window.end(), fissure.outer) - window.begin())];
    fissure.outer_point = internal::farthest_threshold_crossing(tm, outer, canonical, min_curvature_of_vertex, fissure_threshold, lateral);
  }
  if(!fissure.found()) fissure.problem = rejected;
  return fissure;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_EYE_FISSURE_H
