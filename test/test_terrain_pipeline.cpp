// The terrain pipeline end to end: `head_features terrain` on the b9 sample and on a synthetic
// Gaussian hill written as XYZ (outputs exist and parse back, counts agree, heights and the mean
// curvature match the analytic surface), bad input, the smoothing study of seed 001, and the
// crown detection study (`compare --crowns`), checked against the forestry scorer on real data.
#include "support/cli_runner.h"
#include "estimator_registry.h"
#include <CGAL_Head_features/io/landmark_io.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>
#include <CGAL_Head_features/terrain/point_cloud_io.h>
#include <CGAL_Head_features/terrain/synthetic_forest.h>

#include "terrain_grid_io.h"
#include "terrain_pipeline.h"
#include "terrain_study.h"
#include "crown_study.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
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

TEST(CrownStudy, SyntheticForestRowsAndFiles)
{
  HF::study::Crown_study_options options;
  options.cell_sizes = {0.5};
  options.methods = {HF::Crown_method::watershed, HF::Crown_method::hough};
  options.synthetic_densities = {5};
  const HF::study::Crown_study_result result = HF::study::run_crown_study(nullptr, options);
  ASSERT_TRUE(result.failures.empty()) << result.failures.front();
  ASSERT_EQ(result.rows.size(), 2u);
  const HF::study::Crown_study_row& watershed = result.rows[0];
  EXPECT_EQ(watershed.method, "watershed");
  EXPECT_EQ(watershed.n_truth + 1, 100u);  // seed 2026 puts one crown below the 2 m of a tree
  EXPECT_GE(watershed.recall, 0.95);
  EXPECT_NEAR(watershed.density, 5, 0.2);
  EXPECT_NEAR(watershed.f1, 2 * watershed.precision * watershed.recall / (watershed.precision + watershed.recall), 1e-12);
  EXPECT_EQ(result.rows[1].method, "hough");

  const fs::path out = scratch() / "crown_study";
  const HF::study::Crown_study_files files = HF::study::write_crown_study_outputs(result, out);
  const std::string csv = read_text(files.csv);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;
  EXPECT_EQ(csv.rfind("dataset,density,method,cell_size,", 0), 0u);
  EXPECT_NE(read_text(files.markdown).find("| synthetic 5 pts/m2 | 5.0 | watershed | 0.5 | 99 |"), std::string::npos);
  EXPECT_GT(fs::file_size(files.plot), 1000u);

  options.cell_sizes = {};
  EXPECT_THROW(HF::study::run_crown_study(nullptr, options), HF::Invalid_input);
}

TEST(CrownStudy, ReadsReferenceTreesAndHullStrictly)
{
  const fs::path trees = scratch() / "study_trees.csv", hull = scratch() / "study_hull.json";
  std::ofstream(trees) << "tree_id,centre_x,centre_y,crown_radius_area,height\n1,10,20,3,21.5\n2,15,25,2,1.5\n";
  std::ofstream(hull) << "{\"name\": \"x\", \"polygon\": [[0, 0], [40.5, 0], [40.5, -3e1], [0, -30]], \"area_m2\": 1}";
  const std::vector<HF::Tree_crown> t = HF::study::read_reference_trees(trees);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].x, 10);
  EXPECT_EQ(t[0].radius, 3);
  EXPECT_EQ(t[1].height, 1.5);
  const std::vector<Eigen::Vector2d> polygon = HF::study::read_hull_polygon(hull);
  ASSERT_EQ(polygon.size(), 4u);
  EXPECT_EQ(polygon[2], Eigen::Vector2d(40.5, -30));

  std::ofstream(trees) << "tree_id,centre_x,centre_y,height\n1,10,20,21.5\n";
  EXPECT_THROW(HF::study::read_reference_trees(trees), HF::Io_error);
  std::ofstream(trees) << "tree_id,centre_x,centre_y,crown_radius_area,height\n1,10,x,3,21.5\n";
  EXPECT_THROW(HF::study::read_reference_trees(trees), HF::Io_error);
  std::ofstream(hull) << "{\"polygon\": [[0, 0], [1, 1]]}";
  EXPECT_THROW(HF::study::read_hull_polygon(hull), HF::Io_error);
}

TEST(CompareCrownsCli, UsageErrors)
{
  const fs::path hill = scratch() / "hill_crowns.xyz";
  write_xyz(hill, random_points(500, 20, 3, hill_height));
  const std::string out = " -o " + (scratch() / "compare_crowns_bad").string();
  EXPECT_EQ(run("compare --crowns " + hill.string() + out).exit_code, 1);  // no --reference
  EXPECT_EQ(run("compare --reference " + hill.string() + out).exit_code, 1);  // no --crowns
  EXPECT_EQ(run("compare --crowns " + hill.string() + " --reference r.csv --cells 0,1" + out).exit_code, 1);
  EXPECT_EQ(run("compare --crowns " + hill.string() + " --reference r.csv --crown-methods circles" + out).exit_code, 1);
  EXPECT_EQ(run("compare --crowns " + hill.string() + " --reference " + (scratch() / "none.csv").string() + out).exit_code, 2);
}

