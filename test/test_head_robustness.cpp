// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
// Robustness of the head pipeline: the same head at three resolutions, rigid motions with scale
// on every sample head, and the step-by-step pictures.

#include "head_pipeline.h"
#include "head_step_pictures.h"
#include "raster_image.h"
#include "support/landmark_truth.h"

#include <CGAL_Head_features/head/landmark_scoring.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/subdivision_method_3.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

namespace HF = CGAL_Head_features;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace fs = std::filesystem;
using HF::Mesh;

namespace {

const fs::path mannequin_path = fs::path(HF_SAMPLES_DIR) / "mannequin-devil.off";
const fs::path walt_path = fs::path(HF_SHARED_DATA_DIR) / "WaltHead.obj";
const fs::path sfm_path = fs::path(HF_SHARED_DATA_DIR) / "sfm_reference.obj";

// the scorer's IOD: the distance between the ground-truth outer eye corners
double ground_truth_iod(const std::string& stem)
{
  const HF::Landmark_set gt = hf_test::ground_truth(stem);
  const HF::Landmark* right = gt.find("right_eye_outer");
  const HF::Landmark* left = gt.find("left_eye_outer");
  if(!right || !left) return 0;
  return (right->position - left->position).norm();
}

Mesh read_mesh(const fs::path& path)
{
  Mesh mesh;
  HF::read_triangle_mesh(path, mesh);
  return mesh;
}

Mesh loop_subdivided(Mesh mesh, int iterations)
{
  CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(iterations));
  return mesh;
}

// a coarser, isotropic mesh of the same surface (3 iterations of split / collapse / flip / smooth,
// projected back onto the input) with `1 / reduction` of the vertices. The target edge length comes
// from the area rather than from the mean edge (1.5x the mean edge on a uniform mesh is reduction
// 2.25): mannequin-devil's edges are very uneven, and 1.5x its mean edge still leaves 10k vertices.
// An equilateral mesh with edge L has 2 / (sqrt(3) L^2) vertices per unit area.
Mesh isotropically_remeshed_to(Mesh mesh, double target_edge)
{
  PMP::isotropic_remeshing(faces(mesh), target_edge, mesh, PMP::parameters::number_of_iterations(3));
  mesh.collect_garbage();
  return mesh;
}

Mesh isotropically_remeshed(const Mesh& mesh, double reduction)
{
  const double target_vertices = double(mesh.number_of_vertices()) / reduction;
  return isotropically_remeshed_to(mesh, std::sqrt(2 * PMP::area(mesh) / (std::sqrt(3.0) * target_vertices)));
}

double mean_edge_length(const Mesh& mesh)
{
  double sum = 0;
  for(auto e : mesh.edges()) sum += PMP::edge_length(e, mesh);
  return sum / double(mesh.number_of_edges());
}

struct Resolution {
  std::string name;
  std::size_t vertices = 0;
  unsigned k = 0;
  std::string k_rule;
  HF::Landmark_set landmarks;
  bool seed_table_merged = false;
};

Resolution run_at(const std::string& name, const Mesh& mesh)
{
  const HF::Head_pipeline_result result = HF::run_head_pipeline(mesh);
  EXPECT_TRUE(result.frame.found) << name << ": " << result.frame.reason;
  return {name, mesh.number_of_vertices(), result.areas.k, result.areas.k_rule, result.landmarks, result.areas.seed_table_merged};
}

// the mean of the spreads (IODs) over the landmarks found at every resolution
double mean_spread(const std::map<std::string, double>& spread)
{
  double sum = 0;
  for(const auto& entry : spread) sum += entry.second;
  return spread.empty() ? std::numeric_limits<double>::infinity() : sum / double(spread.size());
}

// how many spreads lie within the bar, 5 % IOD
std::size_t within_bar(const std::map<std::string, double>& spread)
{
  return std::size_t(std::count_if(spread.begin(), spread.end(), [](const auto& entry) { return entry.second < 0.05; }));
}

// the largest distance, in IODs, between the positions of each landmark found at every resolution;
// a landmark missing at some resolution is absent from the map and listed in `not_everywhere`
std::map<std::string, double> print_resolution_table(const std::string& head, const std::vector<Resolution>& runs, double iod,
                                                     std::vector<std::string>& not_everywhere)
{
  std::set<std::string> names;
  for(const auto& r : runs)
    for(const auto& l : r.landmarks.landmarks) names.insert(l.name);
  std::printf("== %s at %zu resolutions, landmark distances in %% IOD (IOD %.3f)\n", head.c_str(), runs.size(), iod);
  std::printf("   %-26s", "landmark");
  for(std::size_t i = 0; i < runs.size(); ++i)
    for(std::size_t j = i + 1; j < runs.size(); ++j) std::printf(" %9s", (runs[i].name.substr(0, 4) + "-" + runs[j].name.substr(0, 4)).c_str());
  std::printf("   max\n");
  std::map<std::string, double> spread;
  for(const auto& name : names) {
    std::printf("   %-26s", name.c_str());
    double worst = 0;
    bool everywhere = true;
    for(std::size_t i = 0; i < runs.size(); ++i)
      for(std::size_t j = i + 1; j < runs.size(); ++j) {
        const HF::Landmark* a = runs[i].landmarks.find(name);
        const HF::Landmark* b = runs[j].landmarks.find(name);
        if(!a || !b) {
          everywhere = false;
          std::printf(" %9s", "missing");
          continue;
        }
        const double d = (a->position - b->position).norm() / iod;
        worst = std::max(worst, d);
        std::printf(" %9.2f", 100 * d);
      }
    if(everywhere) spread[name] = worst, std::printf(" %7.2f\n", 100 * worst);
    else not_everywhere.push_back(name), std::printf("       -\n");
  }
  std::printf("   mean over the %zu landmarks found everywhere %.2f %%, %zu within 5 %%\n", spread.size(), 100 * mean_spread(spread),
              within_bar(spread));
  for(const auto& r : runs) std::printf("   %s: %zu vertices, k %u (%s), %zu landmarks\n", r.name.c_str(), r.vertices, r.k, r.k_rule.c_str(),
                                     r.landmarks.landmarks.size());
  return spread;
}

