#!/usr/bin/env python3
"""Writes include/CGAL_Head_features/head/default_face_shape_model.h from a model JSON of
`head_features face-model` (the built-in model is that JSON as a table):

    head_features face-model ../shared/data/*.landmarks.json -o model.json
    tools/write_default_face_model.py model.json > include/CGAL_Head_features/head/default_face_shape_model.h
"""
import json, sys

m = json.load(open(sys.argv[1]))
rows = ",\n".join('      {"%s", {%.6f, %.6f, %.6f}, %.4f}' % (l["name"], *l["mean"], l["spread"]) for l in m["landmarks"])
print('''// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_DEFAULT_FACE_SHAPE_MODEL_H
#define CGAL_HEAD_FEATURES_DEFAULT_FACE_SHAPE_MODEL_H

// The built-in face shape model: the output of `head_features face-model` on the annotated
// heads described in doc/head_pipeline.md ("The face shape model"), written out as a table by
// tools/write_default_face_model.py.

#include <CGAL_Head_features/head/face_shape_model.h>

namespace CGAL_Head_features {

/// \\ingroup HF_head
/// the built-in `Face_shape_model`: a point distribution model (Cootes et al. 1995) of %d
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
%s};
    Face_shape_model m;
    m.n_examples = %d;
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

#endif // CGAL_HEAD_FEATURES_DEFAULT_FACE_SHAPE_MODEL_H''' % (m["examples"], rows, m["examples"]))
