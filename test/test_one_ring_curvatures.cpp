// Meyer (GB2), Gauss-Bonnet with barycentric area (GB1) and the cotangent Laplace-Beltrami
// operator, against analytic truth and exact invariants.
#include <CGAL_Head_features/curvature/cotangent_laplacian_curvatures.h>
#include <CGAL_Head_features/curvature/gauss_bonnet_curvatures.h>
#include <CGAL_Head_features/curvature/meyer_curvatures.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include "support/curvature_errors.h"

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <random>

namespace HF = CGAL_Head_features;
namespace study = CGAL_Head_features::study;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Estimate = HF::Curvature_estimate<Kernel>;
using Estimate_map = Mesh::Property_map<Mesh::Vertex_index, Estimate>;

namespace {

enum class Method { meyer, gb1, laplacian };

const char* method_name(Method m)
{
  return m == Method::meyer ? "meyer" : m == Method::gb1 ? "gb1" : "laplacian";
}

Estimate_map estimate(Mesh& mesh, Method method, HF::Estimation_report* report = nullptr)
{
  auto map = mesh.add_property_map<Mesh::Vertex_index, Estimate>("v:test_curvature").first;
  HF::Estimation_report r;
  switch(method) {
  case Method::meyer: r = HF::compute_meyer_curvatures(mesh, map); break;
  case Method::gb1: r = HF::compute_gauss_bonnet_curvatures(mesh, map); break;
  case Method::laplacian: r = HF::compute_cotangent_laplacian_curvatures(mesh, map); break;
  }
  if(report) *report = r;
  return map;
}

class OneRingEstimator : public ::testing::TestWithParam<Method> {};

std::string param_name(const ::testing::TestParamInfo<Method>& info) { return method_name(info.param); }

} // namespace

// On a Loop-subdivided icosphere (valence 6 except 12 valence-5 vertices) the one-ring operators
// converge with order 2 at regular vertices; the valence-5 vertices keep an O(1) bias (GB1: ~15 %,
// Facts §9), so the median and the 95th percentile are asserted, not the max.
TEST_P(OneRingEstimator, IcosphereMeanAndGaussConvergeWithOrderTwo)
{
  const double radius = 2.0;
  double previous_h = 0, previous_k = 0;
  for(unsigned level = 2; level <= 4; ++level) {
    Mesh mesh;
    const auto exact = study::make_icosphere(radius, level, mesh);
    HF::Estimation_report report;
    const auto map = estimate(mesh, GetParam(), &report);
    ASSERT_EQ(report.n_valid(), num_vertices(mesh));
    const std::vector<bool> all(num_vertices(mesh), true);
    const auto h = hf_test::curvature_error(mesh, map, exact, all, hf_test::pick_mean);
    const auto k = hf_test::curvature_error(mesh, map, exact, all, hf_test::pick_gauss);
    // level 4 has edge length ~0.08 R: h^2 ~ 6e-3, so 2 % of H and 4 % of K are generous
    if(level == 4) {
      EXPECT_LT(h.median, 0.02 / radius) << method_name(GetParam());
      EXPECT_LT(k.median, 0.04 / (radius * radius)) << method_name(GetParam());
      EXPECT_LT(h.p95, 0.05 / radius) << method_name(GetParam());
    }
    if(level > 2) {
      // order 2: halving the edge length divides the error by ~4; assert at least 2
      EXPECT_LT(h.median, previous_h / 2) << method_name(GetParam()) << " level " << level;
      EXPECT_LT(k.median, previous_k / 2) << method_name(GetParam()) << " level " << level;
    }
    previous_h = h.median;
    previous_k = k.median;
    for(auto v : vertices(mesh)) EXPECT_GE(map[v].k1, map[v].k2);
  }
}

