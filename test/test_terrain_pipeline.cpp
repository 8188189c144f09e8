// The terrain pipeline end to end: `head_features terrain` on the b9 sample and on a synthetic
// Gaussian hill written as XYZ (outputs exist and parse back, counts agree, heights and the mean
// curvature match the analytic surface), bad input, and the smoothing study of seed 001.
#include "support/cli_runner.h"
#include <CGAL_Head_features/Estimator_registry.h>
#include <CGAL_Head_features/head/landmarks.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include "terrain_grid_io.h"
#include "terrain_pipeline.h"
#include "terrain_study.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
namespace HF = CGAL_Head_features;

namespace {

using hf_test::Cli_run;
using hf_test::read_text;

fs::path scratch()
{
  static const fs::path dir = hf_test::fresh_scratch_directory("hf_terrain_test");
  return dir;
}

Cli_run run(const std::string& arguments) { return hf_test::run_head_features(arguments, scratch()); }

double number(const HF::Json_value& object, const std::string& key)
{
  const HF::Json_value* v = object.member(key);
  if(!v || v->type != HF::Json_value::Type::number) {
    ADD_FAILURE() << "report.json: no number '" << key << "'";
    return std::nan("");
  }
  return v->number;
}

const HF::Json_value& member(const HF::Json_value& object, const std::string& key)
{
  static const HF::Json_value null_value;
  const HF::Json_value* v = object.member(key);
  if(!v) ADD_FAILURE() << "report.json: no member '" << key << "'";
  return v ? *v : null_value;
}

double quantile(std::vector<double> values, double p)
{
  if(values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(p * (values.size() - 1))];
}

// A Gaussian hill z = A exp(-r^2 / (2 s^2)) on [0, 60]^2: at its top H = A / s^2, K = (A / s^2)^2
// (convex up is positive), and it is smooth enough that a TIN at spacing ~0.5 reproduces it.
constexpr double hill_amplitude = 5, hill_sigma = 10, hill_centre = 30, hill_extent = 60;

double hill_height(double x, double y)
{
  const double r2 = (x - hill_centre) * (x - hill_centre) + (y - hill_centre) * (y - hill_centre);
  return hill_amplitude * std::exp(-r2 / (2 * hill_sigma * hill_sigma));
}

std::vector<Eigen::Vector3d> random_points(std::size_t n, double extent, unsigned seed,
                                           const std::function<double(double, double)>& height)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, extent);
  std::vector<Eigen::Vector3d> points;
  for(std::size_t i = 0; i < n; ++i) {
    const double x = unit(rng), y = unit(rng);
    points.emplace_back(x, y, height(x, y));
  }
  return points;
}

void write_xyz(const fs::path& path, const std::vector<Eigen::Vector3d>& points)
{
  std::ofstream out(path);
  out.precision(17);
  for(const Eigen::Vector3d& p : points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
}

} // namespace

