// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_SRC_TERRAIN_STUDY_H
#define CGAL_HEAD_FEATURES_SRC_TERRAIN_STUDY_H

// The smoothing study of seed 001 (Approach 2): the points of a terrain cloud are averaged per
// grid cell at several cell sizes; every registered estimator runs on the TIN of the cell means
// (irregular) and on the regular grid of the same means, and the two are compared cell by cell.
// Used by `head_features compare --terrain`, examples/compare_estimators_example.cpp and the tests.
// Kept free of CGAL headers; the work is in terrain_study.cpp.

#include <Eigen/Core>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace CGAL_Head_features {
namespace study {

/// what to run; the defaults are the seed's.
struct Smoothing_study_options {
  /// in data units (metres for LiDAR); the seed's six sizes
  std::vector<double> cell_sizes{0.5, 1, 2, 4, 8, 16};
  /// registry names or aliases; empty: every estimator in `estimator_registry()`
  std::vector<std::string> methods;
  /// a cell size is dropped when fewer than this fraction of the cells whose centre lies in the
  /// convex hull of the points receive a point: the TIN would then bridge holes the grid has
  double min_filled_fraction = 0.6;
  /// a cell size is dropped when fewer cells than this receive a point: too few for statistics
  std::size_t min_filled_cells = 100;
  /// an error beyond Q3 + factor * IQR of the method's errors is an outlier (trimmed columns)
  double outlier_iqr_factor = 3;
  /// called with a short description before each step (may be empty)
  std::function<void(const std::string&)> progress;
};

/// one cell size: how well the points fill it and the two meshes built from it.
struct Smoothing_resolution {
  double cell_size = 0;
  std::size_t n_cells_in_hull = 0;  ///< cells whose centre lies in the convex hull of the points
  std::size_t n_filled_cells = 0;   ///< cells holding at least one point
  double filled_fraction = 0;       ///< filled cells in the hull / cells in the hull
  bool used = false;
  std::string dropped_because;      ///< empty when used
  std::size_t n_tin_vertices = 0, n_grid_vertices = 0;
  std::size_t n_compared = 0;       ///< cells interior to both meshes (neither on nor next to a border)
};

/// one line of study.csv: an estimator at one cell size, for one quantity ("mean" or "gaussian").
struct Smoothing_row {
  std::string method, quantity;
  double cell_size = 0;
  std::size_t n_used = 0;      ///< compared cells where the estimator gave a value on both meshes
  double l1 = 0;               ///< sum |tin - grid| / sum |grid|
  double correlation = 0;      ///< Pearson between the TIN and the grid values
  double l1_trimmed = 0, correlation_trimmed = 0;
  std::size_t n_outliers = 0;
  double seconds = 0;          ///< both estimator runs
};

struct Smoothing_study_result {
  std::string input;                               ///< a description of the cloud
  std::size_t n_points = 0;
  double outlier_iqr_factor = 3;
  std::vector<std::string> methods;                ///< canonical registry names, registry order
  std::vector<Smoothing_resolution> resolutions;   ///< every requested cell size, used or not
  std::vector<Smoothing_row> rows;                 ///< used cell size x method x quantity
  std::vector<std::string> failures;               ///< estimator runs that threw
  double seconds = 0;
};

/// runs every chosen estimator on the TIN and the grid of the cell means at every cell size the
/// density can fill; throws `Invalid_input` for an unknown method, no points or a bad cell size.
Smoothing_study_result run_smoothing_study(const std::vector<Eigen::Vector3d>& points,
                                           const Smoothing_study_options& options = {},
                                           const std::string& input_description = {});

struct Smoothing_study_files {
  std::filesystem::path csv, markdown;
  std::vector<std::filesystem::path> plots;
};

/// writes study.csv, study.md and smoothing_<quantity>.png (error and correlation against the
/// cell size, one curve per estimator) into `directory`, each atomically; throws `Io_error`.
Smoothing_study_files write_smoothing_study_outputs(const Smoothing_study_result& result,
                                                    const std::filesystem::path& directory,
                                                    const std::vector<std::filesystem::path>& inputs = {});

} // namespace study
} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_SRC_TERRAIN_STUDY_H
