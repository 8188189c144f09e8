// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_FACE_SHAPE_MODEL_H
#define CGAL_HEAD_FEATURES_FACE_SHAPE_MODEL_H

// A point distribution model of the facial landmark constellation: the mean shape of annotated
// heads after generalised Procrustes analysis and, per landmark, the spread of the heads about
// it (Cootes, Taylor, Cooper, Graham, "Active shape models - their training and application",
// CVIU 61(1), 1995; Gower, "Generalized Procrustes analysis", Psychometrika 40, 1975). A set of
// detected landmarks is fitted to it by a robust similarity transform (least median of squares
// over landmark triples, Rousseeuw 1984, then an inlier refit with Umeyama's closed form,
// IEEE TPAMI 13(4), 1991), so that a detection far outside the spread a face allows is known as
// such, and the share of detections that fit is a measure of how face-like the whole set is.

#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/head/head_frame.h>
#include <CGAL_Head_features/landmarks.h>
#include <CGAL_Head_features/io/landmark_io.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_head
/// the mean landmark constellation of a set of heads and its spread. Coordinates are canonical
/// head coordinates (x the subject's right, y forward, z up, as `Head_frame::to_canonical()`),
/// scaled so that the distance between the outer eye corners (the IOD) is 1 and centred on the
/// centroid of the mean shape.
struct Face_shape_model {
  std::vector<std::string> names;
  std::vector<Eigen::Vector3d> mean;
  /// per landmark, how far a head's landmark may lie from the mean (IOD units, an RMS distance):
  /// the examples' scatter about the mean combined with the population's (see
  /// `Face_shape_model_options`).
  std::vector<double> spread;
  /// per landmark, its share of its anatomical unit (`anatomical_unit_of()`): 1 / the number of
  /// the model's landmarks in the unit, so that each unit counts once in the fit and the score
  /// however many points describe it (an eye's six points come from one fissure).
  std::vector<double> weight;
  std::size_t n_examples = 0;

  /// the index of `name`, or -1.
  int index_of(const std::string& name) const
  {
    for(std::size_t i = 0; i < names.size(); ++i)
      if(names[i] == name) return int(i);
    return -1;
  }
  bool empty() const { return names.empty(); }
};

/// \ingroup HF_head
/// the anatomical unit a landmark name belongs to (doc/landmarks.md): "right_eye", "left_eye"
/// (corners and lids), "nose" (tip, root, bridge, nostrils, columella, subnasale), "mouth"
/// (corners and lip points), "chin", "right_ear", "left_ear", else the name itself.
inline std::string anatomical_unit_of(const std::string& name)
{
  auto starts = [&](const char* prefix) { return name.rfind(prefix, 0) == 0; };
  auto has = [&](const char* part) { return name.find(part) != std::string::npos; };
  if(starts("right_eye")) return "right_eye";
  if(starts("left_eye")) return "left_eye";
  if(starts("right_ear")) return "right_ear";
  if(starts("left_ear")) return "left_ear";
  if(starts("nose") || has("nostril") || name == "columella" || name == "subnasale") return "nose";
  if(has("mouth") || has("lip")) return "mouth";
  return name;
}

/// \ingroup HF_head
/// sets `model.weight` from the landmarks' anatomical units.
inline void assign_unit_weights(Face_shape_model& model)
{
  model.weight.assign(model.names.size(), 1.0);
  for(std::size_t i = 0; i < model.names.size(); ++i) {
    const std::string unit = anatomical_unit_of(model.names[i]);
    const auto members = std::count_if(model.names.begin(), model.names.end(),
                                       [&](const std::string& other) { return anatomical_unit_of(other) == unit; });
    model.weight[i] = 1.0 / double(members);
  }
}

