// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_LANDMARK_SCORING_H
#define CGAL_HEAD_FEATURES_LANDMARK_SCORING_H

// Scoring of predicted landmarks against ground truth, the same figures as
// /work/shared/tools/score_landmarks.py: the error of each landmark divided by the inter-ocular
// distance (IOD, between the ground-truth outer eye corners), with a missing landmark counting
// as a failure.

#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/landmarks.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_head
/// the error of one ground-truth landmark; `missing` when it was not predicted (errors NaN).
struct Landmark_error {
  std::string name;
  bool missing = true;
  double error = std::numeric_limits<double>::quiet_NaN();  ///< in mesh units
  double nme = std::numeric_limits<double>::quiet_NaN();    ///< error / IOD
};

/// \ingroup HF_head
/// the summary of `score_landmarks()`; shares are of all ground-truth landmarks.
struct Landmark_score {
  std::vector<Landmark_error> errors;  ///< in ground-truth order
  double iod = 0;
  std::size_t n_gt = 0, n_predicted = 0, n_missing = 0;
  double mean_nme = std::numeric_limits<double>::quiet_NaN();      ///< over predicted landmarks
  double median_nme = std::numeric_limits<double>::quiet_NaN();    ///< over predicted landmarks
  double median_nme_all = std::numeric_limits<double>::quiet_NaN();///< over all, missing = infinity
  double share_below_5_percent = 0, share_below_10_percent = 0;
  double mean_nme_penalised = 0;  ///< missing landmarks and errors above 1 IOD charged 1 IOD

  const Landmark_error* find(const std::string& name) const
  {
    for(const auto& e : errors)
      if(e.name == name) return &e;
    return nullptr;
  }
};

/// \ingroup HF_head
/// returns `name` lower-cased with '-' and ' ' turned into '_' (the scorer's name matching).
inline std::string normalise_landmark_name(const std::string& name)
{
  std::string out;
  std::size_t b = 0, e = name.size();
  while(b < e && std::isspace(static_cast<unsigned char>(name[b]))) ++b;
  while(e > b && std::isspace(static_cast<unsigned char>(name[e - 1]))) --e;
  for(std::size_t i = b; i < e; ++i) {
    const char c = name[i];
    out += (c == '-' || c == ' ') ? '_' : char(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

namespace internal {
inline double median_of_sorted(const std::vector<double>& v)
{
  if(v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}
} // namespace internal

/// \ingroup HF_head
/// scores `predicted` against `ground_truth` as score_landmarks.py does (names matched by
/// `normalise_landmark_name()`, the first of duplicate predictions kept); throws `Invalid_input`
/// when the ground truth lacks right_eye_outer or left_eye_outer (no IOD).
inline Landmark_score score_landmarks(const Landmark_set& ground_truth, const Landmark_set& predicted)
{
  Landmark_score score;
  const Landmark* right = nullptr;
  const Landmark* left = nullptr;
  for(const auto& l : ground_truth.landmarks) {
    const std::string n = normalise_landmark_name(l.name);
    if(n == "right_eye_outer") right = &l;
    if(n == "left_eye_outer") left = &l;
  }
  if(!right || !left) throw Invalid_input("score_landmarks: the ground truth needs right_eye_outer and left_eye_outer");
  score.iod = (right->position - left->position).norm();
  if(!(score.iod > 0)) throw Invalid_input("score_landmarks: the ground-truth outer eye corners coincide");

  std::vector<double> found, all;
  for(const auto& gt : ground_truth.landmarks) {
    Landmark_error e;
    e.name = normalise_landmark_name(gt.name);
    for(const auto& p : predicted.landmarks)
      if(normalise_landmark_name(p.name) == e.name && p.position.allFinite()) {
        e.missing = false;
        e.error = (p.position - gt.position).norm();
        e.nme = e.error / score.iod;
        break;
      }
    score.errors.push_back(e);
    if(!e.missing) found.push_back(e.nme);
    all.push_back(e.missing ? std::numeric_limits<double>::infinity() : e.nme);
  }
  std::sort(found.begin(), found.end());
  std::sort(all.begin(), all.end());
  score.n_gt = all.size();
  score.n_predicted = found.size();
  score.n_missing = score.n_gt - score.n_predicted;
  if(!found.empty()) {
    double sum = 0;
    for(double x : found) sum += x;
    score.mean_nme = sum / double(found.size());
  }
  score.median_nme = internal::median_of_sorted(found);
  score.median_nme_all = internal::median_of_sorted(all);
  double penalised = 0;
  std::size_t below5 = 0, below10 = 0;
  for(double x : all) {
    below5 += x < 0.05;
    below10 += x < 0.10;
    penalised += std::min(x, 1.0);
  }
  if(score.n_gt) {
    score.share_below_5_percent = double(below5) / double(score.n_gt);
    score.share_below_10_percent = double(below10) / double(score.n_gt);
    score.mean_nme_penalised = penalised / double(score.n_gt);
  }
  return score;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_LANDMARK_SCORING_H
