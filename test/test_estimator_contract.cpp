// The contract every registered estimator keeps (GUIDE §9), whatever its method: sign
// convention, zero on a plane, torus signs, rigid-motion invariance, scaling, NaN only with a
// non-ok status, consistent reports, documented boundary statuses, rejected unknown parameters.
#include "estimator_registry.h"
#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include "support/curvature_errors.h"

#include <CGAL/Aff_transformation_3.h>

#include <gtest/gtest.h>

namespace HF = CGAL_Head_features;
namespace study = CGAL_Head_features::study;
using HF::Mesh;

namespace {

std::vector<std::string> registered_names()
{
  std::vector<std::string> names;
  for(const auto& info : HF::estimator_registry()) names.emplace_back(info.name);
  return names;
}

class EstimatorContract : public ::testing::TestWithParam<std::string> {
protected:
  const HF::Estimator_info& info() const { return *HF::find_estimator(GetParam()); }
  bool has(unsigned capability) const { return (info().capabilities & capability) != 0; }

  HF::Estimate_map run(Mesh& mesh, HF::Estimation_report* report = nullptr) const
  {
    auto map = mesh.add_property_map<Mesh::Vertex_index, HF::Estimate>("v:contract").first;
    const auto r = HF::run_estimator(GetParam(), mesh, map);
    if(report) *report = r;
    return map;
  }
};

} // namespace

TEST_P(EstimatorContract, SphereIsPositiveWithOrderedPrincipalCurvatures)
{
  Mesh mesh;
  study::make_icosphere(2.0, 3, mesh);
  const auto map = run(mesh);
  std::vector<double> mean;
  for(auto v : vertices(mesh)) {
    const auto& e = map[v];
    ASSERT_TRUE(e.is_valid()) << HF::status_name(e.status);
    if(has(HF::provides_mean)) {
      EXPECT_GT(e.mean, 0);
      mean.push_back(e.mean);
    }
    if(has(HF::provides_principal)) { EXPECT_GE(e.k1, e.k2); }
    if(has(HF::provides_gauss)) { EXPECT_GT(e.gauss, 0); }
  }
  // every estimator is within 10 % of H = 1/R at level 3 (edge ~0.3 R); accuracy is tested per method
  if(!mean.empty()) { EXPECT_NEAR(hf_test::percentile(mean, 50), 0.5, 0.05); }
}

TEST_P(EstimatorContract, PlaneGivesZero)
{
  const study::Height_field plane{"plane", [](double x, double y) { return 0.5 * x + 0.1 * y; },
                                  [](double, double) { return std::array<double, 5>{0.5, 0.1, 0, 0, 0}; }};
  Mesh mesh;
  study::make_height_field_mesh(plane, 16, 1.0, 9, mesh);
  const auto map = run(mesh);
  const auto keep = hf_test::interior_vertices(mesh);
  std::size_t checked = 0;
  for(auto v : vertices(mesh)) {
    if(!keep[v.idx()] || !map[v].is_valid()) continue;
    if(has(HF::provides_mean)) { EXPECT_NEAR(map[v].mean, 0, 1e-8); }
    if(has(HF::provides_gauss)) { EXPECT_NEAR(map[v].gauss, 0, 1e-8); }
    ++checked;
  }
  EXPECT_GT(checked, 100u);
}

TEST_P(EstimatorContract, TorusGaussianCurvatureChangesSign)
{
  Mesh mesh;
  // near-equilateral triangles (edge ~0.09): every method's K has the right sign where |K| > 0.3
  const auto exact = study::make_offset_torus(2.0, 0.5, 160, 36, mesh);
  const auto map = run(mesh);
  if(!has(HF::provides_gauss)) GTEST_SKIP() << GetParam() << " gives no Gaussian curvature";
  std::size_t checked = 0, agree = 0;
  for(auto v : vertices(mesh)) {
    if(std::abs(exact[v.idx()].gauss) < 0.3 || !map[v].is_valid()) continue;
    ++checked;
    if((map[v].gauss > 0) == (exact[v.idx()].gauss > 0)) ++agree;
  }
  EXPECT_GT(checked, num_vertices(mesh) / 2);
  // Taubin's tensor K is biased and does not converge (Taubin 1995 builds it for directions and
  // H); it still has the right sign at more than 90 % of these vertices (measured 93 %)
  EXPECT_GE(agree, 0.9 * checked);
}

