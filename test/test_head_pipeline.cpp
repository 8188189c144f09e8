// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include "head_pipeline.h"
#include "support/landmark_truth.h"

#include <CGAL_Head_features/study/analytic_surfaces.h>

#include <CGAL/IO/OFF.h>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace HF = CGAL_Head_features;
namespace fs = std::filesystem;
using HF::Mesh;

namespace {

std::string read_text(const fs::path& path)
{
  std::ifstream is(path);
  std::stringstream buffer;
  buffer << is.rdbuf();
  return buffer.str();
}

struct Head_run {
  Mesh mesh;
  HF::Read_report read;
  HF::Head_pipeline_result result;
  HF::Landmark_set in_file;  // landmark vertices as file indices
};

// the midline points lie on the midline plane x = 0 (canonical), within three mean edges of their vertex
void expect_midline_points_on_the_plane(const Head_run& run)
{
  const HF::Head_frame& frame = run.result.frame.frame;
  double edges = 0;
  for(auto e : run.mesh.edges()) edges += std::sqrt(CGAL::squared_distance(run.mesh.point(run.mesh.source(e.halfedge())), run.mesh.point(run.mesh.target(e.halfedge()))));
  const double mean_edge = edges / double(run.mesh.number_of_edges());
  for(const char* name : {"nose_tip", "nose_root", "chin", "nose_middle", "nose_bridge", "columella", "subnasale"}) {
    const HF::Landmark* l = run.result.landmarks.find(name);
    ASSERT_NE(l, nullptr) << name;
    EXPECT_NEAR(frame.to_canonical(l->position).x(), 0, 1e-9 * frame.scale) << name;
    const auto& v = run.mesh.point(Mesh::Vertex_index(std::uint32_t(l->vertex)));
    EXPECT_LE((l->position - Eigen::Vector3d(v.x(), v.y(), v.z())).norm(), 3 * mean_edge) << name;
  }
}

Head_run run_on(const fs::path& path)
{
  Head_run run;
  run.read = HF::read_triangle_mesh(path, run.mesh);
  run.result = HF::run_head_pipeline(run.mesh);
  run.in_file = run.result.landmarks;
  for(auto& l : run.in_file.landmarks) l.vertex = HF::file_vertex_of(run.read, l.vertex);
  return run;
}

using hf_test::ground_truth;

HF::Landmark_score score_and_print(const std::string& title, const HF::Landmark_set& gt, const HF::Landmark_set& predicted)
{
  const HF::Landmark_score score = HF::score_landmarks(gt, predicted);
  std::cout << "== " << title << " (IOD " << score.iod << ")\n";
  for(const auto& e : score.errors)
    if(!e.missing) std::printf("   %-24s %7.2f %% IOD\n", e.name.c_str(), 100 * e.nme);
  std::printf("   predicted %zu/%zu, median %.2f %% IOD, <5 %% IOD %.0f %%, <10 %% IOD %.0f %%\n", score.n_predicted, score.n_gt,
              100 * score.median_nme, 100 * score.share_below_5_percent, 100 * score.share_below_10_percent);
  return score;
}

using hf_test::nme_of;

bool has_missing(const HF::Landmark_set& set, const std::string& name)
{
  for(const auto& m : set.missing)
    if(m.name == name && !m.reason.empty()) return true;
  return false;
}

int run_cli(const std::string& arguments, std::string& err_text)
{
  const fs::path err = fs::temp_directory_path() / "hf_head_pipeline_cli.err";
  const std::string command = std::string(HF_CLI_PATH) + " " + arguments + " > /dev/null 2> " + err.string() + " < /dev/null";
  const int status = std::system(command.c_str());
  err_text = read_text(err);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const std::string mannequin_path = std::string(HF_SAMPLES_DIR) + "/mannequin-devil.off";

} // namespace

TEST(LandmarkFiles, JsonRoundTripAndStrictReader)
{
  HF::Landmark_set set;
  set.landmarks.push_back({"nose_tip", Eigen::Vector3d(1.5, -2, 3e-7), 42, "nose"});
  set.missing.push_back({"left_ear_top", "no \"left\" ear"});
  std::ostringstream os;
  HF::write_landmarks_json(os, set, {"\"units\": \"mm\""});
  const HF::Json_value document = HF::parse_json(os.str());
  const HF::Landmark_set back = HF::landmarks_from_json(document);
  ASSERT_EQ(back.landmarks.size(), 1u);
  EXPECT_EQ(back.landmarks[0].name, "nose_tip");
  EXPECT_EQ(back.landmarks[0].vertex, 42);
  EXPECT_EQ(back.landmarks[0].area, "nose");
  EXPECT_DOUBLE_EQ(back.landmarks[0].position.x(), 1.5);
  EXPECT_DOUBLE_EQ(back.landmarks[0].position.z(), 3e-7);
  ASSERT_EQ(back.missing.size(), 1u);
  EXPECT_EQ(back.missing[0].reason, "no \"left\" ear");
  EXPECT_EQ(document.member("units")->string, "mm");
  EXPECT_THROW(HF::parse_json("{\"a\": [1, 2,]}"), HF::Invalid_input);
  EXPECT_THROW(HF::parse_json("{\"a\": 1} x"), HF::Invalid_input);
  EXPECT_THROW(HF::parse_json("{\"a\": 01}"), HF::Invalid_input);
  // numbers beyond the double range, more than 64 nested levels and comments are refused; a UTF-8
  // byte order mark is skipped
  EXPECT_THROW(HF::parse_json("{\"rings\": 1e400}"), HF::Invalid_input);
  EXPECT_THROW(HF::parse_json(std::string(65, '[') + std::string(65, ']')), HF::Invalid_input);
  EXPECT_NO_THROW(HF::parse_json(std::string(64, '[') + std::string(64, ']')));
  EXPECT_THROW(HF::parse_json("{\"a\": 1 /* c */}"), HF::Invalid_input);
  EXPECT_EQ(HF::parse_json("\xEF\xBB\xBF{\"a\": 2}").member("a")->number, 2);
  // members keep the file's order
  const HF::Json_value ordered = HF::parse_json("{\"z\": 1, \"a\": 2}");
  ASSERT_EQ(ordered.object.size(), 2u);
  EXPECT_EQ(ordered.object[0].first, "z");
  // a vertex that is no index is refused rather than cast
  for(const char* vertex : {"1e300", "-2", "1.5"})
    EXPECT_THROW(HF::landmarks_from_json(HF::parse_json(std::string("{\"landmarks\": [{\"name\": \"nose_tip\", \"position\": [0, 0, 0], \"vertex\": ") +
                                                        vertex + "}]}")),
                 HF::Invalid_input)
        << vertex;
  std::ostringstream csv, pp;
  HF::write_landmarks_csv(csv, set);
  EXPECT_EQ(csv.str(), "name,x,y,z,vertex\nnose_tip,1.5,-2,3e-07,42\n");
  HF::write_landmarks_pp(pp, set, "head.off");
  EXPECT_NE(pp.str().find("<point x=\"1.5\" y=\"-2\" z=\"3e-07\" active=\"1\" name=\"nose_tip\"/>"), std::string::npos);
}

TEST(LandmarkScoring, MatchesTheDefinitions)
{
  HF::Landmark_set gt, predicted;
  gt.landmarks = {{"right_eye_outer", {-1, 0, 0}, -1, ""}, {"left_eye_outer", {1, 0, 0}, -1, ""},
                  {"nose_tip", {0, 1, 0}, -1, ""}, {"chin", {0, 0, -2}, -1, ""}};
  predicted.landmarks = {{"Right-Eye Outer", {-1, 0, 0.06}, -1, ""}, {"left_eye_outer", {1, 0.3, 0}, -1, ""},
                         {"nose_tip", {0, 1, 0.1}, -1, ""}, {"nose_tip", {5, 5, 5}, -1, ""}};
  const HF::Landmark_score s = HF::score_landmarks(gt, predicted);
  EXPECT_DOUBLE_EQ(s.iod, 2);
  EXPECT_EQ(s.n_predicted, 3u);
  EXPECT_EQ(s.n_missing, 1u);
  EXPECT_NEAR(nme_of(s, "right_eye_outer"), 0.03, 1e-12);
  EXPECT_NEAR(nme_of(s, "nose_tip"), 0.05, 1e-12);  // the first of duplicate predictions counts
  EXPECT_NEAR(s.median_nme, 0.05, 1e-12);
  EXPECT_NEAR(s.median_nme_all, 0.10, 1e-12);       // (0.05 + 0.15) / 2 with chin = infinity last
  EXPECT_DOUBLE_EQ(s.share_below_5_percent, 0.25);  // 0.05 is not below 5 %
  EXPECT_DOUBLE_EQ(s.share_below_10_percent, 0.5);
  EXPECT_NEAR(s.mean_nme_penalised, (0.03 + 0.15 + 0.05 + 1.0) / 4, 1e-12);
}

// mannequin-devil: a clean sculpted head close to the seed's identikit models; every landmark of
// the rules is found. The bounds are the measured errors with about 1.5x margin (the mesh and the
// pipeline are deterministic; the margin absorbs small changes upstream, e.g. in the curvature).
TEST(HeadPipeline, LandmarksOfASculptedHeadWithAnOpenMouth)
{
  if(!fs::exists(mannequin_path)) GTEST_SKIP() << mannequin_path << " is missing (run ./setup.sh samples)";
  const Head_run run = run_on(mannequin_path);
  ASSERT_TRUE(run.result.frame.found) << run.result.frame.reason;
  for(int a = 1; a < HF::number_of_head_areas; ++a) EXPECT_GT(run.result.separation.vertex_count[a], 100u) << HF::head_area_name(a);
  const fs::path gt_path = fs::path(HF_SHARED_DATA_DIR) / "mannequin-devil.landmarks.json";
  if(!fs::exists(gt_path)) GTEST_SKIP() << gt_path << " is missing (/work/shared/data)";
  const HF::Landmark_score s = score_and_print("mannequin-devil", ground_truth("mannequin-devil"), run.in_file);
  EXPECT_LT(nme_of(s, "nose_tip"), 0.05);
  EXPECT_LT(nme_of(s, "nose_root"), 0.05);
  EXPECT_LT(nme_of(s, "chin"), 0.10);
  // the eyes are sculpted shut: the corners are the ends of the palpebral fissure's crease
  // (eye_fissure.h; measured 5.6 / 4.2 / 4.8 / 5.8 % IOD, right and left outer, right and left inner);
  // the bar for corners is 10 %
  for(const char* name : {"right_eye_outer", "left_eye_outer", "right_eye_inner", "left_eye_inner"})
    EXPECT_LT(nme_of(s, name), 0.10) << name;
  for(const char* name : {"right_ear_top", "right_ear_bottom", "left_ear_top", "left_ear_bottom"})
    EXPECT_LT(nme_of(s, name), 0.15) << name;
  // the bar: median over all 26 ground-truth landmarks (missing ones count as infinite)
  // at most 5 % IOD; measured 4.97 % (6.0 before the fissure rule, 4.74 with the outer eye corners at the
  // crease's last vertex rather than its threshold crossing), a narrow pass
  EXPECT_LE(s.median_nme_all, 0.05);
  // the mouth is open but not a hole and has no concave crease: the lip line's ends in the front
  // depth map give the corners (measured 6.5 / 5.5 % IOD)
  for(const char* name : {"right_mouth_corner", "left_mouth_corner"}) EXPECT_LT(nme_of(s, name), 0.10) << name;
  // the 13 primary and the secondary points cover all 26 ground-truth landmarks
  EXPECT_EQ(s.n_predicted, 26u);
  EXPECT_TRUE(run.in_file.missing.empty());
  // the seed's average keeps 14 % of the vertices here, inside what `automatic` accepts as seed-like
  EXPECT_EQ(run.result.areas.mode, HF::Area_mode::seed);
  expect_midline_points_on_the_plane(run);
}

// WaltHead: a detailed scan with hair. The seed's average keeps 37 % of the vertices and merges
// the areas, so `automatic` runs the detailed mode. Its eyes and mouth are openings of the mesh:
// the corners are the lateral ends of those boundary loops, which is how the annotators placed
// them (measured 0.00 % IOD; the bound is the annotators' uncertainty, 0.4-0.5 units = 2.3 % IOD,
// with 2x margin). The nose root lies in a flat valley (measured 3.4 % on the midline plane, 6.6 at
// the profile band's vertex, 9.0 before the parabola refined the valley's bottom between bins;
// bound 1.4x). The ear areas merge with
// the hair and neck; the ear shape rule (ear_points.h) finds the right ear top at 3.7 % IOD (the
// ear bottoms and the left top are asserted in test_head_ear_points.cpp).
TEST(HeadPipeline, EyeAndMouthCornersFromTheMeshOpenings)
{
  const fs::path path = fs::path(HF_SHARED_DATA_DIR) / "WaltHead.obj";
  if(!fs::exists(path)) GTEST_SKIP() << path << " is missing (/work/shared/data)";
  const Head_run run = run_on(path);
  ASSERT_TRUE(run.result.frame.found) << run.result.frame.reason;
  EXPECT_EQ(run.result.areas.mode, HF::Area_mode::detailed);
  const HF::Landmark_score s = score_and_print("WaltHead", ground_truth("WaltHead"), run.in_file);
  EXPECT_LT(nme_of(s, "nose_tip"), 0.05);
  EXPECT_LT(nme_of(s, "nose_root"), 0.05);
  EXPECT_LT(nme_of(s, "chin"), 0.05);
  for(const char* name : {"right_eye_outer", "right_eye_inner", "left_eye_inner", "left_eye_outer", "right_mouth_corner",
                          "left_mouth_corner"})
    EXPECT_LT(nme_of(s, name), 0.05) << name;
  EXPECT_LT(nme_of(s, "right_ear_top"), 0.06);
  expect_midline_points_on_the_plane(run);
}

// a midline profile sampled every 0.005 along z (canonical: +y forward, +z up) from `front(z)`,
// where it is finite; the nose tip at z = 0 (y = 0), the sellion valley `sellion` above it
std::vector<Eigen::Vector3d> midline_profile(const std::function<double(double)>& front_below_tip, double sellion = 1)
{
  std::vector<Eigen::Vector3d> points{Eigen::Vector3d::Zero()};
  for(int k = 1; k <= 300; ++k) {  // forehead: down to the sellion at z = 1, then up
    const double z = 0.005 * k;
    points.emplace_back(0, z <= sellion ? -0.5 * z : -0.5 * sellion + 0.6 * (z - sellion), z);
  }
  for(int k = 1; k <= 160; ++k) {
    const double z = -0.005 * k;
    if(const double y = front_below_tip(z); std::isfinite(y)) points.emplace_back(0, y, z);
  }
  return points;
}

// the columella recedes steeply to z = -0.2, then the lip recedes slowly and never comes forward
// again: no valley, so the base is the corner behind the front hull
TEST(FaceProfile, NoseBaseIsTheCornerWhenTheLipDoesNotRiseAgain)
{
  const auto points = midline_profile([](double z) { return z >= -0.2 ? 2 * z : -0.4 + 0.1 * (z + 0.2); });
  const HF::Face_profile profile = HF::find_face_profile(points, 0, 2.0, 0.02);
  ASSERT_NE(profile.nose_base, HF::Face_profile::no_vertex);
  EXPECT_NEAR(profile.nose_length, 1.0, 0.03);
  EXPECT_NEAR(profile.base.z(), -0.2, 0.03);
}

// the profile's bins are 0.02 high from the tip up; a sellion at 1.013 lies inside the bin
// [1.00, 1.02), whose most forward vertex is at its edge, 1.00: the bottom of the parabola through
// that bin and its neighbours lies within a vertex spacing (0.005) of the valley's
TEST(FaceProfile, NoseRootIsTheValleyBottomBetweenBins)
{
  const auto points = midline_profile([](double z) { return 2 * z; }, 1.013);
  const HF::Face_profile profile = HF::find_face_profile(points, 0, 2.0, 0.02);
  ASSERT_NE(profile.nose_root, HF::Face_profile::no_vertex);
  EXPECT_NEAR(profile.root.z(), 1.013, 0.005);
}

// the corner case's columella, then the upper lip comes forward to z = -0.3 and the open mouth (no
// vertices) leaves a gap down to z = -0.45, whose inside (y = -0.9) is the deepest valley: the base
// stays above the gap
TEST(FaceProfile, NoseBaseIsAboveTheMouthGap)
{
  const auto points = midline_profile([](double z) {
    if(z >= -0.2) return 2 * z;
    if(z >= -0.3) return -0.4 + (-0.2 - z);
    if(z > -0.45) return std::numeric_limits<double>::quiet_NaN();
    return z > -0.55 ? -0.9 : -0.35;
  });
  const HF::Face_profile profile = HF::find_face_profile(points, 0, 2.0, 0.02);
  ASSERT_NE(profile.nose_base, HF::Face_profile::no_vertex);
  EXPECT_NEAR(profile.base.z(), -0.2, 0.03);
}

// the SFM reference face: a face only, 845 vertices; the nose tip holds, the ears must
// be reported missing rather than invented.
TEST(HeadPipeline, FaceOnlyScanReportsEarsMissing)
{
  const fs::path path = fs::path(HF_SHARED_DATA_DIR) / "sfm_reference.obj";
  if(!fs::exists(path)) GTEST_SKIP() << path << " is missing (/work/shared/data)";
  const Head_run run = run_on(path);
  ASSERT_TRUE(run.result.frame.found) << run.result.frame.reason;
  const HF::Landmark_score s = score_and_print("sfm_reference", ground_truth("sfm_reference"), run.in_file);
  EXPECT_LT(nme_of(s, "nose_tip"), 0.05);
  // the open mouth is a boundary loop across the midline (its outer rim is far too wide to be
  // taken for a feature); the ground-truth corners are its ends (measured 0.00 % IOD)
  for(const char* name : {"right_mouth_corner", "left_mouth_corner"}) EXPECT_LT(nme_of(s, name), 0.05) << name;
  // the bars over the 20 ground-truth landmarks: every eye corner <= 10 % IOD (measured 0.0 inner,
  // 7.2 outer) and the median <= 5 % (measured 3.0; the nostrils and the chin, 8.9 and 8.8, are the worst: the
  // coarse profile puts the nose base on the columella's slope)
  for(const char* name : {"right_eye_outer", "right_eye_inner", "left_eye_inner", "left_eye_outer"})
    EXPECT_LT(nme_of(s, name), 0.10) << name;
  EXPECT_LE(s.median_nme_all, 0.05);
  for(const char* name : {"right_ear_top", "right_ear_bottom", "left_ear_top", "left_ear_bottom"}) {
    EXPECT_TRUE(has_missing(run.in_file, name)) << name;
    EXPECT_EQ(run.in_file.find(name), nullptr) << name;
  }
}

// the pipeline is built from rotation- and scale-equivariant steps (frame by symmetry, lengths in
// head sizes, k from the vertex count), so a rotated, scaled copy gives the same vertices.
TEST(HeadPipeline, RotatedAndScaledCopyGivesTheSameVertices)
{
  if(!fs::exists(mannequin_path)) GTEST_SKIP() << mannequin_path << " is missing";
  const Head_run run = run_on(mannequin_path);
  ASSERT_TRUE(run.result.frame.found);
  Mesh moved = run.mesh;
  const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) * Eigen::AngleAxisd(2.1, Eigen::Vector3d::UnitX())).toRotationMatrix();
  for(auto v : moved.vertices()) {
    const Eigen::Vector3d p = 1000 * (rotation * HF::internal::to_eigen(moved.point(v))) + Eigen::Vector3d(5, -7, 11);
    moved.point(v) = HF::Kernel::Point_3(p.x(), p.y(), p.z());
  }
  const HF::Head_pipeline_result again = HF::run_head_pipeline(moved);
  ASSERT_TRUE(again.frame.found) << again.frame.reason;
  EXPECT_EQ(again.landmarks.landmarks.size(), run.result.landmarks.landmarks.size());
  for(const auto& l : run.result.landmarks.landmarks) {
    const HF::Landmark* m = again.landmarks.find(l.name);
    ASSERT_NE(m, nullptr) << l.name;
    EXPECT_EQ(m->vertex, l.vertex) << l.name;
  }
}