TEST(TerrainCli, B9TrainingWithCrownsWritesConsistentOutputs)
{
  const fs::path input = fs::path(HF_SAMPLES_DIR) / "b9_training.ply";
  if(!fs::exists(input)) GTEST_SKIP() << "sample point cloud missing: run ./setup.sh samples";
  const fs::path out = scratch() / "b9";
  const Cli_run r = run("terrain " + input.string() + " -o " + out.string() + " --crowns --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;

  for(const char* name : {"tin.ply", "report.json", "crowns.csv", "crowns.geojson", "crowns_mean_curvature.png",
                          "crowns_height.png"})
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
  const HF::Json_value report = HF::parse_json(read_text(out / "report.json"));
  const HF::Json_value& points = member(report, "points");
  EXPECT_EQ(number(points, "read"), 22300);
  const HF::Json_value& filters = member(report, "filters");
  EXPECT_EQ(number(filters, "n_kept"), number(points, "after_filters"));
  EXPECT_EQ(number(filters, "n_kept"), 22300);  // no filter asked for
  const HF::Json_value& tin = member(report, "tin");
  EXPECT_EQ(number(tin, "n_input"), number(points, "after_filters"));
  EXPECT_LE(number(tin, "n_vertices") + number(tin, "n_duplicate_xy"), number(tin, "n_input"));
  // a TIN of n points has at most 2n faces
  EXPECT_GT(number(tin, "n_faces"), number(tin, "n_vertices"));
  EXPECT_LT(number(tin, "n_faces"), 2 * number(tin, "n_vertices"));
  const HF::Json_value& curvature = member(report, "curvature");
  EXPECT_EQ(member(curvature, "h_method").string, "so");
  EXPECT_EQ(member(curvature, "k_method").string, "meyer");  // gb2 is its alias
  // border vertices have no value; the trimmed border of the site is ragged (about 9 % of the
  // 21,435 vertices are on or at it, measured), the interior has values
  EXPECT_GT(number(curvature, "h_valid"), 0.85 * number(tin, "n_vertices"));
  EXPECT_GT(number(curvature, "k_valid"), 0.85 * number(tin, "n_vertices"));

  const HF::Json_value& grids = member(report, "grids");
  const HF::Json_value& cells = member(grids, "cells_with_value");
  for(const char* name : {"height", "slope", "aspect", "mean_curvature", "gaussian_curvature"}) {
    EXPECT_TRUE(fs::is_regular_file(out / (std::string(name) + ".tif"))) << name;
    EXPECT_TRUE(fs::is_regular_file(out / (std::string(name) + ".png"))) << name;
    const HF::Terrain_grid grid = HF::read_esri_ascii_grid(out / (std::string(name) + ".asc"));
    EXPECT_EQ(double(grid.columns), number(grids, "columns")) << name;
    EXPECT_EQ(double(grid.rows), number(grids, "rows")) << name;
    EXPECT_DOUBLE_EQ(grid.cell_size, number(grids, "cell_size")) << name;
    const auto finite = std::count_if(grid.values.begin(), grid.values.end(), [](double v) { return std::isfinite(v); });
    EXPECT_EQ(double(finite), number(cells, name)) << name;
    // the 91 m x 112 m site: a grid covering it has most cells inside the trimmed TIN
    EXPECT_GT(double(finite), 0.8 * double(grid.values.size())) << name;
  }
  const HF::Terrain_grid height = HF::read_esri_ascii_grid(out / "height.asc");
  for(double z : height.values)
    if(std::isfinite(z)) {
      // the sample's z range is [73.5, 97.2]; linear interpolation cannot leave it
      EXPECT_GE(z, 73.5);
      EXPECT_LE(z, 97.2);
    }
  const HF::Terrain_grid aspect = HF::read_esri_ascii_grid(out / "aspect.asc");
  for(double a : aspect.values)
    if(std::isfinite(a)) {
      EXPECT_GE(a, 0);
      EXPECT_LT(a, 360);
    }

  const HF::Json_value& crowns = member(report, "crowns");
  const double count = number(crowns, "count");
  double labelled = 0;
  for(const auto& [label, n] : member(crowns, "by_label").object) labelled += n.number;
  EXPECT_EQ(labelled, count);
  EXPECT_EQ(double(member(crowns, "list").array.size()), count);
  std::size_t csv_lines = 0;
  std::ifstream csv(out / "crowns.csv");
  for(std::string line; std::getline(csv, line);) ++csv_lines;
  EXPECT_EQ(double(csv_lines), count + 1);  // header
}

TEST(TerrainCli, SyntheticHillAsXyzReproducesHeightAndCurvature)
{
  // 4 points per unit area: median spacing about 0.5 / sqrt(4) = 0.25 for uniform random points
  const fs::path input = scratch() / "hill.xyz";
  write_xyz(input, random_points(14400, hill_extent, 7, hill_height));
  const fs::path out = scratch() / "hill";
  const Cli_run r = run("terrain " + input.string() + " -o " + out.string() + " --cell 1 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const HF::Json_value report = HF::parse_json(read_text(out / "report.json"));
  EXPECT_EQ(number(member(report, "points"), "read"), 14400);
  EXPECT_EQ(number(member(report, "grids"), "cell_size"), 1);

  const HF::Terrain_grid height = HF::read_esri_ascii_grid(out / "height.asc");
  const HF::Terrain_grid mean = HF::read_esri_ascii_grid(out / "mean_curvature.asc");
  const HF::Terrain_grid gauss = HF::read_esri_ascii_grid(out / "gaussian_curvature.asc");
  std::vector<double> height_error, top_mean, top_gauss;
  for(std::size_t row = 0; row < height.rows; ++row)
    for(std::size_t column = 0; column < height.columns; ++column) {
      const double x = height.column_centre_x(column), y = height.row_centre_y(row);
      if(std::isfinite(height.at(column, row))) height_error.push_back(std::fabs(height.at(column, row) - hill_height(x, y)));
      if(std::hypot(x - hill_centre, y - hill_centre) < 3) {
        if(std::isfinite(mean.at(column, row))) top_mean.push_back(mean.at(column, row));
        if(std::isfinite(gauss.at(column, row))) top_gauss.push_back(gauss.at(column, row));
      }
    }
  // linear interpolation errs by at most h^2 / 8 |f''| = 0.5^2 / 8 * A / s^2 ~ 0.002 for edges
  // h ~ 0.5; hull slivers near the border are longer, hence the 95th percentile and a 10x margin
  EXPECT_LT(quantile(height_error, 0.95), 0.02);
  // within r < 3 of the top H falls from A / s^2 = 0.05 to 0.046 and K from 0.0025 to 0.0021;
  // per-vertex values on a random TIN scatter by tens of percent, the median of ~28 cells much less
  const double h_top = hill_amplitude / (hill_sigma * hill_sigma);
  ASSERT_GT(top_mean.size(), 20u);
  EXPECT_NEAR(quantile(top_mean, 0.5), 0.96 * h_top, 0.15 * h_top);
  EXPECT_NEAR(quantile(top_gauss, 0.5), 0.92 * h_top * h_top, 0.3 * h_top * h_top);
}

TEST(TerrainCli, BadInputExitsTwoAndUsageErrorsExitOne)
{
  const fs::path out = scratch() / "bad";
  Cli_run r = run("terrain " + (scratch() / "missing.xyz").string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

  const fs::path two = scratch() / "two_points.xyz";
  write_xyz(two, {{0, 0, 0}, {1, 0, 0}});
  r = run("terrain " + two.string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("points"), std::string::npos) << r.err;

  const fs::path garbage = scratch() / "garbage.xyz";
  std::ofstream(garbage) << "this is not\na point cloud\n";
  r = run("terrain " + garbage.string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;

  // the output directory may not be the input file; the input stays as it was
  const fs::path hill = scratch() / "hill_small.xyz";
  write_xyz(hill, random_points(500, 20, 3, hill_height));
  const std::string before = read_text(hill);
  r = run("terrain " + hill.string() + " -o " + hill.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(read_text(hill), before);

  EXPECT_EQ(run("terrain " + hill.string()).exit_code, 1);
  EXPECT_EQ(run("terrain " + hill.string() + " -o " + out.string() + " --raster nearest").exit_code, 1);
  EXPECT_EQ(run("terrain " + hill.string() + " -o " + out.string() + " --h-method nonsense").exit_code, 1);
  EXPECT_EQ(run("terrain " + hill.string() + " -o " + out.string() + " --cell -1").exit_code, 1);
}

TEST(SmoothingStudy, SmoothHeightFieldGivesFiniteErrorsAndDropsUnfillableCells)
{
  // Franke's function scaled to a 64 x 64 site with 30 m of relief, 3 random points per unit
  // area: a 0.5 cell holds 0.75 points on average, so only 1 - exp(-0.75) = 53 % of the cells
  // get one (dropped, < 60 %); cells of 8 and 16 give 64 and 16 cells (dropped, < 100).
  const HF::study::Height_field franke = HF::study::franke_height_field();
  const auto height = [&franke](double x, double y) { return 30 * franke.f(x / 32 - 1, y / 32 - 1); };
  const std::vector<Eigen::Vector3d> points = random_points(3 * 64 * 64, 64, 11, height);
  const HF::study::Smoothing_study_result result = HF::study::run_smoothing_study(points);

  ASSERT_EQ(result.resolutions.size(), 6u);
  std::vector<double> used;
  for(const HF::study::Smoothing_resolution& s : result.resolutions)
    if(s.used) used.push_back(s.cell_size);
    else EXPECT_FALSE(s.dropped_because.empty());
  EXPECT_EQ(used, (std::vector<double>{1, 2, 4}));
  EXPECT_TRUE(result.failures.empty());
  EXPECT_EQ(result.methods.size(), HF::estimator_registry().size());
  for(const HF::study::Smoothing_row& row : result.rows) {
    EXPECT_TRUE(std::isfinite(row.l1)) << row.method << " " << row.quantity << " @" << row.cell_size;
    EXPECT_TRUE(std::isfinite(row.correlation)) << row.method << " " << row.quantity << " @" << row.cell_size;
    EXPECT_GT(row.n_used, 0u);
  }
}

TEST(SmoothingStudy, OneRingErrorsFallAsTheCellGrowsOnASmoothSurface)
{
  // The seed's smoothing effect: the mean of the random points in a cell lies ever closer to the
  // cell centre (relative scatter ~ 1 / sqrt(points per cell)), so the TIN of the cell means
  // approaches the regular grid as the cell grows. Measured on this field (and on a 128 x 128
  // version): the one-ring schemes' L1 differences fall from ~0.99 at cell 1 to ~0.5 at cell 4.
  const HF::study::Height_field franke = HF::study::franke_height_field();
  const auto height = [&franke](double x, double y) { return 30 * franke.f(x / 32 - 1, y / 32 - 1); };
  HF::study::Smoothing_study_options options;
  options.methods = {"meyer", "gb1", "et", "ta", "so"};
  options.cell_sizes = {1, 4};
  const HF::study::Smoothing_study_result result =
    HF::study::run_smoothing_study(random_points(3 * 64 * 64, 64, 11, height), options);
  ASSERT_EQ(result.methods.size(), options.methods.size());
  // every one of these five computes both H and K, so each of the 10 pairs must be compared: a
  // method whose L1 came out NaN must fail the test, not drop out of it
  std::size_t expected = 0, compared = 0;
  for(const std::string& method : result.methods)
    for(const char* quantity : {"mean", "gaussian"}) {
      const HF::Estimator_info* info = HF::find_estimator(method);
      ASSERT_NE(info, nullptr) << method;
      if(!(info->capabilities & (std::string(quantity) == "mean" ? HF::provides_mean : HF::provides_gauss))) continue;
      ++expected;
      double fine = std::nan(""), coarse = std::nan("");
      for(const HF::study::Smoothing_row& row : result.rows)
        if(row.method == method && row.quantity == quantity) (row.cell_size == 1 ? fine : coarse) = row.l1;
      EXPECT_TRUE(std::isfinite(fine) && std::isfinite(coarse)) << method << " " << quantity << ": no L1 difference";
      if(!std::isfinite(fine) || !std::isfinite(coarse)) continue;
      ++compared;
      EXPECT_LT(coarse, fine) << method << " " << quantity;
    }
  EXPECT_EQ(expected, 2 * options.methods.size());
  EXPECT_EQ(compared, expected);
}
