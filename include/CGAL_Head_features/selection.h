// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_SELECTION_H
#define CGAL_HEAD_FEATURES_SELECTION_H

// The selection package in one include: every public header of selection/ (vertex evaluation:
// quantity, percent normalisation, truncation; thresholds; k-ring morphology; connected regions).

#include <CGAL_Head_features/selection/vertex_evaluation.h>
#include <CGAL_Head_features/selection/vertex_selection.h>
#include <CGAL_Head_features/selection/selection_morphology.h>
#include <CGAL_Head_features/selection/vertex_regions.h>

#endif // CGAL_HEAD_FEATURES_SELECTION_H
