// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include <CGAL_Head_features/head/secondary_control_points.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include "head_pipeline.h"
#include "support/landmark_truth.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

namespace HF = CGAL_Head_features;
namespace fs = std::filesystem;
using HF::Mesh;

namespace {

// a flat face in the x-z plane (forward +y, up +z) on a grid of spacing h, with an elliptical
// eye of half width a and half height b centred at the origin, cut out as a hole if asked
struct Flat_eye {
  Mesh mesh;
  double h = 0.2, a = 3, b = 1;
  std::size_t outer = 0, inner = 0;  // the ends of the eye on +x and -x
  double max_edge = 0;
};

double longest_edge(const Mesh& mesh)
{
  double longest = 0;
  for(auto ed : mesh.edges())
    longest = std::max(longest, std::sqrt(CGAL::squared_distance(mesh.point(mesh.source(ed.halfedge())), mesh.point(mesh.target(ed.halfedge())))));
  return longest;
}

double ellipse_level(const Flat_eye& e, const Eigen::Vector3d& p)
{
  return (p.x() / e.a) * (p.x() / e.a) + (p.z() / e.b) * (p.z() / e.b);
}

Flat_eye make_flat_eye(bool hole)
{
  Flat_eye e;
  const int nx = 50, nz = 30;  // [-5, 5] x [-3, 3]
  std::map<std::pair<int, int>, Mesh::Vertex_index> index;
  auto vertex = [&](int i, int k) {
    auto it = index.find({i, k});
    if(it != index.end()) return it->second;
    const auto v = e.mesh.add_vertex(Mesh::Point(-5 + e.h * i, 0, -3 + e.h * k));
    index[{i, k}] = v;
    return v;
  };
  auto inside = [&](double x, double z) { return (x / e.a) * (x / e.a) + (z / e.b) * (z / e.b) < 1; };
  for(int i = 0; i < nx; ++i)
    for(int k = 0; k < nz; ++k) {
      const double x0 = -5 + e.h * i, z0 = -3 + e.h * k;
      // two triangles per cell, each dropped when its centroid lies in the eye
      if(!(hole && inside(x0 + 2 * e.h / 3, z0 + e.h / 3))) e.mesh.add_face(vertex(i, k), vertex(i + 1, k), vertex(i + 1, k + 1));
      if(!(hole && inside(x0 + e.h / 3, z0 + 2 * e.h / 3))) e.mesh.add_face(vertex(i, k), vertex(i + 1, k + 1), vertex(i, k + 1));
    }
  std::size_t best_outer = 0, best_inner = 0;
  double x_max = -1e300, x_min = 1e300;
  for(auto v : e.mesh.vertices()) {
    const auto& p = e.mesh.point(v);
    // the eye's ends: on the hole's boundary, or on the feature curve of a closed eye
    const bool on_eye = hole ? bool(CGAL::is_border(v, e.mesh)) && std::abs(p.x()) < 4 && std::abs(p.z()) < 2
                             : std::abs(p.z()) < 0.5 * e.h && std::abs(p.x()) <= e.a + 1e-9;
    if(!on_eye) continue;
    if(p.x() > x_max) x_max = p.x(), best_outer = v.idx();
    if(p.x() < x_min) x_min = p.x(), best_inner = v.idx();
  }
  e.outer = best_outer;
  e.inner = best_inner;
  e.max_edge = longest_edge(e.mesh);
  return e;
}

HF::Landmark_set eye_corners(const Flat_eye& e)
{
  HF::Landmark_set set;
  for(const auto& [name, v] : {std::pair<std::string, std::size_t>{"right_eye_outer", e.outer}, {"right_eye_inner", e.inner}}) {
    const auto& p = e.mesh.point(Mesh::Vertex_index(std::uint32_t(v)));
    set.landmarks.push_back({name, Eigen::Vector3d(p.x(), p.y(), p.z()), std::int64_t(v), "right_eye"});
  }
  set.missing.push_back({"left_eye_outer", "test: no left eye"});
  set.missing.push_back({"left_eye_inner", "test: no left eye"});
  return set;
}

HF::Landmark_set run_on_flat_eye(const Flat_eye& e, const std::vector<double>& evaluation,
                                 const HF::Secondary_control_point_options& options = {})
{
  HF::Landmark_set set = eye_corners(e);
  const std::vector<std::int32_t> areas(e.mesh.number_of_vertices(), HF::right_eye);
  HF::find_secondary_control_points(e.mesh, HF::Head_frame{}, HF::Face_profile{}, areas, evaluation, set, options);
  return set;
}

// lid points lie between the corners' projections at their fraction within one edge length (the
// margin vertex nearest the plane is at most half an edge away from it, the corners themselves
// sit up to half an edge off the ideal ends), upper above lower
void expect_lid_points_follow_the_definition(const Flat_eye& e, const HF::Landmark_set& set, double margin_tolerance)
{
  const Eigen::Vector3d outer = set.find("right_eye_outer")->position, inner = set.find("right_eye_inner")->position;
  const double length = (inner - outer).norm();
  const Eigen::Vector3d u = (inner - outer) / length;
  for(const auto& p : HF::internal::lid_points()) {
    const HF::Landmark* upper = set.find(std::string("right_eye_upper_lid_") + p.suffix);
    const HF::Landmark* lower = set.find(std::string("right_eye_lower_lid_") + p.suffix);
    ASSERT_NE(upper, nullptr) << p.suffix;
    ASSERT_NE(lower, nullptr) << p.suffix;
    for(const HF::Landmark* l : {upper, lower}) {
      EXPECT_NEAR((l->position - outer).dot(u), p.t * length, e.max_edge) << l->name;
      // on the margin: the ellipse through the eye's ends, within the grid's resolution
      EXPECT_NEAR(ellipse_level(e, l->position), 1.0, margin_tolerance) << l->name;
    }
    EXPECT_GT(upper->position.z(), lower->position.z() + e.b) << p.suffix;
  }
}

struct Scored_head {
  HF::Landmark_set predicted;
  HF::Landmark_score score;
};

// runs the pipeline, then the secondary points on its primary ones, and prints every
// secondary ground-truth landmark's error in % of the IOD with the C++ scorer
Scored_head score_secondary(const fs::path& mesh_path, const std::string& stem)
{
  Scored_head out;
  Mesh mesh;
  HF::read_triangle_mesh(mesh_path, mesh);
  const HF::Head_pipeline_result result = HF::run_head_pipeline(mesh);
  EXPECT_TRUE(result.frame.found) << result.frame.reason;
  out.predicted = result.landmarks;
  HF::find_secondary_control_points(mesh, result.frame.frame, result.separation.profile, result.area_of_vertex,
                                    result.evaluation, out.predicted);
  const HF::Landmark_set gt = hf_test::ground_truth(stem);
  out.score = HF::score_landmarks(gt, out.predicted);
  const std::vector<std::string> ours = HF::secondary_control_point_names();
  std::cout << "== " << stem << ": secondary landmarks (IOD " << out.score.iod << ")\n";
  for(const auto& e : out.score.errors) {
    if(std::find(ours.begin(), ours.end(), e.name) == ours.end()) continue;
    if(e.missing) std::printf("   %-28s missing\n", e.name.c_str());
    else std::printf("   %-28s %7.2f %% IOD\n", e.name.c_str(), 100 * e.nme);
  }
  for(const auto& m : out.predicted.missing)
    if(std::find(ours.begin(), ours.end(), m.name) != ours.end()) std::printf("   missing %s: %s\n", m.name.c_str(), m.reason.c_str());
  return out;
}

using hf_test::nme_of;

void expect_each_name_once(const HF::Landmark_set& set)
{
  std::map<std::string, int> count;
  for(const auto& l : set.landmarks) ++count[l.name];
  for(const auto& m : set.missing) ++count[m.name];
  for(const std::string& name : HF::secondary_control_point_names()) EXPECT_EQ(count[name], 1) << name;
  for(const auto& m : set.missing) EXPECT_FALSE(m.reason.empty()) << m.name;
}

} // namespace