// Gauss-Bonnet: the angle deficits of a closed mesh sum to 2 pi chi exactly (torus: 0).
TEST_P(OneRingEstimator, IntegratedGaussianCurvatureEqualsTwoPiEulerCharacteristic)
{
  for(int surface = 0; surface < 2; ++surface) {
    Mesh mesh;
    if(surface == 0) study::make_icosphere(1.5, 3, mesh);
    else study::make_torus(2.0, 0.5, 48, 24, 0.6, 7, mesh);
    const double chi = surface == 0 ? 2.0 : 0.0;
    double total = 0, total_from_estimate = 0;
    const auto map = estimate(mesh, GetParam());
    for(auto v : vertices(mesh)) {
      const auto m = HF::internal::one_ring_measures_at(v, mesh, mesh.points(), true);
      total += m.angle_deficit();
      const double area = GetParam() == Method::meyer ? m.area_mixed : m.area_third;
      total_from_estimate += map[v].gauss * area;
    }
    EXPECT_NEAR(total, 2 * M_PI * chi, 1e-9 * 2 * M_PI * std::max(1.0, chi));
    EXPECT_NEAR(total_from_estimate, 2 * M_PI * chi, 1e-9 * 2 * M_PI * std::max(1.0, chi));
  }
}

// A plane, regular or irregular, has zero curvature and zero Laplacian at interior vertices.
TEST_P(OneRingEstimator, PlaneHasZeroCurvature)
{
  const study::Height_field tilted{"tilted", [](double x, double y) { return 0.3 * x - 0.2 * y + 1; },
                                   [](double, double) { return std::array<double, 5>{0.3, -0.2, 0, 0, 0}; }};
  for(double jitter : {0.0, 1.0}) {
    Mesh mesh;
    study::make_height_field_mesh(tilted, 12, jitter, 3, mesh);
    const auto map = estimate(mesh, GetParam());
    std::size_t checked = 0;
    for(auto v : vertices(mesh)) {
      if(CGAL::is_border(v, mesh)) {
        EXPECT_EQ(map[v].status, HF::Estimate_status::boundary);
        EXPECT_TRUE(std::isnan(map[v].mean));
        continue;
      }
      ASSERT_TRUE(map[v].is_valid());
      // the mesh spans ~2 units with edges ~0.17: roundoff on sums of O(10) terms of size O(1/h)
      EXPECT_NEAR(map[v].mean, 0, 1e-10);
      EXPECT_NEAR(map[v].gauss, 0, 1e-10);
      if(GetParam() == Method::laplacian) {
        // exact only without clamping: a clamped cotangent of a sliver (< 3 deg) leaves a
        // tangential residue, which H (projected on n) does not see but |delta| does
        HF::Cotangent_laplacian_options exact_cotangents;
        exact_cotangents.clamp_cotangents = false;
        EXPECT_NEAR(HF::cotangent_laplacian_curvatures_at(v, mesh, exact_cotangents).laplacian, 0, 1e-10);
      }
      ++checked;
    }
    EXPECT_GT(checked, 50u);
  }
}

// A rigid motion changes nothing; a scaling by s scales k by 1/s and K by 1/s^2.
TEST_P(OneRingEstimator, RigidMotionInvarianceAndScalingLaw)
{
  Mesh mesh;
  study::make_torus(2.0, 0.5, 40, 20, 0.5, 11, mesh);
  const auto reference = estimate(mesh, GetParam());
  std::vector<Estimate> before;
  for(auto v : vertices(mesh)) before.push_back(reference[v]);

  const double angle = 0.7, s = 3.5;
  const Kernel::Aff_transformation_3 motion(std::cos(angle), -std::sin(angle), 0, 1.5, std::sin(angle),
                                            std::cos(angle), 0, -2.0, 0, 0, 1, 0.25);
  Mesh moved = mesh, scaled = mesh;
  for(auto v : vertices(moved)) moved.point(v) = motion.transform(moved.point(v));
  for(auto v : vertices(scaled)) scaled.point(v) = Kernel::Point_3(s * mesh.point(v).x(), s * mesh.point(v).y(), s * mesh.point(v).z());
  const auto after_motion = estimate(moved, GetParam());
  const auto after_scaling = estimate(scaled, GetParam());
  for(auto v : vertices(mesh)) {
    const Estimate& b = before[v.idx()];
    ASSERT_TRUE(b.is_valid());
    const double tol = 1e-9 * (1 + std::abs(b.k1) + std::abs(b.k2));
    EXPECT_NEAR(after_motion[v].mean, b.mean, tol);
    EXPECT_NEAR(after_motion[v].gauss, b.gauss, tol * (1 + std::abs(b.k1)));
    EXPECT_NEAR(after_scaling[v].mean * s, b.mean, tol);
    EXPECT_NEAR(after_scaling[v].k1 * s, b.k1, tol);
    EXPECT_NEAR(after_scaling[v].gauss * s * s, b.gauss, tol * (1 + std::abs(b.k1)));
  }
}