// The study's scoring must be the scorer's: the same detections (those of `terrain --crowns`)
// scored by both give the same counts and errors. At 0.25 m local-max puts one detection outside
// the data's hull, which the scorer does not count.
TEST(CompareCrownsCli, AgreesWithTheForestryScorerOnTheRealStand)
{
  const fs::path forest = fs::path(HF_SHARED_DATA_DIR) / "forest";
  const fs::path scorer = fs::path(HF_SHARED_TOOLS_DIR) / "score_crowns.py";
  if(!fs::exists(forest / "mixed_conifer_west.csv") || !fs::exists(scorer))
    GTEST_SKIP() << "the shared forest data or its scorer is absent";
  if(std::system("/usr/bin/python3 -c 'import numpy, scipy' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "the scorer needs python3-numpy and python3-scipy (./setup.sh deps)";
  const std::string points = (forest / "mixed_conifer_west.csv").string(), trees = (forest / "mixed_conifer_west_trees.csv").string();
  const fs::path study = scratch() / "crown_study_west";
  const Cli_run r = run("compare --crowns " + points + " --reference " + trees +
                        " --cells 0.25,1 --crown-methods watershed,local-max --densities none --quiet -o " + study.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::map<std::string, std::vector<std::string>> rows;  // "method cell" -> fields
  std::istringstream csv(read_text(study / "crowns_study.csv"));
  std::string line;
  std::getline(csv, line);
  while(std::getline(csv, line)) {
    std::vector<std::string> f;
    for(std::stringstream s(line); std::getline(s, line, ',');) f.push_back(line);
    ASSERT_EQ(f.size(), 16u);
    rows[f[2] + " " + f[3]] = f;
  }
  ASSERT_EQ(rows.size(), 4u);
  for(const auto& [method, cell] : {std::pair<std::string, std::string>{"watershed", "0.25"}, {"local-max", "1"}}) {
    const fs::path out = scratch() / ("west_" + method + "_" + cell);
    const Cli_run t = run("terrain " + points + " -o " + out.string() + " --crowns --quiet --crown-method " + method +
                          " --canopy-cell " + cell);
    ASSERT_EQ(t.exit_code, 0) << t.err;
    const fs::path json = out / "score.json";
    const std::string command = "/usr/bin/python3 " + scorer.string() + " " + trees + " " + (out / "crowns.csv").string() +
                                " --json " + json.string() + " > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const HF::Json_value score = HF::parse_json(read_text(json));
    const std::vector<std::string>& row = rows.at(method + " " + cell);
    SCOPED_TRACE(method + " at " + cell);
    EXPECT_EQ(std::stod(row[4]), number(score, "n_gt"));
    EXPECT_EQ(std::stod(row[6]), number(score, "n_pred_in_hull"));
    EXPECT_EQ(std::stod(row[7]), number(score, "n_pred_ignored"));
    EXPECT_EQ(std::stod(row[8]), number(score, "tp"));
    EXPECT_NEAR(std::stod(row[9]), number(score, "precision"), 1e-5);
    EXPECT_NEAR(std::stod(row[10]), number(score, "recall"), 1e-5);
    EXPECT_NEAR(std::stod(row[11]), number(score, "f1"), 1e-5);
    EXPECT_NEAR(std::stod(row[12]), number(score, "mean_centre_error_m"), 1e-4);
    EXPECT_NEAR(std::stod(row[13]), number(score, "mean_radius_abs_error_m"), 1e-4);
    EXPECT_NEAR(std::stod(row[14]), number(score, "mean_radius_bias_m"), 1e-4);
  }
}

namespace {

// stdout of a shell command, "" when it cannot run
std::string command_output(const std::string& command)
{
  const fs::path out = scratch() / "command_output.txt";
  if(std::system((command + " > " + out.string() + " 2>&1").c_str()) != 0) return "";
  return read_text(out);
}

bool have_gdal_tools() { return std::system("command -v gdalinfo > /dev/null && command -v ogrinfo > /dev/null") == 0; }

// A small synthetic forest placed in UTM zone 12N coordinates.
HF::Terrain_point_cloud utm_forest()
{
  HF::Synthetic_forest_options options;
  options.size_x = options.size_y = 40;
  options.n_crowns = 12;
  options.seed = 7;
  HF::Terrain_point_cloud cloud = HF::make_synthetic_forest(options).cloud;
  for(Eigen::Vector3d& p : cloud.points) p += Eigen::Vector3d(481000, 3812900, 0);
  for(std::int32_t& c : cloud.classification) c = c == 0 ? 2 : 1;  // LAS ground class
  return cloud;
}

// Every GeoTIFF of `out` has the CRS of EPSG `epsg` (0: none), read back by GDAL.
void expect_grids_in_crs(const fs::path& out, int epsg)
{
  std::size_t n_tif = 0;
  for(const fs::directory_entry& e : fs::directory_iterator(out))
    if(e.path().extension() == ".tif") {
      ++n_tif;
      const std::string wkt = HF::read_raster_crs(e.path());
      if(epsg == 0) EXPECT_EQ(wkt, "") << e.path();
      else EXPECT_EQ(HF::describe_crs(wkt).epsg, epsg) << e.path();
    }
  EXPECT_EQ(n_tif, 8u);  // five TIN grids, chm, dsm, ground
}

} // namespace

TEST(TerrainCli, CrsFromLasOrEpsgReachesEveryGridAndTheCrownsGeojson)
{
  const HF::Terrain_point_cloud cloud = utm_forest();
  const fs::path las = scratch() / "utm_forest.las";
  {
    HF::Las_write_options options;
    options.epsg = 26912;
    std::ofstream out(las, std::ios::binary);
    HF::write_las_point_cloud(out, cloud, options);
  }
  const fs::path out = scratch() / "utm_forest";
  Cli_run r = run("terrain " + las.string() + " -o " + out.string() + " --crowns --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_grids_in_crs(out, 26912);
  const HF::Json_value report = HF::parse_json(read_text(out / "report.json"));
  EXPECT_EQ(number(member(report, "crs"), "epsg"), 26912);
  EXPECT_TRUE(fs::is_regular_file(out / "crowns.prj"));
  EXPECT_NE(read_text(out / "crowns.prj").find("UTM_Zone_12N"), std::string::npos) << read_text(out / "crowns.prj");

  // the GeoJSON: one geometry per feature, unique ids, every crown's height, the crs member
  const HF::Json_value geojson = HF::parse_json(read_text(out / "crowns.geojson"));
  const HF::Json_value& crs = member(geojson, "crs");
  ASSERT_NE(member(crs, "properties").member("name"), nullptr);
  EXPECT_EQ(member(crs, "properties").member("name")->string, "urn:ogc:def:crs:EPSG::26912");
  const std::vector<HF::Json_value>& features = member(geojson, "features").array;
  const std::size_t n_crowns = std::size_t(number(member(report, "crowns"), "count"));
  EXPECT_GE(n_crowns, 10u);
  ASSERT_EQ(features.size(), 2 * n_crowns);
  std::set<double> ids;
  for(const HF::Json_value& f : features) {
    ids.insert(number(f, "id"));
    const HF::Json_value& geometry = member(f, "geometry");
    EXPECT_TRUE(member(geometry, "type").string == "Point" || member(geometry, "type").string == "Polygon");
    EXPECT_GT(number(member(f, "properties"), "height"), 2);
  }
  EXPECT_EQ(ids.size(), features.size());

  // what a GIS sees
  if(!have_gdal_tools()) GTEST_SKIP() << "gdalinfo/ogrinfo missing: ./setup.sh deps installs gdal-bin";
  const std::string info = command_output("gdalinfo " + (out / "chm.tif").string());
  EXPECT_NE(info.find("NAD83 / UTM zone 12N"), std::string::npos) << info;
  EXPECT_NE(info.find("ID[\"EPSG\",26912]"), std::string::npos) << info;
  const std::string ogr = command_output("ogrinfo -ro -al -so " + (out / "crowns.geojson").string());
  EXPECT_NE(ogr.find("NAD83 / UTM zone 12N"), std::string::npos) << ogr;
  EXPECT_NE(ogr.find("ID[\"EPSG\",26912]"), std::string::npos) << ogr;
  EXPECT_NE(ogr.find("Feature Count: " + std::to_string(features.size())), std::string::npos) << ogr;

  // XYZ states no CRS: --epsg gives it, without it the outputs have none
  const fs::path xyz = scratch() / "utm_forest.xyz";
  write_xyz(xyz, cloud.points);
  const fs::path given = scratch() / "utm_forest_epsg", none = scratch() / "utm_forest_none";
  r = run("terrain " + xyz.string() + " -o " + given.string() + " --crowns --quiet --epsg 26912");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_grids_in_crs(given, 26912);
  EXPECT_NE(command_output("ogrinfo -ro -al -so " + (given / "crowns.geojson").string()).find("ID[\"EPSG\",26912]"),
            std::string::npos);
  r = run("terrain " + xyz.string() + " -o " + none.string() + " --crowns --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_grids_in_crs(none, 0);
  EXPECT_FALSE(fs::exists(none / "crowns.prj"));
  EXPECT_EQ(run("terrain " + xyz.string() + " -o " + none.string() + " --epsg 999999").exit_code, 1);
  EXPECT_EQ(run("terrain " + xyz.string() + " -o " + none.string() + " --epsg utm").exit_code, 1);
}