TEST(SecondaryControlPoints, NamesAreUniqueAndCoverTheGroundTruth)
{
  const std::vector<std::string> names = HF::secondary_control_point_names();
  // 8 lid points per eye, 12 lip points, 6 nose points, 3 points per ear
  EXPECT_EQ(names.size(), 2u * 8 + 12 + 6 + 2 * 3);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for(const char* gt : {"right_eye_upper_lid_outer", "right_eye_upper_lid_inner", "right_eye_lower_lid_outer",
                        "right_eye_lower_lid_inner", "left_eye_upper_lid_outer", "left_eye_upper_lid_inner",
                        "left_eye_lower_lid_outer", "left_eye_lower_lid_inner", "upper_lip_top_mid", "lower_lip_bottom_mid",
                        "nose_bridge", "right_nostril", "left_nostril"})
    EXPECT_NE(std::find(names.begin(), names.end(), gt), names.end()) << gt;
}

TEST(SecondaryControlPoints, LidPointsOnAnOpenEyeFollowTheHoleBoundary)
{
  const Flat_eye e = make_flat_eye(true);
  const HF::Landmark_set set = run_on_flat_eye(e, std::vector<double>(e.mesh.number_of_vertices(), 0.0));
  // the hole's boundary is the staircase of grid edges along the ellipse: its vertices lie
  // within about one grid step h of it, i.e. within 2h/b = 0.4 of level 1 near the top
  expect_lid_points_follow_the_definition(e, set, 2 * e.h / e.b);
  for(const auto& l : set.landmarks)
    if(l.name.rfind("right_eye_", 0) == 0 && l.name.find("_lid_") != std::string::npos) {
      EXPECT_TRUE(bool(CGAL::is_border(Mesh::Vertex_index(std::uint32_t(l.vertex)), e.mesh))) << l.name;
    }
}

