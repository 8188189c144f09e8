// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_FACIAL_LANDMARKS_H
#define CGAL_HEAD_FEATURES_FACIAL_LANDMARKS_H

// The whole landmark method in one call: head frame, Meyer curvature, important areas (seed 000
// §3.3), their separation, control points (§3.4), and the choice among frame and nose-root
// hypotheses by the face shape model (face_shape_model.h).

#include <CGAL_Head_features/curvature/meyer_curvatures.h>
#include <CGAL_Head_features/head/area_separation.h>
#include <CGAL_Head_features/head/control_points.h>
#include <CGAL_Head_features/head/default_face_shape_model.h>
#include <CGAL_Head_features/head/face_shape_model.h>
#include <CGAL_Head_features/head/head_frame.h>
#include <CGAL_Head_features/head/important_areas.h>
#include <CGAL_Head_features/head/secondary_control_points.h>
#include <CGAL_Head_features/io/json.h>
#include <CGAL_Head_features/selection/vertex_evaluation.h>

#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_head
/// options of `detect_facial_landmarks()`.
struct Facial_landmark_options {
  Head_frame_options frame;          ///< `frame.up` / `frame.forward` set: the frame is taken as given
  Important_area_options areas;      ///< `Area_mode::automatic` by default
  Area_separation_options separation;
  Control_point_options control_points;
  /// false: stop after the areas and their separation (no control points, no face model).
  bool find_landmarks = true;
  /// the landmark constellation the detections are checked against (empty: no check, no face score).
  Face_shape_model face_model = default_face_shape_model();
  Face_model_check_options face_check;
  /// besides the first frame and profile, also score the estimated frame's alternatives (other
  /// protruding midline points as the nose tip, `Head_frame_estimate::alternatives`), each of
  /// them and the estimated frame also upside down (up and right negated), and in each frame the
  /// nose root within each of `root_reaches` head sizes above the tip, as the profile's deepest
  /// valley and as its corner. A hypothesis replaces the one kept so far
  /// when its face score is higher by more than `hypothesis_margin`, so the first hypotheses (the
  /// estimated frame and the default profile come first) win near-ties: among hypotheses that
  /// explain the face equally well the simplest is kept, rather than the one whose residuals
  /// happen to be smallest.
  bool try_hypotheses = true;
  /// a third of one anatomical unit's share of the face score (7 units): a lid point's worth of
  /// difference is within the detectors' noise.
  double hypothesis_margin = 0.05;
  std::vector<double> root_reaches{0.45, 0.3, 0.2};
  /// ... and each of these multiples of the head size (the RMS radius of the whole mesh) as the
  /// length every head proportion is a multiple of: shoulders, a bust's base or a crown make the
  /// mesh larger than the head. Empty by default: on the annotated heads {0.7, 0.5} improved no
  /// head once the nose-root hypotheses run (doc/head_pipeline.md, "Generalisation").
  std::vector<double> head_size_factors;
  /// once a hypothesis is kept, the ears are looked for again in bands reaching these many
  /// inter-ocular distances behind the nose tip, the IOD being the one of the face model fitted to
  /// the other landmarks (`Ear_point_options::inter_ocular_distance`); on each side the detection
  /// nearest where that fit puts the ear is kept, the first one included. Empty: the first only.
  std::vector<double> ear_band_depths{1.6, 1.8, 2.0};
  /// another band's ear replaces the first detection's only when its cost is lower by more than
  /// this: for an ear placed within the model's spread each of its two points has r^2 ~ chi^2_3 / 3,
  /// so the cost of a right ear scatters by ~1.15 (standard deviation) and smaller gains are noise.
  double ear_candidate_margin = 1.0;
};

