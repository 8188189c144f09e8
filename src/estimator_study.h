// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_SRC_ESTIMATOR_STUDY_H
#define CGAL_HEAD_FEATURES_SRC_ESTIMATOR_STUDY_H

// The reproducible estimator comparison (seed 001, Approach 1, generalised): every registered
// estimator on analytic surfaces at four resolutions, compared with the exact curvature.
// Used by `head_features compare`, examples/compare_estimators_example.cpp and the tests.
// Kept free of CGAL headers so that its users compile fast; the work is in estimator_study.cpp.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace CGAL_Head_features {
namespace study {

/// what to run; the defaults reproduce doc/estimator_comparison.md.
struct Study_options {
  /// smaller meshes (a few seconds); the test suite runs this
  bool quick = false;
  /// registry names or aliases; empty: every estimator in `estimator_registry()`
  std::vector<std::string> methods;
  /// names from `study_surface_names()`; empty: all of them
  std::vector<std::string> surfaces;
  /// seeds the jittered sampling of every surface
  unsigned seed = 2017;
  /// an error beyond Q3 + factor * IQR of the method's errors on that mesh is an outlier
  double outlier_iqr_factor = 3;
  /// the noise part: every vertex of the clean mesh is moved along its (area-weighted) normal by
  /// s * e * z, e the mesh's mean edge length and z ~ N(0, 1) drawn once per vertex from `seed`
  /// (the same z at every level), for each s here; empty: no noise part
  std::vector<double> noise_levels{0, 0.02, 0.05, 0.1, 0.2};
  /// the surfaces of the noise part; empty: those of torus and franke that are chosen, or the
  /// chosen surfaces if neither is
  std::vector<std::string> noise_surfaces;
  /// the resolution of the noise part: 0 (coarsest) .. 3 (finest, the default)
  unsigned noise_resolution = 3;
  /// at every noise level, also run each fitting estimator at each value of its scale parameter
  /// (`study_bandwidth_sweeps()`)
  bool bandwidth_sweep = true;
  /// called with a short description before each estimator run (may be empty)
  std::function<void(const std::string&)> progress;
};

/// a scale parameter of a fitting estimator and the values the bandwidth sweep gives it.
struct Bandwidth_sweep {
  std::string method, parameter;
  std::vector<double> values;
};

/// the sweeps: jet and mls over `rings`, icc over `ball_radius_factor`.
const std::vector<Bandwidth_sweep>& study_bandwidth_sweeps();

/// one line of noise.csv: an estimator on one noisy mesh, for one quantity; `parameter` is empty
/// for the estimator's defaults, else the swept parameter set to `value`.
struct Noise_row {
  std::string method, surface;
  double resolution_ratio = 0;
  std::size_t n_vertices = 0, n_evaluated = 0;
  double mean_edge_length = 0;
  double noise = 0;              ///< s: the normal displacement's standard deviation / mean edge length
  double noise_estimate = 0;     ///< s as the fitting estimators' automatic scale estimates it from the noisy mesh
  double curvature_scale = 0;    ///< the automatic scale's t: edge length times curvature, estimated likewise
  std::string parameter;         ///< "" (defaults), "rings", "ball_radius_factor"
  double value = std::numeric_limits<double>::quiet_NaN();
  std::string quantity;
  double l1 = 0, correlation = 0, l1_trimmed = 0, correlation_trimmed = 0;
  std::size_t n_outliers = 0, n_invalid = 0;
  double seconds = 0;
};

/// one line of study.csv: an estimator on one mesh, for one quantity ("mean" or "gaussian").
struct Study_row {
  std::string method, surface;
  double resolution_ratio = 0;   ///< 1, 0.5, 0.25, 0.125: the sampling cell size relative to the base
  std::size_t n_vertices = 0;    ///< vertices of the mesh
  std::size_t n_evaluated = 0;   ///< the statistics' population: not on or next to the border, in the window
  double mean_edge_length = 0;
  std::string quantity;
  double l1 = 0;                 ///< sum |est - true| / sum |true| over the valid evaluated vertices
  double correlation = 0;        ///< Pearson over the same vertices (NaN when the truth is constant)
  double l1_trimmed = 0, correlation_trimmed = 0;  ///< the same without the outliers
  std::size_t n_outliers = 0;    ///< valid evaluated vertices dropped as outliers
  std::size_t n_invalid = 0;     ///< evaluated vertices without a value (status not ok, or quantity not provided)
  double seconds = 0;            ///< wall time of the estimator on this mesh
};

/// one line of convergence.csv: the observed order p in error ~ h^p, h the mean edge length.
struct Convergence_row {
  std::string method, surface, quantity;
  double order = 0, order_trimmed = 0;  ///< least-squares slope of log l1 against log h; NaN if < 2 points
  std::size_t n_resolutions = 0;        ///< resolutions with a finite positive error
};

struct Study_result {
  bool quick = false;
  unsigned seed = 0;
  double outlier_iqr_factor = 3;
  std::vector<std::string> methods;           ///< canonical registry names, registry order
  std::vector<std::string> surfaces;
  std::vector<double> resolution_ratios;
  std::vector<Study_row> rows;                ///< method x surface x resolution x quantity
  std::vector<Convergence_row> convergence;   ///< method x surface x quantity
  std::vector<double> noise_levels;           ///< the noise part's s values (empty: none)
  std::vector<std::string> noise_surfaces;
  double noise_resolution_ratio = 0;
  std::vector<Noise_row> noise_rows;          ///< surface x s x (method defaults, sweeps) x quantity
  std::vector<std::string> failures;          ///< estimator runs that threw, "method on surface@ratio: what"
  double seconds = 0;
};

/// the metrics of one estimate against the truth.
struct Error_metrics {
  double l1, correlation, l1_trimmed, correlation_trimmed;
  std::size_t n_used, n_outliers;
};

/// returns every surface the study knows, in output order.
const std::vector<std::string>& study_surface_names();

/// returns the quantities compared, "mean" (H) then "gaussian" (K).
const std::vector<std::string>& study_quantities();

/// computes the normalised L1 error sum|e - t| / sum|t| and the Pearson correlation of `estimated`
/// against `exact`, once over all values and once without the outliers, whose absolute error
/// exceeds Q3 + iqr_factor (Q3 - Q1) of all absolute errors (Tukey's far-out fence for factor 3).
Error_metrics compare_to_truth(const std::vector<double>& estimated, const std::vector<double>& exact,
                               double iqr_factor);

/// writes the metrics of `estimated` against `exact` into `row`'s l1, correlation, l1_trimmed,
/// correlation_trimmed and n_outliers; NaN metrics when there is nothing to compare.
template <class Row>
void set_error_metrics(Row& row, const std::vector<double>& estimated, const std::vector<double>& exact, double iqr_factor)
{
  if(estimated.empty()) {
    row.l1 = row.correlation = row.l1_trimmed = row.correlation_trimmed = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const Error_metrics m = compare_to_truth(estimated, exact, iqr_factor);
  row.l1 = m.l1;
  row.correlation = m.correlation;
  row.l1_trimmed = m.l1_trimmed;
  row.correlation_trimmed = m.correlation_trimmed;
  row.n_outliers = m.n_outliers;
}

/// returns the least-squares slope of log(error) against log(h) over the pairs with finite
/// positive values, i.e. the observed order p of error ~ h^p; NaN with fewer than two pairs.
double observed_order(const std::vector<double>& h, const std::vector<double>& error);

/// runs every chosen estimator on every chosen surface at the four resolutions; throws
/// `Invalid_input` for an unknown method or surface name.
Study_result run_estimator_study(const Study_options& options = {});

/// the files `write_study_outputs()` wrote.
struct Study_files {
  std::filesystem::path csv, convergence, markdown, noise;  ///< noise: empty without a noise part
  std::vector<std::filesystem::path> plots;
};

/// returns n independent N(0, 1) draws: Box-Muller on std::mt19937(seed), the same on every
/// platform (unlike std::normal_distribution).
std::vector<double> standard_normal_draws(std::size_t n, unsigned seed);

/// writes study.csv, convergence.csv, study.md and error_<quantity>.png into `directory`
/// (created if missing), and with a noise part noise.csv, noise_<quantity>.png and
/// bandwidth_<quantity>.png, each atomically; throws `Io_error`.
Study_files write_study_outputs(const Study_result& result, const std::filesystem::path& directory);

} // namespace study
} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_SRC_ESTIMATOR_STUDY_H