TEST(SecondaryControlPoints, LidPointsOnAClosedEyeFollowTheFeatureLine)
{
  const Flat_eye e = make_flat_eye(false);
  // the feature line: high evaluation on the grid vertices next to the ellipse, as a crease
  // detector would give, and low elsewhere
  std::vector<double> evaluation(e.mesh.number_of_vertices(), 0.1);
  for(auto v : e.mesh.vertices()) {
    const auto& p = e.mesh.point(v);
    if(std::abs(ellipse_level(e, Eigen::Vector3d(p.x(), p.y(), p.z())) - 1) < 2 * e.h / e.b) evaluation[v.idx()] = 1;
  }
  const HF::Landmark_set set = run_on_flat_eye(e, evaluation);
  expect_lid_points_follow_the_definition(e, set, 2 * e.h / e.b);
}

TEST(SecondaryControlPoints, TheLowerLidIsASecondLineNotTheFlankOfTheFirst)
{
  const Flat_eye e = make_flat_eye(false);
  // a strong feature band several vertex rows wide along the upper arc, and a weaker line along the
  // lower arc: two disjoint paths fit inside the band
  std::vector<double> evaluation(e.mesh.number_of_vertices(), 0.1);
  for(auto v : e.mesh.vertices()) {
    const auto& p = e.mesh.point(v);
    const double off = std::abs(ellipse_level(e, Eigen::Vector3d(p.x(), p.y(), p.z())) - 1);
    if(p.z() > 0 && off < 0.4) evaluation[v.idx()] = 1;
    else if(p.z() < 0 && off < 2 * e.h / e.b) evaluation[v.idx()] = 0.2;
  }
  const HF::Landmark_set set = run_on_flat_eye(e, evaluation);
  // the band's paths lie up to 0.4 off level 1, plus the grid's staircase
  expect_lid_points_follow_the_definition(e, set, 0.4 + 2 * e.h / e.b);
  for(const auto& p : HF::internal::lid_points())
    EXPECT_LT(set.find(std::string("right_eye_lower_lid_") + p.suffix)->position.z(), 0) << p.suffix;

  // without the separation the second path is the band's other flank, above the corner line
  HF::Secondary_control_point_options adjacent;
  adjacent.lid_margin_separation = 0;
  const HF::Landmark_set flank = run_on_flat_eye(e, evaluation, adjacent);
  EXPECT_GT(flank.find("right_eye_lower_lid_outer")->position.z(), 0);
  EXPECT_GT(flank.find("right_eye_lower_lid_inner")->position.z(), 0);
}