double spread_of(const std::map<std::string, double>& spread, const std::string& name)
{
  const auto it = spread.find(name);
  return it == spread.end() ? std::numeric_limits<double>::infinity() : it->second;
}

// the median error over the ground truth (missing = infinite, IOD units) at each resolution: the
// copies keep the input's coordinates, so their landmarks are scored against the same truth
std::vector<double> medians_against_truth(const std::string& stem, const std::vector<Resolution>& runs)
{
  const HF::Landmark_set gt = hf_test::ground_truth(stem);
  std::vector<double> medians;
  for(const auto& r : runs) {
    const HF::Landmark_score score = HF::score_landmarks(gt, r.landmarks);
    std::printf("   %s against the ground truth: median %.2f %% IOD, %zu of %zu found\n", r.name.c_str(), 100 * score.median_nme_all,
                score.n_predicted, gt.landmarks.size());
    medians.push_back(score.median_nme_all);
  }
  return medians;
}

std::vector<Resolution> three_resolutions(const Mesh& mesh)
{
  return {run_at("input", mesh), run_at("loop", loop_subdivided(mesh, 1)), run_at("remeshed", isotropically_remeshed(mesh, 2.25))};
}

// the input, its Loop copy and that copy subdivided again
std::vector<Resolution> twice_subdivided_resolutions(const Mesh& mesh)
{
  const Mesh loop = loop_subdivided(mesh, 1);
  return {run_at("input", mesh), run_at("loop", loop), run_at("loop2", loop_subdivided(loop, 1))};
}

// a rotation, a scaling by 1000 and a translation
Eigen::Vector3d rigid_motion_with_scale(const Eigen::Vector3d& p)
{
  static const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(-1.3, Eigen::Vector3d(3, -1, 2).normalized()) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY())).toRotationMatrix();
  return 1000 * (rotation * p) + Eigen::Vector3d(-250, 40, 1e4);
}

Mesh rotated_scaled_translated(Mesh mesh)
{
  for(auto v : mesh.vertices()) {
    const Eigen::Vector3d p = rigid_motion_with_scale(HF::internal::to_eigen(mesh.point(v)));
    mesh.point(v) = HF::Kernel::Point_3(p.x(), p.y(), p.z());
  }
  return mesh;
}

} // namespace