// Torus: K > 0 on the outer half, K < 0 on the inner half, H > 0 everywhere (R = 2, r = 0.5).
TEST_P(OneRingEstimator, TorusHasSignedGaussianCurvature)
{
  Mesh mesh;
  const auto exact = study::make_torus(2.0, 0.5, 96, 32, 0.0, 1, mesh);
  const auto map = estimate(mesh, GetParam());
  std::size_t checked = 0;
  for(auto v : vertices(mesh)) {
    const auto& x = exact[v.idx()];
    if(std::abs(x.gauss) < 0.3) continue;  // |cos v| small: the sign is within the error
    EXPECT_EQ(map[v].gauss > 0, x.gauss > 0);
    EXPECT_GT(map[v].mean, 0);
    ++checked;
  }
  EXPECT_GT(checked, num_vertices(mesh) / 2);
  const std::vector<bool> all(num_vertices(mesh), true);
  // a regular grid, edge ~0.1: second order, H and K within a few percent of their scale
  EXPECT_LT(hf_test::curvature_error(mesh, map, exact, all, hf_test::pick_mean).l1, 0.03);
  EXPECT_LT(hf_test::curvature_error(mesh, map, exact, all, hf_test::pick_gauss).l1, 0.05);
}

// A saddle has K < 0 and k1 > 0 > k2 at its centre region.
TEST_P(OneRingEstimator, SaddleHasNegativeGaussianCurvature)
{
  Mesh mesh;
  const auto exact = study::make_height_field_mesh(study::saddle_height_field(), 24, 0.0, 1, mesh);
  const auto map = estimate(mesh, GetParam());
  const auto keep = hf_test::interior_vertices(mesh);
  for(auto v : vertices(mesh)) {
    if(!keep[v.idx()]) continue;
    EXPECT_LT(map[v].gauss, 0);
    EXPECT_GT(map[v].k1, 0);
    EXPECT_LT(map[v].k2, 0);
  }
  const auto k = hf_test::curvature_error(mesh, map, exact, keep, hf_test::pick_gauss);
  EXPECT_LT(k.l1, 0.05);
}

// A zero-area face (three collinear points) never produces NaN on a valid vertex; its
// vertices are flagged `degenerate_neighborhood`.
TEST_P(OneRingEstimator, DegenerateFaceIsFlaggedNotPropagated)
{
  Mesh mesh;
  study::make_icosphere(1.0, 2, mesh);
  // collapse one vertex onto the midpoint of an opposite edge of one of its faces
  const auto f = *faces(mesh).begin();
  const auto h = halfedge(f, mesh);
  const auto a = mesh.point(source(h, mesh)), b = mesh.point(target(h, mesh));
  const auto c = target(next(h, mesh), mesh);
  mesh.point(c) = CGAL::midpoint(a, b);
  HF::Estimation_report report;
  const auto map = estimate(mesh, GetParam(), &report);
  EXPECT_GE(report.count(HF::Estimate_status::degenerate_neighborhood), 3u);
  EXPECT_EQ(map[c].status, HF::Estimate_status::degenerate_neighborhood);
  for(auto v : vertices(mesh)) {
    if(map[v].is_valid()) {
      EXPECT_TRUE(std::isfinite(map[v].mean) && std::isfinite(map[v].gauss) && std::isfinite(map[v].k1));
    } else {
      EXPECT_TRUE(std::isnan(map[v].mean));
    }
  }
  EXPECT_EQ(report.n_vertices, num_vertices(mesh));
}