/// \ingroup HF_head
/// options of `build_face_shape_model()`.
struct Face_shape_model_options {
  /// the smallest spread a landmark gets (IOD units). Five annotated heads estimate a spread
  /// poorly; 0.05 IOD is about the annotators' own scatter on soft-tissue points (the ground
  /// truth's uncertainty radii reach 2-5 % IOD) plus the detector's sampling error on a
  /// 10k-vertex head (one mean edge is ~3 % IOD).
  double min_spread = 0.05;
  /// the population's shape variation as a coefficient of variation of facial distances: a
  /// landmark at distance d from the constellation's centroid varies by this times d between
  /// adults. Facial measurements vary by 4-8 % of their mean (Farkas, "Anthropometry of the
  /// head and face", 1994, tables of means and standard deviations); a handful of examples
  /// cannot show that spread, so it is added (in quadrature) to what they show.
  double shape_variation = 0.07;
  /// a landmark seen on fewer examples than this is left out of the model.
  std::size_t min_examples = 2;
  unsigned iterations = 20;
};

/// \ingroup HF_head
/// a similarity transform `p -> scale * rotation * p + translation`.
struct Similarity_3 {
  double scale = 1;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d operator()(const Eigen::Vector3d& p) const { return scale * (rotation * p) + translation; }
  /// the rotation angle in degrees.
  double rotation_degrees() const
  {
    return std::acos(std::clamp((rotation.trace() - 1) / 2, -1.0, 1.0)) * 180 / M_PI;
  }
};

namespace internal {

/// the weighted least-squares similarity taking `from` to `to` (Umeyama 1991, no reflection);
/// false when the points are (nearly) collinear or coincide.
inline bool fit_similarity(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to,
                           const std::vector<double>& weight, Similarity_3& out)
{
  double w_sum = 0;
  Eigen::Vector3d mf = Eigen::Vector3d::Zero(), mt = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < from.size(); ++i) {
    w_sum += weight[i];
    mf += weight[i] * from[i];
    mt += weight[i] * to[i];
  }
  if(!(w_sum > 0)) return false;
  mf /= w_sum;
  mt /= w_sum;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  double var_from = 0;
  for(std::size_t i = 0; i < from.size(); ++i) {
    const Eigen::Vector3d a = from[i] - mf, b = to[i] - mt;
    cov += weight[i] * b * a.transpose();
    var_from += weight[i] * a.squaredNorm();
  }
  if(!(var_from > 0)) return false;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d sv = svd.singularValues();
  // three points span a plane: the second singular value is what tells them from a line
  if(!(sv[1] > 1e-9 * sv[0]) || !(sv[0] > 0)) return false;
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) d(2, 2) = -1;
  out.rotation = svd.matrixU() * d * svd.matrixV().transpose();
  out.scale = (sv.asDiagonal() * d).trace() / var_from;
  out.translation = mt - out.scale * out.rotation * mf;
  return out.scale > 0 && std::isfinite(out.scale);
}

inline double outer_eye_distance(const Landmark_set& set)
{
  const Landmark* r = set.find("right_eye_outer");
  const Landmark* l = set.find("left_eye_outer");
  return r && l ? (r->position - l->position).norm() : std::numeric_limits<double>::quiet_NaN();
}

} // namespace internal

