// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include <CGAL_Head_features/head/important_areas.h>

#include "estimator_registry.h"
#include <CGAL_Head_features/curvature/meyer_curvatures.h>
#include <CGAL_Head_features/head/head_frame.h>
#include <CGAL_Head_features/io/mesh_io.h>
#include <CGAL_Head_features/selection/vertex_regions.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include "mesh_template_instances.h"

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/subdivision_method_3.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

namespace HF = CGAL_Head_features;
using HF::Mesh;

TEST(ImportantAreas, SeedNeighbourhoodTable)
{
  EXPECT_EQ(HF::seed_neighbourhood_k(8000), 5u);
  EXPECT_EQ(HF::seed_neighbourhood_k(13000), 5u);
  EXPECT_EQ(HF::seed_neighbourhood_k(13001), 10u);
  EXPECT_EQ(HF::seed_neighbourhood_k(20000), 10u);
  EXPECT_EQ(HF::seed_neighbourhood_k(20001), 15u);
}

namespace {
// reads a head, estimates its frame and runs the seed's important-area recipe on Meyer curvature
void seed_recipe_on(const std::string& path, Mesh& mesh, HF::Head_frame_estimate& frame,
                    HF::Important_area_report& report)
{
  HF::read_triangle_mesh(path, mesh);
  frame = HF::estimate_head_frame(mesh);
  ASSERT_TRUE(frame.found) << frame.reason;
  auto curvatures = mesh.add_property_map<Mesh::Vertex_index, HF::Estimate>("v:hf_test_curvature").first;
  HF::compute_meyer_curvatures(mesh, curvatures);
  auto selected = mesh.add_property_map<Mesh::Vertex_index, std::uint8_t>("v:hf_test_selected", 0).first;
  HF::Important_area_options seed_recipe;
  seed_recipe.mode = HF::Area_mode::seed;  // the default, automatic, would switch WaltHead to the detailed mode
  report = HF::detect_important_areas(mesh, curvatures, frame.frame.scale, selected, seed_recipe);
}
} // namespace

// The seed's recipe on the seed-like head: the prototype found five components (eyes and
// nose, mouth, both ears, horns and brow); the ears are the two regions far out on either side.
TEST(ImportantAreas, SeedRecipeSeparatesBothEarsOnASculptedHead)
{
  const std::string path = std::string(HF_SAMPLES_DIR) + "/mannequin-devil.off";
  if(!std::filesystem::exists(path)) GTEST_SKIP() << path << " is missing (run ./setup.sh samples)";
  Mesh mesh;
  HF::Head_frame_estimate frame;
  HF::Important_area_report report;
  ASSERT_NO_FATAL_FAILURE(seed_recipe_on(path, mesh, frame, report));
  auto selected = mesh.property_map<Mesh::Vertex_index, std::uint8_t>("v:hf_test_selected").first;
  EXPECT_EQ(report.k, 5u);
  EXPECT_EQ(report.k_rule, "seed_table");
  EXPECT_EQ(report.final_dilation_k, 5u);
  EXPECT_GT(report.n_selected, report.n_thresholded);  // close and dilate grow more than open removes

  auto region = mesh.add_property_map<Mesh::Vertex_index, std::int32_t>("v:hf_test_region", -1).first;
  const std::size_t n_regions = HF::label_vertex_regions(mesh, selected, region);
  std::cout << "k " << report.k << ", threshold " << report.threshold << ", thresholded " << report.n_thresholded
            << ", selected " << report.n_selected << " of " << mesh.number_of_vertices() << ", regions " << n_regions << "\n";
  EXPECT_GE(n_regions, 4u);
  EXPECT_LE(n_regions, 8u);
  std::vector<Eigen::Vector3d> centre(n_regions, Eigen::Vector3d::Zero());
  std::vector<double> count(n_regions, 0);
  for(auto v : mesh.vertices())
    if(region[v] >= 0) {
      centre[region[v]] += frame.frame.to_canonical(HF::internal::to_eigen(mesh.point(v)));
      count[region[v]] += 1;
    }
  // an ear region: its centre lies beyond half the head size to the side (the face regions are
  // within a quarter of it from the midline); one on each side, of similar size
  int right_ear = -1, left_ear = -1;
  for(std::size_t r = 0; r < n_regions; ++r) {
    const Eigen::Vector3d c = centre[r] / count[r] / frame.frame.scale;
    std::cout << "  region " << r << ": " << count[r] << " vertices, centre/scale " << c.transpose() << "\n";
    if(c.x() > 0.5 && right_ear < 0) right_ear = int(r);
    if(c.x() < -0.5 && left_ear < 0) left_ear = int(r);
  }
  ASSERT_GE(right_ear, 0);
  ASSERT_GE(left_ear, 0);
  EXPECT_NEAR(count[right_ear] / count[left_ear], 1.0, 0.2);  // the mesh is mirror-symmetric up to remeshing
}