// The bar is 5 % IOD between resolutions. The areas' k follows a radius outside the seed's
// tested 8k-13k vertices (important_areas.h): 5 rings (seed table) on the 13k input, 10 on its 52k
// Loop copy and 4 on the 6.9k isotropic copy (1.4x longer edges), so the morphology reaches 0.17 head
// sizes at every resolution, and there the threshold keeps 8 % of the surface rather than the vertices
// above their average (14 % of the input's vertices are 2.4 % of its surface, on the isotropic copy
// 22 % and 22 %). Measured (mannequin-devil, IOD 13.39): nose tip 3.6 %, nose root 3.2 (8.1 before
// the root was refined between bins), chin 3.4, mouth corners 2.6 / 5.1 (27-31 before a lip crease
// had to reach both sides), inner eye corners 2.1 / 5.3, outer 10.4 / 9.6 (17.7 / 6.9 for the right
// eye before a weaker crease above the strongest one was taken: on the isotropic copy the closed
// fissure is less concave than the fold below it), ear bottoms 3.4 / 3.5, tops 10.8 / 3.2
// (12.5 / 15.6 before the apex of the helix's arc); the nose base is the profile's point deepest behind its front hull
// (area_separation.h): subnasale 6.3 %, columella 2.8 (9.1 / 13.7 when it was the deepest valley, a dent in the
// nearly upright upper lip wherever the sampling put it; the isotropic copy, with no valley there, lost its chin
// and ears before the hull rule). Against the
// ground truth all 26 landmarks are found at every resolution. Bounds: the measured spreads with
// about 1.4x margin.
TEST(HeadRobustness, SculptedHeadLandmarksAgreeAcrossResolutions)
{
  if(!fs::exists(mannequin_path)) GTEST_SKIP() << mannequin_path << " is missing (run ./setup.sh samples)";
  if(!hf_test::ground_truth_present("mannequin-devil"))
    GTEST_SKIP() << "mannequin-devil.landmarks.json is missing (/work/shared/data): no IOD to measure in";
  const double iod = ground_truth_iod("mannequin-devil");
  ASSERT_GT(iod, 0);
  const std::vector<Resolution> runs = three_resolutions(read_mesh(mannequin_path));
  std::vector<std::string> not_everywhere;
  const auto spread = print_resolution_table("mannequin-devil", runs, iod, not_everywhere);
  // the midline points on the midline plane (landmarks.md): tip 2.0 %, root 3.6, chin 1.6, columella
  // 2.4, subnasale 0.4, nose middle 2.1, bridge 4.5 (3.6 / 3.2 / 3.3 / 2.5 / 2.2 / 2.5 / 5.9 anywhere
  // across the band around the tip vertex's x)
  EXPECT_LT(spread_of(spread, "nose_tip"), 0.05);
  EXPECT_LT(spread_of(spread, "nose_root"), 0.05);
  EXPECT_LT(spread_of(spread, "chin"), 0.05);
  for(const char* name : {"right_mouth_corner", "left_mouth_corner"}) EXPECT_LT(spread_of(spread, name), 0.075) << name;
  for(const char* name : {"right_eye_inner", "left_eye_inner"}) EXPECT_LT(spread_of(spread, name), 0.075) << name;
  // the outer corners at the crease's threshold crossing beyond its last vertex: 7.2 / 5.3 % (9.6 / 10.4
  // at that vertex, where the coarse copy's crease stops up to an edge short)
  for(const char* name : {"right_eye_outer", "left_eye_outer"}) EXPECT_LT(spread_of(spread, name), 0.10) << name;
  for(const char* name : {"right_ear_bottom", "left_ear_bottom"}) EXPECT_LT(spread_of(spread, name), 0.05) << name;
  // the ear tops on the helix rim's crest through the apex of its flat arc: 3.2 / 4.5 % (3.2 / 3.2 at
  // the vertex nearest the apex, 15.6 / 12.5 as the highest vertex; the left one 10.8 when an area bottom off the part standing out of the skull replaced the area's top on
  // the helix too, by the part's top on the head side above it)
  for(const char* name : {"right_ear_top", "left_ear_top"}) EXPECT_LT(spread_of(spread, name), 0.05) << name;
  // the closed mouth's lip line is the stomion of each profile, the groove's deepest point within a
  // bin of its deepest bin (measured 3.0 % on the midline, 4.6 / 3.0 at the sides; 3.2 and 4.2 / 6.8
  // at the parabola's bottom through the bins' fronts, which lie on the upper lip's overhang where the
  // groove is narrower than a bin; 4.1 and 4.0 / 10.2 on a slab's vertices; the two margin paths it
  // replaced were 23-30 % apart) and the lower vermilion border stays above the labiomental fold,
  // skipping the groove's bin (2.3-6.2 %; 17.8 on the left without the skip, where the overhang lies
  // level with the groove's bottom; 2.8-8.2 on a slab's vertices)
  for(const char* name : {"upper_lip_bottom_mid", "lower_lip_top_mid"}) EXPECT_LT(spread_of(spread, name), 0.05) << name;
  // the nostrils stay out of the columella's reach: measured 4.1 / 2.3 % (5.3 / 4.6 when a feature
  // vertex beyond 1.25 rather than 1.5 half widths out sent a copy to the alar-base fallback; the Loop
  // copy's right one lay on the upper lip below the low nose base before, 16.5 %; 7.7 before the right
  // eye's fissure rule, whose inner corner bounds the nose's half width)
  for(const char* name : {"right_nostril", "left_nostril"}) EXPECT_LT(spread_of(spread, name), 0.06) << name;
  // the upper vermilion border is the profile point farthest in front of the chord from the profile's
  // first bin above the lip line (the groove's, on this closed mouth) to the nose base: measured
  // 5.3 / 4.9 / 2.4 % (right / mid / left; 5.7 / 3.3 / 2.4 with the stomion, the chord's lower end,
  // at the parabola's bottom; 7.0 / 3.5 / 2.0 on a slab's vertices rather than the plane's cut,
  // 7.0 / 13.5 / 18.0 as the most forward vertex before the deepest dip).
  // The plane at t = 1/4 crosses the right fang below the lip's overhang, so the profile has two
  // prominences; with the nose base in the sulcus of the lip (above) the chord's end moved with the
  // sampling and the right point took one or the other, 15.8 % apart
  EXPECT_LT(spread_of(spread, "upper_lip_top_left"), 0.05);
  EXPECT_LT(spread_of(spread, "upper_lip_top_mid"), 0.07);
  EXPECT_LT(spread_of(spread, "upper_lip_top_right"), 0.08);
  // the subnasale seen from in front and below, between the profile's vertices: 2.2 % (6.3 as the
  // height-binned profile's corner, Face_profile::nose_base)
  EXPECT_LT(spread_of(spread, "subnasale"), 0.05);
  EXPECT_LT(spread_of(spread, "columella"), 0.05);
  // the lower back points on the auricle's outline at half its peak protrusion: 2.7 / 3.4 % (5.0 / 6.0
  // as the ear feature vertex farthest back)
  for(const char* name : {"right_ear_lower_back", "left_ear_lower_back"}) EXPECT_LT(spread_of(spread, name), 0.05) << name;
  // the second lid margin keeps 0.15 corner distances from the first (tapering at the corners): left
  // lower lids 1.8-4.1 % (5.4-9.8 when the second path could run beside the first, which it did on the
  // Loop copy only); every lid 1.8-9.2, the right ones following their corners (7.2 / 5.3)
  for(const char* name : {"outer_sixth", "outer", "inner", "inner_sixth"})
    EXPECT_LT(spread_of(spread, std::string("left_eye_lower_lid_") + name), 0.06) << name;
  for(const char* side : {"right", "left"})
    for(const char* lid : {"upper", "lower"})
      for(const auto& p : HF::internal::lid_points()) {
        const std::string name = std::string(side) + "_eye_" + lid + "_lid_" + p.suffix;
        EXPECT_LT(spread_of(spread, name), 0.13) << name;
      }
  // all 53: measured 4.18 % on average, 36 within 5 % (4.25 and 35 with the nostrils' tolerance at 1.25
  // half widths; 4.34 and 33 with the stomion at the parabola's
  // bottom through the bins' fronts; 4.59 and 31 with the ear's top and bottom replaced together by the part's; 4.71 and 30 with the midline points anywhere
  // across the band; 5.12 and 26 with the second lid margin beside the first; 5.21 and 24 with the lower back points as feature
  // vertices; 5.29 and 23 with the subnasale as the height-binned
  // profile's corner; 5.15 and 24 with the ear middles as the area's
  // point nearest the midpoint; 5.67 and 23 with the nose base at the deepest valley; 10.8 before the
  // stomion, the auricle's box, the nostrils' least lateral distance and the ear tops' apex; 7.5
  // before the upper vermilion's chord, 7.0 before the fissure above the fold, 6.5 before the lid points on the margin's edges, the ear middles on
  // the surface and the lip profiles on the plane's cut, 6.24 before the outer corners' threshold
  // crossing); the right lids 5.7-9.2 (12.2-16.3 before the fissure above the fold,
  // 8.5-13.2 as the margin vertex nearest the plane, 7.6-10.4 before the crossing). The ear middles
  // (seen from the side) follow the midpoint of their top and bottom: right 3.4 % (top and bottom 3.2 /
  // 3.5 apart), left 2.4 (8.3 with its top 10.8); 0.6 / 3.7 as the area's point nearest the midpoint,
  // 3.9 / 5.4 as its vertex nearest it
  EXPECT_LT(mean_spread(spread), 0.06);
  EXPECT_GE(within_bar(spread), 33u);
  for(const char* name : {"right_ear_middle", "left_ear_middle"}) EXPECT_LT(spread_of(spread, name), 0.05) << name;
  for(const char* name : {"nose_middle", "nose_bridge"}) EXPECT_LT(spread_of(spread, name), 0.065) << name;
  for(const char* side : {"right", "left"})
    for(const char* line : {"upper_lip_bottom_", "lower_lip_top_"}) EXPECT_LT(spread_of(spread, line + std::string(side)), 0.065) << line << side;
  for(const char* name : {"lower_lip_bottom_right", "lower_lip_bottom_mid", "lower_lip_bottom_left"}) EXPECT_LT(spread_of(spread, name), 0.085) << name;
  // against the ground truth every resolution meets the median bar: measured 4.97, 4.39 and
  // 4.22 % (4.60 / 4.51 with the nostrils' tolerance at 1.25 half widths; the isotropic copy 6.7 with the outer corners at the crease's last vertex, 6.9 before the
  // fissure above the fold)
  const std::vector<double> medians = medians_against_truth("mannequin-devil", runs);
  for(double median : medians) EXPECT_LE(median, 0.05);
  for(const auto& r : runs) EXPECT_TRUE(r.landmarks.missing.empty()) << r.name;
  EXPECT_EQ(runs[0].landmarks.landmarks.size(), runs[1].landmarks.landmarks.size()) << "input vs Loop-subdivided";
  EXPECT_EQ(runs[0].k_rule, "seed_table");
  EXPECT_EQ(runs[0].k, 5u);
  for(std::size_t i : {1, 2}) EXPECT_EQ(runs[i].k_rule, "radius") << runs[i].name;
  EXPECT_EQ(runs[1].k, 10u);  // 0.17 head sizes / 0.0164
  EXPECT_EQ(runs[2].k, 4u);   // 0.17 / 0.0470
}

