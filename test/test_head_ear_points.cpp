// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include <CGAL_Head_features/head/ear_points.h>

#include "head_pipeline.h"
#include "support/landmark_truth.h"

#include <CGAL_Head_features/study/analytic_surfaces.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

namespace HF = CGAL_Head_features;
namespace fs = std::filesystem;
using HF::Mesh;

namespace {

// an ellipsoid "head" (semi-axes 0.75 across, 0.95 front to back, 1.1 up, unit frame) with a flat
// flap pushed out of each side: the flap's top and bottom are known exactly
struct Synthetic_head {
  Mesh mesh;
  HF::Face_profile profile;
  double mean_edge = 0;
  double ear_y = 0.1, ear_z = -0.12, half_height = 0.26, half_width = 0.12, protrusion = 0.15;
};

Synthetic_head make_synthetic_head(bool with_ears)
{
  Synthetic_head head;
  HF::study::make_icosphere(1.0, 5, head.mesh);
  for(auto v : head.mesh.vertices()) {
    const auto& p = head.mesh.point(v);
    double x = 0.75 * p.x(), y = 0.95 * p.y(), z = 1.1 * p.z();
    if(with_ears && std::abs(x) > 0.3) {
      const double r2 = std::pow((y - head.ear_y) / head.half_width, 2) + std::pow((z - head.ear_z) / head.half_height, 2);
      // a plateau with steep rims: full height inside r^2 = 3/4, zero outside r^2 = 1
      if(r2 < 1) x += (x > 0 ? 1 : -1) * head.protrusion * std::min(1.0, 4 * (1 - r2));
    }
    head.mesh.point(v) = HF::Kernel::Point_3(x, y, z);
  }
  double sum = 0;
  for(auto e : head.mesh.edges()) sum += std::sqrt(CGAL::squared_distance(head.mesh.point(source(e, head.mesh)), head.mesh.point(target(e, head.mesh))));
  head.mean_edge = sum / double(head.mesh.number_of_edges());
  // a nose in the canon's place: tip in front, root 0.4 above it (L = 0.4), base 0.15 below it
  head.profile.nose_tip = head.profile.nose_root = head.profile.nose_base = 0;
  head.profile.tip = Eigen::Vector3d(0, 1.0, -0.2);
  head.profile.root = Eigen::Vector3d(0, 0.9, 0.2);
  head.profile.base = Eigen::Vector3d(0, 0.9, -0.35);
  head.profile.nose_length = 0.4;
  return head;
}

} // namespace

// the flap's rim is where the push falls below min_protrusion L = 0.032: at r^2 = 1 - 0.032/0.6,
// i.e. 0.97 of the half height from the centre (0.007 from the true top), well inside one edge
// length (~0.04), which is also the sampling error of taking a vertex as the extreme
TEST(EarPoints, SyntheticFlapTopAndBottomWithinOneEdge)
{
  const Synthetic_head head = make_synthetic_head(true);
  for(const bool right : {true, false}) {
    const HF::Ear_points ear = HF::find_ear_points(head.mesh, HF::Head_frame{}, head.profile, right);
    ASSERT_TRUE(ear.found()) << ear.problem;
    const auto top = head.mesh.point(Mesh::Vertex_index(std::uint32_t(ear.top)));
    const auto bottom = head.mesh.point(Mesh::Vertex_index(std::uint32_t(ear.bottom)));
    EXPECT_NEAR(top.z(), head.ear_z + head.half_height, head.mean_edge) << right;
    EXPECT_NEAR(bottom.z(), head.ear_z - head.half_height, head.mean_edge) << right;
    EXPECT_NEAR(top.y(), head.ear_y, head.half_width) << right;
    EXPECT_GT(right ? top.x() : -top.x(), 0.75) << right;
    // the plateau stands 0.15 = 0.375 L out of the ellipsoid; the quadratic envelope is not the
    // ellipsoid exactly, so allow a tenth of L either way
    EXPECT_NEAR(ear.peak_protrusion, head.protrusion / head.profile.nose_length, 0.1) << right;
  }
}