/// \ingroup HF_head
/// builds the model from annotated heads, each in canonical head coordinates (any scale and
/// origin; each must hold both outer eye corners). Generalised Procrustes analysis with missing
/// landmarks: every example is aligned by a similarity to the current mean on the landmarks they
/// share, and each mean landmark is the average of the examples that hold it.
/// Throws `Invalid_input` with fewer than two usable examples.
inline Face_shape_model build_face_shape_model(const std::vector<Landmark_set>& examples,
                                               const Face_shape_model_options& options = {})
{
  std::vector<std::string> names;
  std::vector<std::vector<Eigen::Vector3d>> pts;  // per example, per name
  std::vector<std::vector<char>> has;             // ... and whether the example holds it
  std::vector<const Landmark_set*> usable;
  for(const auto& e : examples)
    if(std::isfinite(internal::outer_eye_distance(e)) && internal::outer_eye_distance(e) > 0) usable.push_back(&e);
  if(usable.size() < 2) throw Invalid_input("face shape model: fewer than two examples with both outer eye corners");
  for(const auto* e : usable)
    for(const auto& l : e->landmarks)
      if(std::find(names.begin(), names.end(), l.name) == names.end()) names.push_back(l.name);
  const std::size_t n_names = names.size(), n_ex = usable.size();
  pts.assign(n_ex, std::vector<Eigen::Vector3d>(n_names, Eigen::Vector3d::Zero()));
  has.assign(n_ex, std::vector<char>(n_names, 0));
  for(std::size_t e = 0; e < n_ex; ++e) {
    const double iod = internal::outer_eye_distance(*usable[e]);
    for(const auto& l : usable[e]->landmarks) {
      const std::size_t k = std::size_t(std::find(names.begin(), names.end(), l.name) - names.begin());
      pts[e][k] = l.position / iod;
      has[e][k] = 1;
    }
  }
  std::vector<std::size_t> count(n_names, 0);
  for(std::size_t e = 0; e < n_ex; ++e)
    for(std::size_t k = 0; k < n_names; ++k) count[k] += has[e][k];

  // start from the example with the most landmarks
  std::size_t first = 0;
  for(std::size_t e = 1; e < n_ex; ++e)
    if(std::count(has[e].begin(), has[e].end(), 1) > std::count(has[first].begin(), has[first].end(), 1)) first = e;
  std::vector<Eigen::Vector3d> mean = pts[first];
  std::vector<char> mean_has = has[first];
  std::vector<std::vector<Eigen::Vector3d>> aligned = pts;
  const int ro = int(std::find(names.begin(), names.end(), "right_eye_outer") - names.begin());
  const int lo = int(std::find(names.begin(), names.end(), "left_eye_outer") - names.begin());
  for(unsigned it = 0; it < options.iterations; ++it) {
    for(std::size_t e = 0; e < n_ex; ++e) {
      std::vector<Eigen::Vector3d> from, to;
      for(std::size_t k = 0; k < n_names; ++k)
        if(has[e][k] && mean_has[k]) from.push_back(pts[e][k]), to.push_back(mean[k]);
      Similarity_3 s;
      if(!internal::fit_similarity(from, to, std::vector<double>(from.size(), 1.0), s)) continue;
      for(std::size_t k = 0; k < n_names; ++k) aligned[e][k] = s(pts[e][k]);
    }
    std::vector<Eigen::Vector3d> next(n_names, Eigen::Vector3d::Zero());
    for(std::size_t k = 0; k < n_names; ++k) {
      for(std::size_t e = 0; e < n_ex; ++e)
        if(has[e][k]) next[k] += aligned[e][k];
      if(count[k]) next[k] /= double(count[k]);
      mean_has[k] = count[k] > 0;
    }
    // normalise the mean: IOD 1, centroid 0 (the gauge of the Procrustes problem)
    const double iod = (next[std::size_t(ro)] - next[std::size_t(lo)]).norm();
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    std::size_t m = 0;
    for(std::size_t k = 0; k < n_names; ++k)
      if(mean_has[k]) c += next[k], ++m;
    c /= double(std::max<std::size_t>(1, m));
    for(auto& p : next) p = (p - c) / iod;
    mean = next;
  }

  Face_shape_model model;
  model.n_examples = n_ex;
  for(std::size_t k = 0; k < n_names; ++k) {
    if(count[k] < options.min_examples) continue;
    double sum = 0;
    for(std::size_t e = 0; e < n_ex; ++e)
      if(has[e][k]) sum += (aligned[e][k] - mean[k]).squaredNorm();
    // n - 1: the mean was estimated from the same examples
    const double population = options.shape_variation * mean[k].norm();
    const double spread = std::sqrt(sum / double(count[k] - 1) + population * population);
    model.names.push_back(names[k]);
    model.mean.push_back(mean[k]);
    model.spread.push_back(std::max(options.min_spread, spread));
  }
  assign_unit_weights(model);
  return model;
}