TEST(SecondaryControlPoints, MissingCornersMakeTheirPointsMissingWithAReason)
{
  const Flat_eye e = make_flat_eye(true);
  HF::Landmark_set set = run_on_flat_eye(e, std::vector<double>(e.mesh.number_of_vertices(), 0.0));
  expect_each_name_once(set);
  for(const auto& m : set.missing) {
    if(m.name.rfind("left_eye_", 0) == 0 && m.name.find("_lid_") != std::string::npos) {
      EXPECT_NE(m.reason.find("left_eye_outer is missing (test: no left eye)"), std::string::npos) << m.reason;
    }
    if(m.name.find("_lip_") != std::string::npos) {
      EXPECT_NE(m.reason.find("right_mouth_corner is missing"), std::string::npos) << m.reason;
    }
    if(m.name.find("_ear_") != std::string::npos && m.name.find("_ear_top") == std::string::npos && m.name.find("_ear_bottom") == std::string::npos) {
      EXPECT_NE(m.reason.find("_ear_top is missing"), std::string::npos) << m.reason;
    }
  }
  // no face profile: every nose point is missing, never invented
  for(const char* name : {"nose_bridge", "nose_middle", "columella", "subnasale", "right_nostril", "left_nostril"})
    EXPECT_EQ(set.find(name), nullptr) << name;
  // all 8 right-eye lid points were found; running again replaces them instead of adding copies
  std::size_t found = set.landmarks.size();
  EXPECT_EQ(found, 2u + 8u);
  const std::vector<std::int32_t> areas(e.mesh.number_of_vertices(), HF::right_eye);
  HF::find_secondary_control_points(e.mesh, HF::Head_frame{}, HF::Face_profile{}, areas,
                                    std::vector<double>(e.mesh.number_of_vertices(), 0.0), set);
  EXPECT_EQ(set.landmarks.size(), found);
  expect_each_name_once(set);
}

TEST(SecondaryControlPoints, RejectsInconsistentInput)
{
  const Flat_eye e = make_flat_eye(true);
  HF::Landmark_set set = eye_corners(e);
  const std::vector<std::int32_t> areas(e.mesh.number_of_vertices(), HF::right_eye);
  EXPECT_THROW(HF::find_secondary_control_points(e.mesh, HF::Head_frame{}, HF::Face_profile{}, areas, std::vector<double>(3, 0.0), set),
               HF::Invalid_input);
  HF::Secondary_control_point_options bad;
  bad.ear_rim_fraction = 0;
  EXPECT_THROW(HF::find_secondary_control_points(e.mesh, HF::Head_frame{}, HF::Face_profile{}, areas,
                                                 std::vector<double>(e.mesh.number_of_vertices(), 0.0), set, bad),
               HF::Invalid_input);
}