// the helix top as a flat arc z = -0.02 y^2, sampled twice as densely in front as behind, with one
// vertex near the back end lifted 0.001 above the arc's apex: that vertex is the highest, the apex
// of the parabola fitted to the vertices within the tolerance is the one at y = 0
TEST(EarPoints, TopIsTheApexOfAFlatArcNotItsHighestVertex)
{
  std::vector<Eigen::Vector3d> canonical;
  for(double y = -1; y < 1.0001; y += y < 0 ? 0.05 : 0.1) canonical.emplace_back(0.5, y, -0.02 * y * y);
  std::size_t lifted = 0;
  for(std::size_t i = 0; i < canonical.size(); ++i)
    if(std::abs(canonical[i].y() - 0.8) < std::abs(canonical[lifted].y() - 0.8)) lifted = i;
  canonical[lifted].z() = 0.001;
  std::vector<std::size_t> candidates(canonical.size());
  for(std::size_t i = 0; i < candidates.size(); ++i) candidates[i] = i;
  EXPECT_EQ(HF::internal::apex_of_extreme(canonical, candidates, 1, 0), lifted);
  const std::size_t apex = HF::internal::apex_of_extreme(canonical, candidates, 1, 0.05);
  EXPECT_NEAR(canonical[apex].y(), 0.0, 1e-9);
  // the lobe bottom, mirrored, the same way
  for(auto& c : canonical) c.z() = -c.z();
  EXPECT_NEAR(canonical[HF::internal::apex_of_extreme(canonical, candidates, -1, 0.05)].y(), 0.0, 1e-9);
  // a tolerance that leaves fewer than three candidates keeps the highest vertex
  EXPECT_EQ(HF::internal::apex_of_extreme(canonical, candidates, -1, 1e-4), lifted);
}

// a ridge z = 1 - 4 x^2 - y^2 / 4 along y, crest on x = 0, triangulated on a grid whose columns miss
// the crest: the section's highest point lies between the grid's vertices, on the column nearest the crest
TEST(EarPoints, SectionThroughARidgePeaksOnTheColumnNearestItsCrest)
{
  std::vector<Eigen::Vector3d> canonical;
  std::vector<std::array<std::size_t, 3>> triangles;
  const int nx = 9, ny = 9;
  auto index = [&](int i, int j) { return std::size_t(j * nx + i); };
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i) {
      const double x = -0.43 + 0.1 * i, y = -1 + 0.25 * j;
      canonical.emplace_back(x, y, 1 - 4 * x * x - y * y / 4);
    }
  for(int j = 0; j + 1 < ny; ++j)
    for(int i = 0; i + 1 < nx; ++i) {
      triangles.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1)});
      triangles.push_back({index(i, j), index(i + 1, j + 1), index(i, j + 1)});
    }
  std::vector<char> all(canonical.size(), 1);
  const auto crest = HF::internal::extreme_point_of_section(canonical, triangles, all, 0.1, 1);
  ASSERT_TRUE(crest.has_value());
  EXPECT_NEAR(crest->y(), 0.1, 1e-12);
  // the highest section point lies on the grid column nearest the crest (x = -0.03), linear between
  // its vertices at y = 0 and 0.25
  EXPECT_NEAR(crest->x(), -0.03, 1e-12);
  EXPECT_NEAR(crest->z(), 1 - 4 * 0.03 * 0.03 - 0.4 * (0.25 * 0.25 / 4), 1e-12);
  // the lowest one, on the grid's edge farther from the crest
  EXPECT_NEAR(HF::internal::extreme_point_of_section(canonical, triangles, all, 0.1, -1)->x(), -0.43, 1e-12);
  // only triangles with all three corners in the mask count; a plane past the mesh cuts none
  std::vector<char> one_side(canonical.size(), 0);
  for(std::size_t k = 0; k < canonical.size(); ++k) one_side[k] = canonical[k].x() > 0.1;
  EXPECT_GT(HF::internal::extreme_point_of_section(canonical, triangles, one_side, 0.1, 1)->x(), 0.1);
  EXPECT_FALSE(HF::internal::extreme_point_of_section(canonical, triangles, all, 1.5, 1).has_value());
  EXPECT_FALSE(HF::internal::extreme_point_of_section(canonical, triangles, std::vector<char>(canonical.size(), 0), 0.1, 1).has_value());
}

TEST(EarPoints, SmoothHeadHasNoEar)
{
  const Synthetic_head head = make_synthetic_head(false);
  for(const bool right : {true, false}) {
    const HF::Ear_points ear = HF::find_ear_points(head.mesh, HF::Head_frame{}, head.profile, right);
    EXPECT_FALSE(ear.found());
    EXPECT_FALSE(ear.problem.empty());
    EXPECT_EQ(ear.top, HF::Face_profile::no_vertex);
  }
}