// Measured (WaltHead, IOD 21.38): nose tip 3.0 %, outer eye corners 1.4-3.3 %, inner ones 4.5-7.2 %,
// mouth corners 3.3 / 5.1 % (the right one 7.6 before it followed the lip crease beyond the rim,
// which the isotropic copies cut short), chin 2.4 %, nose root 4.0 (8.2 before the root was refined between
// bins). k: the table's 5 on the 8k input, the radius rule's 7 on the 32k Loop copy and 3 on the
// 4.2k isotropic one; the detailed mode averages |H| over 0.10 head sizes (2, 4 and 2 rings). The
// open mouth leaves a gap in the copy's midline profile whose inside was taken for the nose base
// (mouth corners 44-53 % and chin 20 % apart); the base is now looked for above that gap. The ears
// come from the shape of the head side (the ear areas merge with the hair) at every resolution: tops
// within 8.5 % (left) and 11.6 % (right; 9.8 / 12.5 before the apex of the helix's arc), bottoms within 4.5 (left) and 7.2 % (right; 27.6 before the
// root's refinement). Bounds: the measured spreads with about 1.4x margin.
TEST(HeadRobustness, HeadWithHairLandmarksAgreeAcrossResolutions)
{
  if(!fs::exists(walt_path)) GTEST_SKIP() << walt_path << " is missing (/work/shared/data)";
  const double iod = ground_truth_iod("WaltHead");
  ASSERT_GT(iod, 0);
  const std::vector<Resolution> runs = three_resolutions(read_mesh(walt_path));
  std::vector<std::string> not_everywhere;
  const auto spread = print_resolution_table("WaltHead", runs, iod, not_everywhere);
  // the midline points on the midline plane: tip 3.8 %, root 3.4, chin 2.3, columella 3.1, subnasale
  // 3.1, nose middle 3.7, bridge 3.5 (2.9 / 4.0 / 2.4 / 3.8 / 4.9 / 2.7 / 4.1 anywhere across the band;
  // with the same-edge copy root, chin and columella 5.3 / 5.1 / 5.6 -> 3.3 / 1.1 / 3.2)
  EXPECT_LT(spread_of(spread, "nose_tip"), 0.055);
  EXPECT_LT(spread_of(spread, "right_eye_outer"), 0.05);
  EXPECT_LT(spread_of(spread, "left_eye_outer"), 0.05);
  EXPECT_LT(spread_of(spread, "right_eye_inner"), 0.10);
  EXPECT_LT(spread_of(spread, "left_eye_inner"), 0.10);
  EXPECT_LT(spread_of(spread, "nose_root"), 0.06);
  EXPECT_LT(spread_of(spread, "chin"), 0.05);
  for(const char* name : {"right_mouth_corner", "left_mouth_corner"}) EXPECT_LT(spread_of(spread, name), 0.072) << name;
  // ... and the lip line's fractions run between the corners (upper_lip_bottom_right 9.1 -> 4.6 %,
  // lower_lip_top_right 8.8 -> 0.5 %)
  for(const char* name : {"upper_lip_bottom_right", "lower_lip_top_right"}) EXPECT_LT(spread_of(spread, name), 0.065) << name;
  for(const char* name : {"right_ear_bottom", "left_ear_bottom"}) EXPECT_LT(spread_of(spread, name), 0.10) << name;
  // the nose's ridge points are surface points at their heights, not the nearest vertex of a 6.6 %
  // IOD long input edge: nose_middle 7.8 -> 2.7 %, nose_bridge 5.3 -> 4.1 %
  EXPECT_LT(spread_of(spread, "nose_middle"), 0.05);
  EXPECT_LT(spread_of(spread, "nose_bridge"), 0.06);
  // the nostrils are holes: their rims' lateral-inferior vertices, 1.3 / 2.5 % apart (10.5 / 8.3 as the
  // nose-area feature vertex farthest lateral plus down, which on the 2.25x copy, whose nostrils are
  // three-vertex holes, lay on the alar crease; 16.7 / 8.3 before the depth bound)
  for(const char* name : {"right_nostril", "left_nostril"}) EXPECT_LT(spread_of(spread, name), 0.05) << name;
  // the ear tops on the helix rim's crest through the apex of its arc: 11.9 / 9.0 % (11.6 / 10.4 at the
  // vertex nearest the apex, 12.5 / 9.8 as the highest vertex; the left one 8.5 when the area's top, on
  // the part standing out of the skull, was replaced by the part's along with an area bottom off it).
  // The 2.25x copy's helix top lies 0.7 units lower and stays within 0.4 units of level over 4 units.
  for(const char* name : {"right_ear_top", "left_ear_top"}) EXPECT_LT(spread_of(spread, name), 0.165) << name;
  // the ear area merged with the hair: only its part in the auricle's box counts (left upper back
  // 3.7 %, 23 % before the box); where the top or bottom came from the ear's shape, the part standing
  // out of the skull is the area (right upper back 3.1 %, 22.5 in the box, whose back reaches into
  // the hair behind the small ear)
  EXPECT_LT(spread_of(spread, "left_ear_upper_back"), 0.09);
  EXPECT_LT(spread_of(spread, "right_ear_upper_back"), 0.05);
  // the vermilion borders on the plane's cut (as above): upper 1.9 / 2.4 / 1.7 % (1.7 / 2.8 / 3.5 with the
  // chord from the open mouth's rim and ending at the nose base, 6.5 / 3.4 / 2.6 on a slab's vertices,
  // 11.7 / 12.0 / 5.0 before the chord rule), lower 4.7 / 1.6 / 4.1 (4.9 / 5.4 / 5.2)
  for(const char* name : {"upper_lip_top_right", "upper_lip_top_mid", "upper_lip_top_left"}) EXPECT_LT(spread_of(spread, name), 0.05) << name;
  for(const char* name : {"lower_lip_bottom_right", "lower_lip_bottom_mid", "lower_lip_bottom_left"}) EXPECT_LT(spread_of(spread, name), 0.065) << name;
  // the lid points are where the rim crosses the plane at their fraction, on a rim edge: 0.2-4.2 %
  // (0.2-9.2 as the rim vertex nearest that plane)
  for(const char* side : {"right", "left"})
    for(const char* lid : {"upper", "lower"})
      for(const auto& p : HF::internal::lid_points()) {
        const std::string name = std::string(side) + "_eye_" + lid + "_lid_" + p.suffix;
        EXPECT_LT(spread_of(spread, name), 0.06) << name;
      }
  // the ear middle seen from the side, on the lateral line through the midpoint of top and bottom:
  // right 4.7 %, left 4.5 (16.6 / 2.4 as the ear area's point nearest the midpoint: the area merges
  // with the hair, and its extent changes with the sampling; 14.9 / 5.0 as its vertex nearest it)
  for(const char* name : {"right_ear_middle", "left_ear_middle"}) EXPECT_LT(spread_of(spread, name), 0.05) << name;
  // the subnasale seen from in front and below: 4.9 % (9.1 as the height-binned profile's corner, which
  // the level columella hid: the lip's deepest point)
  EXPECT_LT(spread_of(spread, "subnasale"), 0.07);
  // the columella half way down to that subnasale: 3.8 % (6.2 half way to the nose base), 3.1 on the
  // midline plane
  EXPECT_LT(spread_of(spread, "columella"), 0.045);
  // the lower back points on the auricle's outline at half its peak protrusion: 5.6 / 2.4 % (13.9 / 14.1
  // as the ear feature vertex farthest back, which jumped between the rim and the sulcus behind it)
  for(const char* name : {"right_ear_lower_back", "left_ear_lower_back"}) EXPECT_LT(spread_of(spread, name), 0.08) << name;
  // all 53: measured 3.12 % on average, 47 within 5 % (3.16 with the upper vermilion's chord from the
  // open mouth's rim; before the ear tops on the helix rim's crest 3.18, and 3.14 and 47 with the ear's top and bottom replaced
  // together by the part's; 3.18 and 47 with the midline points anywhere
  // across the band; 3.56 and 46 with the lower back points as feature
  // vertices; 3.61 and 45 with the columella half way to the
  // nose base; 3.69 and 44 with the subnasale as the
  // height-binned profile's corner; 3.97 and 42 with the nostrils among the nose
  // area's feature vertices; 4.15 and 41 with the ear middles as the area's point nearest the
  // midpoint; 7.8 before the stomion, the auricle's box and the ear tops' apex; 6.0 before the upper
  // vermilion's chord and the shape part as the ear area; 5.45 before the commissures beyond the
  // rim, the nostrils' depth bound and the ridge's surface points; 4.9 before the lid and lip line
  // points on the rim's edges, the ear middle on the surface and the lip profiles on the plane's cut)
  EXPECT_LT(mean_spread(spread), 0.04);
  EXPECT_GE(within_bar(spread), 45u);
  // against the ground truth every resolution meets the median bar (measured 0.87, 0.89, 2.95 %;
  // the annotations are vertices, the lid and lip points surface points now)
  if(hf_test::ground_truth_present("WaltHead")) {
    for(double median : medians_against_truth("WaltHead", runs)) EXPECT_LE(median, 0.05);
  }
  EXPECT_EQ(runs[0].k_rule, "seed_table");
  EXPECT_EQ(runs[0].k, 5u);
  for(std::size_t i : {1, 2}) EXPECT_EQ(runs[i].k_rule, "radius") << runs[i].name;
  EXPECT_EQ(runs[1].k, 7u);  // 0.17 head sizes / 0.0240
  EXPECT_EQ(runs[2].k, 3u);  // 0.17 / 0.0598
}

