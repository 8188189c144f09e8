// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_TERRAIN_H
#define CGAL_HEAD_FEATURES_TERRAIN_H

// The terrain package in one include: every public header of terrain/ (point clouds and their
// readers, TINs, grids, the canopy surface, morphometry, crown segmentation and matching, the
// synthetic forest). These headers need CGAL, Eigen and Boost only; GDAL and OpenCV are used by
// the terrain part of the tools library, not here.

#include <CGAL_Head_features/terrain/canopy_surface.h>
#include <CGAL_Head_features/terrain/crown_matching.h>
#include <CGAL_Head_features/terrain/crown_segmentation.h>
#include <CGAL_Head_features/terrain/morphometry.h>
#include <CGAL_Head_features/terrain/point_cloud_io.h>
#include <CGAL_Head_features/terrain/rasterize.h>
#include <CGAL_Head_features/terrain/synthetic_forest.h>
#include <CGAL_Head_features/terrain/terrain_tin.h>
#include <CGAL_Head_features/terrain/terrain_types.h>

#endif // CGAL_HEAD_FEATURES_TERRAIN_H
