// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_HEAD_H
#define CGAL_HEAD_FEATURES_HEAD_H

// The head package in one include: every public header of head/ (frame, important areas, their
// separation and area features, eye fissures, ear points, control points and secondary control
// points, the face-shape model, landmark files and their scoring, facial landmark detection).

#include <CGAL_Head_features/head/area_features.h>
#include <CGAL_Head_features/head/area_separation.h>
#include <CGAL_Head_features/head/control_points.h>
#include <CGAL_Head_features/head/default_face_shape_model.h>
#include <CGAL_Head_features/head/ear_points.h>
#include <CGAL_Head_features/head/eye_fissure.h>
#include <CGAL_Head_features/head/face_shape_model.h>
#include <CGAL_Head_features/head/facial_landmarks.h>
#include <CGAL_Head_features/head/head_frame.h>
#include <CGAL_Head_features/head/important_areas.h>
#include <CGAL_Head_features/head/landmark_scoring.h>
#include <CGAL_Head_features/head/secondary_control_point_options.h>
#include <CGAL_Head_features/head/secondary_control_points.h>
#include <CGAL_Head_features/io/landmark_io.h>
#include <CGAL_Head_features/landmarks.h>

#endif // CGAL_HEAD_FEATURES_HEAD_H