// Two more resolutions. mannequin-devil's isotropic copy with 1.5x fewer vertices (10.1k, inside the
// seed's 8k-13k, where the automatic rule keeps the seed's table unless its areas merge) next to the
// input and its Loop copy; measured before the rules this locks in: outer eye corners 24.2 / 21.3 %
// IOD apart (the strongest crease factor kept a 0.45 L fragment of the fissure, 0.81-0.97 L at the
// weaker ones), ear tops 22.5 / 16.4 (the seed's table merged the whole head into one component, and
// the ears came from the part standing out of the skull, whose top lies above the helix), all 53
// 8.69 % on average, 15 within 5 %. Bounds: the measured spreads with about 1.4x margin.
TEST(HeadRobustness, SculptedHeadLandmarksAgreeWithACopyInsideTheSeedRange)
{
  if(!fs::exists(mannequin_path)) GTEST_SKIP() << mannequin_path << " is missing (run ./setup.sh samples)";
  if(!hf_test::ground_truth_present("mannequin-devil"))
    GTEST_SKIP() << "mannequin-devil.landmarks.json is missing (/work/shared/data): no IOD to measure in";
  const double iod = ground_truth_iod("mannequin-devil");
  const Mesh input = read_mesh(mannequin_path);
  const std::vector<Resolution> runs{run_at("input", input), run_at("loop", loop_subdivided(input, 1)),
                                     run_at("remeshed", isotropically_remeshed(input, 1.5))};
  std::vector<std::string> not_everywhere;
  const auto spread = print_resolution_table("mannequin-devil", runs, iod, not_everywhere);
  EXPECT_TRUE(not_everywhere.empty());
  ASSERT_GE(runs[2].vertices, 8000u);
  ASSERT_LE(runs[2].vertices, 13000u);
  EXPECT_TRUE(runs[2].seed_table_merged);
  EXPECT_EQ(runs[2].k_rule, "radius");
  EXPECT_FALSE(runs[0].seed_table_merged);
  // measured: outer corners 2.9 / 1.6 %, inner 4.9 / 2.8, ear tops 2.5 / 2.1 (3.4 / 3.3 at the vertex
  // nearest the apex of the helix's arc), bottoms 2.6 / 3.7
  for(const char* name : {"right_eye_outer", "left_eye_outer"}) EXPECT_LT(spread_of(spread, name), 0.05) << name;
  for(const char* name : {"right_eye_inner", "left_eye_inner"}) EXPECT_LT(spread_of(spread, name), 0.07) << name;
  for(const char* name : {"right_ear_top", "left_ear_top", "right_ear_bottom", "left_ear_bottom"})
    EXPECT_LT(spread_of(spread, name), 0.05) << name;
  // the stomion at the groove's bottom: 2.8 % on the midline, 4.2 / 5.4 at the sides (9.6 on the left
  // at the parabola's bottom through the bins' fronts)
  for(const char* side : {"right", "left", "mid"}) EXPECT_LT(spread_of(spread, std::string("upper_lip_bottom_") + side), 0.075) << side;
  // the nose tip 5.0 %, chin 2.4, mouth corners 4.8 / 5.9 (this copy alone takes them from the lip
  // crease; 5.4 / 6.5 at the crease's end vertices rather than its threshold crossings); all 53 3.66 %
  // on average, 43 within 5 % (3.74 and 39 at the end vertices, 3.92 and 39 with the stomion at the
  // parabola's bottom)
  EXPECT_LT(spread_of(spread, "nose_tip"), 0.07);
  EXPECT_LT(spread_of(spread, "chin"), 0.05);
  for(const char* name : {"right_mouth_corner", "left_mouth_corner"}) EXPECT_LT(spread_of(spread, name), 0.085) << name;
  EXPECT_LT(mean_spread(spread), 0.052);
  EXPECT_GE(within_bar(spread), 40u);
}

