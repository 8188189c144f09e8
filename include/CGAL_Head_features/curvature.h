// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_CURVATURE_H
#define CGAL_HEAD_FEATURES_CURVATURE_H

// The curvature package in one include: the per-vertex result type and every estimator of
// curvature/ (one-ring, tensor and fitting methods).

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/curvature/corrected_curvatures.h>
#include <CGAL_Head_features/curvature/cotangent_laplacian_curvatures.h>
#include <CGAL_Head_features/curvature/gauss_bonnet_curvatures.h>
#include <CGAL_Head_features/curvature/hildebrandt_polthier_curvatures.h>
#include <CGAL_Head_features/curvature/jet_fitting_curvatures.h>
#include <CGAL_Head_features/curvature/meyer_curvatures.h>
#include <CGAL_Head_features/curvature/paraboloid_fitting_curvatures.h>
#include <CGAL_Head_features/curvature/taubin_curvatures.h>
#include <CGAL_Head_features/curvature/watanabe_belyaev_curvatures.h>
#include <CGAL_Head_features/curvature/weighted_mls_curvatures.h>

#endif // CGAL_HEAD_FEATURES_CURVATURE_H