TEST(EarPoints, RotatedScaledCopyGivesTheSameVertices)
{
  Synthetic_head head = make_synthetic_head(true);
  const HF::Ear_points before = HF::find_ear_points(head.mesh, HF::Head_frame{}, head.profile, true);
  ASSERT_TRUE(before.found()) << before.problem;
  HF::Head_frame frame;
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  frame.right = rotation * Eigen::Vector3d::UnitX(), frame.forward = rotation * Eigen::Vector3d::UnitY(), frame.up = rotation * Eigen::Vector3d::UnitZ();
  frame.origin = Eigen::Vector3d(3, -1, 2) * 250;
  frame.scale = 250;
  for(auto v : head.mesh.vertices()) {
    const Eigen::Vector3d p = frame.origin + 250 * (rotation * HF::internal::to_eigen(head.mesh.point(v)));
    head.mesh.point(v) = HF::Kernel::Point_3(p.x(), p.y(), p.z());
  }
  head.profile.tip *= 250, head.profile.root *= 250, head.profile.base *= 250, head.profile.nose_length *= 250;
  const HF::Ear_points after = HF::find_ear_points(head.mesh, frame, head.profile, true);
  ASSERT_TRUE(after.found()) << after.problem;
  EXPECT_EQ(after.top, before.top);
  EXPECT_EQ(after.bottom, before.bottom);
}

TEST(EarPoints, MissingProfileOrBadOptions)
{
  Synthetic_head head = make_synthetic_head(true);
  head.profile.nose_base = HF::Face_profile::no_vertex;
  const HF::Ear_points ear = HF::find_ear_points(head.mesh, HF::Head_frame{}, head.profile, true);
  EXPECT_FALSE(ear.found());
  EXPECT_NE(ear.problem.find("nose"), std::string::npos) << ear.problem;
  HF::Ear_point_options bad;
  bad.max_behind_tip = bad.min_behind_tip;
  EXPECT_THROW(HF::find_ear_points(head.mesh, HF::Head_frame{}, head.profile, true, bad), HF::Invalid_input);
}

namespace {

struct Real_head {
  Mesh mesh;
  HF::Head_pipeline_result result;
  HF::Landmark_set truth;
  HF::Landmark_score score;
  bool available = false;
};

Real_head run_real_head(const fs::path& mesh_path, const std::string& stem)
{
  Real_head head;
  if(!fs::exists(mesh_path) || !hf_test::ground_truth_present(stem)) return head;
  head.available = true;
  HF::read_triangle_mesh(mesh_path, head.mesh);
  head.result = HF::run_head_pipeline(head.mesh);
  head.truth = hf_test::ground_truth(stem);
  head.score = HF::score_landmarks(head.truth, head.result.landmarks);
  const HF::Head_frame& frame = head.result.frame.frame;
  const HF::Face_profile& profile = head.result.separation.profile;
  std::printf("== %s: scale %.3f, L %.3f (%.3f scale), tip (%.3f %.3f %.3f) root z %.3f base z %.3f\n", stem.c_str(), frame.scale,
              profile.nose_length, profile.nose_length / frame.scale, profile.tip.x() / frame.scale, profile.tip.y() / frame.scale,
              profile.tip.z() / frame.scale, profile.root.z() / frame.scale, profile.base.z() / frame.scale);
  for(const auto& e : head.score.errors) {
    const HF::Landmark* t = head.truth.find(e.name);
    const HF::Landmark* p = head.result.landmarks.find(e.name);
    const Eigen::Vector3d tc = t ? Eigen::Vector3d(frame.to_canonical(t->position) / frame.scale) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d pc = p ? Eigen::Vector3d(frame.to_canonical(p->position) / frame.scale) : Eigen::Vector3d::Zero();
    std::printf("   %-20s %7.2f %% IOD  truth (%.3f %.3f %.3f) predicted (%.3f %.3f %.3f)\n", e.name.c_str(),
                e.missing ? -1.0 : 100 * e.nme, tc.x(), tc.y(), tc.z(), pc.x(), pc.y(), pc.z());
  }
  for(const auto& m : head.result.landmarks.missing)
    if(m.name.find("ear") != std::string::npos || m.name.find("nostril") != std::string::npos)
      std::printf("   missing %s: %s\n", m.name.c_str(), m.reason.c_str());
  return head;
}

using hf_test::nme_of;

} // namespace