// WaltHead's Loop copy subdivided again (130k vertices) next to the input and its first Loop copy.
// There the detailed mode's ear areas are found (at 8k and 32k the ears came from the part standing
// out of the skull) and their lowest feature vertex lay on the neck behind the lobe: ear bottoms 54 /
// 36 % IOD apart and the ear middles, which follow them, 27 / 22 before the bottom had to lie at most
// `max_lobe_behind_top` behind the top and within 0.05 L of the part (0.25 before); all 53 3.87 % on
// average, 46 within 5 %.
TEST(HeadRobustness, HeadWithHairLandmarksAgreeWithItsTwiceSubdividedCopy)
{
  if(!fs::exists(walt_path)) GTEST_SKIP() << walt_path << " is missing (/work/shared/data)";
  const double iod = ground_truth_iod("WaltHead");
  ASSERT_GT(iod, 0);
  const std::vector<Resolution> runs = twice_subdivided_resolutions(read_mesh(walt_path));
  std::vector<std::string> not_everywhere;
  const auto spread = print_resolution_table("WaltHead", runs, iod, not_everywhere);
  EXPECT_TRUE(not_everywhere.empty());
  EXPECT_EQ(runs[2].k_rule, "radius");
  // measured: ear bottoms 2.9 / 4.0 %, middles 0.4 / 1.7; the ear tops 3.4 / 1.8 on the helix rim's
  // crest (7.6 / 3.4 at the vertex nearest the apex of the helix's flat arc: the input's lay on the
  // rim's inner flank); the upper vermilion border 0.9 / 0.9 / 1.7 % (the midline's 5.0 with the chord
  // from the open mouth's rim, whose farthest point was on the lip's curl into the mouth and moved
  // down 0.5 units with each Loop step); all 53 1.06 % on average, every one within 5 % (1.26 and 52)
  for(const char* name : {"right_ear_bottom", "left_ear_bottom", "right_ear_middle", "left_ear_middle"})
    EXPECT_LT(spread_of(spread, name), 0.055) << name;
  for(const char* name : {"right_ear_top", "left_ear_top"}) EXPECT_LT(spread_of(spread, name), 0.05) << name;
  for(const char* name : {"upper_lip_top_right", "upper_lip_top_mid", "upper_lip_top_left"}) EXPECT_LT(spread_of(spread, name), 0.03) << name;
  EXPECT_EQ(within_bar(spread), spread.size());
  EXPECT_LT(mean_spread(spread), 0.014);
}