TEST_P(EstimatorContract, InvariantUnderRigidMotionAndScalesAsInverseLength)
{
  Mesh mesh;
  study::make_ellipsoid(1.0, 0.75, 0.5, 3, mesh);
  const auto map = run(mesh);
  std::vector<HF::Estimate> before;
  for(auto v : vertices(mesh)) before.push_back(map[v]);
  const double c = std::cos(1.1), s = std::sin(1.1), scale = 7.0;
  const HF::Kernel::Aff_transformation_3 motion(1, 0, 0, -3, 0, c, -s, 2, 0, s, c, 5);
  Mesh moved = mesh, scaled = mesh;
  for(auto v : vertices(moved)) moved.point(v) = motion.transform(moved.point(v));
  for(auto v : vertices(scaled))
    scaled.point(v) = HF::Kernel::Point_3(scale * mesh.point(v).x(), scale * mesh.point(v).y(), scale * mesh.point(v).z());
  const auto m = run(moved);
  const auto sc = run(scaled);
  for(auto v : vertices(mesh)) {
    const auto& b = before[v.idx()];
    ASSERT_EQ(m[v].status, b.status);
    ASSERT_EQ(sc[v].status, b.status);
    if(!b.is_valid()) continue;
    const double tol = 1e-7 * (1 + std::abs(b.k1) + std::abs(b.k2));
    if(has(HF::provides_mean)) {
      EXPECT_NEAR(m[v].mean, b.mean, tol);
      EXPECT_NEAR(sc[v].mean * scale, b.mean, tol);
    }
    if(has(HF::provides_gauss)) {
      EXPECT_NEAR(m[v].gauss, b.gauss, tol * (1 + std::abs(b.k1)));
      EXPECT_NEAR(sc[v].gauss * scale * scale, b.gauss, tol * (1 + std::abs(b.k1)));
    }
    if(has(HF::provides_principal)) {
      EXPECT_NEAR(m[v].k1, b.k1, tol);
      EXPECT_NEAR(sc[v].k2 * scale, b.k2, tol);
    }
  }
}

TEST_P(EstimatorContract, NanOnlyWithNonOkStatusAndReportAddsUp)
{
  Mesh mesh;
  study::make_height_field_mesh(study::franke_height_field(), 20, 1.0, 4, mesh);
  mesh.add_vertex(HF::Kernel::Point_3(9, 9, 9));  // isolated
  HF::Estimation_report report;
  const auto map = run(mesh, &report);
  EXPECT_EQ(report.n_vertices, num_vertices(mesh));
  std::array<std::size_t, HF::number_of_estimate_statuses> counted{};
  for(auto v : vertices(mesh)) {
    const auto& e = map[v];
    ++counted[static_cast<std::size_t>(e.status)];
    EXPECT_NE(e.status, HF::Estimate_status::not_computed);
    if(e.is_valid()) {
      if(has(HF::provides_mean)) { EXPECT_TRUE(std::isfinite(e.mean)); }
      if(has(HF::provides_gauss)) { EXPECT_TRUE(std::isfinite(e.gauss)); }
      if(has(HF::provides_principal)) { EXPECT_TRUE(std::isfinite(e.k1) && std::isfinite(e.k2)); }
      if(has(HF::provides_laplacian)) { EXPECT_TRUE(std::isfinite(e.laplacian)); }
    } else {
      EXPECT_TRUE(std::isnan(e.mean) && std::isnan(e.gauss) && std::isnan(e.k1)) << HF::status_name(e.status);
    }
    // a border vertex is either flagged `boundary` or given a finite one-sided value
    if(CGAL::is_border(v, mesh)) {
      EXPECT_TRUE(e.status == HF::Estimate_status::boundary || e.is_valid()) << HF::status_name(e.status);
    }
  }
  EXPECT_EQ(counted, report.per_status);
  EXPECT_EQ(map[Mesh::Vertex_index(static_cast<Mesh::size_type>(num_vertices(mesh) - 1))].status,
            HF::Estimate_status::isolated);
}

TEST_P(EstimatorContract, RejectsUnknownParameters)
{
  Mesh mesh;
  study::make_icosphere(1.0, 1, mesh);
  auto map = mesh.add_property_map<Mesh::Vertex_index, HF::Estimate>("v:contract").first;
  EXPECT_THROW(HF::run_estimator(GetParam(), mesh, map, {{"no_such_parameter", "1"}}), HF::Invalid_input);
}

INSTANTIATE_TEST_SUITE_P(AllEstimators, EstimatorContract, ::testing::ValuesIn(registered_names()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

TEST(EstimatorRegistry, FindsNamesAndAliasesAndRejectsUnknown)
{
  ASSERT_NE(HF::find_estimator("meyer"), nullptr);
  EXPECT_EQ(HF::find_estimator("gb2"), HF::find_estimator("meyer"));
  EXPECT_EQ(HF::find_estimator("no-such-method"), nullptr);
  Mesh mesh;
  auto map = mesh.add_property_map<Mesh::Vertex_index, HF::Estimate>("v:c").first;
  EXPECT_THROW(HF::run_estimator("no-such-method", mesh, map), HF::Invalid_input);
  for(const auto& info : HF::estimator_registry()) {
    EXPECT_FALSE(info.description.empty()) << info.name;
    EXPECT_FALSE(info.source.empty()) << info.name;
  }
}