// WaltHead: the hair merges the right ear with the head's curvature area (no ear area) and the left
// ear area with the neck; the shape rule finds both. Measured (% IOD): right top 5.7 (3.7 as the
// highest vertex, before the apex of the helix's arc), bottom 4.1, left top 5.3 (7.5), bottom 4.1. The bounds are the task's 10 % IOD bar (an ear point of a scan with hair;
// the annotators' own uncertainty is ~2 % IOD), tighter where the measurement leaves room. The right
// bottom was 25.7 % while the nose root sat a bin too high: the ear band, placed by the profile,
// then let the standing-out part run into the jaw below the lobe.
TEST(EarPoints, TheShapeRuleFindsEarsThatHairMergedWithTheHead)
{
  const Real_head head = run_real_head(fs::path(HF_SHARED_DATA_DIR) / "WaltHead.obj", "WaltHead");
  if(!head.available) GTEST_SKIP() << "WaltHead and its ground truth in " << HF_SHARED_DATA_DIR << " are missing";
  for(const char* name : {"right_ear_top", "right_ear_bottom", "left_ear_top", "left_ear_bottom"})
    ASSERT_NE(head.result.landmarks.find(name), nullptr) << name;
  EXPECT_LT(nme_of(head.score, "right_ear_top"), 0.06);
  EXPECT_LT(nme_of(head.score, "right_ear_bottom"), 0.06);
  EXPECT_LT(nme_of(head.score, "left_ear_top"), 0.10);
  EXPECT_LT(nme_of(head.score, "left_ear_bottom"), 0.06);
  // the secondary ear points follow the primary ones, also without an ear area
  for(const char* name : {"right_ear_upper_back", "right_ear_lower_back", "right_ear_middle"})
    EXPECT_NE(head.result.landmarks.find(name), nullptr) << name;
}

// mannequin-devil: its ears stand out less than 0.2 L (measured 0.18 / 0.23 L before the height
// test), so the ear areas decide, as before this rule: 2.41 / 4.25 (right top / bottom) and
// 3.49 / 8.21 % IOD (left); the tops were 8.42 and 4.20 as the highest feature vertex, before the
// apex of the helix's arc. It must not get worse: bounds are those values rounded up. With the top
// on the rim's crest through the apex (`ear_top_crest_reach`) the tops are 2.83 / 1.99 %.
TEST(EarPoints, EarsThatStandOutLittleKeepTheirAreaPoints)
{
  const Real_head head = run_real_head(fs::path(HF_SAMPLES_DIR) / "mannequin-devil.off", "mannequin-devil");
  if(!head.available) GTEST_SKIP() << "mannequin-devil or its ground truth is missing";
  EXPECT_LT(nme_of(head.score, "right_ear_top"), 0.029);
  EXPECT_LT(nme_of(head.score, "right_ear_bottom"), 0.043);
  EXPECT_LT(nme_of(head.score, "left_ear_top"), 0.021);
  EXPECT_LT(nme_of(head.score, "left_ear_bottom"), 0.083);
  // nostrils: 2.60 / 2.43 % IOD before and after
  EXPECT_LT(nme_of(head.score, "right_nostril"), 0.027);
  EXPECT_LT(nme_of(head.score, "left_nostril"), 0.025);
}

// the SFM reference is a face only: nothing on its sides stands out 0.2 L (measured 0.11 L at
// most), so the ears stay missing, each with the reasons of both rules
TEST(EarPoints, FaceOnlyScanKeepsEarsMissing)
{
  const Real_head head = run_real_head(fs::path(HF_SHARED_DATA_DIR) / "sfm_reference.obj", "sfm_reference");
  if(!head.available) GTEST_SKIP() << "sfm_reference and its ground truth in " << HF_SHARED_DATA_DIR << " are missing";
  for(const char* name : {"right_ear_top", "right_ear_bottom", "left_ear_top", "left_ear_bottom"}) {
    EXPECT_EQ(head.result.landmarks.find(name), nullptr) << name;
    const auto it = std::find_if(head.result.landmarks.missing.begin(), head.result.landmarks.missing.end(),
                                 [&](const HF::Missing_landmark& m) { return m.name == name; });
    ASSERT_NE(it, head.result.landmarks.missing.end()) << name;
    EXPECT_NE(it->reason.find("skull envelope"), std::string::npos) << it->reason;
  }
  // the ear rule leaves the nostrils alone (measured 7.3 % IOD; 11.9 before a feature vertex far
  // behind the subnasale was taken for the cheek)
  for(const char* name : {"right_nostril", "left_nostril"}) EXPECT_LT(nme_of(head.score, name), 0.10) << name;
}