/// \ingroup HF_head
/// what `detect_facial_landmarks()` found. Per-vertex vectors are indexed by the mesh's vertex
/// index (`get(CGAL::vertex_index, tm)`), and so are the landmarks' `vertex` fields.
struct Facial_landmark_result {
  Head_frame_estimate frame;  ///< the frame of the kept hypothesis; `frame.found` false: no head
  std::size_t nose_tip_vertex = Face_profile::no_vertex;
  Important_area_report areas;
  Area_separation_report separation;
  std::vector<std::int32_t> area_of_vertex;  ///< `Head_area` per vertex
  std::vector<double> evaluation;            ///< the important-area evaluation per vertex (NaN where unknown)
  std::vector<std::uint8_t> selected;        ///< the important-area selection per vertex
  std::vector<double> mean_curvature;        ///< Meyer's signed H per vertex (NaN where unknown)
  Landmark_set landmarks;
  Face_model_check_report face_check;        ///< the face model's fit and face score for `landmarks`
  bool frame_flipped = false;                ///< the estimated frame was turned upside down
  std::string hypothesis = "default";        ///< the frame and nose-root hypothesis kept
  std::size_t n_hypotheses = 1;              ///< hypotheses whose landmarks were scored
  std::vector<std::pair<std::string, double>> timings;  ///< step name, seconds
};

/// \ingroup HF_head
/// finds the control points as `find_control_points()` and then the secondary ones
/// (`find_secondary_control_points()`) of a head whose frame, profile and areas are known;
/// `mean_curvature` is the signed H per vertex index (NaN where unknown), whose magnitude picks
/// each area's feature vertices (those at least the area's mean), unless `feature_mask` (0/1 per
/// vertex) is given: then an area's feature vertices are its masked ones. `evaluation` guides the
/// lid and lip lines.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Landmark_set find_all_control_points(const TriangleMesh& tm, const Head_frame& frame, const Face_profile& profile,
                                     const std::vector<std::int32_t>& area_of_vertex, const std::vector<double>& mean_curvature,
                                     const std::vector<double>& evaluation, const Control_point_options& options,
                                     const std::vector<std::uint8_t>* feature_mask = nullptr,
                                     const NamedParameters& np = CGAL::parameters::default_values())
{
  Landmark_set landmarks;
  if(feature_mask) {
    // the 0/1 indicator's average over an area is its feature share, so "at least the area's
    // average" picks exactly the area's masked vertices (the whole area when none is masked)
    Control_point_options masked = options;
    masked.feature_factor = 1;
    landmarks = find_control_points(tm, frame, profile, area_of_vertex,
                                    std::vector<double>(feature_mask->begin(), feature_mask->end()), mean_curvature, masked, np);
  } else {
    std::vector<double> abs_mean(mean_curvature.size());
    std::transform(mean_curvature.begin(), mean_curvature.end(), abs_mean.begin(), [](double h) { return std::abs(h); });
    landmarks = find_control_points(tm, frame, profile, area_of_vertex, abs_mean, mean_curvature, options, np);
  }
  Secondary_control_point_options secondary;
  secondary.ear_shape = options.ear_shape;
  find_secondary_control_points(tm, frame, profile, area_of_vertex, evaluation, landmarks, secondary, np);
  return landmarks;
}

