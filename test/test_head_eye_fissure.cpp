// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include <CGAL_Head_features/head/eye_fissure.h>

#include <CGAL_Head_features/head/landmark_scoring.h>

#include "head_pipeline.h"
#include "support/landmark_truth.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <sstream>

namespace HF = CGAL_Head_features;
namespace fs = std::filesystem;
using HF::Mesh;

namespace {

// a flat face in the x-z plane (forward +y, up +z) with a lens-shaped V groove of constant wall
// slope: the groove is w(x) = w0 sqrt(1 - ((x - centre) / half)^2) high around z = z0 and s w(x)
// deep, so its bottom line, a sharp concave crease, runs exactly from centre - half to centre + half
struct Grooved_face {
  Mesh mesh;
  std::vector<Eigen::Vector3d> canonical;
  HF::Face_profile profile;
  double h = 0.02, centre = 0.7, half = 0.3, z0 = -0.1, w0 = 0.06, slope = 1.0;
  // an optional second, shallower groove of constant half width from `spur_from` to `spur_to` (x, z),
  // as the concave side wall of a coarse nose can continue the fissure downwards at its inner end
  bool spur = false;
  Eigen::Vector2d spur_from{0.42, -0.16}, spur_to{0.37, -0.4};
  double spur_half_width = 0.03, spur_slope = 0.5;
  // the wall slope as a function of x (constant `slope` unless set)
  std::function<double(double)> slope_at;
};

Grooved_face make_grooved_face(bool spur = false, Grooved_face g = {})
{
  g.spur = spur;
  const int nx = 81, nz = 66;  // x in [0, 1.6], z in [-0.8, 0.5]
  std::vector<Mesh::Vertex_index> grid;
  for(int i = 0; i < nx; ++i)
    for(int k = 0; k < nz; ++k) {
      const double x = i * g.h, z = -0.8 + k * g.h;
      const double u = (x - g.centre) / g.half;
      const double w = u * u < 1 ? g.w0 * std::sqrt(1 - u * u) : 0;
      double depth = std::max(0.0, w - std::abs(z - g.z0));
      if(g.spur) {
        const Eigen::Vector2d p(x, z), d = g.spur_to - g.spur_from;
        const double t = std::clamp((p - g.spur_from).dot(d) / d.squaredNorm(), 0.0, 1.0);
        depth = std::max(depth, g.spur_slope / g.slope * (g.spur_half_width - (p - (g.spur_from + t * d)).norm()));
      }
      const double y = -(g.slope_at ? g.slope_at(x) : g.slope) * depth;
      grid.push_back(g.mesh.add_vertex(Mesh::Point(x, y, z)));
      g.canonical.emplace_back(x, y, z);
    }
  auto at = [&](int i, int k) { return grid[std::size_t(i * nz + k)]; };
  // counter-clockwise seen from +y, so the normals face forward
  for(int i = 0; i + 1 < nx; ++i)
    for(int k = 0; k + 1 < nz; ++k) {
      g.mesh.add_face(at(i, k), at(i, k + 1), at(i + 1, k));
      g.mesh.add_face(at(i + 1, k), at(i, k + 1), at(i + 1, k + 1));
    }
  // the midline at x = 0, the nose root at z = 0 one unit (the nose length) above the tip
  g.profile.nose_tip = g.profile.nose_root = 0;
  g.profile.tip = Eigen::Vector3d(0, 0.5, -1);
  g.profile.root = Eigen::Vector3d(0, 0, 0);
  g.profile.nose_length = 1;
  return g;
}

TEST(EyeFissure, GrooveEndsAreTheCorners)
{
  const Grooved_face g = make_grooved_face();
  const HF::Eye_fissure fissure = HF::find_eye_fissure(g.mesh, g.canonical, g.profile, HF::right_eye);
  ASSERT_TRUE(fissure.found()) << fissure.problem;
  // the crease ends at the lens tips; the grid resolves them to one spacing (the wall kinks close
  // to within a cell of the tip, so the last concave bottom vertex may stop one cell short)
  const double diagonal = std::sqrt(2.0) * g.h;
  EXPECT_NEAR(g.canonical[fissure.inner].x(), g.centre - g.half, diagonal);
  EXPECT_NEAR(g.canonical[fissure.outer].x(), g.centre + g.half, diagonal);
  EXPECT_NEAR(g.canonical[fissure.inner].z(), g.z0, diagonal);
  EXPECT_NEAR(g.canonical[fissure.outer].z(), g.z0, diagonal);
}

TEST(EyeFissure, SpurBelowTheInnerEndIsNotTheCorner)
{
  // the spur runs from near the inner end of the fissure down and medially, so its lowest vertices
  // are the crease's most medial ones; the corner is the fissure's end all the same
  const Grooved_face g = make_grooved_face(true);
  const HF::Eye_fissure fissure = HF::find_eye_fissure(g.mesh, g.canonical, g.profile, HF::right_eye);
  ASSERT_TRUE(fissure.found()) << fissure.problem;
  const double diagonal = std::sqrt(2.0) * g.h;
  EXPECT_NEAR(g.canonical[fissure.inner].x(), g.centre - g.half, 2 * diagonal);
  EXPECT_NEAR(g.canonical[fissure.inner].z(), g.z0, 2 * diagonal);
  EXPECT_NEAR(g.canonical[fissure.outer].x(), g.centre + g.half, diagonal);
  // with a band wide enough to hold the whole spur (and no weight on the height, which alone takes
  // the corner partway down this spur), its medial end would be taken
  HF::Eye_fissure_options no_band;
  no_band.band_half_width = 10;
  no_band.inner_corner_height_weight = 0;
  const HF::Eye_fissure unbanded = HF::find_eye_fissure(g.mesh, g.canonical, g.profile, HF::right_eye, no_band);
  ASSERT_TRUE(unbanded.found()) << unbanded.problem;
  EXPECT_LT(g.canonical[unbanded.inner].z(), g.z0 - 0.2);
}

TEST(EyeFissure, SteepRunDownFromTheInnerEndIsNotTheCorner)
{
  // a run from the fissure's inner end down the nose's side wall, 8 times as steep as it is medial:
  // inside a band tall enough to hold it, its lowest vertices are the crease's most medial ones
  // (0.0375 medial of the fissure's end). Weighted by their height from the crease's median (0.15 x
  // 0.3 = 0.045 at the bottom), they are not the corner; unweighted, the bottom is.
  Grooved_face spec;
  spec.spur_from = {0.40, -0.1};
  spec.spur_to = {0.3625, -0.4};
  const Grooved_face g = make_grooved_face(true, spec);
  HF::Eye_fissure_options tall_band;
  tall_band.band_half_width = 0.35;
  const HF::Eye_fissure fissure = HF::find_eye_fissure(g.mesh, g.canonical, g.profile, HF::right_eye, tall_band);
  ASSERT_TRUE(fissure.found()) << fissure.problem;
  const double diagonal = std::sqrt(2.0) * g.h;
  EXPECT_NEAR(g.canonical[fissure.inner].x(), g.centre - g.half, 2 * diagonal);
  EXPECT_NEAR(g.canonical[fissure.inner].z(), g.z0, 2 * diagonal);
  HF::Eye_fissure_options unweighted = tall_band;
  unweighted.inner_corner_height_weight = 0;
  const HF::Eye_fissure nearest = HF::find_eye_fissure(g.mesh, g.canonical, g.profile, HF::right_eye, unweighted);
  ASSERT_TRUE(nearest.found()) << nearest.problem;
  EXPECT_LT(g.canonical[nearest.inner].z(), g.z0 - 0.2);
  EXPECT_LT(g.canonical[nearest.inner].x(), g.canonical[fissure.inner].x());
}

TEST(EyeFissure, StrongFragmentOfAWiderCreaseIsNotTheFissure)
{
  // a 0.8 L groove whose medial half has walls nearly four times as steep; on this flat face the
  // window's mean |H| is small, so the factors are raised until only that half passes the strongest
  // one (measured: the whole groove up to 32, the steep half alone from 41 to 54), where it is a
  // plausible crease by its own span (0.4 L)
  Grooved_face shape;
  shape.centre = 0.75;
  shape.half = 0.4;
  shape.slope_at = [](double x) { return x < 0.7 ? 1.5 : x > 0.8 ? 0.4 : 1.5 - (x - 0.7) / 0.1 * (1.5 - 0.4); };
  const Grooved_face g = make_grooved_face(false, shape);
  HF::Eye_fissure_options options;
  options.strongest_crease_factor = 45;
  options.crease_factor_step = 5;
  options.crease_factor = 5;
  const HF::Eye_fissure fissure = HF::find_eye_fissure(g.mesh, g.canonical, g.profile, HF::right_eye, options);
  ASSERT_TRUE(fissure.found()) << fissure.problem;
  const double diagonal = std::sqrt(2.0) * g.h;
  EXPECT_NEAR(g.canonical[fissure.inner].x(), g.centre - g.half, diagonal);
  EXPECT_NEAR(g.canonical[fissure.outer].x(), g.centre + g.half, 2 * diagonal);
  // taking the first factor with a plausible crease stops at the steep half's end
  options.min_share_of_widest = 0;
  const HF::Eye_fissure fragment = HF::find_eye_fissure(g.mesh, g.canonical, g.profile, HF::right_eye, options);
  ASSERT_TRUE(fragment.found()) << fragment.problem;
  EXPECT_NEAR(g.canonical[fragment.outer].x(), 0.75, 2 * diagonal);
}

// a field linear along the edges crosses its threshold where the linear interpolation says, on every
// edge leaving the vertex toward higher values; the crossing kept is the one scoring highest
TEST(EyeFissure, ThresholdCrossingOfALinearFieldIsExact)
{
  const Grooved_face g = make_grooved_face();
  std::vector<double> x_of(g.canonical.size());
  for(std::size_t i = 0; i < x_of.size(); ++i) x_of[i] = g.canonical[i].x();
  // a grid vertex at x = 0.5, z = -0.1 (columns and rows every h = 0.02)
  const auto v = *std::find_if(g.mesh.vertices().begin(), g.mesh.vertices().end(), [&](Mesh::Vertex_index u) {
    return std::abs(g.canonical[u.idx()].x() - 0.5) < 1e-9 && std::abs(g.canonical[u.idx()].z() + 0.1) < 1e-9;
  });
  const auto rightward = [](const Eigen::Vector3d& c) { return c.x(); };
  const Eigen::Vector3d crossing = HF::internal::farthest_threshold_crossing(g.mesh, v, g.canonical, x_of, 0.515, rightward);
  EXPECT_NEAR(crossing.x(), 0.515, 1e-12);
  EXPECT_NEAR(crossing.z(), -0.1, g.h);  // on one of the edges to the next column
  // no crossing scores higher toward -x: the vertex itself
  const auto leftward = [](const Eigen::Vector3d& c) { return -c.x(); };
  EXPECT_EQ(HF::internal::farthest_threshold_crossing(g.mesh, v, g.canonical, x_of, 0.515, leftward), g.canonical[v.idx()]);
}

TEST(EyeFissure, MirroredGrooveIsTheLeftEye)
{
  Grooved_face g = make_grooved_face();
  for(auto& c : g.canonical) c.x() = -c.x();
  const HF::Eye_fissure left = HF::find_eye_fissure(g.mesh, g.canonical, g.profile, HF::left_eye);
  ASSERT_TRUE(left.found()) << left.problem;
  EXPECT_NEAR(g.canonical[left.inner].x(), -(g.centre - g.half), std::sqrt(2.0) * g.h);
  // nothing on the right side: the fissure is not invented
  const HF::Eye_fissure right = HF::find_eye_fissure(g.mesh, g.canonical, g.profile, HF::right_eye);
  EXPECT_FALSE(right.found());
  EXPECT_FALSE(right.problem.empty());
}

TEST(EyeFissure, ScaledGrooveGivesTheSameCorners)
{
  // lengths are in nose lengths, so scaling the face and its profile keeps the same vertices
  const Grooved_face g = make_grooved_face();
  Grooved_face big = make_grooved_face();
  const double factor = 7.5;
  for(auto v : big.mesh.vertices()) {
    const auto& p = big.mesh.point(v);
    big.mesh.point(v) = Mesh::Point(factor * p.x(), factor * p.y(), factor * p.z());
  }
  for(auto& c : big.canonical) c *= factor;
  big.profile.tip *= factor;
  big.profile.root *= factor;
  big.profile.nose_length *= factor;
  const HF::Eye_fissure a = HF::find_eye_fissure(g.mesh, g.canonical, g.profile, HF::right_eye);
  const HF::Eye_fissure b = HF::find_eye_fissure(big.mesh, big.canonical, big.profile, HF::right_eye);
  ASSERT_TRUE(a.found() && b.found());
  EXPECT_EQ(a.inner, b.inner);
  EXPECT_EQ(a.outer, b.outer);
}

TEST(EyeFissure, FlatFaceHasNoFissure)
{
  Grooved_face g = make_grooved_face();
  for(auto v : g.mesh.vertices()) {
    const auto& p = g.mesh.point(v);
    g.mesh.point(v) = Mesh::Point(p.x(), 0, p.z());
  }
  const HF::Eye_fissure fissure = HF::find_eye_fissure(g.mesh, g.canonical, g.profile, HF::right_eye);
  EXPECT_FALSE(fissure.found());
  EXPECT_FALSE(fissure.problem.empty());
}

// the pipeline's landmarks on a real head scored against its ground truth, eye errors printed
HF::Landmark_score score_head(const fs::path& mesh_path, const std::string& stem)
{
  Mesh mesh;
  HF::read_triangle_mesh(mesh_path, mesh);
  const HF::Head_pipeline_result result = HF::run_head_pipeline(mesh);
  EXPECT_TRUE(result.frame.found) << result.frame.reason;
  const HF::Landmark_set gt = hf_test::ground_truth(stem);
  const HF::Landmark_score score = HF::score_landmarks(gt, result.landmarks);
  std::printf("== %s (IOD %g): median %.2f %% IOD, < 5 %%: %.0f %%, < 10 %%: %.0f %%\n", stem.c_str(), score.iod,
              100 * score.median_nme_all, 100 * score.share_below_5_percent, 100 * score.share_below_10_percent);
  for(const auto& e : score.errors)
    if(e.name.find("_eye_") != std::string::npos) {
      if(e.missing) std::printf("   %-28s missing\n", e.name.c_str());
      else std::printf("   %-28s %7.2f %% IOD\n", e.name.c_str(), 100 * e.nme);
    }
  return score;
}

using hf_test::nme_of;

const char* const corner_names[] = {"right_eye_outer", "right_eye_inner", "left_eye_inner", "left_eye_outer"};
const char* const lid_names[] = {"right_eye_upper_lid_outer", "right_eye_upper_lid_inner", "right_eye_lower_lid_outer",
                                 "right_eye_lower_lid_inner", "left_eye_upper_lid_outer",  "left_eye_upper_lid_inner",
                                 "left_eye_lower_lid_outer",  "left_eye_lower_lid_inner"};

using hf_test::ground_truth_present;

TEST(EyeFissureHeads, NearlyShutSculptedEyesGiveTheirCorners)
{
  const fs::path path = fs::path(HF_SAMPLES_DIR) / "mannequin-devil.off";
  if(!fs::exists(path)) GTEST_SKIP() << path << " is missing (run ./setup.sh samples)";
  if(!ground_truth_present("mannequin-devil")) GTEST_SKIP() << "the ground truth in " << HF_SHARED_DATA_DIR << " is missing";
  const HF::Landmark_score score = score_head(path, "mannequin-devil");
  // measured (fissure rule, factors 3 -> 1.5): corners 5.6 / 4.8 / 5.8 / 4.2 % IOD (right outer, right inner,
  // left inner, left outer; 4.7 and 3.6 for the outer ones at the crease's last vertex rather than its threshold
  // crossing beyond it; the area rule gave 8.4 / 5.8 / 6.2 / 4.4, a fixed factor 1.5 gave 8.4 for the right
  // outer corner, whose weaker crease runs on past the canthus). The 5 % goal is missed by the right outer and
  // left inner corners.
  // The annotation's own uncertainty is 0.3 units (2.2 % IOD); the bound leaves ~1.5 % above the worst corner.
  for(const char* name : corner_names) EXPECT_LT(nme_of(score, name), 0.075) << name;
}

TEST(EyeFissureHeads, ACoarseSmoothFaceGivesItsCorners)
{
  const fs::path path = fs::path(HF_SHARED_DATA_DIR) / "sfm_reference.obj";
  if(!fs::exists(path) || !ground_truth_present("sfm_reference")) GTEST_SKIP() << path << " or its ground truth is missing";
  const HF::Landmark_score score = score_head(path, "sfm_reference");
  // before the fissure rule no eye was found at all (all 12 missing). Measured: inner corners 0.0 % IOD, outer
  // 7.2 (7.5 at the crease's last vertex, one vertex short of the canthus), lids 1.1-5.2 (feature-line margins
  // between the corners); the mesh is exactly symmetric, so both sides measure the same. Without the band around the
  // crease's line the inner corners were 11.5 % off, on the nose's side wall. The edges here are ~5 % IOD
  // long: the corners are held to the 10 %, the lids to half an edge above the worst one.
  for(const char* name : lid_names) EXPECT_LT(nme_of(score, name), 0.075) << name;
  for(const char* name : corner_names) EXPECT_LT(nme_of(score, name), 0.10) << name;
}

TEST(EyeFissureHeads, EyeHolesKeepTheOpeningRule)
{
  const fs::path path = fs::path(HF_SHARED_DATA_DIR) / "WaltHead.obj";
  if(!fs::exists(path) || !ground_truth_present("WaltHead")) GTEST_SKIP() << path << " or its ground truth is missing";
  const HF::Landmark_score score = score_head(path, "WaltHead");
  // the eyes are holes: the corners are the hole boundary's vertices the annotator picked, exactly; the
  // lid points are where the boundary crosses the plane at their fraction, on the edge next to the
  // vertex the annotator picked (measured 0.4-1.4 % IOD), so within the annotation uncertainty of
  // 0.5 units = 2.3 % IOD
  for(const char* name : corner_names) EXPECT_LT(nme_of(score, name), 1e-9) << name;
  for(const char* name : lid_names) EXPECT_LT(nme_of(score, name), 0.023) << name;
}

} // namespace