// The real heads: the secondary points hang from the primary ones, so their errors include the
// primary corners' errors (printed by test_head_pipeline); the bounds are the measured errors
// of this pipeline with head room, see the comments.
TEST(SecondaryControlPoints, AllFoundOnACompleteSculptedHead)
{
  const fs::path path = fs::path(HF_SAMPLES_DIR) / "mannequin-devil.off";
  if(!fs::exists(path)) GTEST_SKIP() << path << " is missing (run ./setup.sh samples)";
  if(!fs::exists(fs::path(HF_SHARED_DATA_DIR) / "mannequin-devil.landmarks.json"))
    GTEST_SKIP() << "the ground truth in " << HF_SHARED_DATA_DIR << " is missing";
  const Scored_head run = score_secondary(path, "mannequin-devil");
  expect_each_name_once(run.predicted);
  // measured: lid points 1.3-11.1 % IOD (median 8.9 %). The eyes are sculpted almost shut, so
  // both rims of the slit lie within 0.2 units (1.5 % IOD) of each other and the error is the
  // primary corners' (4-8.5 % IOD) carried along the corner line; bound with ~1/3 head room.
  std::vector<double> lids;
  for(const char* side : {"right", "left"})
    for(const char* which : {"upper_lid_outer", "upper_lid_inner", "lower_lid_outer", "lower_lid_inner"}) {
      const std::string name = std::string(side) + "_eye_" + which;
      EXPECT_LT(nme_of(run.score, name), 0.15) << name;
      lids.push_back(nme_of(run.score, name));
    }
  std::sort(lids.begin(), lids.end());
  EXPECT_LT(0.5 * (lids[3] + lids[4]), 0.11);
  // measured 5.0 and 1.55 % IOD; the ground truth's own uncertainty is 0.5-0.7 units (4-5 % IOD)
  EXPECT_LT(nme_of(run.score, "upper_lip_top_mid"), 0.08);
  EXPECT_LT(nme_of(run.score, "lower_lip_bottom_mid"), 0.05);
  // measured 3.1 % IOD: the annotated bridge is the root's vertex on this mesh, and the bridge is the
  // surface point at the upper lids' level now (0 as the frontmost vertex near that level, the
  // root's); the ground truth's own uncertainty is 4-5 % IOD (below). Nostrils 2.4-2.6 % IOD
  EXPECT_LT(nme_of(run.score, "nose_bridge"), 0.045);
  for(const char* name : {"right_nostril", "left_nostril"}) EXPECT_LT(nme_of(run.score, name), 0.05) << name;
  // every secondary point is found on this complete head
  for(const std::string& name : HF::secondary_control_point_names()) EXPECT_NE(run.predicted.find(name), nullptr) << name;
}

TEST(SecondaryControlPoints, OnAHeadWithEyeAndMouthHoles)
{
  const fs::path path = fs::path(HF_SHARED_DATA_DIR) / "WaltHead.obj";
  if(!fs::exists(path)) GTEST_SKIP() << path << " is missing (/work/shared/data)";
  const Scored_head run = score_secondary(path, "WaltHead");
  expect_each_name_once(run.predicted);
  // the eyes, mouth and nostrils are holes, and the hole-boundary rule is how the ground truth
  // was proposed too; the annotations are vertices, the lid points and the vermilion borders are
  // surface points on the rim's edges and the plane's cut: measured 0.4-1.4 % IOD on the lids, 3.2 / 2.7
  // on the upper / lower vermilion (2.3 / 0.0 as slab vertices). Bound by the annotation
  // uncertainty (0.5 units = 2.3 % IOD on the lids, 0.6-0.7 = 2.8-3.3 % on the lips, 0.8 on the nose).
  for(const char* side : {"right", "left"})
    for(const char* which : {"upper_lid_outer", "upper_lid_inner", "lower_lid_outer", "lower_lid_inner"}) {
      const std::string name = std::string(side) + "_eye_" + which;
      EXPECT_LT(nme_of(run.score, name), 0.023) << name;
    }
  for(const char* name : {"upper_lip_top_mid", "lower_lip_bottom_mid"}) EXPECT_LT(nme_of(run.score, name), 0.033) << name;
  for(const char* name : {"nose_bridge", "right_nostril", "left_nostril"}) EXPECT_LT(nme_of(run.score, name), 0.037) << name;
  // the ear points exist exactly when the ear's top and bottom do
  for(const char* side : {"right", "left"}) {
    const bool ear = run.predicted.find(std::string(side) + "_ear_top") && run.predicted.find(std::string(side) + "_ear_bottom");
    for(const char* what : {"_ear_upper_back", "_ear_lower_back", "_ear_middle"}) {
      EXPECT_EQ(run.predicted.find(side + std::string(what)) != nullptr, ear) << side << what;
    }
  }
}