namespace internal {

// per vertex index, the input position and whether the vertex lies on a border
template <class TriangleMesh, class NamedParameters>
std::pair<std::vector<Eigen::Vector3d>, std::vector<char>> positions_and_border_flags(const TriangleMesh& tm, const NamedParameters& np)
{
  const auto vpm = Mesh_geometry<TriangleMesh, NamedParameters>::vertex_point_map(tm, np);
  const auto index = get(CGAL::vertex_index, tm);
  std::pair<std::vector<Eigen::Vector3d>, std::vector<char>> out{std::vector<Eigen::Vector3d>(num_vertices(tm)), std::vector<char>(num_vertices(tm), 0)};
  for(auto v : vertices(tm)) {
    out.first[get(index, v)] = to_eigen(get(vpm, v));
    out.second[get(index, v)] = bool(CGAL::is_border(v, tm));
  }
  return out;
}

// the hypothesis search of `detect_facial_landmarks()`, before the second pass
template <class TriangleMesh, class NamedParameters>
Facial_landmark_result most_face_like_hypothesis(const TriangleMesh& tm, const Facial_landmark_options& options, const NamedParameters& np)
{
  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); };
  using GT = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  const auto index = get(CGAL::vertex_index, tm);
  const std::size_t n = num_vertices(tm);
  if(!CGAL::is_triangle_mesh(tm)) throw Invalid_input("detect_facial_landmarks: the mesh is not a triangle mesh");

  Facial_landmark_result result;
  auto start = Clock::now();
  result.frame = estimate_head_frame(tm, options.frame, np);
  result.timings.emplace_back("frame", seconds_since(start));
  if(!result.frame.found) return result;
  const Head_frame estimated_frame = result.frame.frame;
  const auto positions_and_borders = positions_and_border_flags(tm, np);
  const std::vector<Eigen::Vector3d>& positions = positions_and_borders.first;
  const std::vector<char>& on_border = positions_and_borders.second;
  if(result.frame.method == "auto") {
    result.nose_tip_vertex = result.frame.nose_tip_vertex;
  } else {
    // a stated frame has no symmetry fit: the seed's rule, the most forward vertex
    double best = -std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < n; ++i)
      if(const double y = estimated_frame.to_canonical(positions[i]).y(); y > best) best = y, result.nose_tip_vertex = i;
  }

  start = Clock::now();
  auto curvatures = get(CGAL::dynamic_vertex_property_t<Curvature_estimate<GT>>(), tm);
  compute_meyer_curvatures(tm, curvatures, Meyer_options{}, np);
  result.timings.emplace_back("curvature", seconds_since(start));

  std::vector<double>& mean_curvature = result.mean_curvature;
  mean_curvature.assign(n, std::numeric_limits<double>::quiet_NaN());
  result.evaluation.assign(n, std::numeric_limits<double>::quiet_NaN());
  for(auto v : vertices(tm)) {
    const Curvature_estimate<GT> e = get(curvatures, v);
    if(e.is_valid()) mean_curvature[get(index, v)] = CGAL::to_double(e.mean);
    result.evaluation[get(index, v)] = quantity_value(e, options.areas.quantity);
  }

  // the important areas depend on the head size; everything after them also on the frame and on
  // the nose root's place: each hypothesis runs from here
  auto selected = get(CGAL::dynamic_vertex_property_t<std::uint8_t>(), tm);
  auto areas = get(CGAL::dynamic_vertex_property_t<std::int32_t>(), tm);
  struct Sized_areas {  // the important areas at one head size
    Important_area_report report;
    std::vector<std::uint8_t> selected;
  };
  auto run_areas = [&](double head_size, const std::string& timing_suffix) {
    const auto t0 = Clock::now();
    Sized_areas sized;
    for(auto v : vertices(tm)) put(selected, v, std::uint8_t(0));
    sized.report = detect_important_areas(tm, curvatures, head_size, selected, options.areas, np);
    sized.selected.resize(n);
    for(auto v : vertices(tm)) sized.selected[get(index, v)] = get(selected, v);
    result.timings.emplace_back("important_areas" + timing_suffix, seconds_since(t0));
    return sized;
  };
  struct Outcome {  // what depends on the frame and the nose root
    Area_separation_report separation;
    std::vector<std::int32_t> area_of_vertex;
    Landmark_set landmarks;
    Face_model_check_report face_check;
  };
  // `selected` must hold the areas of the hypothesis' head size
  auto run_hypothesis = [&](const Head_frame& f, std::size_t tip, const Area_separation_options& separation,
                            const std::string& timing_suffix) {
    Outcome r;
    auto t0 = Clock::now();
    r.separation = separate_head_areas(tm, f, tip, selected, areas, separation, np);
    r.area_of_vertex.resize(n);
    for(auto v : vertices(tm)) r.area_of_vertex[get(index, v)] = get(areas, v);
    result.timings.emplace_back("area_separation" + timing_suffix, seconds_since(t0));
    if(!options.find_landmarks) return r;
    t0 = Clock::now();
    r.landmarks = find_all_control_points(tm, f, r.separation.profile, r.area_of_vertex, mean_curvature, result.evaluation,
                                          options.control_points, nullptr, np);
    result.timings.emplace_back("control_points" + timing_suffix, seconds_since(t0));
    if(options.face_model.empty()) return r;
    t0 = Clock::now();
    r.face_check = check_landmarks_with_face_model(
        options.face_model, r.landmarks, positions, [&](const Eigen::Vector3d& p) { return f.to_canonical(p); },
        [&](const Eigen::Vector3d& c) { return f.from_canonical(c); }, options.face_check, &on_border);
    result.timings.emplace_back("face_model" + timing_suffix, seconds_since(t0));
    return r;
  };
  auto keep = [&](Sized_areas sized, Outcome outcome) {
    result.areas = std::move(sized.report);
    result.selected = std::move(sized.selected);
    result.separation = std::move(outcome.separation);
    result.area_of_vertex = std::move(outcome.area_of_vertex);
    result.landmarks = std::move(outcome.landmarks);
    result.face_check = std::move(outcome.face_check);
  };
  const Sized_areas first_areas = run_areas(estimated_frame.scale, "");
  keep(first_areas, run_hypothesis(estimated_frame, result.nose_tip_vertex, options.separation, ""));
  if(!options.try_hypotheses || !options.find_landmarks || options.face_model.empty()) return result;
  // a face score can reach 1 at most, so once the kept one is within the margin of it no other
  // hypothesis can replace it
  const auto settled = [&] { return result.face_check.face_score + options.hypothesis_margin >= 1; };
  if(settled()) return result;

  // the frames: the estimated one, the other protruding midline points as nose tips, each also
  // upside down (an estimated frame only: a stated one is the user's)
  struct Frame_hypothesis {
    Head_frame frame;
    std::size_t tip;
    bool flipped;
    std::string name;
  };
  std::vector<Frame_hypothesis> frames{{estimated_frame, result.nose_tip_vertex, false, ""}};
  if(result.frame.method == "auto") {
    for(std::size_t k = 0; k < result.frame.alternatives.size(); ++k)
      frames.push_back({result.frame.alternatives[k].first, result.frame.alternatives[k].second, false,
                        "nose tip candidate " + std::to_string(k + 2) + ", "});
    for(std::size_t k = 0, count = frames.size(); k < count; ++k) {
      Frame_hypothesis flipped = frames[k];
      flipped.frame.up = -frames[k].frame.up;
      flipped.frame.right = -frames[k].frame.right;
      flipped.flipped = true;
      flipped.name += "frame upside down, ";
      frames.push_back(flipped);
    }
  }
  std::vector<std::pair<std::string, Area_separation_options>> roots{{"default nose root", options.separation}};
  for(const bool corner : {false, true})
    for(const double reach : options.root_reaches) {
      Area_separation_options s = options.separation;
      s.root_reach = reach;
      s.root_at_corner = corner;
      roots.emplace_back(std::string("nose root ") + (corner ? "corner" : "valley") + " within " + internal::json_number(reach) +
                             " head sizes",
                         s);
    }

  const double mean_edge = mean_canonical_edge(tm, positions);  // a length: the same in any frame
  std::vector<Eigen::Vector3d> canonical(n);
  std::vector<double> size_factors{1.0};
  size_factors.insert(size_factors.end(), options.head_size_factors.begin(), options.head_size_factors.end());
  for(const double factor : size_factors) {
    Sized_areas sized;
    if(factor == 1.0) {
      sized = first_areas;
      for(auto v : vertices(tm)) put(selected, v, first_areas.selected[get(index, v)]);
    } else {
      sized = run_areas(factor * estimated_frame.scale, " (other hypotheses)");
      ++result.n_hypotheses;
    }
    const std::string size_name = factor == 1.0 ? "" : internal::json_number(factor) + " x head size, ";
    for(std::size_t fi = 0; fi < frames.size(); ++fi) {
      Head_frame f = frames[fi].frame;
      f.scale *= factor;
      for(std::size_t i = 0; i < n; ++i) canonical[i] = f.to_canonical(positions[i]);
      std::vector<std::size_t> tried;  // nose roots already tried in this frame give the same landmarks
      for(std::size_t ri = 0; ri < roots.size(); ++ri) {
        const Area_separation_options& separation = roots[ri].second;
        const Face_profile profile = find_face_profile(canonical, frames[fi].tip, f.scale, std::max(0.02 * f.scale, mean_edge),
                                                       separation.root_reach, separation.root_at_corner);
        if(std::find(tried.begin(), tried.end(), profile.nose_root) != tried.end()) continue;
        tried.push_back(profile.nose_root);
        if(factor == 1.0 && fi == 0 && ri == 0) continue;  // the first hypothesis, run above
        if(settled()) return result;
        Outcome other = run_hypothesis(f, frames[fi].tip, separation, " (other hypotheses)");
        ++result.n_hypotheses;
        if(other.face_check.face_score > result.face_check.face_score + options.hypothesis_margin) {
          keep(sized, std::move(other));
          result.frame.frame = f;
          result.nose_tip_vertex = result.frame.nose_tip_vertex = frames[fi].tip;
          result.frame_flipped = frames[fi].flipped;
          result.hypothesis = size_name + frames[fi].name + roots[ri].first;
        }
      }
    }
  }
  return result;
}

} // namespace internal

