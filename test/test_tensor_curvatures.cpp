// The edge-based one-ring estimators of seed 001 (ET, TA, PF, SO) against analytic truth.
//
// Tolerances come from each method's known behaviour, checked against the measured errors
// (quoted in the comments, R = 2 so that H = 0.5 and K = 0.25 on the sphere):
// - PF and SO are second-order accurate on smooth meshes: errors fall by ~4 per subdivision level.
// - ET and TA use the normal curvature of the chord circle, kappa_i = -2 <n, e_i>/|e_i|^2, which is
//   exact on a sphere when n is radial, so there their H error is set by the normal error only. Both
//   integrate kappa over the tangent directions with a quadrature whose nodes are the edge directions:
//   it is exact only for fans as uniform as a regular hexagon, so on anisotropic fans (a scaled
//   icosphere, a grid with diagonals) the bias is O(1) and does not fall with refinement
//   (Meek & Walton 2000). Their tolerances are bounds on that bias, not convergence rates.
#include <CGAL_Head_features/curvature/hildebrandt_polthier_curvatures.h>
#include <CGAL_Head_features/curvature/paraboloid_fitting_curvatures.h>
#include <CGAL_Head_features/curvature/taubin_curvatures.h>
#include <CGAL_Head_features/curvature/watanabe_belyaev_curvatures.h>
#include "estimator_registry.h"
#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace HF = CGAL_Head_features;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Estimate = HF::Curvature_estimate<Kernel>;
using Estimate_map = Mesh::Property_map<Mesh::Vertex_index, Estimate>;
using Vertex = Mesh::Vertex_index;

