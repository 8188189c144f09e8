// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_SECONDARY_CONTROL_POINTS_H
#define CGAL_HEAD_FEATURES_SECONDARY_CONTROL_POINTS_H

// The secondary control points of seed 000 §3.4: 8 lid points per eye, 12 lip points besides the
// mouth corners, 6 nose points besides the tip and root, and 3 ear points besides the top and
// bottom. They are placed relative to the primary points (control_points.h), so a point whose
// primary points are missing is reported missing too. doc/landmarks.md defines every name.

#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/head/area_separation.h>
#include <CGAL_Head_features/head/control_points.h>
#include <CGAL_Head_features/head/head_frame.h>
#include <CGAL_Head_features/head/internal/ear_rim_points.h>
#include <CGAL_Head_features/head/internal/head_geometry.h>
#include <CGAL_Head_features/head/internal/lid_points.h>
#include <CGAL_Head_features/head/internal/lip_points.h>
#include <CGAL_Head_features/head/internal/nose_points.h>
#include <CGAL_Head_features/head/internal/secondary_context.h>
#include <CGAL_Head_features/landmarks.h>
#include <CGAL_Head_features/head/secondary_control_point_options.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_head
/// finds the secondary control points of seed 000 §3.4 from the primary ones already in
/// `landmarks` (from `find_control_points()`) and appends them to `landmarks.landmarks`, or to
/// `landmarks.missing` with a reason; earlier entries with the same names are replaced. Points are
/// in input coordinates; `vertex` is a mesh vertex index, the point itself where not said otherwise.
///
/// - Lids (per eye, between its outer and inner corner): the upper and lower lid margin is the
///   boundary loop of the eye opening when the eye is a hole, else two vertex-disjoint cheapest
///   paths between the corners that follow the high values of `evaluation` (the feature line), the
///   second kept `lid_margin_separation` corner distances from the first (tapering at the corners);
///   the point at fraction t is where the margin crosses the plane orthogonal to the corner line
///   at t (`margin_point_at()`, a point on a margin edge), t = 1/6, 1/3, 2/3, 5/6 from the outer corner.
/// - Lips (between the mouth corners, t = 1/4, 1/2, 3/4 from the right one): the lip line (the
///   upper lip's lower edge and the lower lip's upper edge) is the halves of the opening's rim on
///   an open mouth (crossed by the plane at t as on the lids); on a closed one both are the
///   stomion, the bottom of the deepest dip of the front profile of the plane at t (its cut points
///   with the mesh edges, the most forward per height bin) within `stomion_search_height` of the
///   corner line (the lid-style margin paths where the profile has no dip). The upper vermilion
///   border is the profile point farthest in front of the chord from the lip's edge to the
///   profile's end below the nose base; the lower one the most forward profile point between the
///   lip line and the deepest dip below it, the labiomental fold. These are surface points; their
///   `vertex` is the nearer end of the edge they lie on.
/// - Nose: the subnasale is the midline profile's corner seen from in front and below
///   (`subnasale_seen_from_below()`); nose_middle and nose_bridge are the most forward
///   surface points of the midline band (`frontmost_point_at_height()`; their `vertex` is the
///   nearest mesh vertex) at the heights half way from the tip to the root and of the upper lids'
///   1/3 and 2/3 points; the columella is the most forward midline vertex within half an edge of
///   the height half way from the tip to the subnasale; these four are then moved to the nearest
///   point of the midline plane's cut through the surface (`internal::Midline_cut`); a nostril
///   modelled as a hole (an opening, neither eye nor mouth, wholly within half a nose length of the
///   midline) is its rim's vertex
///   farthest lateral plus down from the tip; otherwise the nostrils are the
///   nose-area feature vertices farthest lateral plus down from the tip, at least `nostril_min_lateral` of the
///   nose's half width from the midline and at most `nostril_max_depth_behind_base` L behind the
///   subnasale; when that vertex lies farther from the
///   midline than the inner eye corners (or `nostril_max_lateral` L without them), i.e. on the
///   cheek (beyond `nostril_lateral_tolerance` times it), the most lateral vertex within that half
///   width that is concave seen from the front (behind the mean of its neighbours), between the
///   tip and subnasale heights: the alar base.
/// - Ears (seed's v3, v4, v5): within the auricle's box (between the ear top and bottom heights,
///   from 0.25 ear heights in front of them to 0.6 behind, lateral of the nearer one to the
///   midline), the ear-area feature vertex farthest back within the top quarter of the ear height;
///   within the bottom quarter the backmost point of the auricle's outline, where the area stands
///   out of the skull envelope by `ear_outline_share` of its largest protrusion
///   (`backmost_point_in_slab()`; the feature vertex farthest back when no envelope was fitted);
///   and the outermost surface point on the lateral line through the middle of the ear top and
///   bottom (`outermost_point_on_lateral_line()`): the ear's middle seen from the side, where the
///   auricle stands out of the head. When the top or bottom is no vertex of the ear area (it came
///   from the ear's shape), the ear's part standing out of the skull (`find_ear_points()` with
///   `ear_shape`) is the area.
///
/// \param areas `Head_area` per vertex index
/// \param evaluation the important-area evaluation per vertex index (|H| by default), NaN where unknown
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
void find_secondary_control_points(const TriangleMesh& tm, const Head_frame& frame, const Face_profile& profile,
                                   const std::vector<std::int32_t>& areas, const std::vector<double>& evaluation,
                                   Landmark_set& landmarks, const Secondary_control_point_options& options = {},
                                   const NamedParameters& np = CGAL::parameters::default_values())
{
  using Geometry = internal::Mesh_geometry<TriangleMesh, NamedParameters>;
  const std::size_t n = num_vertices(tm);
  if(areas.size() != n || evaluation.size() != n)
    throw Invalid_input("find_secondary_control_points: one area and one evaluation per vertex expected");
  if(!(options.margin_search_width > 0) || !(options.max_opening_perimeter > 0) || !(options.feature_floor > 0) ||
     !(options.lip_search_height > 0) || !(options.stomion_search_height > 0) || !(options.nostril_min_lateral >= 0) || !(options.nostril_max_depth_behind_base > 0) || !(options.ear_rim_fraction > 0 && options.ear_rim_fraction <= 1) ||
     !(options.lid_margin_separation >= 0))
    throw Invalid_input("find_secondary_control_points: the options must be positive (ear_rim_fraction at most 1, lid_margin_separation at least 0)");
  const internal::Head_geometry m = internal::make_head_geometry(tm, Geometry::vertex_point_map(tm, np), frame);

  const std::vector<std::string> names = secondary_control_point_names();
  auto is_ours = [&](const std::string& name) { return std::find(names.begin(), names.end(), name) != names.end(); };
  landmarks.landmarks.erase(std::remove_if(landmarks.landmarks.begin(), landmarks.landmarks.end(),
                                           [&](const Landmark& l) { return is_ours(l.name); }),
                            landmarks.landmarks.end());
  landmarks.missing.erase(std::remove_if(landmarks.missing.begin(), landmarks.missing.end(),
                                         [&](const Missing_landmark& l) { return is_ours(l.name); }),
                          landmarks.missing.end());
  internal::Secondary_context s{m, frame, profile, areas, evaluation, options, landmarks, landmarks};

  const std::vector<double> upper_lid_heights = internal::find_lid_points(s);
  // the subnasale ends the middle plane's upper lip profile and is itself a nose point
  const internal::Surface_hit subnasale = profile.nose_tip != Face_profile::no_vertex && profile.nose_base != Face_profile::no_vertex
                                              ? internal::subnasale_seen_from_below(m.canonical, profile, s.midline_band())
                                              : internal::Surface_hit{};
  internal::find_lip_points(s, subnasale);
  internal::find_nose_midline_points(s, subnasale, upper_lid_heights);
  internal::find_nostrils(s);
  internal::find_ear_rim_points(s);
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_SECONDARY_CONTROL_POINTS_H