/// \ingroup HF_head
/// options of `fit_face_shape_model()`.
struct Face_shape_fit_options {
  /// a detection farther than this many spreads from the fitted model is an outlier. With the
  /// spread as an RMS distance in 3D, a normally scattered landmark lies beyond 3 spreads with
  /// probability ~1e-5: a detection there is another point of the head, not a scattered one.
  double inlier_threshold = 3;
  /// the fitted rotation may turn the model this far from the head frame; a frame that is
  /// right to within the symmetry fit's and the pitch's error needs far less.
  double max_rotation_degrees = 30;
  unsigned refinement_iterations = 10;
};

/// \ingroup HF_head
/// the outcome of `fit_face_shape_model()`: detected ~ `transform(model.mean)`.
struct Face_shape_fit {
  bool valid = false;
  Similarity_3 transform;
  /// per model landmark, |detected - fitted| / (scale * spread); NaN where not detected.
  std::vector<double> standardized_residual;
  std::vector<char> inlier;
  std::size_t n_model = 0, n_detected = 0, n_inliers = 0;
  /// the inliers' share of the model's weight (each anatomical unit weighs 1): how much of a face
  /// the detections make. Missing landmarks count as not fitting, so a set that found only a
  /// nose scores low.
  double inlier_share = 0;
  /// the truncated quadratic cost (MSAC, Torr and Zisserman 2000) of the fit: the weighted sum
  /// over the model's landmarks of min(r^2, t^2), with t the inlier threshold and a missing
  /// landmark charged t^2; lower is more face-like, infinite without a valid fit.
  double cost = std::numeric_limits<double>::infinity();

  Eigen::Vector3d predicted(const Face_shape_model& model, std::size_t i) const { return transform(model.mean[i]); }
};

