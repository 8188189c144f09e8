// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
// Per-area feature detection (seed 000 §4.5): the seed recipes are the default, each area is
// thresholded exactly at its own average, the lips truncation follows truncate_top_percent's
// formula, the JSON configuration round-trips and rejects unknown keys, and the `features` and
// `landmarks` subcommands write files that parse back with matching counts.
#include "support/cli_runner.h"
#include "head_config.h"
#include "head_features_step.h"
#include "head_pipeline.h"

#include <CGAL_Head_features/curvature/meyer_curvatures.h>
#include <CGAL_Head_features/io/json.h>
#include <CGAL_Head_features/io/scalar_export.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include <CGAL/Surface_mesh/IO/PLY.h>

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace HF = CGAL_Head_features;
namespace fs = std::filesystem;
using HF::Mesh;

namespace {

using hf_test::Cli_run;
using hf_test::read_text;

fs::path sample_head() { return fs::path(HF_SAMPLES_DIR) / "mannequin-devil.off"; }

// the areas of the devil once per executable: the pipeline without its own feature step
struct Devil {
  Mesh mesh;
  HF::Head_pipeline_result pipeline;
};

const Devil& devil()
{
  static const Devil d = [] {
    Devil r;
    HF::read_triangle_mesh(sample_head(), r.mesh);
    HF::Head_pipeline_options options;
    options.find_landmarks = false;
    options.find_features = false;
    r.pipeline = HF::run_head_pipeline(r.mesh, options);
    return r;
  }();
  return d;
}

const HF::Area_feature_step_result& devil_features()
{
  static const HF::Area_feature_step_result step = HF::run_area_feature_step(devil().mesh, devil().pipeline.area_of_vertex);
  return step;
}

#define REQUIRE_DEVIL()                                                                                        \
  if(!fs::exists(sample_head())) GTEST_SKIP() << "sample head missing: run ./setup.sh samples";                 \
  ASSERT_TRUE(devil().pipeline.frame.found) << devil().pipeline.frame.reason

fs::path scratch()
{
  static const fs::path dir = hf_test::fresh_scratch_directory("hf_area_features_test");
  return dir;
}

Cli_run run_cli(const std::string& arguments) { return hf_test::run_head_features(arguments, scratch()); }

std::size_t line_count(const std::string& text) { return std::size_t(std::count(text.begin(), text.end(), '\n')); }

} // namespace

TEST(AreaFeatureConfiguration, DefaultsAreTheSeedRecipes)
{
  const HF::Area_feature_configuration c;
  const auto& eyes = c.recipe(HF::Feature_area::eyes);
  const auto& ears = c.recipe(HF::Feature_area::ears);
  const auto& lips = c.recipe(HF::Feature_area::lips);
  const auto& nose = c.recipe(HF::Feature_area::nose);
  EXPECT_EQ(eyes.method, "mls");
  EXPECT_EQ(eyes.quantity, HF::Quantity::kmax);
  EXPECT_EQ(ears.method, "mls");
  EXPECT_EQ(ears.quantity, HF::Quantity::mean);
  EXPECT_EQ(lips.method, "meyer");
  EXPECT_EQ(lips.quantity, HF::Quantity::mean);
  EXPECT_EQ(lips.truncate_percent, 5);
  EXPECT_EQ(nose.method, "meyer");
  EXPECT_EQ(nose.quantity, HF::Quantity::kmax);
  for(HF::Feature_area group : HF::all_feature_areas) {
    const auto& r = c.recipe(group);
    EXPECT_EQ(r.threshold.mode, HF::Threshold::Mode::average) << HF::feature_area_name(group);
    EXPECT_EQ(r.threshold.lower, 0);
    EXPECT_TRUE(r.ops.empty());
    EXPECT_TRUE(r.parameters.empty());
    if(group != HF::Feature_area::lips) {
      EXPECT_EQ(r.truncate_percent, 0);
    }
  }
  // no vertex of any area: no estimator needs to run
  EXPECT_EQ(HF::run_area_feature_step(Mesh(), {}).estimator_runs.size(), 0u);
}