/// \ingroup HF_head
/// detects the facial landmarks of a head mesh in any orientation and unit.
///
/// Steps: the head frame (`estimate_head_frame()`, or the stated axes), Meyer's curvature
/// (`compute_meyer_curvatures()`), the important areas (`detect_important_areas()`), and then,
/// for each hypothesis of the frame and of the nose root's place, the areas' separation
/// (`separate_head_areas()`), the control points (`find_all_control_points()`) and their check
/// against the face shape model (`check_landmarks_with_face_model()`): a detection outside the
/// spread the model allows is replaced by the model's prediction or reported missing, and the
/// hypothesis with the most face-like constellation (highest face score) is kept. In the kept
/// hypothesis the ears are then detected again in bands placed by the IOD of the model fitted to
/// the other landmarks, and on each side the ear detection nearest the model's prediction is kept
/// (`Facial_landmark_options::ear_band_depths`). `result.face_check.face_score` (the
/// share of the model's landmarks found where a face has them) tells a head from a body, a
/// sphere or a terrain: `doc/head_pipeline.md` gives the measured scores.
///
/// \tparam TriangleMesh a model of `FaceListGraph` with an internal vertex index
/// \param np `vertex_point_map` (default: the mesh's points)
/// \returns `result.frame.found` false (with `frame.reason`) when no head frame was found
/// \throws Invalid_input when `tm` is not a triangle mesh, or for invalid options
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Facial_landmark_result detect_facial_landmarks(const TriangleMesh& tm, const Facial_landmark_options& options = {},
                                               const NamedParameters& np = CGAL::parameters::default_values())
{
  Facial_landmark_result result = internal::most_face_like_hypothesis(tm, options, np);
  if(options.ear_band_depths.empty() || !result.frame.found || !options.find_landmarks || options.face_model.empty()) return result;
  const auto start = std::chrono::steady_clock::now();
  const auto positions_and_borders = internal::positions_and_border_flags(tm, np);
  const std::vector<Eigen::Vector3d>& positions = positions_and_borders.first;
  const std::vector<char>& on_border = positions_and_borders.second;
  const Head_frame& f = result.frame.frame;
  auto detect = [&](const Control_point_options& control_points) {
    return find_all_control_points(tm, f, result.separation.profile, result.area_of_vertex, result.mean_curvature, result.evaluation,
                                   control_points, nullptr, np);
  };
  const auto is_ear = [](const std::string& name, const std::string& side) { return anatomical_unit_of(name) == side + "_ear"; };
  const auto ear_unit = [&](const std::string& name) { return is_ear(name, "right") || is_ear(name, "left"); };
  // the first detection's landmarks (before the model's check) and the face model fitted to them
  // without the ears: its prediction of the ears owes nothing to any ear candidate
  Landmark_set first = detect(options.control_points);
  Landmark_set face_in_frame;
  for(const Landmark& l : first.landmarks)
    if(!ear_unit(l.name)) face_in_frame.landmarks.push_back({l.name, f.to_canonical(l.position), l.vertex, l.area});
  const Face_shape_fit fit = fit_face_shape_model(options.face_model, face_in_frame, options.face_check.fit);
  if(!fit.valid) return result;
  std::vector<Landmark_set> candidates{first};
  Control_point_options by_iod = options.control_points;
  by_iod.ear_shape.inter_ocular_distance = fit.transform.scale;
  for(const double depth : options.ear_band_depths) {
    by_iod.ear_shape.max_behind_tip_iod = depth;
    candidates.push_back(detect(by_iod));
  }
  // per side, the candidate whose ear points lie nearest the prediction (truncated quadratic cost,
  // a missing point charged the inlier threshold's square); the first detection unless beaten by
  // more than the margin
  const double t2 = options.face_check.fit.inlier_threshold * options.face_check.fit.inlier_threshold;
  auto cost_of = [&](const Landmark_set& set, const std::string& side) {
    double cost = 0;
    for(std::size_t i = 0; i < options.face_model.names.size(); ++i) {
      if(!is_ear(options.face_model.names[i], side)) continue;
      const Landmark* l = set.find(options.face_model.names[i]);
      const double r = l ? (f.to_canonical(l->position) - fit.predicted(options.face_model, i)).norm() /
                               (fit.transform.scale * options.face_model.spread[i])
                         : std::numeric_limits<double>::infinity();
      cost += std::min(r * r, t2);
    }
    return cost;
  };
  Landmark_set landmarks = first;
  for(const std::string side : {"right", "left"}) {
    std::size_t best = 0;
    double best_cost = cost_of(first, side) - options.ear_candidate_margin;
    for(std::size_t k = 1; k < candidates.size(); ++k)
      if(const double c = cost_of(candidates[k], side); c < best_cost) best_cost = c, best = k;
    if(best == 0) continue;
    const auto off_side = [&](const auto& l) { return is_ear(l.name, side); };
    landmarks.landmarks.erase(std::remove_if(landmarks.landmarks.begin(), landmarks.landmarks.end(), off_side), landmarks.landmarks.end());
    landmarks.missing.erase(std::remove_if(landmarks.missing.begin(), landmarks.missing.end(), off_side), landmarks.missing.end());
    for(const Landmark& l : candidates[best].landmarks)
      if(off_side(l)) landmarks.landmarks.push_back(l);
    for(const Missing_landmark& m : candidates[best].missing)
      if(off_side(m)) landmarks.missing.push_back(m);
  }
  result.face_check = check_landmarks_with_face_model(
      options.face_model, landmarks, positions, [&](const Eigen::Vector3d& p) { return f.to_canonical(p); },
      [&](const Eigen::Vector3d& c) { return f.from_canonical(c); }, options.face_check, &on_border);
  result.landmarks = std::move(landmarks);
  result.timings.emplace_back("ear_candidates", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return result;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_FACIAL_LANDMARKS_H