// WaltHead's input and Loop copy next to its isotropic copy at the input's mean edge length (CGAL's
// isotropic remeshing, 8.1k vertices): the three resolutions with a remeshed one. Measured:
// all 53 within 5 % IOD of each other, 1.56 % on average (1.61 before the upper vermilion's chord
// started above an open mouth's rim and the middle one reached the subnasale; 52 with the new start
// alone, the profile ending at the nose base: upper_lip_top_mid 5.2 %; 1.62 with the side planes'
// profiles reaching the subnasale too)
TEST(HeadRobustness, HeadWithHairLandmarksAgreeWithASameEdgeIsotropicCopy)
{
  if(!fs::exists(walt_path)) GTEST_SKIP() << walt_path << " is missing (/work/shared/data)";
  const double iod = ground_truth_iod("WaltHead");
  ASSERT_GT(iod, 0);
  const Mesh input = read_mesh(walt_path);
  const std::vector<Resolution> runs{run_at("input", input), run_at("loop", loop_subdivided(input, 1)),
                                     run_at("remeshed", isotropically_remeshed_to(input, mean_edge_length(input)))};
  std::vector<std::string> not_everywhere;
  const auto spread = print_resolution_table("WaltHead", runs, iod, not_everywhere);
  EXPECT_TRUE(not_everywhere.empty());
  EXPECT_EQ(spread.size(), 53u);
  EXPECT_EQ(within_bar(spread), spread.size());
  EXPECT_LT(mean_spread(spread), 0.02);
}

// mannequin-devil's Loop copy subdivided again (207k vertices, the size the speed bar names)
// next to the input and its first Loop copy: the mannequin was tested only at 13k vertices and
// below besides its 52k Loop copy. Measured: all 53 within 5 % of each other, 1.67 % apart on
// average (1.94 and 51 with the right inner corner at the crease vertex nearest the midline, which on
// the Loop-twice copy lay on the crease's run down the nose's side wall, 0.38 units below the input's:
// the right eye's inner sixth lid points were 6.6 / 5.6 % apart); the left nostril is 1.3 % (6.6 when
// its feature vertex, 1.27 half widths out on the Loop-twice copy, went to the alar-base fallback
// beyond 1.25). Against the ground truth the medians are 4.97 / 4.39 / 4.36 %.
TEST(HeadRobustness, SculptedHeadLandmarksAgreeWithItsTwiceSubdividedCopy)
{
  if(!fs::exists(mannequin_path)) GTEST_SKIP() << mannequin_path << " is missing (run ./setup.sh samples)";
  if(!hf_test::ground_truth_present("mannequin-devil"))
    GTEST_SKIP() << "mannequin-devil.landmarks.json is missing (/work/shared/data): no IOD to measure in";
  const double iod = ground_truth_iod("mannequin-devil");
  ASSERT_GT(iod, 0);
  const std::vector<Resolution> runs = twice_subdivided_resolutions(read_mesh(mannequin_path));
  std::vector<std::string> not_everywhere;
  const auto spread = print_resolution_table("mannequin-devil", runs, iod, not_everywhere);
  EXPECT_TRUE(not_everywhere.empty());
  EXPECT_EQ(runs[2].k_rule, "radius");
  for(const char* name : {"nose_tip", "nose_root", "chin", "right_eye_outer", "left_eye_outer", "right_eye_inner", "left_eye_inner",
                          "right_mouth_corner", "left_mouth_corner", "right_ear_top", "left_ear_top", "right_ear_bottom", "left_ear_bottom"})
    EXPECT_LT(spread_of(spread, name), 0.05) << name;
  for(const char* name : {"right_nostril", "left_nostril"}) EXPECT_LT(spread_of(spread, name), 0.05) << name;
  EXPECT_EQ(spread.size(), 53u);
  EXPECT_EQ(within_bar(spread), spread.size());
  EXPECT_LT(mean_spread(spread), 0.022);
  for(double median : medians_against_truth("mannequin-devil", runs)) EXPECT_LE(median, 0.05);
}

// The same surface with the input's mean edge length but an isotropic triangulation: the face keeps
// about its resolution, so the bars against the ground truth apply. On mannequin-devil's
// copy (22.7k vertices: the back of the head gets finer, the dense face a little coarser) the lip
// line corners once took the back of the head for the valley between the lips where a cell of the
// front depth map held no face vertex (right mouth corner 164 % IOD off). Measured: every landmark
// found; mannequin-devil median 4.8 %, eye corners 1.8-7.5, mouth corners 8.2 / 5.7, nose tip 2.5;
// WaltHead (8.1k) median 1.8 %, right mouth corner 2.7 (7.6 before it followed the lip crease beyond
// the rim the remesh cut short), the other corners and the tip 0.0-2.8. The
// median bound on mannequin-devil is the measured value with ~1.4x margin (the 5 % is met
// on the input and its Loop copy only).
TEST(HeadRobustness, IsotropicRemeshAtTheInputsEdgeLengthMeetsTheBars)
{
  std::size_t heads = 0;
  for(const auto& [path, stem, median_bound] : {std::tuple{mannequin_path, std::string("mannequin-devil"), 0.07},
                                                std::tuple{walt_path, std::string("WaltHead"), 0.05}}) {
    if(!fs::exists(path) || !hf_test::ground_truth_present(stem)) continue;
    ++heads;
    const Mesh input = read_mesh(path);
    const Mesh copy = isotropically_remeshed_to(input, mean_edge_length(input));
    const HF::Head_pipeline_result result = HF::run_head_pipeline(copy);
    ASSERT_TRUE(result.frame.found) << stem << ": " << result.frame.reason;
    EXPECT_TRUE(result.landmarks.missing.empty()) << stem;
    const HF::Landmark_score score = HF::score_landmarks(hf_test::ground_truth(stem), result.landmarks);
    std::printf("== %s remeshed isotropically at its mean edge (%zu vertices): median %.2f %% IOD\n", stem.c_str(),
                std::size_t(copy.number_of_vertices()), 100 * score.median_nme_all);
    for(const auto& e : score.errors) {
      std::printf("   %-26s %6.2f\n", e.name.c_str(), e.missing ? -1.0 : 100 * e.error / score.iod);
      const bool corner_or_tip = e.name.find("_eye_outer") != std::string::npos || e.name.find("_eye_inner") != std::string::npos ||
                                 e.name.find("mouth_corner") != std::string::npos || e.name == "nose_tip";
      if(corner_or_tip) {
        EXPECT_LE(e.missing ? 1e9 : e.error / score.iod, 0.10) << stem << " " << e.name;
      }
    }
    EXPECT_LE(score.median_nme_all, median_bound) << stem;
  }
  if(!heads) GTEST_SKIP() << "no sample head with ground truth";
}