// The seed's recipe on a detailed scan with hair: the issue measured ~37 % of the vertices above
// the average and one merged component. This records that limit of the exact recipe.
TEST(ImportantAreas, SeedRecipeMergesADetailedHeadWithHair)
{
  const std::string path = std::string(HF_SHARED_DATA_DIR) + "/WaltHead.obj";
  if(!std::filesystem::exists(path)) GTEST_SKIP() << path << " is missing (/work/shared/data)";
  Mesh mesh;
  HF::Head_frame_estimate frame;
  HF::Important_area_report report;
  ASSERT_NO_FATAL_FAILURE(seed_recipe_on(path, mesh, frame, report));
  const double share = double(report.n_thresholded) / double(mesh.number_of_vertices());
  std::cout << "thresholded share " << share << ", selected " << report.n_selected << "\n";
  EXPECT_GT(share, 0.30);
  EXPECT_GT(double(report.n_selected) / double(mesh.number_of_vertices()), 0.8);
}

TEST(ImportantAreas, RadiusRuleIsResolutionIndependentAndChecksItsInput)
{
  const std::string path = std::string(HF_SAMPLES_DIR) + "/mannequin-devil.off";
  if(!std::filesystem::exists(path)) GTEST_SKIP() << path << " is missing (run ./setup.sh samples)";
  Mesh mesh;
  HF::read_triangle_mesh(path, mesh);
  auto curvatures = mesh.add_property_map<Mesh::Vertex_index, HF::Estimate>("v:hf_test_curvature").first;
  HF::compute_meyer_curvatures(mesh, curvatures);
  auto selected = mesh.add_property_map<Mesh::Vertex_index, std::uint8_t>("v:hf_test_selected", 0).first;
  const double scale = HF::estimate_head_frame(mesh).frame.scale;
  HF::Important_area_options options;
  options.neighbourhood = HF::Area_neighbourhood::radius;
  // the default radius is calibrated so that the radius rule reproduces the seed's k = 5 here
  EXPECT_EQ(HF::detect_important_areas(mesh, curvatures, scale, selected, options).k, 5u);
  options.final_dilation = false;
  EXPECT_EQ(HF::detect_important_areas(mesh, curvatures, scale, selected, options).final_dilation_k, 0u);
  EXPECT_THROW(HF::detect_important_areas(mesh, curvatures, 0.0, selected, options), HF::Invalid_input);
}

namespace {
struct Area_run {
  HF::Important_area_report report;
  double edge_over_scale = 0;
};

// runs detect_important_areas() with `options` on `mesh` (Meyer curvature, the estimated frame's scale)
Area_run areas_of(Mesh& mesh, const HF::Important_area_options& options)
{
  auto curvatures = mesh.add_property_map<Mesh::Vertex_index, HF::Estimate>("v:hf_test_curvature").first;
  HF::compute_meyer_curvatures(mesh, curvatures);
  auto selected = mesh.add_property_map<Mesh::Vertex_index, std::uint8_t>("v:hf_test_selected", 0).first;
  const HF::Head_frame_estimate frame = HF::estimate_head_frame(mesh);
  EXPECT_TRUE(frame.found) << frame.reason;
  Area_run run;
  run.report = HF::detect_important_areas(mesh, curvatures, frame.frame.scale, selected, options);
  run.edge_over_scale = run.report.mean_edge_length / frame.frame.scale;
  return run;
}

Mesh loop_subdivided(Mesh mesh)
{
  CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(1));
  return mesh;
}
} // namespace