/// \ingroup HF_head
/// fits `model` to `detected` (canonical head coordinates of one head): least weighted median of
/// the standardized residuals (each landmark weighing `model.weight`, so each anatomical unit
/// weighs the same) over all similarity transforms through three detected landmarks whose
/// rotation stays within `max_rotation_degrees`, then a weighted refit (weights
/// `model.weight` / spread^2) on the inliers until they no longer change. Landmarks of `detected` the model does not know are
/// ignored. Invalid (with `valid` false) when fewer than three model landmarks were detected or
/// no triple gives an admissible transform.
inline Face_shape_fit fit_face_shape_model(const Face_shape_model& model, const Landmark_set& detected,
                                           const Face_shape_fit_options& options = {})
{
  Face_shape_fit fit;
  const std::size_t n = model.names.size();
  fit.n_model = n;
  fit.standardized_residual.assign(n, std::numeric_limits<double>::quiet_NaN());
  fit.inlier.assign(n, 0);
  std::vector<std::size_t> index;  // model index of each detected model landmark
  std::vector<Eigen::Vector3d> from, to;
  std::vector<double> spread, weight;
  const auto weight_of = [&](std::size_t i) { return model.weight.size() == n ? model.weight[i] : 1.0; };
  for(std::size_t i = 0; i < n; ++i)
    if(const Landmark* l = detected.find(model.names[i]); l && l->position.allFinite()) {
      index.push_back(i);
      from.push_back(model.mean[i]);
      to.push_back(l->position);
      spread.push_back(model.spread[i]);
      weight.push_back(weight_of(i));
    }
  const std::size_t m = index.size();
  fit.n_detected = m;
  if(m < 3) return fit;

  auto residuals = [&](const Similarity_3& s, std::vector<double>& r) {
    r.resize(m);
    for(std::size_t j = 0; j < m; ++j) r[j] = (s(from[j]) - to[j]).norm() / (s.scale * spread[j]);
  };
  // the weighted median residual: the smallest r with half the detections' weight at or below it
  const double half_weight = 0.5 * std::accumulate(weight.begin(), weight.end(), 0.0);
  std::vector<std::size_t> order(m);
  auto weighted_median = [&](const std::vector<double>& res) {
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return res[x] < res[y]; });
    double sum = 0;
    for(std::size_t j : order)
      if((sum += weight[j]) >= half_weight) return res[j];
    return res[order.back()];
  };
  double best_median = std::numeric_limits<double>::infinity();
  Similarity_3 best;
  std::vector<double> r;
  const std::vector<double> unit(3, 1.0);
  for(std::size_t a = 0; a < m; ++a)
    for(std::size_t b = a + 1; b < m; ++b)
      for(std::size_t c = b + 1; c < m; ++c) {
        Similarity_3 s;
        if(!internal::fit_similarity({from[a], from[b], from[c]}, {to[a], to[b], to[c]}, unit, s)) continue;
        if(s.rotation_degrees() > options.max_rotation_degrees) continue;
        residuals(s, r);
        if(const double med = weighted_median(r); med < best_median) best_median = med, best = s;
      }
  if(!std::isfinite(best_median)) return fit;

  std::vector<char> inlier(m, 0);
  residuals(best, r);
  for(std::size_t j = 0; j < m; ++j) inlier[j] = r[j] <= options.inlier_threshold;
  for(unsigned it = 0; it < options.refinement_iterations; ++it) {
    std::vector<Eigen::Vector3d> f, t;
    std::vector<double> w;
    for(std::size_t j = 0; j < m; ++j)
      if(inlier[j]) f.push_back(from[j]), t.push_back(to[j]), w.push_back(weight[j] / (spread[j] * spread[j]));
    Similarity_3 s;
    if(f.size() < 3 || !internal::fit_similarity(f, t, w, s) || s.rotation_degrees() > options.max_rotation_degrees) break;
    residuals(s, r);
    std::vector<char> next(m);
    for(std::size_t j = 0; j < m; ++j) next[j] = r[j] <= options.inlier_threshold;
    best = s;
    if(next == inlier) break;
    inlier = next;
  }
  residuals(best, r);
  fit.valid = true;
  fit.transform = best;
  for(std::size_t j = 0; j < m; ++j) {
    fit.standardized_residual[index[j]] = r[j];
    fit.inlier[index[j]] = r[j] <= options.inlier_threshold;
    fit.n_inliers += fit.inlier[index[j]];
  }
  const double t2 = options.inlier_threshold * options.inlier_threshold;
  double total = 0, fitting = 0;
  fit.cost = 0;
  for(std::size_t i = 0; i < n; ++i) {
    const double res = fit.standardized_residual[i], w = weight_of(i);
    total += w;
    fitting += fit.inlier[i] ? w : 0;
    fit.cost += w * (std::isnan(res) ? t2 : std::min(res * res, t2));
  }
  fit.inlier_share = total > 0 ? fitting / total : 0;
  return fit;
}

/// \ingroup HF_head
/// writes the model as JSON: `{"names":[...],"mean":[[x,y,z],...],"spread":[...],"examples":N}`.
inline void write_face_shape_model_json(std::ostream& os, const Face_shape_model& model)
{
  using internal::json_number;
  os << "{\n \"coordinates\": \"canonical head coordinates: x the subject's right, y forward, z up; IOD 1\",\n"
     << " \"examples\": " << model.n_examples << ",\n \"landmarks\": [";
  for(std::size_t i = 0; i < model.names.size(); ++i)
    os << (i ? ",\n" : "\n") << "  {\"name\": \"" << internal::json_escape(model.names[i]) << "\", \"mean\": ["
       << json_number(model.mean[i].x()) << ", " << json_number(model.mean[i].y()) << ", " << json_number(model.mean[i].z())
       << "], \"spread\": " << json_number(model.spread[i]) << "}";
  os << "\n ]\n}\n";
}