// test_head_pipeline.cpp checks mannequin-devil; the frame by symmetry, lengths in head sizes and
// k from the vertex count make every step equivariant, so the other heads must give the same vertices
// too, and the same positions moved along (the nose's middle and bridge are surface points between
// vertices; measured: equal to within 6e-16 head sizes)
TEST(HeadRobustness, RotatedScaledTranslatedHeadsGiveTheSameVertices)
{
  std::size_t heads = 0;
  for(const fs::path& path : {walt_path, sfm_path}) {
    if(!fs::exists(path)) continue;
    ++heads;
    const Mesh mesh = read_mesh(path);
    const HF::Head_pipeline_result original = HF::run_head_pipeline(mesh);
    const HF::Head_pipeline_result moved = HF::run_head_pipeline(rotated_scaled_translated(mesh));
    ASSERT_TRUE(original.frame.found) << path << ": " << original.frame.reason;
    ASSERT_TRUE(moved.frame.found) << path << ": " << moved.frame.reason;
    EXPECT_EQ(moved.nose_tip_vertex, original.nose_tip_vertex) << path;
    EXPECT_EQ(moved.landmarks.landmarks.size(), original.landmarks.landmarks.size()) << path;
    EXPECT_EQ(moved.landmarks.missing.size(), original.landmarks.missing.size()) << path;
    for(const auto& l : original.landmarks.landmarks) {
      const HF::Landmark* m = moved.landmarks.find(l.name);
      ASSERT_NE(m, nullptr) << path << ": " << l.name;
      EXPECT_EQ(m->vertex, l.vertex) << path << ": " << l.name;
      EXPECT_LT((m->position - rigid_motion_with_scale(l.position)).norm(), 1e-9 * moved.frame.frame.scale) << path << ": " << l.name;
    }
    EXPECT_EQ(moved.area_of_vertex, original.area_of_vertex) << path;
  }
  if(heads == 0) GTEST_SKIP() << "WaltHead.obj and sfm_reference.obj are missing (/work/shared/data)";
}

namespace {

bool is_chromatic(HF::render::Rgb c)
{
  return std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}) > 50;
}

} // namespace

// each picture must decode and show the step, not a blank or one-colour mesh: the mesh area
// (non-background pixels) must hold both chromatic pixels (curvature colours, selected vertices,
// areas) and grey ones (unselected vertices, no area, labels), and step 1 several hues of the map
TEST(HeadStepPictures, WritesFiveDecodablePicturesThatShowTheSteps)
{
  if(!fs::exists(mannequin_path)) GTEST_SKIP() << mannequin_path << " is missing (run ./setup.sh samples)";
  const Mesh mesh = read_mesh(mannequin_path);
  const HF::Head_pipeline_result result = HF::run_head_pipeline(mesh);
  ASSERT_TRUE(result.frame.found) << result.frame.reason;
  const fs::path out = fs::temp_directory_path() / "hf_head_step_pictures_test";
  fs::remove_all(out);
  HF::Head_step_picture_options options;
  options.view_size = 300;
  options.head_name = "mannequin-devil";
  const std::vector<fs::path> written = HF::write_head_step_pictures(out, mesh, result, options);
  ASSERT_EQ(written.size(), 5u);
  for(std::size_t i = 0; i < written.size(); ++i) {
    EXPECT_EQ(written[i].filename().string(), HF::head_step_picture_names()[i]);
    ASSERT_TRUE(fs::exists(written[i])) << written[i];
    const HF::render::Image image = HF::render::load_png(written[i]);
    EXPECT_EQ(image.width(), 2 * options.view_size) << written[i];
    EXPECT_GT(image.height(), options.view_size) << written[i];
    std::size_t mesh_pixels = 0, chromatic = 0;
    std::set<int> hues;  // the dominant channel of chromatic pixels
    for(int y = 0; y < image.height(); ++y)
      for(int x = 0; x < image.width(); ++x) {
        const HF::render::Rgb c = image.at(x, y);
        if(c == HF::render::Rgb{255, 255, 255}) continue;
        ++mesh_pixels;
        if(!is_chromatic(c)) continue;
        ++chromatic;
        hues.insert(c.r >= c.g && c.r >= c.b ? 0 : c.g >= c.b ? 1 : 2);
      }
    const double share = double(chromatic) / double(std::max<std::size_t>(mesh_pixels, 1));
    EXPECT_GT(mesh_pixels, std::size_t(image.width() * image.height() / 10)) << written[i];
    EXPECT_GT(share, 0.01) << written[i];
    EXPECT_LT(share, 0.99) << written[i];
    if(i == 0) {
      EXPECT_GE(hues.size(), 2u) << "the curvature map shows one hue only";
    }
  }
  HF::Head_pipeline_result no_head;
  EXPECT_THROW(HF::write_head_step_pictures(out, mesh, no_head), HF::Invalid_input);
  fs::remove_all(out);
}