namespace {

enum class Method { et, ta, pf, so };

std::string method_name(Method m)
{
  switch(m) {
  case Method::et: return "ET";
  case Method::ta: return "TA";
  case Method::pf: return "PF";
  case Method::so: return "SO";
  }
  return "unknown";
}

bool has_directions(Method m) { return m != Method::et; }

template <class TriangleMesh, class Map, class NamedParameters = CGAL::parameters::Default_named_parameters>
HF::Estimation_report estimate(Method m, const TriangleMesh& mesh, Map map,
                               const NamedParameters& np = CGAL::parameters::default_values())
{
  switch(m) {
  case Method::et: return HF::compute_watanabe_belyaev_curvatures(mesh, map, {}, np);
  case Method::ta: return HF::compute_taubin_curvatures(mesh, map, {}, np);
  case Method::pf: return HF::compute_paraboloid_fitting_curvatures(mesh, map, {}, np);
  case Method::so: return HF::compute_hildebrandt_polthier_curvatures(mesh, map, {}, np);
  }
  return {};
}

Estimate estimate_at(Method m, Vertex v, const Mesh& mesh)
{
  switch(m) {
  case Method::et: return HF::watanabe_belyaev_curvatures_at(v, mesh);
  case Method::ta: return HF::taubin_curvatures_at(v, mesh);
  case Method::pf: return HF::paraboloid_fitting_curvatures_at(v, mesh);
  case Method::so: return HF::hildebrandt_polthier_curvatures_at(v, mesh);
  }
  return {};
}

Estimate_map estimate_map(Mesh& mesh) { return mesh.add_property_map<Vertex, Estimate>("v:test_curvature").first; }

double percentile(std::vector<double> values, double p)
{
  if(values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t k = static_cast<std::size_t>(p / 100.0 * (values.size() - 1) + 0.5);
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

struct Errors {
  double median, p95;
};

Errors summarize(const std::vector<double>& errors) { return {percentile(errors, 50), percentile(errors, 95)}; }

/// vertices neither on the border nor next to it, where one-ring methods see a full fan.
std::vector<Vertex> inner_vertices(const Mesh& mesh)
{
  std::vector<Vertex> inner;
  for(Vertex v : vertices(mesh)) {
    bool near_border = static_cast<bool>(CGAL::is_border(v, mesh));
    for(Vertex w : CGAL::vertices_around_target(v, mesh)) near_border = near_border || static_cast<bool>(CGAL::is_border(w, mesh));
    if(!near_border) inner.push_back(v);
  }
  return inner;
}

Eigen::Vector3d to_eigen(const Kernel::Vector_3& v) { return {v.x(), v.y(), v.z()}; }

/// a torus ((R + r cos v) cos u, (R + r cos v) sin u, r sin v) on a regular grid whose odd rows are
/// shifted by half a cell, so that the triangles are near-equilateral at the tube's centre line.
std::vector<HF::study::Exact_curvature> make_hexagonal_torus(double R, double r, std::size_t nv, Mesh& mesh)
{
  const std::size_t nu = static_cast<std::size_t>(std::lround(std::sqrt(3.0) / 2 * R / r * nv));
  std::vector<Kernel::Point_3> points;
  std::vector<HF::study::Exact_curvature> exact;
  for(std::size_t j = 0; j < nv; ++j)
    for(std::size_t i = 0; i < nu; ++i) {
      const double u = 2 * M_PI * (i + 0.5 * (j % 2)) / nu, v = 2 * M_PI * j / nv;
      points.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
      exact.push_back(HF::study::torus_curvature(R, r, v));
    }
  const auto id = [nu, nv](std::size_t i, std::size_t j) { return (j % nv) * nu + i % nu; };
  std::vector<std::array<std::size_t, 3>> triangles;
  for(std::size_t j = 0; j < nv; ++j)
    for(std::size_t i = 0; i < nu; ++i) {
      if(j % 2 == 0) {
        triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  mesh.clear();
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, mesh);
  return exact;
}

/// exact principal curvatures and directions of the ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 at p:
/// with g = (x/a^2, y/b^2, z/c^2) (half the gradient), N = g/|g| and P = I - N N^T, the shape
/// operator is P diag(1/a^2, 1/b^2, 1/c^2) P / |g| (the Hessian of F/2 over |grad F/2|), positive
/// for the outward normal; its eigenpairs in the tangent plane are (k1, d1), (k2, d2).
struct Ellipsoid_principal {
  double k1, k2;
  Eigen::Vector3d d1;
};

Ellipsoid_principal ellipsoid_principal(double a, double b, double c, const Kernel::Point_3& p)
{
  const Eigen::Vector3d g(p.x() / (a * a), p.y() / (b * b), p.z() / (c * c));
  const Eigen::Vector3d n = g.normalized();
  const Eigen::Matrix3d projection = Eigen::Matrix3d::Identity() - n * n.transpose();
  const Eigen::Matrix3d shape =
    projection * Eigen::Vector3d(1 / (a * a), 1 / (b * b), 1 / (c * c)).asDiagonal() * projection / g.norm();
  // ascending eigenvalues: 0 (along N), k2, k1
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(shape);
  return {solver.eigenvalues()[2], solver.eigenvalues()[1], solver.eigenvectors().col(2)};
}

/// the ellipsoid 1 x 0.75 x 0.5 remeshed to near-equilateral triangles (edge ~0.1) and put back
/// on the surface; a scaled icosphere has fans stretched 2:1, the worst case of ET and TA.
void make_isotropic_ellipsoid(double a, double b, double c, Mesh& mesh)
{
  HF::study::make_ellipsoid(a, b, c, 3, mesh);
  CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(mesh), 0.1, mesh,
                                                     CGAL::parameters::number_of_iterations(5));
  mesh.collect_garbage();
  for(Vertex v : vertices(mesh)) {
    const Kernel::Point_3 p = mesh.point(v);
    const double s = 1 / std::sqrt(p.x() * p.x() / (a * a) + p.y() * p.y() / (b * b) + p.z() * p.z() / (c * c));
    mesh.point(v) = Kernel::Point_3(s * p.x(), s * p.y(), s * p.z());
  }
}

/// per-method tolerances (absolute on the sphere of radius 2; relative elsewhere).
struct Tolerances {
  // sphere, levels 2, 3, 4
  std::array<double, 3> sphere_mean_median, sphere_mean_p95, sphere_gauss_median, sphere_gauss_p95;
  double sphere_convergence;  // error(level 2) / error(level 4) of the median (PF, SO) or p95 (ET, TA) of H
  // hexagonal torus 111 x 32: median relative H error
  double torus_mean_median;
  // isotropic ellipsoid: relative k1, k2 errors and d1 angle (degrees) at anisotropic vertices
  double k1_median, k1_p95, k2_median, k2_p95, angle_median, angle_p95;
};

Tolerances tolerances(Method m)
{
  switch(m) {
  case Method::et:
    // sphere: H med 4.7e-5/5.5e-5/2.4e-5, p95 1.5e-3/2.0e-3/5.5e-4; K med 2e-5, p95 <= 9.2e-4
    // torus H 5.0 %; ellipsoid k1 3.3 %/11.5 %, k2 5.7 %/19 %
    return {{2e-4, 2e-4, 1e-4}, {4e-3, 4e-3, 1.5e-3}, {1e-4, 1e-4, 1e-4}, {2e-3, 2e-3, 1e-3}, 1.5,
            0.08, 0.06, 0.2, 0.1, 0.3, 0, 0};
  case Method::ta:
    // sphere: H med 3e-5/2e-5/4e-6, p95 3.8e-4/6.2e-4/2e-4; K med 1.8e-4/1.9e-4/2.5e-4 and p95
    // <= 5.5e-4 at every level: K = H^2 - (k1 - k2)^2 / 4 keeps the fan's anisotropy
    // torus H 7.8 %; ellipsoid k1 11.6 %/29 %, k2 16.6 %/41 %, d1 5.9/12.1 deg
    return {{1e-4, 1e-4, 1e-4}, {1.5e-3, 1.5e-3, 1e-3}, {5e-4, 5e-4, 5e-4}, {1.5e-3, 1.5e-3, 1.5e-3}, 1.5,
            0.12, 0.18, 0.45, 0.25, 0.6, 9, 20};
  case Method::pf:
    // sphere: H and K med 1.2e-2/2.9e-3/7.3e-4, p95 1.2e-2/3.1e-3/7.7e-4 (the sphere is not a
    // paraboloid: O(h^2)); torus H 1.0 %; ellipsoid k1 1.0 %/5.1 %, k2 1.4 %/7.6 %, d1 0.84/3.7 deg
    return {{2e-2, 5e-3, 1.25e-3}, {2e-2, 5e-3, 1.25e-3}, {2e-2, 5e-3, 1.25e-3}, {2e-2, 5e-3, 1.25e-3}, 8,
            0.02, 0.02, 0.1, 0.03, 0.12, 1.5, 6};
  case Method::so:
    // sphere: H and K med 3.8e-3/9.7e-4/2.5e-4 (O(h^2)); p95 6.8e-2/1.2e-3/7.2e-4, at level 2
    // the 12 valence-5 vertices are 7 % of 162; torus H 0.08 %; ellipsoid k1 2.3 %/12.4 %,
    // k2 7.4 %/45 %, d1 1.9/11.6 deg
    return {{6e-3, 1.5e-3, 4e-4}, {0.1, 2e-3, 1.2e-3}, {6e-3, 1.5e-3, 4e-4}, {0.11, 2e-3, 1.2e-3}, 8,
            0.003, 0.04, 0.2, 0.12, 0.65, 3, 18};
  }
  return {};
}

class TensorCurvatures : public ::testing::TestWithParam<Method> {};

TEST_P(TensorCurvatures, SphereMeanAndGaussianCurvatureConverge)
{
  const Method m = GetParam();
  const Tolerances tol = tolerances(m);
  std::array<double, 3> mean_median{}, mean_p95{};
  for(unsigned level = 2; level <= 4; ++level) {
    Mesh mesh;
    HF::study::make_icosphere(2.0, level, mesh);
    Estimate_map map = estimate_map(mesh);
    const auto report = estimate(m, mesh, map);
    ASSERT_EQ(report.n_valid(), num_vertices(mesh));
    std::vector<double> mean_errors, gauss_errors;
    for(Vertex v : vertices(mesh)) {
      EXPECT_GE(map[v].k1, map[v].k2);
      mean_errors.push_back(std::abs(map[v].mean - 0.5));
      gauss_errors.push_back(std::abs(map[v].gauss - 0.25));
    }
    const Errors mean = summarize(mean_errors), gauss = summarize(gauss_errors);
    const std::size_t i = level - 2;
    SCOPED_TRACE("level " + std::to_string(level));
    EXPECT_LE(mean.median, tol.sphere_mean_median[i]);
    EXPECT_LE(mean.p95, tol.sphere_mean_p95[i]);
    EXPECT_LE(gauss.median, tol.sphere_gauss_median[i]);
    EXPECT_LE(gauss.p95, tol.sphere_gauss_p95[i]);
    mean_median[i] = mean.median;
    mean_p95[i] = mean.p95;
  }
  // PF and SO: O(h^2), so ~16 over two levels; ET and TA: their worst (p95) vertices improve
  const bool second_order = m == Method::pf || m == Method::so;
  const double level2 = second_order ? mean_median[0] : mean_p95[0];
  const double level4 = second_order ? mean_median[2] : mean_p95[2];
  EXPECT_GE(level2 / level4, tol.sphere_convergence);
}

TEST_P(TensorCurvatures, TorusGaussianCurvatureSignAndMeanCurvature)
{
  const Method m = GetParam();
  Mesh mesh;
  const auto exact = make_hexagonal_torus(2.0, 0.5, 32, mesh);
  Estimate_map map = estimate_map(mesh);
  ASSERT_EQ(estimate(m, mesh, map).n_valid(), num_vertices(mesh));
  std::vector<double> mean_errors;
  std::size_t outside = 0, inside = 0;
  for(Vertex v : vertices(mesh)) {
    const auto& x = exact[v.idx()];
    mean_errors.push_back(std::abs(map[v].mean - x.mean) / std::abs(x.mean));
    // away from the circles K = 0 (|K| ranges over [0, 1.33]), where any sign is within error
    if(x.gauss > 0.3) {
      ++outside;
      EXPECT_GT(map[v].gauss, 0) << "outer vertex " << v.idx();
    } else if(x.gauss < -0.3) {
      ++inside;
      EXPECT_LT(map[v].gauss, 0) << "inner vertex " << v.idx();
    }
  }
  EXPECT_GT(outside, 1000u);
  EXPECT_GT(inside, 500u);
  EXPECT_LE(percentile(mean_errors, 50), tolerances(m).torus_mean_median);
}

TEST_P(TensorCurvatures, EllipsoidPrincipalCurvaturesAndDirections)
{
  const Method m = GetParam();
  const Tolerances tol = tolerances(m);
  const double a = 1, b = 0.75, c = 0.5;
  Mesh mesh;
  make_isotropic_ellipsoid(a, b, c, mesh);
  Estimate_map map = estimate_map(mesh);
  ASSERT_EQ(estimate(m, mesh, map).n_valid(), num_vertices(mesh));
  std::vector<double> k1_errors, k2_errors, angles;
  for(Vertex v : vertices(mesh)) {
    const Ellipsoid_principal x = ellipsoid_principal(a, b, c, mesh.point(v));
    k1_errors.push_back(std::abs(map[v].k1 - x.k1) / x.k1);
    k2_errors.push_back(std::abs(map[v].k2 - x.k2) / x.k2);
    // the generic vertices: d1 is only defined where k1 and k2 are well apart (4 umbilics)
    if(has_directions(m) && x.k1 - x.k2 > 0.3 * x.k1) {
      ASSERT_TRUE(map[v].flags & HF::has_directions);
      const Eigen::Vector3d d1 = to_eigen(map[v].d1), d2 = to_eigen(map[v].d2);
      EXPECT_NEAR(d1.norm(), 1, 1e-12);
      EXPECT_NEAR(d1.dot(d2), 0, 1e-12);
      angles.push_back(std::acos(std::min(1.0, std::abs(d1.dot(x.d1)))) * 180 / M_PI);
    }
  }
  EXPECT_LE(percentile(k1_errors, 50), tol.k1_median);
  EXPECT_LE(percentile(k1_errors, 95), tol.k1_p95);
  EXPECT_LE(percentile(k2_errors, 50), tol.k2_median);
  EXPECT_LE(percentile(k2_errors, 95), tol.k2_p95);
  if(has_directions(m)) {
    EXPECT_GT(angles.size(), num_vertices(mesh) / 2);
    EXPECT_LE(percentile(angles, 50), tol.angle_median);
    EXPECT_LE(percentile(angles, 95), tol.angle_p95);
  } else {
    EXPECT_TRUE(angles.empty());
  }
}

TEST_P(TensorCurvatures, SaddleHasNegativeGaussianCurvature)
{
  const Method m = GetParam();
  Mesh mesh;
  HF::study::make_height_field_mesh(HF::study::saddle_height_field(), 24, 0.0, 1, mesh);
  Estimate_map map = estimate_map(mesh);
  estimate(m, mesh, map);
  const auto inner = inner_vertices(mesh);
  ASSERT_GT(inner.size(), 400u);
  for(Vertex v : inner) {
    // |k1|, |k2| >= 1/3 everywhere on z = (x^2 - y^2)/2 over [-1, 1]^2 (1/3 at the corners)
    ASSERT_TRUE(map[v].is_valid());
    EXPECT_LT(map[v].gauss, 0) << v.idx();
    EXPECT_GT(map[v].k1, 0) << v.idx();
    EXPECT_LT(map[v].k2, 0) << v.idx();
  }
}

TEST_P(TensorCurvatures, PlaneHasZeroCurvature)
{
  const Method m = GetParam();
  HF::study::Height_field plane{"plane", [](double x, double y) { return 0.3 * x - 0.2 * y + 1; },
                                [](double, double) { return std::array<double, 5>{0.3, -0.2, 0, 0, 0}; }};
  Mesh mesh;
  HF::study::make_height_field_mesh(plane, 16, 0.8, 3, mesh);  // a jittered Delaunay TIN
  Estimate_map map = estimate_map(mesh);
  estimate(m, mesh, map);
  for(Vertex v : inner_vertices(mesh)) {
    ASSERT_TRUE(map[v].is_valid());
    // every edge lies in the plane: only rounding remains, ~1e-16 / edge length (~0.1)
    EXPECT_NEAR(map[v].k1, 0, 1e-12);
    EXPECT_NEAR(map[v].k2, 0, 1e-12);
    EXPECT_NEAR(map[v].mean, 0, 1e-12);
    EXPECT_NEAR(map[v].gauss, 0, 1e-12);
  }
}

TEST_P(TensorCurvatures, RigidMotionLeavesCurvatureUnchanged)
{
  const Method m = GetParam();
  Mesh mesh;
  HF::study::make_ellipsoid(1, 0.75, 0.5, 3, mesh);
  Mesh moved = mesh;
  const Eigen::Matrix3d rotation =
    (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) * Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
  const Eigen::Vector3d shift(3.5, -2, 10);
  for(Vertex v : vertices(moved)) {
    const Kernel::Point_3 p = moved.point(v);
    const Eigen::Vector3d q = rotation * Eigen::Vector3d(p.x(), p.y(), p.z()) + shift;
    moved.point(v) = Kernel::Point_3(q.x(), q.y(), q.z());
  }
  Estimate_map before = estimate_map(mesh), after = estimate_map(moved);
  estimate(m, mesh, before);
  estimate(m, moved, after);
  for(Vertex v : vertices(mesh)) {
    // curvature ~1..4 from coordinates ~10 after the shift: rounding of ~1e-15 relative, amplified
    // by 1/h^2 in the fits
    EXPECT_NEAR(after[v].k1, before[v].k1, 1e-8);
    EXPECT_NEAR(after[v].k2, before[v].k2, 1e-8);
    EXPECT_NEAR(after[v].mean, before[v].mean, 1e-8);
    EXPECT_NEAR(after[v].gauss, before[v].gauss, 1e-8);
    if(has_directions(m) && before[v].k1 - before[v].k2 > 0.1) {
      const Eigen::Vector3d d1 = rotation * to_eigen(before[v].d1);
      EXPECT_NEAR(std::abs(d1.dot(to_eigen(after[v].d1))), 1, 1e-6);
    }
  }
}

TEST_P(TensorCurvatures, ScalingDividesCurvatureByScale)
{
  const Method m = GetParam();
  for(double s : {1e-3, 250.0}) {
    Mesh mesh;
    HF::study::make_ellipsoid(1, 0.75, 0.5, 3, mesh);
    Mesh scaled = mesh;
    for(Vertex v : vertices(scaled)) {
      const Kernel::Point_3 p = scaled.point(v);
      scaled.point(v) = Kernel::Point_3(s * p.x(), s * p.y(), s * p.z());
    }
    Estimate_map base = estimate_map(mesh), map = estimate_map(scaled);
    estimate(m, mesh, base);
    estimate(m, scaled, map);
    for(Vertex v : vertices(mesh)) {
      EXPECT_NEAR(s * map[v].k1, base[v].k1, 1e-9 * std::abs(base[v].k1) + 1e-12);
      EXPECT_NEAR(s * map[v].k2, base[v].k2, 1e-9 * std::abs(base[v].k2) + 1e-12);
      EXPECT_NEAR(s * s * map[v].gauss, base[v].gauss, 1e-9 * std::abs(base[v].gauss) + 1e-12);
    }
  }
}

TEST_P(TensorCurvatures, OpenPatchBorderVerticesHaveBoundaryStatus)
{
  const Method m = GetParam();
  Mesh mesh;
  HF::study::make_height_field_mesh(HF::study::paraboloid_height_field(1, 0.5), 10, 0.0, 1, mesh);
  Estimate_map map = estimate_map(mesh);
  const auto report = estimate(m, mesh, map);
  std::size_t border = 0;
  for(Vertex v : vertices(mesh)) {
    if(CGAL::is_border(v, mesh)) {
      ++border;
      EXPECT_EQ(map[v].status, HF::Estimate_status::boundary);
      EXPECT_TRUE(std::isnan(map[v].k1) && std::isnan(map[v].k2));
      EXPECT_TRUE(std::isnan(map[v].mean) && std::isnan(map[v].gauss));
    } else {
      EXPECT_TRUE(map[v].is_valid());
    }
  }
  EXPECT_EQ(border, 40u);
  EXPECT_EQ(report.count(HF::Estimate_status::boundary), border);
  EXPECT_EQ(report.n_valid(), num_vertices(mesh) - border);
  EXPECT_EQ(report.n_vertices, num_vertices(mesh));
}

TEST_P(TensorCurvatures, ZeroAreaFaceGivesNoNanOnValidVertices)
{
  const Method m = GetParam();
  Mesh mesh;
  HF::study::make_height_field_mesh(HF::study::paraboloid_height_field(1, 0.5), 8, 0.0, 1, mesh);
  // an interior face whose third corner is moved onto the midpoint of the other two: zero area
  Mesh::Face_index flat;
  for(auto f : faces(mesh)) {
    bool interior = true;
    for(Vertex v : CGAL::vertices_around_face(halfedge(f, mesh), mesh)) interior = interior && !CGAL::is_border(v, mesh);
    if(interior) { flat = f; break; }
  }
  ASSERT_NE(flat, Mesh::null_face());
  const auto h = halfedge(flat, mesh);
  const Vertex a = source(h, mesh), b = target(h, mesh), c = target(next(h, mesh), mesh);
  mesh.point(c) = CGAL::midpoint(mesh.point(a), mesh.point(b));
  Estimate_map map = estimate_map(mesh);
  const auto report = estimate(m, mesh, map);
  for(Vertex v : {a, b, c}) EXPECT_EQ(map[v].status, HF::Estimate_status::degenerate_neighborhood);
  std::size_t total = 0;
  for(std::size_t s = 0; s < HF::number_of_estimate_statuses; ++s) total += report.per_status[s];
  EXPECT_EQ(total, num_vertices(mesh));
  EXPECT_EQ(report.count(HF::Estimate_status::degenerate_neighborhood), 3u);
  for(Vertex v : vertices(mesh)) {
    if(!map[v].is_valid()) continue;
    EXPECT_TRUE(std::isfinite(map[v].k1) && std::isfinite(map[v].k2)) << v.idx();
    EXPECT_TRUE(std::isfinite(map[v].mean) && std::isfinite(map[v].gauss)) << v.idx();
  }
}

TEST_P(TensorCurvatures, SingleVertexEstimateEqualsMeshEstimate)
{
  const Method m = GetParam();
  Mesh mesh;
  HF::study::make_ellipsoid(1, 0.75, 0.5, 2, mesh);
  Estimate_map map = estimate_map(mesh);
  estimate(m, mesh, map);
  for(Vertex v : vertices(mesh)) {
    const Estimate single = estimate_at(m, v, mesh);
    EXPECT_EQ(single.status, map[v].status);
    EXPECT_DOUBLE_EQ(single.k1, map[v].k1);
    EXPECT_DOUBLE_EQ(single.k2, map[v].k2);
    EXPECT_EQ(single.flags, map[v].flags);
  }
}

TEST_P(TensorCurvatures, GivenNormalMapOrientsTheSign)
{
  const Method m = GetParam();
  Mesh mesh;
  HF::study::make_icosphere(2.0, 2, mesh);
  auto inward = mesh.add_property_map<Vertex, Kernel::Vector_3>("v:inward").first;
  for(Vertex v : vertices(mesh)) inward[v] = CGAL::ORIGIN - mesh.point(v);
  Estimate_map outward_map = estimate_map(mesh);
  auto inward_map = mesh.add_property_map<Vertex, Estimate>("v:test_inward").first;
  estimate(m, mesh, outward_map);
  estimate(m, mesh, inward_map, CGAL::parameters::vertex_normal_map(inward));
  for(Vertex v : vertices(mesh)) {
    // the area-weighted normal is ~radial, so reversing it negates H and keeps K; k1 <-> -k2 only
    // where they are native (ET derives them through a square root that amplifies 1e-3 to 5e-2)
    EXPECT_NEAR(inward_map[v].mean, -outward_map[v].mean, 1e-2);
    EXPECT_NEAR(inward_map[v].gauss, outward_map[v].gauss, 1e-2);
    if(m != Method::et) {
      EXPECT_NEAR(inward_map[v].k1, -outward_map[v].k2, 1e-2);
    }
    EXPECT_LT(inward_map[v].mean, 0);
  }
}

TEST_P(TensorCurvatures, SimpleCartesianKernelGivesSameEstimate)
{
  using Sc_kernel = CGAL::Simple_cartesian<double>;
  using Sc_mesh = CGAL::Surface_mesh<Sc_kernel::Point_3>;
  const Method m = GetParam();
  Mesh mesh;
  HF::study::make_icosphere(2.0, 2, mesh);
  Sc_mesh copy;
  HF::study::make_icosphere(2.0, 2, copy);
  Estimate_map map = estimate_map(mesh);
  auto copy_map = copy.add_property_map<Sc_mesh::Vertex_index, HF::Curvature_estimate<Sc_kernel>>("v:c").first;
  estimate(m, mesh, map);
  estimate(m, copy, copy_map);
  for(Vertex v : vertices(mesh)) EXPECT_NEAR(copy_map[Sc_mesh::Vertex_index(v.idx())].mean, map[v].mean, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(SeedMethods, TensorCurvatures,
                         ::testing::Values(Method::et, Method::ta, Method::pf, Method::so),
                         [](const ::testing::TestParamInfo<Method>& info) { return method_name(info.param); });

/// a valence-4 vertex with its neighbours on the axes: the xy column of the 1-ring fit is zero.
Vertex make_axis_diamond(Mesh& mesh, double a, double b, double c)
{
  const auto height = [=](double x, double y) { return -(a * x * x + b * x * y + c * y * y); };
  const double h = 0.1;
  std::vector<Kernel::Point_3> points{{0, 0, 0}};
  for(auto [x, y] : std::vector<std::pair<double, double>>{{h, 0}, {0, h}, {-h, 0}, {0, -h}, {h, h}, {-h, h}, {-h, -h}, {h, -h}})
    points.emplace_back(x, y, height(x, y));
  const std::vector<std::array<std::size_t, 3>> triangles{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1},
                                                          {1, 5, 2}, {2, 6, 3}, {3, 7, 4}, {4, 8, 1}};
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, mesh);
  return Vertex(0);
}

TEST(ParaboloidFittingCurvatures, SingularOneRingGrowsToTwoRing)
{
  // z = -(a x^2 + b xy + c y^2): the fan is centrally symmetric, so the area-weighted normal is
  // exactly +z and the 2-ring fit (8 samples of the quadric itself) recovers a, b, c exactly
  const double a = 0.8, b = 0.3, c = 0.2;
  Mesh mesh;
  const Vertex centre = make_axis_diamond(mesh, a, b, c);
  ASSERT_FALSE(CGAL::is_border(centre, mesh));
  ASSERT_EQ(degree(centre, mesh), 4u);
  const Estimate e = HF::paraboloid_fitting_curvatures_at(centre, mesh);
  ASSERT_EQ(e.status, HF::Estimate_status::ok);
  EXPECT_TRUE(e.flags & HF::grown_neighborhood);
  EXPECT_NEAR(e.mean, a + c, 1e-12);
  EXPECT_NEAR(e.gauss, 4 * a * c - b * b, 1e-12);

  HF::Paraboloid_fitting_options one_ring_only;
  one_ring_only.grow_to_two_ring = false;
  const Estimate failed = HF::paraboloid_fitting_curvatures_at(centre, mesh, one_ring_only);
  EXPECT_EQ(failed.status, HF::Estimate_status::ill_conditioned);
  EXPECT_TRUE(std::isnan(failed.k1) && std::isnan(failed.mean));
}

TEST(ParaboloidFittingCurvatures, InvalidOptionThrows)
{
  Mesh mesh;
  HF::study::make_icosphere(1.0, 1, mesh);
  Estimate_map map = estimate_map(mesh);
  HF::Paraboloid_fitting_options options;
  options.min_reciprocal_condition = -1;
  EXPECT_THROW(HF::compute_paraboloid_fitting_curvatures(mesh, map, options), HF::Invalid_input);
}

TEST(WatanabeBelyaevCurvatures, LiteralTwoPiWeightsAreBiasedOnCurvedVertices)
{
  // with 1/(2 pi) the weights sum to (2 pi - deficit)/(2 pi) < 1 on a sphere, which scales H down
  // by ~K A/(2 pi) and breaks K = 3 H^2 - 2 <kappa^2>; normalising by the angle sum removes that
  Mesh mesh;
  HF::study::make_icosphere(2.0, 1, mesh);
  Estimate_map map = estimate_map(mesh);
  HF::Watanabe_belyaev_options literal;
  literal.normalize_angle_weights = false;
  HF::compute_watanabe_belyaev_curvatures(mesh, map, literal);
  std::vector<double> literal_errors;
  for(Vertex v : vertices(mesh)) literal_errors.push_back(std::abs(map[v].gauss - 0.25));
  HF::compute_watanabe_belyaev_curvatures(mesh, map);
  std::vector<double> normalized_errors;
  for(Vertex v : vertices(mesh)) normalized_errors.push_back(std::abs(map[v].gauss - 0.25));
  EXPECT_LT(4 * percentile(normalized_errors, 50), percentile(literal_errors, 50));
}

TEST(TensorCurvaturesRegistry, SeedMethodsRunByNameAndRejectUnknownKeys)
{
  Mesh mesh;
  HF::study::make_icosphere(2.0, 2, mesh);
  Estimate_map map = estimate_map(mesh);
  for(const char* name : {"et", "ta", "pf", "so", "taubin", "paraboloid"}) {
    SCOPED_TRACE(name);
    const auto report = HF::run_estimator(name, mesh, map);
    EXPECT_EQ(report.n_valid(), num_vertices(mesh));
    // vertex 0 is an icosahedron corner, valence 5, where SO is 14 % off: use the last vertex
    // (valence 6), where all four are within 2.5 % at level 2
    EXPECT_NEAR(map[Vertex(num_vertices(mesh) - 1)].mean, 0.5, 0.0125);
    EXPECT_THROW(HF::run_estimator(name, mesh, map, {{"no_such_key", "1"}}), HF::Invalid_input);
  }
  EXPECT_NO_THROW(HF::run_estimator("pf", mesh, map, {{"grow_to_two_ring", "false"}, {"min_reciprocal_condition", "1e-6"}}));
  EXPECT_NO_THROW(HF::run_estimator("et", mesh, map, {{"normalize_angle_weights", "false"}}));
  EXPECT_THROW(HF::run_estimator("pf", mesh, map, {{"min_reciprocal_condition", "-2"}}), HF::Invalid_input);
  const HF::Estimator_info* ta = HF::find_estimator("ta");
  ASSERT_NE(ta, nullptr);
  EXPECT_TRUE(ta->capabilities & HF::provides_directions);
  EXPECT_FALSE(HF::find_estimator("et")->capabilities & HF::provides_directions);
}

} // namespace