/// \ingroup HF_head
/// reads a model written by `write_face_shape_model_json()`; throws `Invalid_input`.
inline Face_shape_model face_shape_model_from_json(const Json_value& document)
{
  const Json_value* list = document.member("landmarks");
  if(!list || list->type != Json_value::Type::array) throw Invalid_input("face model JSON: no \"landmarks\" array");
  Face_shape_model model;
  if(const Json_value* n = document.member("examples"); n && n->type == Json_value::Type::number && n->number >= 0)
    model.n_examples = std::size_t(n->number);
  for(const auto& entry : list->array) {
    const Json_value* name = entry.member("name");
    const Json_value* mean = entry.member("mean");
    const Json_value* spread = entry.member("spread");
    if(!name || name->type != Json_value::Type::string) throw Invalid_input("face model JSON: an entry without a name");
    if(!mean || mean->type != Json_value::Type::array || mean->array.size() != 3 ||
       std::any_of(mean->array.begin(), mean->array.end(), [](const Json_value& v) { return v.type != Json_value::Type::number; }))
      throw Invalid_input("face model JSON: '" + name->string + "' has no numeric [x, y, z] mean");
    if(!spread || spread->type != Json_value::Type::number || !(spread->number > 0))
      throw Invalid_input("face model JSON: '" + name->string + "' has no positive spread");
    model.names.push_back(name->string);
    model.mean.emplace_back(mean->array[0].number, mean->array[1].number, mean->array[2].number);
    model.spread.push_back(spread->number);
  }
  assign_unit_weights(model);
  if(model.index_of("right_eye_outer") < 0 || model.index_of("left_eye_outer") < 0 || model.names.size() < 3)
    throw Invalid_input("face model JSON: needs at least three landmarks, the outer eye corners among them");
  return model;
}

/// \ingroup HF_head
/// the landmarks of an annotated head (`{"landmarks":[...], "frame":{"up":"+y","forward":"+z"}}`,
/// the ground-truth format) in canonical head coordinates, for `build_face_shape_model()`;
/// throws `Invalid_input` without the frame's axes.
inline Landmark_set annotated_head_in_canonical_coordinates(const Json_value& document)
{
  const Json_value* frame = document.member("frame");
  const Json_value* up = frame ? frame->member("up") : nullptr;
  const Json_value* forward = frame ? frame->member("forward") : nullptr;
  if(!up || !forward || up->type != Json_value::Type::string || forward->type != Json_value::Type::string)
    throw Invalid_input("annotated head: no \"frame\" with \"up\" and \"forward\" axes");
  Head_frame axes;  // at the origin, unit scale: canonical coordinates are then the axes' components
  axes.up = parse_axis(up->string);
  axes.forward = parse_axis(forward->string);
  if(std::abs(axes.up.dot(axes.forward)) > 0.5) throw Invalid_input("annotated head: up and forward are the same axis");
  axes.right = axes.forward.cross(axes.up);
  Landmark_set set = landmarks_from_json(document);
  for(auto& l : set.landmarks) l.position = axes.to_canonical(l.position);
  return set;
}

/// \ingroup HF_head
/// options of `check_landmarks_with_face_model()`.
struct Face_model_check_options {
  Face_shape_fit_options fit;
  /// an outlier or a missing landmark is put where the fitted model predicts it, at the nearest
  /// vertex, when that vertex lies within this many spreads of the prediction; otherwise it is
  /// reported missing (a hole, a cut or a crop where the face model puts it). With false, every
  /// outlier is reported missing and nothing is predicted.
  bool predict_from_model = true;
  double max_surface_gap = 1.0;
};

/// \ingroup HF_head
/// what `check_landmarks_with_face_model()` did.
struct Face_model_check_report {
  Face_shape_fit fit;
  std::vector<std::string> replaced;   ///< detected, but outliers: now at the model's prediction
  std::vector<std::string> predicted;  ///< not detected: placed at the model's prediction
  std::vector<std::string> removed;    ///< outliers with no surface at the prediction: now missing
  /// the face score in [0, 1]: the share of the model's landmarks that the detectors found where a
  /// face has them (`Face_shape_fit::inlier_share`), 0 without a valid fit.
  double face_score = 0;
};

