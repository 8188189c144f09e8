// The estimator comparison study (src/estimator_study.h): its metrics, its outputs, and what the
// quick study must show if the estimators behave as the literature says they do.
#include "estimator_study.h"

#include "estimator_registry.h"
#include <CGAL_Head_features/exceptions.h>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace HF = CGAL_Head_features;
namespace fs = std::filesystem;
using HF::study::Study_result;
using HF::study::Study_row;

namespace {

const Study_result& quick_study()
{
  static const Study_result result = [] {
    HF::study::Study_options options;
    options.quick = true;
    options.noise_levels.clear();  // the noise part has its own study below
    return HF::study::run_estimator_study(options);
  }();
  return result;
}

/// the noise part alone: a one-ring scheme and the fitting estimators, two levels, on the
/// second-finest quick meshes of the two default noise surfaces
const Study_result& noise_study()
{
  static const Study_result result = [] {
    HF::study::Study_options options;
    options.quick = true;
    options.methods = {"meyer", "jet", "mls", "icc"};
    options.surfaces = {"franke", "torus", "sphere"};
    options.noise_levels = {0, 0.1};
    options.noise_resolution = 2;
    return HF::study::run_estimator_study(options);
  }();
  return result;
}

const HF::study::Noise_row& noise_row_of(const Study_result& r, const std::string& method, const std::string& surface,
                                         double s, const std::string& parameter, double value,
                                         const std::string& quantity)
{
  for(const auto& row : r.noise_rows)
    if(row.method == method && row.surface == surface && row.noise == s && row.parameter == parameter
       && row.quantity == quantity && (parameter.empty() || row.value == value))
      return row;
  throw std::runtime_error("no noise row " + method + " " + surface + " " + std::to_string(s) + " " + parameter);
}

fs::path fresh_directory(const std::string& name)
{
  const fs::path dir = fs::temp_directory_path() / ("hf_test_estimator_study_" + name);
  fs::remove_all(dir);
  return dir;
}

bool is_registered(const std::string& method)
{
  const HF::Estimator_info* info = HF::find_estimator(method);
  return info && info->name == method;
}

unsigned capability_of(const std::string& quantity)
{
  return quantity == "mean" ? HF::provides_mean : HF::provides_gauss;
}

const Study_row& row_of(const Study_result& r, const std::string& method, const std::string& surface, double ratio,
                        const std::string& quantity)
{
  for(const Study_row& row : r.rows)
    if(row.method == method && row.surface == surface && row.resolution_ratio == ratio && row.quantity == quantity)
      return row;
  throw std::runtime_error("no row " + method + " " + surface + " " + std::to_string(ratio) + " " + quantity);
}

double order_of(const Study_result& r, const std::string& method, const std::string& surface,
                const std::string& quantity)
{
  for(const auto& c : r.convergence)
    if(c.method == method && c.surface == surface && c.quantity == quantity) return c.order;
  throw std::runtime_error("no convergence row " + method + " " + surface + " " + quantity);
}

std::vector<std::vector<std::string>> read_csv(const fs::path& path)
{
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for(std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for(std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

bool is_png(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG" && fs::file_size(path) > 1000;
}

const std::vector<std::string> jittered_tins{"gaussian_hills", "franke", "saddle"};

} // namespace

TEST(EstimatorStudyMetrics, CompareToTruthDropsFarOutliers)
{
  // errors {0, 0, 0, 0, 95}: Q1 = Q3 = 0, so the fence is 0 and only the 95 is beyond it
  const auto m = HF::study::compare_to_truth({1, 2, 3, 4, 100}, {1, 2, 3, 4, 5}, 3);
  EXPECT_DOUBLE_EQ(m.l1, 95.0 / 15.0);
  EXPECT_EQ(m.n_outliers, 1u);
  EXPECT_DOUBLE_EQ(m.l1_trimmed, 0.0);
  EXPECT_DOUBLE_EQ(m.correlation_trimmed, 1.0);
  EXPECT_LT(m.correlation, 1.0);
}

TEST(EstimatorStudyMetrics, CompareToTruthKeepsErrorsInsideTheFence)
{
  // errors 0.1 .. 0.5: Q1 = 0.2, Q3 = 0.4, fence 0.4 + 3 * 0.2 = 1.0 keeps all five
  const auto m = HF::study::compare_to_truth({1.1, 2.2, 2.7, 4.4, 4.5}, {1, 2, 3, 4, 5}, 3);
  EXPECT_EQ(m.n_outliers, 0u);
  EXPECT_NEAR(m.l1, 1.5 / 15.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.l1_trimmed, m.l1);
  EXPECT_GT(m.correlation, 0.95);
}

TEST(EstimatorStudyMetrics, ConstantTruthHasNoCorrelation)
{
  const auto m = HF::study::compare_to_truth({0.9, 1.0, 1.1}, {1, 1, 1}, 3);
  EXPECT_TRUE(std::isnan(m.correlation));
  EXPECT_NEAR(m.l1, 0.2 / 3.0, 1e-12);
}

TEST(EstimatorStudyMetrics, ObservedOrderRecoversAPowerLaw)
{
  const std::vector<double> h{0.4, 0.2, 0.1, 0.05};
  std::vector<double> e;
  for(double x : h) e.push_back(3 * x * x);
  EXPECT_NEAR(HF::study::observed_order(h, e), 2.0, 1e-12);
  // a non-positive error cannot be on a log-log line and is skipped; one point leaves no slope
  EXPECT_NEAR(HF::study::observed_order(h, {e[0], 0.0, e[2], e[3]}), 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(HF::study::observed_order({0.1}, {0.01})));
}

TEST(EstimatorStudy, UnknownMethodOrSurfaceIsRejected)
{
  HF::study::Study_options options;
  options.quick = true;
  options.methods = {"no_such_estimator"};
  EXPECT_THROW(HF::study::run_estimator_study(options), HF::Invalid_input);
  options.methods = {"meyer"};
  options.surfaces = {"klein_bottle"};
  EXPECT_THROW(HF::study::run_estimator_study(options), HF::Invalid_input);
}

TEST(EstimatorStudy, SubsetAndAliasesSelectCanonicalMethods)
{
  HF::study::Study_options options;
  options.quick = true;
  options.methods = {"gb2,gb1"};
  options.surfaces = {"sphere"};
  const Study_result r = HF::study::run_estimator_study(options);
  // registry order, canonical names, alias "gb2" resolved to "meyer"
  EXPECT_EQ(r.methods, (std::vector<std::string>{"meyer", "gb1"}));
  EXPECT_EQ(r.rows.size(), 2u * 4u * 2u);
}

TEST(EstimatorStudy, CsvHasEveryRowAndNoMissingErrorForProvidedQuantities)
{
  const Study_result& r = quick_study();
  ASSERT_EQ(r.methods.size(), HF::estimator_registry().size());
  EXPECT_TRUE(r.failures.empty()) << r.failures.front();
  const fs::path dir = fresh_directory("csv");
  const auto files = HF::study::write_study_outputs(r, dir);

  const auto csv = read_csv(files.csv);
  ASSERT_FALSE(csv.empty());
  const std::vector<std::string> header{"method", "surface", "resolution_ratio", "n_vertices", "mean_edge_length",
                                        "quantity", "l1", "correlation", "l1_trimmed", "correlation_trimmed",
                                        "n_outliers", "n_invalid", "seconds"};
  ASSERT_GE(csv[0].size(), header.size());
  for(std::size_t i = 0; i < header.size(); ++i) EXPECT_EQ(csv[0][i], header[i]);

  std::set<std::tuple<std::string, std::string, double, std::string>> seen;
  for(std::size_t i = 1; i < csv.size(); ++i) {
    const auto& c = csv[i];
    ASSERT_EQ(c.size(), csv[0].size()) << "line " << i + 1;
    const double ratio = std::stod(c[2]);
    EXPECT_TRUE(seen.emplace(c[0], c[1], ratio, c[5]).second) << "duplicate row at line " << i + 1;
    const HF::Estimator_info* info = HF::find_estimator(c[0]);
    ASSERT_NE(info, nullptr) << c[0];
    if(info->capabilities & capability_of(c[5])) {
      EXPECT_NE(c[6], "nan") << c[0] << " on " << c[1] << " @" << c[2] << " " << c[5];
      EXPECT_TRUE(std::isfinite(std::stod(c[6]))) << c[0] << " on " << c[1] << " " << c[5];
    } else {
      EXPECT_EQ(c[6], "nan");
    }
  }
  std::size_t expected = 0;
  for(const auto& method : r.methods)
    for(const auto& surface : HF::study::study_surface_names())
      for(double ratio : {1.0, 0.5, 0.25, 0.125})
        for(const auto& quantity : HF::study::study_quantities()) {
          EXPECT_EQ(seen.count({method, surface, ratio, quantity}), 1u)
            << method << " " << surface << " " << ratio << " " << quantity;
          ++expected;
        }
  EXPECT_EQ(csv.size() - 1, expected);

  const auto convergence = read_csv(files.convergence);
  EXPECT_EQ(convergence.size() - 1, r.methods.size() * HF::study::study_surface_names().size() * 2);
  EXPECT_GT(fs::file_size(files.markdown), 1000u);
  ASSERT_EQ(files.plots.size(), 2u);
  for(const auto& plot : files.plots) EXPECT_TRUE(is_png(plot)) << plot;
  EXPECT_TRUE(files.noise.empty());
  fs::remove_all(dir);
}

TEST(EstimatorStudyNoise, NoiseCsvHasTheDefaultsAndEverySweepValue)
{
  const Study_result& r = noise_study();
  EXPECT_TRUE(r.failures.empty()) << r.failures.front();
  const fs::path dir = fresh_directory("noise_csv");
  const auto files = HF::study::write_study_outputs(r, dir);
  // error_*, noise_* and bandwidth_* for H and K
  ASSERT_EQ(files.plots.size(), 6u);
  for(const auto& plot : files.plots) EXPECT_TRUE(is_png(plot)) << plot;
  // noise.csv: per surface and level, every method's defaults plus every sweep value
  const auto noise = read_csv(files.noise);
  ASSERT_FALSE(noise.empty());
  EXPECT_EQ(noise[0][5], "noise");
  EXPECT_EQ(noise[0][6], "parameter");
  std::size_t per_level = r.methods.size();
  for(const auto& sweep : HF::study::study_bandwidth_sweeps())
    if(std::find(r.methods.begin(), r.methods.end(), sweep.method) != r.methods.end()) per_level += sweep.values.size();
  EXPECT_EQ(noise.size() - 1, per_level * r.noise_levels.size() * r.noise_surfaces.size() * 2);
  fs::remove_all(dir);
}

TEST(EstimatorStudyNoise, DrawsAreStandardNormalAndReproducible)
{
  const std::vector<double> z = HF::study::standard_normal_draws(20001, 5);
  double sum = 0, squares = 0;
  for(double x : z) {
    sum += x;
    squares += x * x;
  }
  const double mean = sum / z.size(), variance = squares / z.size() - mean * mean;
  // standard errors: 1/sqrt(n) = 0.007 for the mean, sqrt(2/n) = 0.01 for the variance
  EXPECT_NEAR(mean, 0.0, 0.03);
  EXPECT_NEAR(variance, 1.0, 0.04);
  EXPECT_EQ(HF::study::standard_normal_draws(7, 5), HF::study::standard_normal_draws(7, 5));
  EXPECT_NE(HF::study::standard_normal_draws(7, 5), HF::study::standard_normal_draws(7, 6));
}

TEST(EstimatorStudyNoise, NoiseHurtsTheOneRingSchemesAndTheSurfacesDefaultToTorusAndFranke)
{
  const Study_result& r = noise_study();
  ASSERT_EQ(r.noise_surfaces, (std::vector<std::string>{"franke", "torus"}));
  EXPECT_EQ(r.noise_resolution_ratio, 0.25);
  if(!is_registered("meyer")) GTEST_SKIP() << "meyer not registered";
  for(const std::string& surface : r.noise_surfaces)
    for(const std::string& quantity : HF::study::study_quantities()) {
      const double clean = noise_row_of(r, "meyer", surface, 0, "", 0, quantity).l1;
      const double noisy = noise_row_of(r, "meyer", surface, 0.1, "", 0, quantity).l1;
      // s = 0 is the clean mesh of the main study
      EXPECT_NEAR(clean, row_of(r, "meyer", surface, 0.25, quantity).l1, 1e-12 * clean) << surface << " " << quantity;
      // the one-ring K divides the displacement by e^2: 0.1 e of noise is an O(1) error
      EXPECT_GT(noisy, 2 * clean) << surface << " " << quantity;
    }
}

TEST(EstimatorStudyNoise, LargerScalesResistNoise)
{
  // bias against variance: under noise the fourth swept scale beats the smallest one
  const Study_result& r = noise_study();
  std::size_t checked = 0;
  for(const auto& sweep : HF::study::study_bandwidth_sweeps()) {
    if(!is_registered(sweep.method)) continue;
    for(const std::string& surface : r.noise_surfaces) {
      const double small = noise_row_of(r, sweep.method, surface, 0.1, sweep.parameter, sweep.values.front(), "gaussian").l1;
      const double large = noise_row_of(r, sweep.method, surface, 0.1, sweep.parameter, sweep.values[3], "gaussian").l1;
      EXPECT_LT(large, small) << sweep.method << " on " << surface;
      ++checked;
    }
  }
  if(checked == 0) GTEST_SKIP() << "no fitting estimator registered";
}

TEST(EstimatorStudy, ResolutionsHalveTheEdgeLength)
{
  const Study_result& r = quick_study();
  const std::string method = r.methods.front();
  for(const auto& surface : r.surfaces)
    for(std::size_t i = 1; i < r.resolution_ratios.size(); ++i) {
      const double coarse = row_of(r, method, surface, r.resolution_ratios[i - 1], "mean").mean_edge_length;
      const double fine = row_of(r, method, surface, r.resolution_ratios[i], "mean").mean_edge_length;
      // halving up to the jitter and the curvature of the surface: 0.45 .. 0.55
      EXPECT_NEAR(fine / coarse, 0.5, 0.05) << surface << " step " << i;
    }
}

TEST(EstimatorStudy, ConvergentEstimatorsImproveOnTheIcosphere)
{
  // On the projected Loop icosphere the one-ring schemes are second-order consistent at the
  // valence-6 vertices, and the 12 valence-5 vertices (a fixed error each, Facts §9) weigh
  // 12/N ~ h^2 in the L1 sum: the error must fall at every refinement, at an order well above 1.
  // Fitting estimators on exact samples of a sphere are at least first order.
  const Study_result& r = quick_study();
  for(const std::string method : {"meyer", "gb1", "laplacian", "pf", "jet", "mls"}) {
    if(!is_registered(method)) continue;
    const unsigned capabilities = HF::find_estimator(method)->capabilities;
    for(const auto& quantity : HF::study::study_quantities()) {
      if(!(capabilities & capability_of(quantity))) continue;
      for(std::size_t i = 1; i < r.resolution_ratios.size(); ++i)
        EXPECT_LT(row_of(r, method, "sphere", r.resolution_ratios[i], quantity).l1,
                  row_of(r, method, "sphere", r.resolution_ratios[i - 1], quantity).l1)
          << method << " " << quantity << " step " << i;
      EXPECT_GT(order_of(r, method, "sphere", quantity), 1.0) << method << " " << quantity;
    }
  }
}

TEST(EstimatorStudy, MixedAreaGaussianCurvatureBeatsBarycentricOnTerrainTins)
{
  // Same angle deficit, different area: A_mixed is the Voronoi cell (Meyer's obtuse-safe
  // version), the dual region Gauss-Bonnet integrates over; A/3 is the dual area only for a
  // regular valence-6 ring. This is an observation of seed 001 (GB2 ahead of GB1 for K), not a
  // theorem: it holds at every resolution on the two terrain-like fields, whose K changes sign,
  // but not on the saddle (K < 0 everywhere), where GB1 is 5-10 % better (doc/estimator_comparison.md).
  const Study_result& r = quick_study();
  if(!is_registered("meyer") || !is_registered("gb1")) GTEST_SKIP() << "meyer or gb1 not registered";
  for(const std::string surface : {"gaussian_hills", "franke"})
    for(double ratio : r.resolution_ratios)
      EXPECT_LT(row_of(r, "meyer", surface, ratio, "gaussian").l1, row_of(r, "gb1", surface, ratio, "gaussian").l1)
        << surface << " @" << ratio;
}

TEST(EstimatorStudy, AngleDeficitAndCotangentSchemesPlateauOnJitteredTins)
{
  // The angle deficit over any local area does not converge pointwise to K on irregular meshes
  // (Borrelli, Cazals, Morvan 2003; Xu 2006), nor does the cotangent Laplacian to H (Xu 2004;
  // Hildebrandt, Polthier, Wardetzky 2006): their error stays O(1) as h -> 0 on jittered samples,
  // so the observed order stays near 0. Bound 0.5: half of the first order fitting must reach.
  const Study_result& r = quick_study();
  const std::vector<std::pair<std::string, std::string>> schemes{
    {"meyer", "gaussian"}, {"gb1", "gaussian"}, {"meyer", "mean"}, {"laplacian", "mean"}};
  for(const auto& [method, quantity] : schemes) {
    if(!is_registered(method)) continue;
    for(const auto& surface : jittered_tins)
      EXPECT_LT(order_of(r, method, surface, quantity), 0.5) << method << " " << quantity << " on " << surface;
  }
}

TEST(EstimatorStudy, FittingEstimatorsConvergeOnJitteredTins)
{
  // A least-squares degree-d jet (or weighted MLS polynomial) fitted to a k-ring of samples of a
  // smooth surface has curvature error O(h^(d-1)) whatever the sampling (Cazals, Pouget 2005), so
  // at least first order for d >= 2 (the registry defaults are cubic: about 2 is observed);
  // 0.5 leaves room for the coarsest, under-resolved level.
  const Study_result& r = quick_study();
  std::size_t checked = 0;
  for(const std::string method : {"jet", "mls"}) {
    if(!is_registered(method)) continue;
    for(const auto& surface : jittered_tins)
      for(const auto& quantity : HF::study::study_quantities()) {
        EXPECT_GT(order_of(r, method, surface, quantity), 0.5) << method << " " << quantity << " on " << surface;
        ++checked;
      }
  }
  if(checked == 0) GTEST_SKIP() << "no fitting estimator (jet, mls) is registered yet";
}

TEST(EstimatorStudyCli, CompareQuickWritesTheStudyFiles)
{
  const fs::path dir = fresh_directory("cli");
  // a subset keeps the test fast; the full quick study already ran in-process
  const std::string command = std::string("\"") + HF_CLI_PATH + "\" compare --quick --quiet --methods gb2,gb1 "
                              "--surfaces sphere,saddle -o \"" + dir.string() + "\" > \""
                              + (fs::temp_directory_path() / "hf_test_estimator_study_cli.log").string() + "\" 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  for(const char* name : {"study.csv", "convergence.csv", "study.md"}) {
    ASSERT_TRUE(fs::exists(dir / name)) << name;
    EXPECT_GT(fs::file_size(dir / name), 100u) << name;
  }
  EXPECT_TRUE(is_png(dir / "error_mean.png"));
  EXPECT_TRUE(is_png(dir / "error_gaussian.png"));
  // 2 methods x 2 surfaces x 4 resolutions x 2 quantities, and the header
  EXPECT_EQ(read_csv(dir / "study.csv").size(), 1u + 2 * 2 * 4 * 2);
  // neither torus nor franke chosen: the noise part runs on the chosen surfaces, 5 levels
  EXPECT_EQ(read_csv(dir / "noise.csv").size(), 1u + 2 * 2 * 5 * 2);
  EXPECT_TRUE(is_png(dir / "noise_gaussian.png"));
  EXPECT_FALSE(fs::exists(dir / "bandwidth_gaussian.png"));  // no fitting estimator chosen
  fs::remove_all(dir);
}

TEST(EstimatorStudyCli, NoiseNoneWritesNoNoiseFiles)
{
  const fs::path dir = fresh_directory("cli_no_noise");
  const std::string command = std::string("\"") + HF_CLI_PATH + "\" compare --quick --quiet --methods gb1 "
                              "--surfaces sphere --noise none -o \"" + dir.string() + "\" > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  EXPECT_TRUE(fs::exists(dir / "study.csv"));
  EXPECT_FALSE(fs::exists(dir / "noise.csv"));
  EXPECT_FALSE(fs::exists(dir / "noise_mean.png"));
  const std::string bad = std::string("\"") + HF_CLI_PATH + "\" compare --quick --quiet --noise 0,-1 -o \""
                          + dir.string() + "\" > /dev/null 2>&1";
  const int status = std::system(bad.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  fs::remove_all(dir);
}

TEST(EstimatorStudyCli, UnknownMethodIsAUsageError)
{
  const fs::path dir = fresh_directory("cli_usage");
  const std::string command = std::string("\"") + HF_CLI_PATH + "\" compare --quick --methods nonsense -o \""
                              + dir.string() + "\" > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_FALSE(fs::exists(dir / "study.csv"));
}
