// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_SRC_TERRAIN_PIPELINE_H
#define CGAL_HEAD_FEATURES_SRC_TERRAIN_PIPELINE_H

// The terrain pipeline of seed 001 behind `head_features terrain`: airborne points -> filters ->
// 2.5D Delaunay TIN -> per-vertex slope, aspect, K and H (any registered estimator) -> regular
// grids -> optionally tree crowns found by a circular Hough transform on the mean-curvature grid.

#include "estimator_registry.h"
#include <CGAL_Head_features/terrain/crown_matching.h>
#include <CGAL_Head_features/terrain/point_cloud_io.h>
#include <CGAL_Head_features/terrain/rasterize.h>
#include <CGAL_Head_features/terrain/terrain_tin.h>
#include <CGAL_Head_features/terrain/terrain_types.h>

#include "tree_crowns.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_Head_features {

/// what `run_terrain_pipeline` does; lengths in the units of the points (metres for LiDAR).
struct Terrain_pipeline_options {
  Point_cloud_filter_options filters;
  /// grid cell side; 0: the median nearest-neighbour spacing of the points rounded up to 1, 2 or
  /// 5 times a power of ten, the finest grid whose cells the TIN still resolves
  double cell_size = 0;
  /// TIN border trimming (`Tin_options::max_edge_length`); < 0: 8 times the median spacing;
  /// 0: keep the whole convex hull. Three times, as first planned, trims deep into uniformly
  /// random clouds: the nearest neighbour is much closer than the longest edge of a typical
  /// Delaunay triangle (14,078 of 28,775 faces trimmed on 14,400 random points, doc/terrain.md)
  double max_edge_length = -1;
  /// when the filtered points average at least this many per grid cell ((cell / spacing)^2), the
  /// TIN is built from the mean point of each cell (`average_points_per_cell`) instead of the raw
  /// points; 0 = never. A curvature estimate's noise grows like the height noise / spacing^2, so
  /// on dense clouds the raw TIN's H noise swamps a tree crown's H; averaging n points per cell
  /// divides the height noise by sqrt(n) and the spacing becomes the cell (doc/terrain.md)
  double average_at_points_per_cell = 3;
  std::string h_method = "so", k_method = "gb2";  ///< registry names for H and K
  Raster_method raster = Raster_method::tin_interpolation;
  bool crowns = false;
  /// the detector; all but `hough_tin` work on the canopy height model of the filtered points
  Crown_method crown_method = Crown_method::watershed;
  Canopy_surface_options canopy;
  Canopy_crown_options canopy_crowns;    ///< its `method` is set from `crown_method`
  Crown_detection_options crown_options; ///< `hough_tin` only
  /// called with a short description before each step (may be empty)
  std::function<void(const std::string&)> progress;
};

/// the majority label under each crown (see `label_crowns`).
struct Crown_labelling {
  /// per crown: the most frequent class among the labelled points (class >= 0) inside its circle,
  /// ties to the smaller class; -1 when no labelled point lies inside
  std::vector<std::int32_t> label_of_crown;
  std::map<std::int32_t, std::size_t> crowns_per_label;
};

struct Terrain_pipeline_result {
  std::size_t n_read = 0;
  Point_cloud_filter_report filter_report;
  std::string source_format;
  /// the coordinate reference system of the points (`Terrain_point_cloud::crs`), given to every output
  std::string crs;
  double median_spacing = 0;       ///< of the filtered points, nearest neighbour in xy
  double max_edge_length = 0;      ///< used for trimming (0 = none)
  double cell_size = 0;            ///< used for the grids
  /// whether the TIN was built from the per-cell mean points (`average_at_points_per_cell`)
  bool averaged_per_cell = false;
  std::size_t n_tin_points = 0;    ///< points given to the TIN: filtered, or cell means
  Tin_report tin_report;
  Mesh tin;
  /// point of each TIN vertex among the `n_tin_points` (the filtered points or the cell means)
  std::vector<std::size_t> point_of_vertex;
  /// per TIN vertex (index order): degrees, degrees clockwise from north, 1/length, 1/length^2
  std::vector<double> slope, aspect, mean_curvature, gaussian_curvature;
  Estimation_report h_report, k_report;
  std::string h_method, k_method;  ///< canonical registry names
  /// height, slope, aspect, mean_curvature, gaussian_curvature: one layout, `cell_size`
  std::vector<Terrain_grid> grids;
  std::vector<Tree_crown> crowns;
  Crown_method crown_method = Crown_method::watershed;
  /// the canopy height model (with `crowns` by a canopy method; empty otherwise)
  Canopy_height_model canopy;
  Terrain_grid canopy_curvature;   ///< `hough`: the mean curvature of the CHM it searched
  Hough_trace hough_trace;         ///< `hough`, `hough_tin`: every circle and its fate
  Crown_labelling crown_labels;    ///< empty without classification
  std::vector<std::pair<std::string, double>> timings;  ///< seconds per step, in order
  double seconds = 0;

  const Terrain_grid& grid(const std::string& name) const;
};

/// returns the median over (up to 20,000 evenly spread) points of the xy distance to the nearest
/// other point with a different xy; 0 with fewer than two distinct positions.
double median_nearest_neighbour_spacing(const std::vector<Eigen::Vector3d>& points);

/// returns the smallest value 1, 2 or 5 times a power of ten that is >= `length` (> 0).
double round_up_to_1_2_5(double length);

/// labels every crown by the majority class of the labelled points of `cloud` inside it.
Crown_labelling label_crowns(const std::vector<Tree_crown>& crowns, const Terrain_point_cloud& cloud);

/// filters `cloud` (consumed), builds the TIN, computes slope, aspect, H and K per vertex and
/// rasterises them, and with `options.crowns` detects crowns on the mean-curvature grid.
/// \throws Invalid_input for unknown estimators, bad options, or too few points after filtering;
///         the messages of the pieces are kept
Terrain_pipeline_result run_terrain_pipeline(Terrain_point_cloud cloud, const Terrain_pipeline_options& options);

/// writes into `directory`: tin.ply (binary, vertex properties slope, aspect, mean_curvature,
/// gaussian_curvature), <grid>.tif, <grid>.asc and <grid>.png for every grid, with crowns
/// crowns.csv, crowns.geojson (with crowns.prj), crowns_mean_curvature.png and crowns_height.png, and report.json
/// (counts, reports, timings, including `extra_timings` such as reading, first). `result.crs` goes
/// into every GeoTIFF, the GeoJSON's `crs` member (as an EPSG URN when it has a code) and the .prj;
/// one GDAL cannot interpret is named in report.json and left out of the files. Every file is
/// written atomically and none may be one of `inputs`. \returns the files written
std::vector<std::filesystem::path> write_terrain_outputs(const Terrain_pipeline_result& result,
                                                         const std::filesystem::path& directory,
                                                         const std::vector<std::filesystem::path>& inputs = {},
                                                         const std::vector<std::pair<std::string, double>>& extra_timings = {});

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_SRC_TERRAIN_PIPELINE_H