TEST(AreaFeatures, EveryAreaHasSomeButNotAllVerticesAsFeatures)
{
  REQUIRE_DEVIL();
  const auto& step = devil_features();
  EXPECT_EQ(step.estimator_runs, (std::vector<std::string>{"mls", "meyer"}));
  std::size_t total = 0;
  for(int area = 1; area < HF::number_of_head_areas; ++area) {
    const HF::Area_feature_result& r = step.report.areas[std::size_t(area)];
    EXPECT_EQ(r.n_vertices, devil().pipeline.separation.vertex_count[std::size_t(area)]) << HF::head_area_name(area);
    EXPECT_GT(r.n_features, 0u) << HF::head_area_name(area);
    EXPECT_LT(r.n_features, r.n_vertices) << HF::head_area_name(area);
    total += r.n_features;
  }
  EXPECT_EQ(total, step.report.n_features);
  EXPECT_EQ(std::size_t(std::count(step.feature.begin(), step.feature.end(), 1)), total);
  for(std::size_t i = 0; i < step.feature.size(); ++i)
    if(devil().pipeline.area_of_vertex[i] == HF::no_area) {
      EXPECT_EQ(step.feature[i], 0) << i;
      EXPECT_TRUE(std::isnan(step.evaluation[i])) << i;
    }
}

TEST(AreaFeatures, AverageThresholdSplitsEachAreaExactlyAtItsMean)
{
  REQUIRE_DEVIL();
  const auto& step = devil_features();
  const auto& area_of = devil().pipeline.area_of_vertex;
  for(int area = 1; area < HF::number_of_head_areas; ++area) {
    double sum = 0;
    std::size_t n = 0;
    for(std::size_t i = 0; i < area_of.size(); ++i)
      if(area_of[i] == area && std::isfinite(step.evaluation[i])) sum += step.evaluation[i], ++n;
    ASSERT_GT(n, 0u) << HF::head_area_name(area);
    const double mean = sum / double(n);
    // the same sum in the same order: only the rounding of the division may differ
    EXPECT_NEAR(step.report.areas[std::size_t(area)].threshold_lower, mean, 1e-12 * std::abs(mean)) << HF::head_area_name(area);
    for(std::size_t i = 0; i < area_of.size(); ++i) {
      if(area_of[i] != area) continue;
      const double w = step.evaluation[i];
      const double lower = step.report.areas[std::size_t(area)].threshold_lower;
      if(step.feature[i]) {
        EXPECT_GE(w, lower) << HF::head_area_name(area) << " vertex " << i;
      } else {
        EXPECT_TRUE(!(w >= lower)) << HF::head_area_name(area) << " vertex " << i;  // below, or NaN
      }
    }
  }
}

TEST(AreaFeatures, LipsTruncationFollowsTheFormula)
{
  REQUIRE_DEVIL();
  const auto& area_of = devil().pipeline.area_of_vertex;
  // the raw evaluation of the lips recipe, computed here without the registry
  Mesh mesh = devil().mesh;
  auto curvatures = mesh.add_property_map<Mesh::Vertex_index, HF::Estimate>("v:test_curvature").first;
  HF::compute_meyer_curvatures(mesh, curvatures);
  std::vector<double> lips;
  for(auto v : mesh.vertices())
    if(area_of[v.idx()] == HF::lips)
      if(const double w = HF::quantity_value(curvatures[v], HF::Quantity::mean); std::isfinite(w)) lips.push_back(w);
  ASSERT_GT(lips.size(), 100u);
  std::vector<double> sorted = lips;
  std::sort(sorted.begin(), sorted.end(), std::greater<double>());
  const std::size_t n_top = std::size_t(std::floor(0.05 * double(sorted.size())));
  const double cap = sorted[n_top];
  double raw_sum = 0, truncated_sum = 0;
  for(double w : lips) raw_sum += w, truncated_sum += std::min(w, cap);
  const double raw_mean = raw_sum / double(lips.size()), truncated_mean = truncated_sum / double(lips.size());

  const HF::Area_feature_result& r = devil_features().report.areas[HF::lips];
  EXPECT_EQ(r.truncation.n_top, n_top);
  EXPECT_EQ(r.truncation.cap, cap);
  // summation order differs from ours (mesh order vs. list order): a few ulps of the sum
  EXPECT_NEAR(r.threshold_lower, truncated_mean, 1e-10 * std::abs(truncated_mean));
  EXPECT_LT(r.threshold_lower, raw_mean - 1e-6 * std::abs(raw_mean)) << "truncating the top only lowers the mean";

  HF::Area_feature_configuration untruncated;
  untruncated.recipe(HF::Feature_area::lips).truncate_percent = 0;
  const auto step = HF::run_area_feature_step(devil().mesh, area_of, untruncated);
  EXPECT_NEAR(step.report.areas[HF::lips].threshold_lower, raw_mean, 1e-10 * std::abs(raw_mean));
  EXPECT_GE(step.report.areas[HF::lips].n_features, 1u);
}