TEST(SecondaryControlPoints, OnAFaceOnlyMeshWithoutEars)
{
  const fs::path path = fs::path(HF_SHARED_DATA_DIR) / "sfm_reference.obj";
  if(!fs::exists(path)) GTEST_SKIP() << path << " is missing (/work/shared/data)";
  const Scored_head run = score_secondary(path, "sfm_reference");
  expect_each_name_once(run.predicted);
  // a face only, 845 vertices: lid points exist exactly when the eye corners do
  for(const char* side : {"right", "left"}) {
    const bool corners = run.predicted.find(std::string(side) + "_eye_outer") && run.predicted.find(std::string(side) + "_eye_inner");
    for(const auto& p : HF::internal::lid_points()) {
      const std::string name = std::string(side) + "_eye_upper_lid_" + p.suffix;
      EXPECT_EQ(run.predicted.find(name) != nullptr, corners) << name;
    }
  }
  // measured 0.00 and 4.1 % IOD on the lips and 8.9 % IOD on the nostrils (7.3 with the nose base at the
  // profile's deepest valley rather than its front hull's corner; 11.9 before a feature vertex more than
  // 0.15 L behind the subnasale was taken for the cheek): the mesh's edges are
  // ~8 % IOD long, so a one-vertex miss costs that much
  EXPECT_LT(nme_of(run.score, "upper_lip_top_mid"), 0.03);
  EXPECT_LT(nme_of(run.score, "lower_lip_bottom_mid"), 0.07);
  for(const char* name : {"right_nostril", "left_nostril"}) EXPECT_LT(nme_of(run.score, name), 0.10) << name;
  for(const char* name : {"right_ear_upper_back", "left_ear_middle"}) EXPECT_EQ(run.predicted.find(name), nullptr) << name;
}

// The nose ridge's points are where the plane at a height cuts the triangles, within a band around
// the midline: on an inscribed sphere the frontmost cut point lies at that height exactly, inside the
// band, and at most a triangle's sagitta inside the sphere (circumradius^2 / 2R <= h^2 / 6R for
// edges up to h); its vertex is a corner of the cut triangle. Above the sphere nothing is cut.
// an icosphere of radius 2 in the identity frame, its longest edge and the sagitta bound
struct Inscribed_sphere {
  static constexpr double radius = 2;
  Mesh mesh;
  HF::internal::Head_geometry m;
  double longest = 0, sagitta = 0;
  Inscribed_sphere()
  {
    HF::study::make_icosphere(radius, 3, mesh);
    m = HF::internal::make_head_geometry(mesh, mesh.points(), HF::Head_frame{});
    longest = longest_edge(mesh);
    sagitta = longest * longest / (6 * radius);
  }
};

// the midline plane x = 0 cuts the inscribed sphere in a polygon within the sagitta inside the
// great circle y^2 + z^2 = R^2; the nearest cut point of a vertex near the plane is no farther
// than two edges, and a point beyond `reach` of every cut stays where it is
TEST(SecondaryControlPoints, NearestPointOnTheMidlinePlaneLiesOnTheSphereCut)
{
  const Inscribed_sphere sphere;
  const auto& m = sphere.m;
  const HF::internal::Midline_cut cut(m.canonical, m.triangles);
  EXPECT_GT(cut.segments.size(), 10u);
  std::size_t tested = 0;
  for(const Eigen::Vector3d& p : m.canonical) {
    if(!(std::abs(p.x()) > 0 && std::abs(p.x()) < sphere.longest)) continue;
    const Eigen::Vector3d q = cut.nearest(p, 3 * sphere.longest);
    EXPECT_LE(std::abs(q.x()), 1e-12);
    EXPECT_LE(q.norm(), sphere.radius + 1e-12);
    EXPECT_GE(q.norm(), sphere.radius - sphere.sagitta);
    EXPECT_GE((q - p).norm(), std::abs(p.x()) - 1e-12);
    EXPECT_LE((q - p).norm(), 2 * sphere.longest);
    ++tested;
  }
  EXPECT_GT(tested, 10u);
  const Eigen::Vector3d far(1.5, 0.5, 0.5);
  EXPECT_EQ(cut.nearest(far, 0.1), far);
}