/// \ingroup HF_head
/// checks `landmarks` (input coordinates; `canonical` maps a point to canonical head coordinates,
/// `from_canonical` back) against `model`: fits it robustly, gives every landmark of the model a
/// confidence `exp(-r^2 / 2)` from its standardized residual `r`, and replaces each outlier and
/// each missing model landmark by the model's prediction at the nearest vertex of `vertices` (input
/// coordinates; index = the landmark's `vertex`), with source "face_model" and confidence 0, or
/// reports it missing when no vertex lies near the prediction or the nearest one is on the mesh's
/// border (`on_border`, per vertex, when given: a cut or a crop's rim is not where the landmark
/// is). Landmarks the model does not know keep their place and get no confidence. Without a valid
/// fit nothing changes and the score is 0.
template <class ToCanonical, class FromCanonical>
Face_model_check_report check_landmarks_with_face_model(const Face_shape_model& model, Landmark_set& landmarks,
                                                        const std::vector<Eigen::Vector3d>& vertices,
                                                        const ToCanonical& canonical, const FromCanonical& from_canonical,
                                                        const Face_model_check_options& options = {},
                                                        const std::vector<char>* on_border = nullptr)
{
  Face_model_check_report report;
  Landmark_set in_frame;
  for(const auto& l : landmarks.landmarks) in_frame.landmarks.push_back({l.name, canonical(l.position), l.vertex, l.area});
  report.fit = fit_face_shape_model(model, in_frame, options.fit);
  const Face_shape_fit& fit = report.fit;
  if(!fit.valid) return report;
  report.face_score = fit.inlier_share;

  auto nearest_vertex = [&](const Eigen::Vector3d& p) {
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for(std::size_t v = 0; v < vertices.size(); ++v)
      if(const double d = (vertices[v] - p).squaredNorm(); d < best_d) best_d = d, best = v;
    return std::make_pair(best, std::sqrt(best_d));
  };
  for(std::size_t i = 0; i < model.names.size(); ++i) {
    const std::string& name = model.names[i];
    auto it = std::find_if(landmarks.landmarks.begin(), landmarks.landmarks.end(), [&](const Landmark& l) { return l.name == name; });
    const bool found = it != landmarks.landmarks.end();
    if(found && fit.inlier[i]) {
      const double r = fit.standardized_residual[i];
      it->confidence = std::exp(-0.5 * r * r);
      it->source = "detector";
      continue;
    }
    const Eigen::Vector3d prediction = from_canonical(fit.predicted(model, i));
    const auto [v, gap] = vertices.empty() ? std::make_pair(std::size_t(0), std::numeric_limits<double>::infinity())
                                           : nearest_vertex(prediction);
    const bool on_surface = options.predict_from_model && gap <= options.max_surface_gap * fit.transform.scale * model.spread[i] &&
                            !(on_border && v < on_border->size() && (*on_border)[v]);
    if(on_surface) {
      Landmark l{name, vertices[v], std::int64_t(v), "face_model"};
      l.confidence = 0;
      l.source = "face_model";
      if(found) *it = l, report.replaced.push_back(name);
      else {
        landmarks.landmarks.push_back(l);
        landmarks.missing.erase(std::remove_if(landmarks.missing.begin(), landmarks.missing.end(),
                                               [&](const Missing_landmark& m) { return m.name == name; }),
                                landmarks.missing.end());
        report.predicted.push_back(name);
      }
    } else if(found) {
      char buffer[160];
      std::snprintf(buffer, sizeof buffer, "the detection lies %.1f spreads off the face model's constellation%s",
                    fit.standardized_residual[i],
                    options.predict_from_model ? ", and no surface (or only the mesh's border) lies where the model puts it" : "");
      landmarks.missing.push_back({name, buffer});
      landmarks.landmarks.erase(it);
      report.removed.push_back(name);
    }
  }
  return report;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_FACE_SHAPE_MODEL_H