// The per-vertex function gives the same values as the whole-mesh pass.
TEST_P(OneRingEstimator, PerVertexFunctionMatchesMeshPass)
{
  Mesh mesh;
  study::make_height_field_mesh(study::franke_height_field(), 16, 1.0, 5, mesh);
  const auto map = estimate(mesh, GetParam());
  for(auto v : vertices(mesh)) {
    Estimate e;
    switch(GetParam()) {
    case Method::meyer: e = HF::meyer_curvatures_at(v, mesh); break;
    case Method::gb1: e = HF::gauss_bonnet_curvatures_at(v, mesh); break;
    case Method::laplacian: e = HF::cotangent_laplacian_curvatures_at(v, mesh); break;
    }
    ASSERT_EQ(e.status, map[v].status);
    if(!e.is_valid()) continue;
    EXPECT_NEAR(e.mean, map[v].mean, 1e-9 * (1 + std::abs(e.mean)));
    EXPECT_NEAR(e.gauss, map[v].gauss, 1e-9 * (1 + std::abs(e.gauss)));
  }
}

INSTANTIATE_TEST_SUITE_P(SeedEstimators, OneRingEstimator,
                         ::testing::Values(Method::meyer, Method::gb1, Method::laplacian), param_name);

// Meyer's mixed area is what keeps obtuse triangles (a latitude-longitude sphere near its poles)
// from giving negative or oversized areas: all vertices valid, H close to 1/R.
TEST(MeyerCurvatures, ObtuseUvSphereStaysAccurate)
{
  Mesh mesh;
  const auto exact = study::make_uv_sphere(1.0, 40, 80, mesh);
  const auto map = estimate(mesh, Method::meyer);
  double total_area = 0;
  for(auto v : vertices(mesh)) {
    ASSERT_TRUE(map[v].is_valid());
    const double area_mixed = HF::internal::one_ring_measures_at(v, mesh, mesh.points(), true).area_mixed;
    EXPECT_GT(area_mixed, 0);
    total_area += area_mixed;
  }
  // the mixed areas tile the surface: their sum is the mesh area (< 4 pi, within 1 %)
  EXPECT_NEAR(total_area, 4 * M_PI, 0.01 * 4 * M_PI);
  const std::vector<bool> all(num_vertices(mesh), true);
  EXPECT_LT(hf_test::curvature_error(mesh, map, exact, all, hf_test::pick_mean).median, 0.01);
}

// GB2 (mixed area) is more accurate for K than GB1 (barycentric area) on an irregular TIN, the
// finding of seed 001 that the mixed area exists for.
TEST(MeyerCurvatures, MixedAreaBeatsBarycentricAreaOnIrregularTin)
{
  Mesh mesh;
  const auto exact = study::make_height_field_mesh(study::gaussian_hills_height_field(), 64, 1.0, 2, mesh);
  const auto keep = hf_test::interior_vertices(mesh);
  const auto meyer = estimate(mesh, Method::meyer);
  const double meyer_k = hf_test::curvature_error(mesh, meyer, exact, keep, hf_test::pick_gauss).l1;
  const auto gb1 = estimate(mesh, Method::gb1);
  const double gb1_k = hf_test::curvature_error(mesh, gb1, exact, keep, hf_test::pick_gauss).l1;
  EXPECT_LT(meyer_k, gb1_k);
}

// The seed's unsigned magnitude |Kvec|/2 is available and differs from the projection only in sign
// and tangential error.
TEST(MeyerCurvatures, UnprojectedMeanKeepsMagnitudeAndSign)
{
  Mesh mesh;
  study::make_torus(2.0, 0.5, 60, 24, 0.0, 1, mesh);
  auto projected = mesh.add_property_map<Mesh::Vertex_index, Estimate>("v:a").first;
  auto magnitude = mesh.add_property_map<Mesh::Vertex_index, Estimate>("v:b").first;
  HF::compute_meyer_curvatures(mesh, projected);
  HF::Meyer_options seed_form;
  seed_form.project_on_normal = false;
  HF::compute_meyer_curvatures(mesh, magnitude, seed_form);
  for(auto v : vertices(mesh)) {
    EXPECT_GE(std::abs(magnitude[v].mean), std::abs(projected[v].mean) - 1e-12);
    EXPECT_EQ(magnitude[v].mean > 0, projected[v].mean > 0);
  }
}