// The automatic rule keeps the seed's table on the 13k head (inside 8k-13k vertices) and, on its
// 52k Loop copy, reaches the same surface distance: the rings times the mean edge stay within half
// an edge (the rounding of k) of the radius 0.17 head sizes, where the seed table's k = 15 would
// reach 0.25 head sizes (1.5x farther). Mode seed keeps the table there.
TEST(ImportantAreas, AutomaticNeighbourhoodKeepsTheSurfaceRadiusOnAFinerCopy)
{
  const std::string path = std::string(HF_SAMPLES_DIR) + "/mannequin-devil.off";
  if(!std::filesystem::exists(path)) GTEST_SKIP() << path << " is missing (run ./setup.sh samples)";
  Mesh input;
  HF::read_triangle_mesh(path, input);
  Mesh fine = loop_subdivided(input);
  const HF::Important_area_options automatic;
  const Area_run coarse_run = areas_of(input, automatic);
  EXPECT_EQ(coarse_run.report.k_rule, "seed_table");
  EXPECT_EQ(coarse_run.report.k, 5u);
  EXPECT_EQ(coarse_run.report.mode, HF::Area_mode::seed);
  const Area_run fine_run = areas_of(fine, automatic);
  EXPECT_EQ(fine_run.report.k_rule, "radius");
  EXPECT_EQ(fine_run.report.mode, HF::Area_mode::seed);
  const double reach = fine_run.report.k * fine_run.edge_over_scale;
  EXPECT_NEAR(reach, automatic.radius, 0.5 * fine_run.edge_over_scale);
  EXPECT_NEAR(reach / (coarse_run.report.k * coarse_run.edge_over_scale), 1.0, 0.1);  // measured 1.00: k 10 x 0.0164 vs 5 x 0.0332
  EXPECT_EQ(fine_run.report.final_dilation_k, fine_run.report.k);

  HF::Important_area_options seed_table;
  seed_table.neighbourhood = HF::Area_neighbourhood::seed_table;
  const Area_run table_run = areas_of(fine, seed_table);
  EXPECT_EQ(table_run.report.k, 15u);
  EXPECT_EQ(table_run.report.k_rule, "seed_table");
}

// Inside the seed's vertex range the automatic rule keeps its table only when the areas come out as
// more than one component. On an isotropic remesh of mannequin-devil with 1.5x fewer vertices (10k)
// the seed's average keeps 22 % of the surface rather than 2.4 %, and with k = 5 the whole head is
// one component: the radius rule then runs, whose threshold keeps 8 % of the surface.
TEST(ImportantAreas, AutomaticNeighbourhoodLeavesTheSeedTableWhenItsAreasMerge)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  const std::string path = std::string(HF_SAMPLES_DIR) + "/mannequin-devil.off";
  if(!std::filesystem::exists(path)) GTEST_SKIP() << path << " is missing (run ./setup.sh samples)";
  Mesh input;
  HF::read_triangle_mesh(path, input);
  Mesh coarse = input;
  const double target_vertices = double(num_vertices(input)) / 1.5;
  PMP::isotropic_remeshing(faces(coarse), std::sqrt(2 * PMP::area(coarse) / (std::sqrt(3.0) * target_vertices)), coarse,
                           PMP::parameters::number_of_iterations(3));
  coarse.collect_garbage();
  ASSERT_GE(num_vertices(coarse), 8000u);
  ASSERT_LE(num_vertices(coarse), 13000u);
  auto regions_of = [](Mesh& mesh) {
    auto selected = mesh.property_map<Mesh::Vertex_index, std::uint8_t>("v:hf_test_selected").first;
    auto regions = mesh.add_property_map<Mesh::Vertex_index, std::int32_t>("v:hf_test_regions", -1).first;
    return HF::label_vertex_regions(mesh, selected, regions);
  };
  HF::Important_area_options seed_table;
  seed_table.neighbourhood = HF::Area_neighbourhood::seed_table;
  const Area_run table_run = areas_of(coarse, seed_table);
  EXPECT_EQ(table_run.report.k, 5u);
  EXPECT_FALSE(table_run.report.seed_table_merged);
  EXPECT_EQ(regions_of(coarse), 1u);
  const Area_run automatic_run = areas_of(coarse, HF::Important_area_options{});
  EXPECT_TRUE(automatic_run.report.seed_table_merged);
  EXPECT_EQ(automatic_run.report.k_rule, "radius");
  EXPECT_GE(regions_of(coarse), 3u);  // measured 3: the face and both ears
  // the input keeps the table: five components
  const Area_run input_run = areas_of(input, HF::Important_area_options{});
  EXPECT_FALSE(input_run.report.seed_table_merged);
  EXPECT_EQ(input_run.report.k_rule, "seed_table");
  EXPECT_EQ(regions_of(input), 5u);
}