TEST(AreaFeatures, MorphologyStaysInsideTheArea)
{
  REQUIRE_DEVIL();
  HF::Area_feature_configuration c;
  HF::apply_area_feature_override(c, "nose:ops=dilate:3");
  HF::apply_area_feature_override(c, "eyes:method=meyer,threshold=percentile:80,ops=close:1,open:1");
  const auto step = HF::run_area_feature_step(devil().mesh, devil().pipeline.area_of_vertex, c);
  const auto& area_of = devil().pipeline.area_of_vertex;
  const HF::Area_feature_result& nose = step.report.areas[HF::nose];
  EXPECT_GT(nose.n_features, devil_features().report.areas[HF::nose].n_features);
  for(std::size_t i = 0; i < area_of.size(); ++i)
    if(area_of[i] == HF::no_area) {
      EXPECT_EQ(step.feature[i], 0) << i;
    }
  // a single estimator is shared by eyes (meyer kmax), lips and nose now
  EXPECT_EQ(step.estimator_runs, (std::vector<std::string>{"meyer", "mls"}));
  const HF::Area_feature_result& eye = step.report.areas[HF::right_eye];
  // the 80th percentile keeps ~20 % before the morphology: within one vertex of a 5th of the values
  EXPECT_NEAR(double(eye.n_thresholded), 0.2 * double(eye.n_evaluated), 1.0 + 0.01 * double(eye.n_evaluated));
}

TEST(AreaFeatureConfiguration, JsonRoundTrip)
{
  HF::Area_feature_configuration c;
  auto& eyes = c.recipe(HF::Feature_area::eyes);
  eyes.method = "jet";
  eyes.parameters = {{"rings", "4"}, {"degree_fitting", "4"}};
  eyes.threshold = HF::Threshold::percentile(80, 97.5);
  eyes.ops = HF::parse_morphology_ops("close:1,open:2");
  auto& ears = c.recipe(HF::Feature_area::ears);
  ears.threshold = HF::Threshold::z_score(0.1);
  ears.truncate_percent = 2.5;
  c.recipe(HF::Feature_area::nose).threshold = HF::Threshold::at_least(-0.1);
  c.recipe(HF::Feature_area::lips).threshold = HF::Threshold::below_average();
  const std::string json = HF::area_feature_config_json(c);
  const HF::Area_feature_configuration back = HF::parse_area_feature_config(json);
  EXPECT_TRUE(back == c) << json;
  EXPECT_TRUE(HF::parse_area_feature_config(HF::area_feature_config_json(HF::Area_feature_configuration())) ==
              HF::Area_feature_configuration());
  for(const HF::Threshold& t : {HF::Threshold::interval(-1.0 / 3, 2), HF::Threshold::at_most(1e-17), HF::Threshold::average(),
                                HF::Threshold{HF::Threshold::Mode::average, -0.5, 0.25}, HF::Threshold::z_score(-1, 1)}) {
    const HF::Threshold u = HF::parse_threshold_rule(HF::threshold_rule_text(t));
    EXPECT_EQ(u.mode, t.mode) << HF::threshold_rule_text(t);
    EXPECT_EQ(u.lower, t.lower) << HF::threshold_rule_text(t);
    EXPECT_EQ(u.upper, t.upper) << HF::threshold_rule_text(t);
  }
}