TEST(HeadCli, AutoWritesAllOutputsAndSphereIsNoHead)
{
  std::string err;
  const fs::path dir = fs::temp_directory_path() / "hf_head_pipeline_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  Mesh sphere;
  HF::study::make_icosphere(1.0, 3, sphere);
  {
    std::ofstream os(dir / "sphere.off");
    ASSERT_TRUE(CGAL::IO::write_OFF(os, sphere));
  }
  EXPECT_EQ(run_cli("auto " + (dir / "sphere.off").string() + " -o " + (dir / "sphere_out").string() + " --quiet", err), 3);
  EXPECT_NE(err.find("no head found"), std::string::npos) << err;

  if(!fs::exists(mannequin_path)) GTEST_SKIP() << mannequin_path << " is missing";
  const fs::path out = dir / "mannequin";
  ASSERT_EQ(run_cli("auto " + mannequin_path + " -o " + out.string() + " --quiet", err), 0) << err;
  for(const char* file : {"regions.ply", "regions.png", "report.json", "landmarks.json", "landmarks.pp", "landmarks.csv", "landmarks.png"})
    EXPECT_TRUE(fs::exists(out / file) && fs::file_size(out / file) > 0) << file;
  const HF::Json_value report = HF::parse_json(read_text(out / "report.json"));
  ASSERT_NE(report.member("timings_seconds"), nullptr);
  EXPECT_GE(report.member("timings_seconds")->object.size(), 6u);
  EXPECT_TRUE(report.member("frame")->member("found")->boolean);
  EXPECT_EQ(report.member("important_areas")->member("k")->number, 5);
  EXPECT_EQ(report.member("important_areas")->member("mode")->string, "seed");
  EXPECT_EQ(run_cli("areas " + mannequin_path + " -o " + (dir / "bad_mode").string() + " --area-mode best", err), 1);

  // the morphology's rings from the command line: an explicit k, the radius rule, no final dilation
  const fs::path areas_out = dir / "areas_k3";
  ASSERT_EQ(run_cli("areas " + mannequin_path + " -o " + areas_out.string() + " --k 3 --final-dilation off --quiet", err), 0) << err;
  const HF::Json_value report_k3 = HF::parse_json(read_text(areas_out / "report.json"));
  const HF::Json_value* areas_k3 = report_k3.member("important_areas");
  ASSERT_NE(areas_k3, nullptr);
  EXPECT_EQ(areas_k3->member("k")->number, 3);
  EXPECT_EQ(areas_k3->member("k_rule")->string, "explicit");
  EXPECT_EQ(areas_k3->member("final_dilation_k")->number, 0);
  EXPECT_LT(areas_k3->member("selected")->number, report.member("important_areas")->member("selected")->number);
  ASSERT_EQ(run_cli("areas " + mannequin_path + " -o " + areas_out.string() + " --k-rule radius --final-dilation 2 --quiet", err), 0) << err;
  const HF::Json_value report_radius = HF::parse_json(read_text(areas_out / "report.json"));
  const HF::Json_value* areas_radius = report_radius.member("important_areas");
  ASSERT_NE(areas_radius, nullptr);
  EXPECT_EQ(areas_radius->member("k_rule")->string, "radius");
  EXPECT_EQ(areas_radius->member("k")->number, 5);  // 0.17 head sizes / 0.033 mean edge, the table's k here
  EXPECT_EQ(areas_radius->member("final_dilation_k")->number, 2);
  for(const char* bad : {"--k 0", "--k two", "--final-dilation -1", "--k-rule widest"})
    EXPECT_EQ(run_cli("areas " + mannequin_path + " -o " + areas_out.string() + " " + bad, err), 1) << bad;
  const HF::Landmark_set written = HF::landmarks_from_json(HF::parse_json(read_text(out / "landmarks.json")));
  EXPECT_EQ(written.landmarks.size(), 53u);  // 13 primary + 40 secondary points
  EXPECT_EQ(run_cli("auto " + mannequin_path + " -o " + out.string() + " --up +z", err), 1);  // --forward missing

  // the C++ scorer against the reference script, on the same prediction file
  const fs::path gt = fs::path(HF_SHARED_DATA_DIR) / "mannequin-devil.landmarks.json";
  const fs::path script = fs::path(HF_SHARED_DATA_DIR) / "../tools/score_landmarks.py";
  if(!fs::exists(gt) || !fs::exists(script) || std::system("python3 -c 1 > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3, the ground truth or score_landmarks.py is missing: scorer cross-check skipped";
  const fs::path scored = dir / "score.json";
  const std::string command = "python3 " + script.string() + " " + gt.string() + " " + (out / "landmarks.json").string() +
                              " --json " + scored.string() + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  // Python's json.dump writes the median over all landmarks (missing = inf) as Infinity, which is
  // not JSON; the strict reader takes it as null
  std::string text = read_text(scored);
  for(const std::string token : {"-Infinity", "Infinity", "NaN"})
    for(std::size_t at = text.find(token); at != std::string::npos; at = text.find(token)) text.replace(at, token.size(), "null");
  const HF::Json_value reference = HF::parse_json(text);
  const HF::Landmark_score mine = HF::score_landmarks(ground_truth("mannequin-devil"), written);
  const HF::Json_value& summary = *reference.member("summary");
  EXPECT_NEAR(summary.member("iod")->number, mine.iod, 1e-9);
  EXPECT_NEAR(summary.member("median_nme")->number, mine.median_nme, 1e-9);
  EXPECT_NEAR(summary.member("mean_nme")->number, mine.mean_nme, 1e-9);
  EXPECT_NEAR(summary.member("share_lt_5pct_iod")->number, mine.share_below_5_percent, 1e-12);
  EXPECT_NEAR(summary.member("share_lt_10pct_iod")->number, mine.share_below_10_percent, 1e-12);
  EXPECT_NEAR(summary.member("mean_nme_penalised")->number, mine.mean_nme_penalised, 1e-9);
  EXPECT_EQ(std::size_t(summary.member("n_predicted")->number), mine.n_predicted);
}