TEST(SecondaryControlPoints, FrontmostPointAtHeightLiesOnTheSphereAtThatHeight)
{
  const Inscribed_sphere sphere;
  const auto& m = sphere.m;
  const double radius = sphere.radius, longest = sphere.longest, sagitta = sphere.sagitta, band = 0.1;
  for(const double z : {-1.7, -0.9, 0.0, 0.35, 1.2, 1.9}) {
    const HF::internal::Surface_hit hit = HF::internal::frontmost_point_at_height(m, 0.0, band, z);
    ASSERT_NE(hit.vertex, HF::Face_profile::no_vertex) << z;
    EXPECT_NEAR(hit.point.z(), z, 1e-12);
    EXPECT_LE(std::abs(hit.point.x()), band + 1e-12);
    EXPECT_GT(hit.point.y(), 0) << "the frontmost cut is on the +y side";
    EXPECT_LE(hit.point.norm(), radius + 1e-12);
    EXPECT_GE(hit.point.norm(), radius - sagitta) << z;
    // frontmost within the band: the cut polygon lies within the sagitta inside the sphere, so at
    // |x| <= band it reaches at least the circle of radius R - sagitta there
    EXPECT_GE(hit.point.y(), std::sqrt((radius - sagitta) * (radius - sagitta) - z * z - band * band) - 1e-12) << z;
    EXPECT_LE((m.canonical[hit.vertex] - hit.point).norm(), longest) << z;
  }
  EXPECT_EQ(HF::internal::frontmost_point_at_height(m, 0.0, band, radius + 0.1).vertex, HF::Face_profile::no_vertex);
  EXPECT_EQ(HF::internal::frontmost_point_at_height(m, 5.0, band, 0.0).vertex, HF::Face_profile::no_vertex) << "the band misses the sphere";
}

// The ear middle is where the lateral line through a (y, z) pierces the outermost sheet: on an
// inscribed sphere that point lies at those y and z exactly, on the side `sign` points to, and at most
// a triangle's sagitta inside the sphere; a line beside the sphere meets nothing.
TEST(SecondaryControlPoints, OutermostPointOnLateralLineLiesOnTheSphereOnThatSide)
{
  const Inscribed_sphere sphere;
  const auto& m = sphere.m;
  const double radius = sphere.radius, longest = sphere.longest, sagitta = sphere.sagitta;
  for(const double sign : {1.0, -1.0})
    for(const auto& [y, z] : {std::pair{0.0, 0.0}, std::pair{0.7, -0.4}, std::pair{-1.1, 1.3}, std::pair{1.5, 0.9}}) {
      const HF::internal::Surface_hit hit = HF::internal::outermost_point_on_lateral_line(m, sign, y, z);
      ASSERT_NE(hit.vertex, HF::Face_profile::no_vertex) << y << " " << z;
      EXPECT_NEAR(hit.point.y(), y, 1e-12);
      EXPECT_NEAR(hit.point.z(), z, 1e-12);
      EXPECT_GT(sign * hit.point.x(), 0) << "the outer sheet on the side sign points to";
      EXPECT_LE(hit.point.norm(), radius + 1e-12);
      EXPECT_GE(hit.point.norm(), radius - sagitta) << y << " " << z;
      EXPECT_LE((m.canonical[hit.vertex] - hit.point).norm(), longest);
    }
  EXPECT_EQ(HF::internal::outermost_point_on_lateral_line(m, 1.0, 0.0, radius + 0.1).vertex, HF::Face_profile::no_vertex);
}