TEST(AreaFeatureConfiguration, BriefExampleAndPartialDocuments)
{
  const auto c = HF::parse_area_feature_config(
      R"({"areas": {"eyes": {"method": "mls", "quantity": "kmax", "truncate": 0, "threshold": "average",
          "ops": "close:1", "params": {"rings": 3}}, "lips": {"method": "jet", "threshold": "z-score:0.5"}}})");
  const auto& eyes = c.recipe(HF::Feature_area::eyes);
  EXPECT_EQ(eyes.parameters, (std::map<std::string, std::string>{{"rings", "3"}}));
  EXPECT_EQ(eyes.ops, HF::parse_morphology_ops("close:1"));
  const auto& lips = c.recipe(HF::Feature_area::lips);
  EXPECT_EQ(lips.method, "jet");
  EXPECT_EQ(lips.quantity, HF::Quantity::mean);  // kept from the seed recipe
  EXPECT_EQ(lips.truncate_percent, 5);
  EXPECT_EQ(lips.threshold.mode, HF::Threshold::Mode::z_score);
  EXPECT_EQ(lips.threshold.lower, 0.5);
  EXPECT_TRUE(c.recipe(HF::Feature_area::nose) == HF::Area_feature_configuration().recipe(HF::Feature_area::nose));
}