// Simple_cartesian<double> and a user vertex normal map work as well as Epick.
TEST(MeyerCurvatures, WorksWithSimpleCartesianAndGivenNormals)
{
  using SC = CGAL::Simple_cartesian<double>;
  using SC_mesh = CGAL::Surface_mesh<SC::Point_3>;
  SC_mesh mesh;
  study::make_icosphere(1.0, 3, mesh);
  auto map = mesh.add_property_map<SC_mesh::Vertex_index, HF::Curvature_estimate<SC>>("v:c").first;
  auto normals = mesh.add_property_map<SC_mesh::Vertex_index, SC::Vector_3>("v:n").first;
  for(auto v : vertices(mesh)) normals[v] = -(mesh.point(v) - CGAL::ORIGIN);  // inward on purpose
  HF::compute_meyer_curvatures(mesh, map, HF::Meyer_options(), CGAL::parameters::vertex_normal_map(normals));
  for(auto v : vertices(mesh)) EXPECT_NEAR(map[v].mean, -1.0, 0.03);  // sign follows the given normals
}

// Boundary vertices of an open patch get status `boundary` and NaN; isolated vertices `isolated`.
TEST(MeyerCurvatures, BoundaryAndIsolatedVerticesAreFlagged)
{
  Mesh mesh;
  study::make_height_field_mesh(study::paraboloid_height_field(1, 1), 6, 0.0, 1, mesh);
  const auto lonely = mesh.add_vertex(Kernel::Point_3(5, 5, 5));
  HF::Estimation_report report;
  const auto map = estimate(mesh, Method::meyer, &report);
  EXPECT_EQ(map[lonely].status, HF::Estimate_status::isolated);
  EXPECT_EQ(report.count(HF::Estimate_status::boundary), 24u);  // 4 * 6 border vertices of a 6x6 grid
  EXPECT_EQ(report.n_valid() + report.count(HF::Estimate_status::boundary) + 1, num_vertices(mesh));
}

// Non-triangle faces are rejected by an always-on check.
TEST(MeyerCurvatures, RejectsQuadMeshes)
{
  Mesh mesh;
  const auto a = mesh.add_vertex({0, 0, 0}), b = mesh.add_vertex({1, 0, 0}), c = mesh.add_vertex({1, 1, 0}),
             d = mesh.add_vertex({0, 1, 0});
  mesh.add_face(a, b, c, d);
  auto map = mesh.add_property_map<Mesh::Vertex_index, Estimate>("v:c").first;
  EXPECT_THROW(HF::compute_meyer_curvatures(mesh, map), HF::Invalid_input);
  EXPECT_THROW(HF::compute_gauss_bonnet_curvatures(mesh, map), HF::Invalid_input);
  EXPECT_THROW(HF::compute_cotangent_laplacian_curvatures(mesh, map), HF::Invalid_input);
}

// The Laplacian norm is 2|H| up to the tangential error, and its H agrees with Meyer's on a
// regular sphere (the two differ only in the area: barycentric vs mixed).
TEST(CotangentLaplacian, NormIsTwiceMeanCurvature)
{
  Mesh mesh;
  study::make_icosphere(0.5, 4, mesh);
  const auto map = estimate(mesh, Method::laplacian);
  std::vector<double> rel;
  for(auto v : vertices(mesh)) rel.push_back(std::abs(map[v].laplacian - 2 * std::abs(map[v].mean)) / map[v].laplacian);
  EXPECT_LT(hf_test::percentile(rel, 50), 1e-3);
  const std::vector<bool> all(num_vertices(mesh), true);
  std::vector<study::Exact_curvature> exact(num_vertices(mesh), study::Exact_curvature::from_principal(2, 2));
  EXPECT_LT(hf_test::curvature_error(mesh, map, exact, all, hf_test::pick_mean).median, 0.02 * 2);
}