// A midline profile with a level columella: its underside runs back from the tip at z = -0.2 and
// meets an upright upper lip at y = 0.4, sampled every 0.05 with the corner 0.03 from the nearest
// sample on either side. Seen from in front and below, the corner is the point deepest behind the
// hull; it is found on the polyline between those two samples, so within their chord's distance
// from the true corner (0.03 / sqrt(2)), well inside one spacing. A straight receding slope has no
// corner, and the given nose base stands.
TEST(SecondaryControlPoints, SubnasaleIsTheCornerUnderALevelColumella)
{
  const double spacing = 0.05, offset = 0.03, band = 0.02;
  std::vector<Eigen::Vector3d> canonical{{0, 1.0, 0}};  // the tip
  for(double y = 0.4 + offset; y < 1.0; y += spacing) canonical.emplace_back(0, y, -0.2);
  for(double z = -0.2 - offset; z > -0.8; z -= spacing) canonical.emplace_back(0, 0.4, z);
  canonical.emplace_back(0, -0.5, -0.4);  // the back of the head at the lip's height, behind the window
  HF::Face_profile profile;
  profile.nose_tip = 0;
  profile.tip = canonical[0];
  profile.nose_length = 1;
  profile.nose_base = canonical.size() - 2;  // the lip's lowest sample, as a height-binned profile may give
  profile.base = Eigen::Vector3d(0, 0.4, -0.5);
  const HF::internal::Surface_hit corner = HF::internal::subnasale_seen_from_below(canonical, profile, band);
  ASSERT_NE(corner.vertex, HF::Face_profile::no_vertex);
  EXPECT_LE((corner.point - Eigen::Vector3d(0, 0.4, -0.2)).norm(), offset / std::sqrt(2.0) + 1e-12);
  EXPECT_LE((canonical[corner.vertex] - Eigen::Vector3d(0, 0.4, -0.2)).norm(), offset + 1e-12);

  std::vector<Eigen::Vector3d> slope{{0, 1.0, 0}};
  for(double z = -spacing; z > -0.8; z -= spacing) slope.emplace_back(0, 1.0 + 0.3 * z, z);
  profile.nose_base = slope.size() / 2;
  profile.base = slope[profile.nose_base];
  const HF::internal::Surface_hit none = HF::internal::subnasale_seen_from_below(slope, profile, band);
  EXPECT_EQ(none.vertex, profile.nose_base);
  EXPECT_EQ(none.point, profile.base);
}

// The ear's lower back is the backmost point of a region clipped by a slab of heights and a level:
// on an inscribed sphere with level x - x0 (linear, so the clipping is exact), that point lies in the
// slab and at x >= x0, no farther back than the sphere there, and at least as far back as the
// inner sphere of radius R - sagitta, which the polyhedron contains, along the line through the
// region's point nearest the centre. A region of no vertex has no point.
TEST(SecondaryControlPoints, BackmostPointInSlabLiesOnTheClippedSphere)
{
  const Inscribed_sphere sphere;
  const auto& m = sphere.m;
  const double radius = sphere.radius, inner = radius - sphere.sagitta;
  const std::size_t n = m.canonical.size();
  const std::vector<char> everywhere(n, 1);
  for(const auto& [x0, z_low, z_high] : {std::tuple{-3.0, -0.4, 0.3}, std::tuple{0.5, 0.8, 1.2}, std::tuple{0.9, -1.5, -0.6}}) {
    std::vector<double> level(n);
    for(std::size_t i = 0; i < n; ++i) level[i] = m.canonical[i].x() - x0;
    const HF::internal::Surface_hit hit = HF::internal::backmost_point_in_slab(m, everywhere, level, z_low, z_high);
    ASSERT_NE(hit.vertex, HF::Face_profile::no_vertex) << x0;
    EXPECT_GE(hit.point.z(), z_low - 1e-12);
    EXPECT_LE(hit.point.z(), z_high + 1e-12);
    EXPECT_GE(hit.point.x(), x0 - 1e-12);
    const double x_nearest = std::max(x0, 0.0), z_nearest = std::clamp(0.0, z_low, z_high);
    const double r2 = x_nearest * x_nearest + z_nearest * z_nearest;
    EXPECT_GE(hit.point.y(), -std::sqrt(radius * radius - r2) - 1e-12) << x0;
    EXPECT_LE(hit.point.y(), -std::sqrt(inner * inner - r2) + 1e-12) << x0;
    EXPECT_LE((m.canonical[hit.vertex] - hit.point).norm(), sphere.longest);
  }
  const std::vector<double> level(n, 1.0);
  EXPECT_EQ(HF::internal::backmost_point_in_slab(m, std::vector<char>(n, 0), level, -1, 1).vertex, HF::Face_profile::no_vertex);
}