TEST(AreaFeatureConfiguration, UnknownKeysAreNamedInTheError)
{
  auto message_of = [](const std::string& text) {
    try {
      HF::parse_area_feature_config(text);
    } catch(const HF::Invalid_input& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message_of(R"({"area": {}})").find("\"area\""), std::string::npos);
  EXPECT_NE(message_of(R"({"areas": {"mouth": {}}})").find("\"mouth\""), std::string::npos);
  EXPECT_NE(message_of(R"({"areas": {"eyes": {"treshold": "average"}}})").find("\"treshold\""), std::string::npos);
  EXPECT_NE(message_of(R"({"areas": {"eyes": {"method": "nope"}}})").find("nope"), std::string::npos);
  EXPECT_NE(message_of(R"({"areas": {"eyes": {"truncate": 100}}})").find("truncate"), std::string::npos);
  EXPECT_NE(message_of(R"({"areas": {"eyes": {"threshold": "percentile:120"}}})").find("percentile"), std::string::npos);
  EXPECT_NE(message_of(R"({"areas": {"eyes": {"ops": "grow:1"}}})").find("grow"), std::string::npos);
  EXPECT_NE(message_of(R"({"areas": {"eyes": {},}})").find("JSON"), std::string::npos);

  HF::Area_feature_configuration c;
  EXPECT_THROW(HF::apply_area_feature_override(c, "eyes:colour=red"), HF::Invalid_input);
  EXPECT_THROW(HF::apply_area_feature_override(c, "brows:method=jet"), HF::Invalid_input);
  EXPECT_THROW(HF::apply_area_feature_override(c, "eyes"), HF::Invalid_input);
  HF::apply_area_feature_override(c, "eyes:method=jet,quantity=kmax,threshold=percentile:80,ops=open:1,close:2,param.rings=4");
  const auto& eyes = c.recipe(HF::Feature_area::eyes);
  EXPECT_EQ(eyes.method, "jet");
  EXPECT_EQ(eyes.threshold.lower, 80);
  EXPECT_EQ(eyes.ops, HF::parse_morphology_ops("open:1,close:2"));
  EXPECT_EQ(eyes.parameters, (std::map<std::string, std::string>{{"rings", "4"}}));
}

TEST(HeadFeaturesCli, FeaturesThenLandmarksFromTheFiles)
{
  if(!fs::exists(sample_head())) GTEST_SKIP() << "sample head missing: run ./setup.sh samples";
  const fs::path out = scratch() / "features";
  const Cli_run r = run_cli("features " + sample_head().string() + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for(const char* f : {"features.ply", "features.png", "features.json"}) EXPECT_TRUE(fs::exists(out / f)) << f;

  Mesh mesh;
  std::ifstream in(out / "features.ply", std::ios::binary);
  ASSERT_TRUE(CGAL::IO::read_PLY(in, mesh));
  ASSERT_EQ(num_vertices(mesh), 12977u);
  const auto label = mesh.property_map<Mesh::Vertex_index, std::int32_t>("v:label");
  const auto feature = mesh.property_map<Mesh::Vertex_index, std::uint8_t>("v:feature");
  const auto evaluation = mesh.property_map<Mesh::Vertex_index, double>("v:evaluation");
  ASSERT_TRUE(label.second && feature.second && evaluation.second);
  EXPECT_TRUE((mesh.property_map<Mesh::Vertex_index, CGAL::IO::Color>("v:color").second));
  std::array<std::size_t, HF::number_of_head_areas> counts{};
  for(auto v : mesh.vertices()) {
    ASSERT_GE(label.first[v], 0);
    ASSERT_LT(label.first[v], HF::number_of_head_areas);
    if(feature.first[v]) ++counts[std::size_t(label.first[v])];
  }
  EXPECT_EQ(counts[HF::no_area], 0u);

  const HF::Json_value report = HF::parse_json(read_text(out / "features.json"));
  const HF::Json_value* areas = report.member("areas");
  ASSERT_TRUE(areas);
  std::size_t total = 0;
  for(int a = 1; a < HF::number_of_head_areas; ++a) {
    const HF::Json_value* area = areas->member(HF::head_area_name(a));
    ASSERT_TRUE(area) << HF::head_area_name(a);
    EXPECT_EQ(std::size_t(area->member("features")->number), counts[std::size_t(a)]) << HF::head_area_name(a);
    EXPECT_TRUE(area->member("recipe")->member("method"));
    total += counts[std::size_t(a)];
  }
  EXPECT_EQ(std::size_t(report.member("features")->number), total);
  EXPECT_NE(r.out.find("features: " + std::to_string(total)), std::string::npos) << r.out;

  // the same areas from a regions.ply give the same features
  const fs::path from_regions = scratch() / "features_from_regions";
  ASSERT_EQ(run_cli("areas " + sample_head().string() + " -o " + (scratch() / "areas").string() + " --quiet").exit_code, 0);
  const Cli_run again = run_cli("features " + sample_head().string() + " --regions " + (scratch() / "areas" / "regions.ply").string() +
                                " -o " + from_regions.string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(std::size_t(HF::parse_json(read_text(from_regions / "features.json")).member("features")->number), total);

  // control points from the features file equal those from the features the command computes itself
  // with the seed recipes (an empty configuration)
  const fs::path marks = scratch() / "landmarks", marks_computed = scratch() / "landmarks_computed";
  const fs::path empty_config = scratch() / "empty_config.json";
  std::ofstream(empty_config) << R"({"areas": {}})";
  const Cli_run l = run_cli("landmarks " + sample_head().string() + " --features " + (out / "features.ply").string() + " -o " + marks.string());
  ASSERT_EQ(l.exit_code, 0) << l.err;
  const Cli_run l2 = run_cli("landmarks " + sample_head().string() + " --config " + empty_config.string() + " -o " +
                             marks_computed.string() + " --quiet");
  ASSERT_EQ(l2.exit_code, 0) << l2.err;
  for(const char* f : {"landmarks.json", "landmarks.pp", "landmarks.csv", "landmarks.png"}) EXPECT_TRUE(fs::exists(marks / f)) << f;
  const HF::Landmark_set set = HF::landmarks_from_json(HF::parse_json(read_text(marks / "landmarks.json")));
  const HF::Landmark_set computed = HF::landmarks_from_json(HF::parse_json(read_text(marks_computed / "landmarks.json")));
  EXPECT_GE(set.landmarks.size(), 10u);
  EXPECT_EQ(line_count(read_text(marks / "landmarks.csv")), set.landmarks.size() + 1);
  ASSERT_EQ(set.landmarks.size(), computed.landmarks.size());
  for(std::size_t i = 0; i < set.landmarks.size(); ++i) {
    EXPECT_EQ(set.landmarks[i].name, computed.landmarks[i].name);
    EXPECT_EQ(set.landmarks[i].vertex, computed.landmarks[i].vertex) << set.landmarks[i].name;
  }
  EXPECT_NE(l.out.find("landmarks: " + std::to_string(set.landmarks.size()) + " found"), std::string::npos) << l.out;

  // without features the step finds exactly the landmarks of `auto`
  const fs::path marks_default = scratch() / "landmarks_default", whole = scratch() / "auto_for_landmarks";
  ASSERT_EQ(run_cli("landmarks " + sample_head().string() + " -o " + marks_default.string() + " --quiet").exit_code, 0);
  ASSERT_EQ(run_cli("auto " + sample_head().string() + " -o " + whole.string() + " --quiet").exit_code, 0);
  const HF::Landmark_set step = HF::landmarks_from_json(HF::parse_json(read_text(marks_default / "landmarks.json")));
  const HF::Landmark_set from_auto = HF::landmarks_from_json(HF::parse_json(read_text(whole / "landmarks.json")));
  ASSERT_EQ(step.landmarks.size(), from_auto.landmarks.size());
  EXPECT_GT(step.landmarks.size(), 40u) << "the secondary control points are part of the step";
  for(std::size_t i = 0; i < step.landmarks.size(); ++i) {
    EXPECT_EQ(step.landmarks[i].name, from_auto.landmarks[i].name);
    EXPECT_EQ(step.landmarks[i].vertex, from_auto.landmarks[i].vertex) << step.landmarks[i].name;
  }
}

TEST(HeadFeaturesCli, BadInputAndUsageExitCodes)
{
  if(!fs::exists(sample_head())) GTEST_SKIP() << "sample head missing: run ./setup.sh samples";
  // a regions.ply of another mesh: a labelled icosphere
  Mesh sphere;
  HF::study::make_icosphere(1.0, 2, sphere);
  sphere.add_property_map<Mesh::Vertex_index, std::int32_t>("v:label", 0);
  const fs::path wrong = scratch() / "sphere_regions.ply";
  {
    std::ofstream os(wrong, std::ios::binary);
    HF::write_ply(os, sphere, true);
  }
  const Cli_run mismatch = run_cli("features " + sample_head().string() + " --regions " + wrong.string() + " -o " +
                                   (scratch() / "bad").string());
  EXPECT_EQ(mismatch.exit_code, 2) << mismatch.err;
  EXPECT_EQ(line_count(mismatch.err), 1u) << mismatch.err;
  EXPECT_NE(mismatch.err.find("vertices"), std::string::npos) << mismatch.err;
  const Cli_run landmarks = run_cli("landmarks " + sample_head().string() + " --features " + wrong.string() + " -o " +
                                    (scratch() / "bad").string());
  EXPECT_EQ(landmarks.exit_code, 2) << landmarks.err;

  const fs::path config = scratch() / "bad_config.json";
  std::ofstream(config) << R"({"areas": {"eyes": {"methd": "jet"}}})";
  const Cli_run bad_config = run_cli("features " + sample_head().string() + " --config " + config.string() + " -o " +
                                     (scratch() / "bad").string());
  EXPECT_EQ(bad_config.exit_code, 2) << bad_config.err;
  EXPECT_NE(bad_config.err.find("\"methd\""), std::string::npos) << bad_config.err;
  EXPECT_EQ(line_count(bad_config.err), 1u) << bad_config.err;

  const Cli_run bad_override = run_cli("features " + sample_head().string() + " --area-feature eyes:colour=red -o " +
                                       (scratch() / "bad").string());
  EXPECT_EQ(bad_override.exit_code, 1) << bad_override.err;
  EXPECT_NE(bad_override.err.find("colour"), std::string::npos) << bad_override.err;
  EXPECT_EQ(run_cli("features " + sample_head().string()).exit_code, 1);
  EXPECT_FALSE(fs::exists(scratch() / "bad" / "features.ply"));
}
