// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_DEFAULT_FACE_SHAPE_MODEL_H
#define CGAL_HEAD_FEATURES_DEFAULT_FACE_SHAPE_MODEL_H

// The built-in face shape model: the output of `head_features face-model` on the annotated
// heads described in doc/head_pipeline.md ("The face shape model"), written out as a table by
// tools/write_default_face_model.py.

#include <CGAL_Head_features/head/face_shape_model.h>

namespace CGAL_Head_features {

/// \ingroup HF_head
/// the built-in `Face_shape_model`: a point distribution model (Cootes et al. 1995) of 5
/// annotated heads of different kinds, canonical coordinates with IOD 1; which heads they are is
/// in doc/head_pipeline.md.
inline const Face_shape_model& default_face_shape_model()
{
  static const Face_shape_model model = [] {
    struct Row {
      const char* name;
      double mean[3];
      double spread;
    };
    static const Row rows[] = {
      {"right_eye_outer", {0.497665, 0.001368, 0.241991}, 0.0543},
      {"right_eye_inner", {0.198283, 0.070079, 0.237954}, 0.0500},
      {"left_eye_inner", {-0.198919, 0.068383, 0.234254}, 0.0500},
      {"left_eye_outer", {-0.502323, 0.003962, 0.246212}, 0.0584},
      {"right_eye_upper_lid_outer", {0.394852, 0.084212, 0.271971}, 0.0615},
      {"right_eye_upper_lid_inner", {0.288676, 0.098539, 0.278217}, 0.0500},
      {"right_eye_lower_lid_outer", {0.389901, 0.074145, 0.218830}, 0.0513},
      {"right_eye_lower_lid_inner", {0.298984, 0.084462, 0.223981}, 0.0500},
      {"left_eye_upper_lid_outer", {-0.402257, 0.094439, 0.278807}, 0.0659},
      {"left_eye_upper_lid_inner", {-0.295381, 0.104102, 0.279750}, 0.0514},
      {"left_eye_lower_lid_outer", {-0.396454, 0.079116, 0.221957}, 0.0589},
      {"left_eye_lower_lid_inner", {-0.303738, 0.089061, 0.223569}, 0.0500},
      {"right_mouth_corner", {0.280361, 0.109133, -0.493139}, 0.0912},
      {"left_mouth_corner", {-0.281972, 0.111794, -0.486192}, 0.0842},
      {"upper_lip_top_mid", {0.006932, 0.325877, -0.406146}, 0.0500},
      {"lower_lip_bottom_mid", {-0.012947, 0.271699, -0.630105}, 0.0978},
      {"nose_tip", {-0.002470, 0.490117, -0.141866}, 0.0601},
      {"nose_root", {-0.007240, 0.244279, 0.319150}, 0.0500},
      {"nose_bridge", {0.003872, 0.263026, 0.274813}, 0.0500},
      {"right_nostril", {0.147914, 0.282605, -0.224218}, 0.0500},
      {"left_nostril", {-0.150671, 0.270253, -0.221606}, 0.0571},
      {"chin", {0.012086, 0.195018, -0.963593}, 0.0899},
      {"right_ear_top", {0.928480, -0.915512, 0.315010}, 0.1233},
      {"right_ear_bottom", {0.807729, -0.806692, -0.321348}, 0.0997},
      {"left_ear_top", {-0.897145, -0.901117, 0.310588}, 0.1337},
      {"left_ear_bottom", {-0.804220, -0.792350, -0.288839}, 0.1159}};
    Face_shape_model m;
    m.n_examples = 5;
    for(const Row& r : rows) {
      m.names.emplace_back(r.name);
      m.mean.emplace_back(r.mean[0], r.mean[1], r.mean[2]);
      m.spread.push_back(r.spread);
    }
    assign_unit_weights(m);
    return m;
  }();
  return model;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_DEFAULT_FACE_SHAPE_MODEL_H