// The detailed mode's averaging is a radius too: 2 rings on the 8k WaltHead (0.10 head sizes),
// 4 on its 32k Loop copy, whose edges are half as long; the detailed threshold keeps the same
// 15 % of the vertices at both resolutions, within the ties of the quantile.
TEST(ImportantAreas, DetailedSmoothingKeepsItsRadiusOnAFinerCopy)
{
  const std::string path = std::string(HF_SHARED_DATA_DIR) + "/WaltHead.obj";
  if(!std::filesystem::exists(path)) GTEST_SKIP() << path << " is missing (/work/shared/data)";
  Mesh input;
  HF::read_triangle_mesh(path, input);
  Mesh fine = loop_subdivided(input);
  const HF::Important_area_options automatic;
  for(Mesh* mesh : {&input, &fine}) {
    const Area_run run = areas_of(*mesh, automatic);
    EXPECT_EQ(run.report.mode, HF::Area_mode::detailed);
    EXPECT_NEAR(run.report.smoothing_rings * run.edge_over_scale, automatic.detailed_smoothing_radius, 0.5 * run.edge_over_scale);
    EXPECT_NEAR(double(run.report.n_thresholded) / double(mesh->number_of_vertices()), automatic.detailed_share, 0.01);
  }
  HF::Important_area_options two_rings;
  two_rings.detailed_smoothing_rings = 2;
  EXPECT_EQ(areas_of(fine, two_rings).report.smoothing_rings, 2u);
  HF::Important_area_options bad;
  bad.detailed_smoothing_radius = 0;
  EXPECT_THROW(areas_of(fine, bad), HF::Invalid_input);
}

// On a uniform mesh a share of the area is a share of the vertices: the area-weighted quantile of
// the detailed mode must match the vertex quantile on an icosphere (all vertex areas within a few %)
TEST(ImportantAreas, AreaWeightedQuantileMatchesTheVertexQuantileOnAUniformMesh)
{
  Mesh sphere;
  HF::study::make_icosphere(1.0, 4, sphere);
  auto value = sphere.add_property_map<Mesh::Vertex_index, double>("v:hf_test_value", 0).first;
  for(auto v : sphere.vertices()) value[v] = sphere.point(v).z();  // uniform in [-1, 1] by area (Archimedes)
  const double by_vertices = HF::internal::upper_quantile(sphere, value, 0.15);
  const double by_area = HF::internal::area_weighted_upper_quantile(sphere, sphere.points(), value, 0.15);
  // exact for the area: z above 1 - 2 * 0.15 = 0.7; 2562 vertices leave a discretisation of about
  // one vertex row (0.04 in z at level 4), and the vertex share also sees the uneven vertex areas
  EXPECT_NEAR(by_area, 0.7, 0.02);
  EXPECT_NEAR(by_vertices, 0.7, 0.05);
}

// With the radius rule the seed mode keeps a share of the surface: the vertex average keeps 14 % of
// mannequin-devil's vertices but only 2.4 % of its surface (the small triangles sit on its detail),
// so `automatic` replaces the average by the level above which 8 % of the surface lies.
TEST(ImportantAreas, RadiusRuleKeepsAShareOfTheSurface)
{
  const std::string path = std::string(HF_SAMPLES_DIR) + "/mannequin-devil.off";
  if(!std::filesystem::exists(path)) GTEST_SKIP() << path << " is missing (run ./setup.sh samples)";
  Mesh mesh;
  HF::read_triangle_mesh(path, mesh);
  HF::Important_area_options options;
  options.neighbourhood = HF::Area_neighbourhood::radius;
  options.radius_surface_share = 0;
  const Area_run average = areas_of(mesh, options);
  options.radius_surface_share = 0.08;
  const Area_run surface = areas_of(mesh, options);
  EXPECT_EQ(average.report.k_rule, "radius");
  EXPECT_NEAR(average.report.seed_surface_share, 0.024, 0.005);
  EXPECT_NEAR(average.report.seed_share, 0.14, 0.01);
  EXPECT_LT(surface.report.threshold, average.report.threshold);
  // the surface at or above the threshold, each vertex standing for a third of its faces
  auto curvatures = mesh.add_property_map<Mesh::Vertex_index, HF::Estimate>("v:hf_test_curvature").first;
  const auto area = HF::internal::barycentric_vertex_areas(mesh, mesh.points());
  double above = 0, total = 0;
  for(auto v : mesh.vertices()) {
    if(!curvatures[v].is_valid()) continue;
    total += get(area, v);
    if(std::abs(CGAL::to_double(curvatures[v].mean)) >= surface.report.threshold) above += get(area, v);
  }
  EXPECT_NEAR(above / total, 0.08, 0.005);
  // the mode `seed` asked for explicitly keeps the seed's average
  options.mode = HF::Area_mode::seed;
  EXPECT_DOUBLE_EQ(areas_of(mesh, options).report.threshold, average.report.threshold);
}
