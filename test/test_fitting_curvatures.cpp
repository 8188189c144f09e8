// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
// Tests of the fitting estimators: k-ring neighbourhoods, jet fitting (CGAL Monge), the seed's
// weighted MLS and the interpolated corrected curvature measures.

#include <CGAL_Head_features/neighborhoods.h>  // first: the header must compile on its own
#include <CGAL_Head_features/curvature/corrected_curvatures.h>
#include <CGAL_Head_features/curvature/jet_fitting_curvatures.h>
#include <CGAL_Head_features/curvature/weighted_mls_curvatures.h>
#include "estimator_registry.h"
#include <CGAL_Head_features/curvature/internal/scale_selection.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <sstream>
#include <tuple>
#include <vector>

namespace HF = CGAL_Head_features;
namespace study = CGAL_Head_features::study;

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using V = Mesh::Vertex_index;
using Estimate = HF::Curvature_estimate<K>;
using Exact = std::vector<study::Exact_curvature>;
using Runner = std::function<HF::Estimation_report(const Mesh&, Mesh::Property_map<V, Estimate>)>;

/// the estimates of `run` on `mesh`, indexed by vertex index.
std::vector<Estimate> estimate(const Mesh& mesh, const Runner& run, HF::Estimation_report* report = nullptr)
{
  Mesh copy = mesh;  // the map lives on a copy: the input stays untouched
  auto map = copy.add_property_map<V, Estimate>("v:test_estimate").first;
  const HF::Estimation_report r = run(copy, map);
  if(report) *report = r;
  std::vector<Estimate> out(copy.num_vertices());
  for(V v : copy.vertices()) out[v.idx()] = map[v];
  return out;
}

Runner jet(unsigned rings, unsigned degree, unsigned threads = 1)
{
  return [=](const Mesh& m, auto map) {
    HF::Jet_fitting_options o;
    o.rings = rings;
    o.degree_fitting = degree;
    o.threads = threads;
    return HF::compute_jet_fitting_curvatures(m, map, o);
  };
}

/// the seed's MLS: a Gaussian of one mean edge (`edge_bandwidth`) on the given ring
Runner mls(unsigned rings, unsigned degree, unsigned threads = 1)
{
  return [=](const Mesh& m, auto map) {
    HF::Weighted_mls_options o;
    o.rings = rings;
    o.edge_bandwidth = true;
    o.degree = degree;
    o.threads = threads;
    return HF::compute_weighted_mls_curvatures(m, map, o);
  };
}

Runner icc(double ball_radius_factor = 1.0, unsigned threads = 1)
{
  return [=](const Mesh& m, auto map) {
    HF::Corrected_curvature_options o;
    o.ball_radius_factor = ball_radius_factor;
    o.threads = threads;
    return HF::compute_corrected_curvatures(m, map, o);
  };
}

/// vertices away from the border: not on it and not in the 1-ring of a border vertex (the
/// exclusion rule of the accuracy bar).
std::vector<bool> interior_mask(const Mesh& m)
{
  std::vector<bool> keep(m.num_vertices(), true);
  for(V v : m.vertices())
    if(m.is_border(v)) {
      keep[v.idx()] = false;
      for(V w : CGAL::vertices_around_target(v, m)) keep[w.idx()] = false;
    }
  return keep;
}

std::vector<bool> all_vertices(const Mesh& m) { return std::vector<bool>(m.num_vertices(), true); }

struct L1_errors {
  double gauss = 0, mean = 0;
  std::size_t invalid = 0;
};

/// sum |est - true| / sum |true| over the masked vertices; invalid vertices are counted apart.
L1_errors normalised_l1(const std::vector<Estimate>& est, const Exact& exact, const std::vector<bool>& mask)
{
  double ek = 0, tk = 0, eh = 0, th = 0;
  L1_errors r;
  for(std::size_t i = 0; i < est.size(); ++i) {
    if(!mask[i]) continue;
    if(!est[i].is_valid()) {
      ++r.invalid;
      continue;
    }
    ek += std::abs(est[i].gauss - exact[i].gauss);
    tk += std::abs(exact[i].gauss);
    eh += std::abs(est[i].mean - exact[i].mean);
    th += std::abs(exact[i].mean);
  }
  r.gauss = ek / tk;
  r.mean = eh / th;
  return r;
}

double percentile(std::vector<double> values, double q)
{
  if(values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, std::size_t(q * double(values.size() - 1) + 0.5))];
}

/// every ok estimate is finite, and every non-ok one is NaN (the result-type contract).
void expect_nan_only_where_not_ok(const std::vector<Estimate>& est)
{
  for(const Estimate& e : est) {
    if(e.is_valid()) {
      ASSERT_TRUE(std::isfinite(e.k1) && std::isfinite(e.k2) && std::isfinite(e.mean) && std::isfinite(e.gauss));
      ASSERT_GE(e.k1, e.k2);
    } else {
      ASSERT_TRUE(std::isnan(e.mean) && std::isnan(e.gauss));
    }
  }
}

Mesh grid_mesh(std::size_t n, const std::function<double(double, double)>& f)
{
  Mesh m;
  study::make_height_field_mesh(study::Height_field{"f", f, [](double, double) { return std::array<double, 5>{}; }},
                                n, 0.0, 1, m);
  return m;
}

// ------------------------------------------------------------------------------------------------
// neighbourhoods

TEST(Neighborhoods, KRingMatchesBreadthFirstDistances)
{
  Mesh m;
  study::make_height_field_mesh(study::saddle_height_field(), 12, 1.0, 3, m);  // irregular TIN
  // brute force: all-pairs graph distances by plain BFS
  HF::Ring_scratch<Mesh> scratch(m);
  std::vector<V> ring;
  for(V source : m.vertices()) {
    std::vector<int> dist(m.num_vertices(), -1);
    std::queue<V> queue;
    dist[source.idx()] = 0;
    queue.push(source);
    while(!queue.empty()) {
      V v = queue.front();
      queue.pop();
      for(V w : CGAL::vertices_around_target(v, m))
        if(dist[w.idx()] < 0) { dist[w.idx()] = dist[v.idx()] + 1; queue.push(w); }
    }
    for(unsigned k = 1; k <= 3; ++k) {
      HF::k_ring_vertices(source, m, k, ring, scratch);
      std::set<std::size_t> expected, got;
      for(V v : m.vertices())
        if(dist[v.idx()] >= 0 && dist[v.idx()] <= int(k)) expected.insert(v.idx());
      for(V v : ring) got.insert(v.idx());
      ASSERT_EQ(got, expected) << "k = " << k;
      ASSERT_EQ(got.size(), ring.size()) << "no duplicates";
      ASSERT_EQ(ring.front(), source);
      // ring order: distances never decrease along the output
      for(std::size_t i = 1; i < ring.size(); ++i) ASSERT_LE(dist[ring[i - 1].idx()], dist[ring[i].idx()]);
    }
  }
  // the one-off overload (no per-vertex stamps) gives the same rings
  std::vector<V> again;
  const V v0 = *m.vertices().begin();
  HF::k_ring_vertices(v0, m, 2, ring, scratch);
  HF::k_ring_vertices(v0, m, 2, again);
  EXPECT_EQ(ring, again);
}

TEST(Neighborhoods, CollectRingsUntilStopsAtFirstRingWithEnoughPoints)
{
  const Mesh m = grid_mesh(10, [](double, double) { return 0.0; });
  HF::Ring_scratch<Mesh> scratch(m);
  std::vector<V> ring;
  // an interior vertex of the regular grid has 7, 19, 37 vertices in its 1-, 2-, 3-ring
  V centre;
  for(V v : m.vertices())
    if(std::abs(m.point(v).x()) < 1e-9 && std::abs(m.point(v).y()) < 1e-9) centre = v;
  EXPECT_EQ(HF::collect_rings_until(centre, m, 8, 6, ring, scratch), 2u);
  EXPECT_EQ(ring.size(), 19u);
  EXPECT_EQ(HF::collect_rings_until(centre, m, 20, 6, ring, scratch), 3u);
  EXPECT_EQ(ring.size(), 37u);
  EXPECT_EQ(HF::collect_rings_until(centre, m, 1000, 2, ring, scratch), 2u) << "max_k caps the growth";
  EXPECT_EQ(HF::collect_rings_until(centre, m, 1, 6, ring, scratch, 3), 3u) << "min_k is honoured";
  EXPECT_EQ(scratch.ring_sizes(), (std::vector<std::size_t>{1, 6, 12, 18}));
  // a component smaller than the ring: growth stops when nothing is left
  Mesh tetra;
  CGAL::make_tetrahedron(K::Point_3(0, 0, 0), K::Point_3(1, 0, 0), K::Point_3(0, 1, 0), K::Point_3(0, 0, 1), tetra);
  EXPECT_EQ(HF::collect_rings_until(*tetra.vertices().begin(), tetra, 100, 6, ring), 1u);
  EXPECT_EQ(ring.size(), 4u);
}

// ------------------------------------------------------------------------------------------------
// sign convention and sphere accuracy

TEST(JetFittingCurvatures, SphereIsConvexPositiveAndAccurateAtDegreeFour)
{
  Mesh m;
  const Exact exact = study::make_icosphere(2.0, 3, m);  // 642 vertices exactly on the sphere
  for(unsigned rings : {2u, 3u}) {
    for(unsigned degree : {2u, 4u}) {
      const auto est = estimate(m, jet(rings, degree));
      std::vector<double> err;
      for(const Estimate& e : est) {
        ASSERT_TRUE(e.is_valid());
        ASSERT_GT(e.k2, 0) << "convex is positive with outward normals";
        err.push_back(std::max(std::abs(e.k1 - 0.5), std::abs(e.k2 - 0.5)) / 0.5);
      }
      // Facts §2: d = 2 leaves the quartic terms of the sphere in the fit, d = 4 captures them and
      // leaves the sixth-order remainder; both grow with the ring radius (h/R ~ 0.13 at level 3:
      // measured 2.8e-2 / 6.1e-2 for d = 2, 8.5e-4 / 4.2e-3 for d = 4 on the 2- / 3-ring)
      const double bound = degree == 2 ? (rings == 2 ? 4e-2 : 8e-2) : (rings == 2 ? 1.5e-3 : 6e-3);
      std::printf("[ measured ] jet sphere rings %u degree %u: median %.3g, p95 %.3g\n", rings, degree,
                  percentile(err, 0.5), percentile(err, 0.95));
      EXPECT_LT(percentile(err, 0.5), bound) << "rings " << rings << " degree " << degree;
      EXPECT_LT(percentile(err, 0.95), 1.5 * bound) << "rings " << rings << " degree " << degree;
    }
  }
}

TEST(WeightedMlsCurvatures, SphereIsConvexPositive)
{
  Mesh m;
  study::make_icosphere(2.0, 3, m);
  for(unsigned degree : {3u, 4u}) {
    const auto est = estimate(m, mls(3, degree));
    std::vector<double> err;
    for(const Estimate& e : est) {
      ASSERT_TRUE(e.is_valid());
      ASSERT_GT(e.k2, 0);
      err.push_back(std::abs(e.mean - 0.5) / 0.5);
    }
    // the cubic cannot hold the sphere's quartic terms, which alias into its quadratic part
    // at O(h^2) (h ~ 0.13 R here); the quartic fit leaves O(h^4). Measured 2.4e-2 and 1.05e-3
    std::printf("[ measured ] mls sphere degree %u: median %.3g\n", degree, percentile(err, 0.5));
    EXPECT_LT(percentile(err, 0.5), degree == 3 ? 4e-2 : 2e-3) << degree;
  }
}

TEST(WeightedMlsCurvatures, CubicHeightFieldIsReproducedExactly)
{
  // p(x, y) lies in the fitted space when the reference plane is z = 0, so the weighted fit is
  // exact whatever the weights: seed 000 §3.1.2 with the full Monge-patch formulas, not the
  // small-slope approximation (|grad p| reaches 1 here)
  const study::Height_field cubic{
    "cubic", [](double x, double y) { return 0.3 * x * x * x - 0.2 * x * x * y + 0.4 * x * y + 0.25 * y * y + 0.5 * x; },
    [](double x, double y) {
      return std::array<double, 5>{0.9 * x * x - 0.4 * x * y + 0.4 * y + 0.5, -0.2 * x * x + 0.4 * x + 0.5 * y,
                                   1.8 * x - 0.4 * y, -0.4 * x + 0.4, 0.5};
    }};
  Mesh m;
  const Exact exact = study::make_height_field_mesh(cubic, 16, 1.0, 7, m);
  auto normals = m.add_property_map<V, K::Vector_3>("v:up", K::Vector_3(0, 0, 1)).first;
  auto map = m.add_property_map<V, Estimate>("v:est").first;
  HF::compute_weighted_mls_curvatures(m, map, {}, CGAL::parameters::vertex_normal_map(normals));
  for(V v : m.vertices()) {
    ASSERT_TRUE(map[v].is_valid());
    const auto& x = exact[v.idx()];
    // only rounding remains; the normal equations square the design matrix's condition number
    // (~1e4 for a 3-ring cubic), so ~1e-8 relative is the expected residue (6e-8 measured)
    EXPECT_NEAR(map[v].k1, x.k1, 1e-6 * (1 + std::abs(x.k1)));
    EXPECT_NEAR(map[v].k2, x.k2, 1e-6 * (1 + std::abs(x.k2)));
  }
}

// ------------------------------------------------------------------------------------------------
// accuracy bar: jittered and regular torus, jittered TINs

// the bar (libigl quadric fit, 65,536 vertices): torus K 9.5e-3 / H 2.6e-3
TEST(FittingCurvatures, JitteredTorusBeatsTheAccuracyBar)
{
  // the bar's own mesh: 256 x 256 parameter grid, every vertex jittered by up to +-0.35 cell
  Mesh m;
  const Exact exact = study::make_torus(2.0, 0.5, 256, 256, 0.7, 1, m);
  ASSERT_EQ(m.number_of_vertices(), 65536u);
  const auto mask = all_vertices(m);  // closed: every vertex is interior
  // our best estimator: the quartic weighted MLS on the 2-ring. Measured K 1.1e-5, H 1.0e-5:
  // it meets the aim (2e-3 / 6e-4) with a margin of 50x, asserted here with 3x slack
  const L1_errors best = normalised_l1(estimate(m, mls(2, 4)), exact, mask);
  EXPECT_EQ(best.invalid, 0u);
  EXPECT_LT(best.gauss, 3.3e-5);
  EXPECT_LT(best.mean, 3.2e-5);
  // the seed's configuration (cubic, 3-ring) and CGAL's jet with its defaults (d = 3, 3-ring)
  // are order-2 methods; they still pass libigl's bar (9.5e-3 / 2.6e-3) on this mesh
  const L1_errors seed = normalised_l1(estimate(m, mls(3, 3)), exact, mask);
  EXPECT_LT(seed.gauss, 9.5e-3);
  EXPECT_LT(seed.mean, 2.6e-3);
  const L1_errors cgal = normalised_l1(estimate(m, jet(2, 4)), exact, mask);
  EXPECT_LT(cgal.gauss, 9.5e-3);
  EXPECT_LT(cgal.mean, 2.6e-3);
  // corrected curvature measures with 2-ring quadric-jet normals (issue 3: 1.8e-3 / 5.2e-4 measured
  // by the author with a CGAL 6-like integration)
  const L1_errors corrected = normalised_l1(estimate(m, icc()), exact, mask);
  std::printf("[ measured ] torus 65k L1 K/H: mls4 %.3g %.3g, mls3 %.3g %.3g, jet4 %.3g %.3g, icc %.3g %.3g\n",
              best.gauss, best.mean, seed.gauss, seed.mean, cgal.gauss, cgal.mean, corrected.gauss, corrected.mean);
  EXPECT_LT(corrected.gauss, 6e-3);
  EXPECT_LT(corrected.mean, 1.5e-3);
}

TEST(FittingCurvatures, RegularTorusConverges)
{
  // observed order of convergence = log2(e(n) / e(2n)) when the edge length halves
  std::map<std::string, std::array<L1_errors, 2>> errors;
  for(int level = 0; level < 2; ++level) {
    Mesh m;
    const std::size_t n = 32u << level;
    const Exact exact = study::make_torus(2.0, 0.5, n, n, 0.0, 1, m);
    const auto mask = all_vertices(m);
    errors["mls4"][level] = normalised_l1(estimate(m, mls(2, 4)), exact, mask);
    errors["mls3"][level] = normalised_l1(estimate(m, mls(3, 3)), exact, mask);
    errors["jet3"][level] = normalised_l1(estimate(m, jet(2, 3)), exact, mask);
  }
  const auto order = [](double coarse, double fine) { return std::log2(coarse / fine); };
  for(const auto& [name, e] : errors)
    std::printf("[ measured ] regular torus %s: K %.3g -> %.3g, H %.3g -> %.3g\n", name.c_str(), e[0].gauss,
                e[1].gauss, e[0].mean, e[1].mean);
  // a degree-d fit leaves O(h^(d-1)) in the curvature: order >= 2 for cubics (0.2 below, for the
  // pre-asymptotic ring), >= 3 for quartics (on the regular grid symmetric rings give more)
  EXPECT_GT(order(errors["mls3"][0].gauss, errors["mls3"][1].gauss), 1.8);
  EXPECT_GT(order(errors["mls3"][0].mean, errors["mls3"][1].mean), 1.8);
  EXPECT_GT(order(errors["jet3"][0].gauss, errors["jet3"][1].gauss), 1.8);
  EXPECT_GT(order(errors["jet3"][0].mean, errors["jet3"][1].mean), 1.8);
  EXPECT_GT(order(errors["mls4"][0].gauss, errors["mls4"][1].gauss), 2.8);
  EXPECT_GT(order(errors["mls4"][0].mean, errors["mls4"][1].mean), 2.8);
  // the issue: "on regular meshes keep order 2 and about 1e-4" (64 x 64 here, 4,096 vertices)
  EXPECT_LT(errors["mls4"][1].gauss, 1e-3);
  EXPECT_LT(errors["mls4"][1].mean, 3e-4);
}

TEST(FittingCurvatures, JitteredTinsBeatTheAccuracyBar)
{
  // the bar's meshes: 65,536 jittered samples over [-1, 1]^2, 2.5D Delaunay; boundary vertices and
  // their 1-ring excluded. libigl: Franke 3.7e-2 / 2.2e-2, four Gaussians 4.4e-2 / 2.2e-2
  struct Case { study::Height_field field; double bar_k, bar_h, best_k, best_h; };
  for(const Case& c : {Case{study::franke_height_field(), 3.7e-2, 2.2e-2, 1.5e-4, 1.2e-4},
                       Case{study::gaussian_hills_height_field(), 4.4e-2, 2.2e-2, 2.5e-5, 4e-5}}) {
    Mesh m;
    const Exact exact = study::make_height_field_mesh(c.field, 256, 1.0, 1, m);
    ASSERT_EQ(m.number_of_vertices(), 65536u);
    const auto mask = interior_mask(m);
    const auto best_est = estimate(m, mls(2, 4));
    const L1_errors best = normalised_l1(best_est, exact, mask);
    EXPECT_LE(best.invalid, 2u) << c.field.name;
    EXPECT_LT(best.gauss, c.best_k) << c.field.name;
    EXPECT_LT(best.mean, c.best_h) << c.field.name;
    const L1_errors seed = normalised_l1(estimate(m, mls(3, 3)), exact, mask);
    std::printf("[ measured ] %s TIN 65k L1 K/H: mls4 %.3g %.3g, mls3 %.3g %.3g\n", c.field.name.c_str(), best.gauss,
                best.mean, seed.gauss, seed.mean);
    EXPECT_LT(seed.gauss, c.bar_k) << c.field.name;
    EXPECT_LT(seed.mean, c.bar_h) << c.field.name;
  }
}

// ------------------------------------------------------------------------------------------------
// directions, signs

/// the exact principal directions of the ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1: the tangent
/// eigenvectors of P Hess(F) P / |grad F| (its eigenvalues are k1, k2 >= 0).
std::pair<Eigen::Vector3d, double> ellipsoid_max_direction(double a, double b, double c, const Eigen::Vector3d& p)
{
  const Eigen::Vector3d grad(2 * p.x() / (a * a), 2 * p.y() / (b * b), 2 * p.z() / (c * c));
  const Eigen::Vector3d n = grad.normalized();
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n * n.transpose();
  const Eigen::Matrix3d hess = Eigen::Vector3d(2 / (a * a), 2 / (b * b), 2 / (c * c)).asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(P * hess * P / grad.norm());
  return {solver.eigenvectors().col(2), solver.eigenvalues()(2) - solver.eigenvalues()(1)};
}

TEST(FittingCurvatures, EllipsoidPrincipalDirectionsAgreeModuloSign)
{
  Mesh m;
  const double a = 1, b = 0.75, c = 0.5;
  study::make_ellipsoid(a, b, c, 4, m);  // 2,562 vertices
  for(const auto& [name, run] : std::vector<std::pair<std::string, Runner>>{{"jet", jet(3, 3)}, {"mls", mls(3, 3)},
                                                                            {"mls4", mls(2, 4)}}) {
    const auto est = estimate(m, run);
    std::vector<double> angle_error;
    for(V v : m.vertices()) {
      const auto p = m.point(v);
      const auto [d1, gap] = ellipsoid_max_direction(a, b, c, Eigen::Vector3d(p.x(), p.y(), p.z()));
      if(gap < 0.3) continue;  // near the four umbilics the direction is not defined
      const Estimate& e = est[v.idx()];
      ASSERT_TRUE(e.is_valid());
      ASSERT_TRUE(e.flags & HF::has_directions);
      const Eigen::Vector3d e1(e.d1.x(), e.d1.y(), e.d1.z()), e2(e.d2.x(), e.d2.y(), e.d2.z());
      ASSERT_NEAR(e1.norm(), 1, 1e-9);
      ASSERT_NEAR(e1.dot(e2), 0, 1e-9);
      angle_error.push_back(std::acos(std::min(1.0, std::abs(e1.dot(d1)))));
    }
    ASSERT_GT(angle_error.size(), 1000u);
    std::printf("[ measured ] ellipsoid %s direction error: median %.3g, p95 %.3g rad\n", name.c_str(),
                percentile(angle_error, 0.5), percentile(angle_error, 0.95));
    // a direction error is the curvature error over the gap k1 - k2 (>= 0.3 here)
    EXPECT_LT(percentile(angle_error, 0.5), 0.1) << name;
    EXPECT_LT(percentile(angle_error, 0.95), 0.3) << name;
  }
}

TEST(FittingCurvatures, TorusDirectionsFollowMeridiansAndParallels)
{
  Mesh m;
  study::make_torus(2.0, 0.5, 48, 48, 0.0, 1, m);
  for(const Runner& run : {jet(3, 3), mls(3, 3)}) {
    const auto est = estimate(m, run);
    for(V v : m.vertices()) {
      const auto p = m.point(v);
      // k1 = 1/r along the meridian everywhere, so d2 runs along the parallel (-sin u, cos u, 0)
      const Eigen::Vector3d parallel = Eigen::Vector3d(-p.y(), p.x(), 0).normalized();
      const Estimate& e = est[v.idx()];
      ASSERT_TRUE(e.is_valid());
      EXPECT_GT(std::abs(parallel.dot(Eigen::Vector3d(e.d2.x(), e.d2.y(), e.d2.z()))), 0.995);
    }
  }
}

TEST(FittingCurvatures, SaddleSignsAgree)
{
  Mesh m;
  const Exact exact = study::make_height_field_mesh(study::saddle_height_field(), 24, 1.0, 5, m);
  const auto mask = interior_mask(m);
  // K = -1/(1 + x^2 + y^2)^2 <= -1/9 on [-1, 1]^2, so the signs are decided by a wide margin. The
  // value tolerances are per method on the 95th percentile (not the max: irregular Delaunay vertices
  // next to the excluded border ring are legitimately worse) of this coarse (24 x 24) TIN
  for(const auto& [name, run, tolerance, min_sign_agreement] :
      std::vector<std::tuple<std::string, Runner, double, double>>{
        // measured p95: jet 0.099, mls 0.012, mls4 8.6e-4, icc 0.22 (icc: 509 of 510 signs agree)
        {"jet", jet(3, 3), 0.25, 1.0}, {"mls", mls(3, 3), 0.03, 1.0}, {"mls4", mls(2, 4), 3e-3, 1.0},
        {"icc", icc(), 0.5, 0.99}}) {
    const auto est = estimate(m, run);
    std::vector<double> relative_error;
    std::size_t agree = 0, total = 0;
    for(V v : m.vertices()) {
      if(!mask[v.idx()]) continue;
      const Estimate& e = est[v.idx()];
      ASSERT_TRUE(e.is_valid());
      ++total;
      if(e.gauss < 0 && e.k1 > 0 && e.k2 < 0) ++agree;
      relative_error.push_back(std::abs(e.gauss - exact[v.idx()].gauss) / std::abs(exact[v.idx()].gauss));
    }
    const double p95 = percentile(relative_error, 0.95);
    std::printf("[ measured ] saddle %s: sign agreement %zu / %zu, p95 relative K error %.3g, max %.3g\n",
                name.c_str(), agree, total, p95, percentile(relative_error, 1.0));
    EXPECT_GE(double(agree), min_sign_agreement * double(total)) << name;
    EXPECT_LT(p95, tolerance) << name;
  }
}

TEST(FittingCurvatures, FrankeTinBoundaryDoesNotBlowUp)
{
  Mesh m;
  const Exact exact = study::make_height_field_mesh(study::franke_height_field(), 48, 1.0, 2, m);
  const auto interior = interior_mask(m);
  // the factor (border p95 over interior p95) and the absolute p95 bound per method, from the
  // measured values rounded up (jet 1.11 / 0.084, mls 0.12 / 0.020, mls4 0.25 / 0.0022,
  // icc 1.29 / 0.098 at the first run): one-sided fits extrapolate, but stay finite and of the
  // order of the curvature itself on this coarse Franke TIN
  for(const auto& [name, run, factor, absolute] : std::vector<std::tuple<std::string, Runner, double, double>>{
        {"jet", jet(3, 3), 20, 1.5}, {"mls", mls(3, 3), 10, 0.2}, {"mls4", mls(2, 4), 150, 0.4},
        {"icc", icc(), 20, 2.0}}) {
    HF::Estimation_report report;
    const auto est = estimate(m, run, &report);
    expect_nan_only_where_not_ok(est);
    std::vector<double> border_error, interior_error;
    std::size_t border_invalid = 0;
    for(V v : m.vertices()) {
      const Estimate& e = est[v.idx()];
      const double scale = std::abs(exact[v.idx()].k1) + std::abs(exact[v.idx()].k2) + 1;  // k ~ 1..10 here
      if(m.is_border(v)) {
        if(!e.is_valid()) { ++border_invalid; continue; }
        border_error.push_back(std::abs(e.mean - exact[v.idx()].mean) / scale);
      } else if(interior[v.idx()] && e.is_valid()) {
        interior_error.push_back(std::abs(e.mean - exact[v.idx()].mean) / scale);
      }
    }
    // computed, not skipped: the policy is status ok at the border
    EXPECT_LE(border_invalid, 2u) << name;
    // one-sided fits extrapolate: their error is larger but bounded. The factor is stated per
    // method from the measured ratio (rounded up): what "does not blow up" means here
    const double p95_border = percentile(border_error, 0.95), p95_interior = percentile(interior_error, 0.95);
    std::printf("[ measured ] franke boundary %s: p95 border %.3g, interior %.3g, invalid %zu\n", name.c_str(),
                p95_border, p95_interior, border_invalid);
    EXPECT_LT(p95_border, factor * p95_interior) << name << " " << p95_border << " vs " << p95_interior;
    EXPECT_LT(p95_border, absolute) << name << ": relative to |k1| + |k2| + 1";
  }
}

TEST(FittingCurvatures, TooSmallNeighbourhoodsAreReportedOrGrown)
{
  Mesh tetra;
  CGAL::make_tetrahedron(K::Point_3(0, 0, 0), K::Point_3(1, 0, 0), K::Point_3(0, 1, 0), K::Point_3(0, 0, 1), tetra);
  for(const Runner& run : {jet(3, 3), mls(3, 3)}) {
    HF::Estimation_report report;
    const auto est = estimate(tetra, run, &report);
    EXPECT_EQ(report.count(HF::Estimate_status::insufficient_points), 4u) << "4 points < 10 + 3";
    expect_nan_only_where_not_ok(est);
  }
  // rings = 1 on a regular grid: 7 points < 6 + 3 for a quadric jet, so the 2-ring is used
  const Mesh grid = grid_mesh(8, [](double x, double y) { return 0.5 * (x * x + y * y); });
  HF::Jet_fitting_options o;
  o.rings = 1;
  o.degree_fitting = 2;
  Mesh copy = grid;
  auto out = copy.add_property_map<V, Estimate>("v:e").first;
  const auto report = HF::compute_jet_fitting_curvatures(copy, out, o);
  EXPECT_EQ(report.n_valid(), copy.number_of_vertices());
  std::size_t grown = 0;
  for(V v : copy.vertices()) grown += (out[v].flags & HF::grown_neighborhood) ? 1 : 0;
  EXPECT_EQ(grown, copy.number_of_vertices()) << "every 1-ring has at most 7 < 9 points";
}

TEST(FittingCurvatures, DegenerateInputIsIllConditionedNeverNan)
{
  Mesh m = grid_mesh(6, [](double, double) { return 0.0; });
  auto up = m.add_property_map<V, K::Vector_3>("v:up", K::Vector_3(0, 0, 1)).first;
  // collinear: every vertex on the x axis; identical: every vertex at one point
  for(bool identical : {false, true}) {
    Mesh d = m;
    for(V v : d.vertices()) d.point(v) = identical ? K::Point_3(1, 2, 3) : K::Point_3(d.point(v).x(), 0, 0);
    auto normals = d.property_map<V, K::Vector_3>("v:up").first;
    auto out = d.add_property_map<V, Estimate>("v:e").first;
    const auto np = CGAL::parameters::vertex_normal_map(normals);
    for(int method = 0; method < 2; ++method) {
      const HF::Estimation_report report = method == 0 ? HF::compute_jet_fitting_curvatures(d, out, {}, np)
                                                       : HF::compute_weighted_mls_curvatures(d, out, {}, np);
      std::vector<Estimate> est;
      for(V v : d.vertices()) est.push_back(out[v]);
      expect_nan_only_where_not_ok(est);
      EXPECT_EQ(report.n_valid(), 0u) << (identical ? "identical" : "collinear") << " method " << method;
      // MLS has no bandwidth h when all edges have zero length: degenerate, not ill-conditioned
      const std::size_t expected_bad = report.count(HF::Estimate_status::ill_conditioned)
                                       + (identical && method == 1 ? report.count(HF::Estimate_status::degenerate_neighborhood) : 0);
      EXPECT_EQ(expected_bad, d.number_of_vertices());
    }
  }
  (void)up;
  // without a given normal the collinear fan has no face normal: degenerate_neighborhood
  Mesh d = m;
  for(V v : d.vertices()) d.point(v) = K::Point_3(d.point(v).x(), 0, 0);
  const auto est = estimate(d, jet(3, 3));
  for(const Estimate& e : est) EXPECT_EQ(e.status, HF::Estimate_status::degenerate_neighborhood);
}

// ------------------------------------------------------------------------------------------------
// invariance, scaling, threads, registry

TEST(FittingCurvatures, RigidMotionAndScalingLaws)
{
  Mesh m;
  study::make_ellipsoid(1.0, 0.75, 0.5, 3, m);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const double s = 25.0;
  Mesh moved = m, scaled = m;
  for(V v : m.vertices()) {
    const Eigen::Vector3d p(m.point(v).x(), m.point(v).y(), m.point(v).z());
    const Eigen::Vector3d q = R * p + Eigen::Vector3d(100, -50, 30);  // far from the origin too
    moved.point(v) = K::Point_3(q.x(), q.y(), q.z());
    scaled.point(v) = K::Point_3(s * p.x(), s * p.y(), s * p.z());
  }
  for(const Runner& run : {jet(3, 3), mls(3, 3), icc()}) {
    const auto a = estimate(m, run), b = estimate(moved, run), c = estimate(scaled, run);
    for(std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_TRUE(a[i].is_valid() && b[i].is_valid() && c[i].is_valid());
      // only rounding separates them: coordinates ~100 carry ~1e-14 relative error, amplified by
      // the fit's conditioning (<= ~1e4) and the 1/h^2 of curvature
      EXPECT_NEAR(b[i].k1, a[i].k1, 1e-6 * std::abs(a[i].k1));
      EXPECT_NEAR(b[i].k2, a[i].k2, 1e-6 * std::abs(a[i].k2));
      EXPECT_NEAR(s * c[i].k1, a[i].k1, 1e-9 * std::abs(a[i].k1));
      EXPECT_NEAR(s * s * c[i].gauss, a[i].gauss, 1e-9 * std::abs(a[i].gauss));
    }
  }
}

TEST(FittingCurvatures, TwoThreadsGiveIdenticalResults)
{
  Mesh m;
  study::make_torus(2.0, 0.5, 40, 40, 0.7, 3, m);
  const std::vector<std::pair<Runner, Runner>> pairs{{jet(3, 3, 1), jet(3, 3, 2)}, {mls(2, 4, 1), mls(2, 4, 2)},
                                                     {icc(1.0, 1), icc(1.0, 2)}};
  for(const auto& [one, two] : pairs) {
    const auto a = estimate(m, one), b = estimate(m, two);
    for(std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].status, b[i].status);
      ASSERT_EQ(a[i].k1, b[i].k1);
      ASSERT_EQ(a[i].k2, b[i].k2);
      ASSERT_EQ(a[i].d1, b[i].d1);
    }
  }
}

TEST(FittingCurvatures, RegistryRunsJetMlsAndIcc)
{
  Mesh m;
  study::make_icosphere(1.0, 3, m);  // h ~ 0.13: the seed's cubic MLS is 2.4% off (O(h^2) bias)
  auto out = m.add_property_map<V, Estimate>("v:e").first;
  for(const char* name : {"jet", "mls", "icc"}) {
    ASSERT_NE(HF::find_estimator(name), nullptr) << name;
    const auto report = HF::run_estimator(name, m, out);
    EXPECT_EQ(report.n_valid(), m.number_of_vertices()) << name;
    // plumbing check: the defaults' O(h^2) bias on this sphere is up to 5.8% (jet d 3 on the 3-ring)
    for(V v : m.vertices()) EXPECT_NEAR(out[v].mean, 1.0, 0.1) << name;
  }
  EXPECT_EQ(HF::run_estimator("mls", m, out, {{"degree", "4"}, {"rings", "2"}}).n_valid(), m.number_of_vertices());
  EXPECT_THROW(HF::run_estimator("jet", m, out, {{"ring", "2"}}), HF::Invalid_input);
  EXPECT_THROW(HF::run_estimator("mls", m, out, {{"degree", "7"}}), HF::Invalid_input);
}

TEST(FittingCurvatures, InvalidOptionsThrow)
{
  Mesh m;
  study::make_icosphere(1.0, 1, m);
  auto out = m.add_property_map<V, Estimate>("v:e").first;
  HF::Jet_fitting_options j;
  j.degree_monge = 4;
  j.degree_fitting = 3;
  EXPECT_THROW(HF::compute_jet_fitting_curvatures(m, out, j), HF::Invalid_input);
  HF::Weighted_mls_options w;
  w.bandwidth_factor = 0;
  EXPECT_THROW(HF::compute_weighted_mls_curvatures(m, out, w), HF::Invalid_input);
  HF::Corrected_curvature_options c;
  c.ball_radius_factor = -1;
  EXPECT_THROW(HF::compute_corrected_curvatures(m, out, c), HF::Invalid_input);
}

TEST(CorrectedCurvatures, SphereMeasuresGiveExactCurvatureWithExactNormals)
{
  // with u = x / R the interpolated normal field is the sphere's own Gauss map restricted to the
  // mesh: mu1 = 2 mu0 / R and mu2 = mu0 / R^2 hold per triangle exactly (Lachaud et al. 2020)
  Mesh m;
  study::make_icosphere(2.0, 3, m);
  auto normals = m.add_property_map<V, K::Vector_3>("v:radial").first;
  for(V v : m.vertices()) normals[v] = (m.point(v) - CGAL::ORIGIN) / 2.0;
  auto out = m.add_property_map<V, Estimate>("v:e").first;
  HF::compute_corrected_curvatures(m, out, {}, CGAL::parameters::vertex_normal_map(normals));
  for(V v : m.vertices()) {
    ASSERT_TRUE(out[v].is_valid());
    EXPECT_NEAR(out[v].mean, 0.5, 1e-12);
    EXPECT_NEAR(out[v].gauss, 0.25, 1e-12);
  }
}

} // namespace

// ------------------------------------------------------------------------------------------------
// the automatic scale: noise estimate, rules, and what they buy under noise

namespace {

double mesh_mean_edge(const Mesh& m)
{
  double sum = 0;
  for(auto e : m.edges()) sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1)))));
  return sum / double(m.number_of_edges());
}

/// every vertex moved along its area-weighted normal by N(0, (s e)^2), e the mean edge length
void add_normal_noise(Mesh& m, double s, unsigned seed)
{
  const double sigma = s * mesh_mean_edge(m);
  std::mt19937 random(seed);
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<Eigen::Vector3d> normals(m.num_vertices());
  for(V v : m.vertices()) normals[v.idx()] = HF::internal::area_weighted_normal(v, m, m.points()).normalized();
  for(V v : m.vertices()) {
    const Eigen::Vector3d d = normal(random) * normals[v.idx()];
    m.point(v) = m.point(v) + K::Vector_3(d.x(), d.y(), d.z());
  }
}

Runner jet_defaults()
{
  return [](const Mesh& m, auto map) { return HF::compute_jet_fitting_curvatures(m, map); };
}
Runner mls_defaults()
{
  return [](const Mesh& m, auto map) { return HF::compute_weighted_mls_curvatures(m, map); };
}

} // namespace

TEST(ScaleSelection, NoiseEstimateRecoversTheNoiseLevel)
{
  // a jittered planar TIN: no curvature, so the residual is the noise alone
  for(double s : {0.02, 0.1, 0.2}) {
    Mesh plane = grid_mesh(40, [](double, double) { return 0.0; });
    add_normal_noise(plane, s, 11);
    const double rho = HF::internal::estimate_noise_ratio(plane, plane.points());
    // the median of ~1600 residuals has a relative standard error of ~3%; the constant is
    // calibrated to 1 within ~10% (irregular rings)
    EXPECT_NEAR(rho, s, 0.15 * s) << "s = " << s;
  }
  // clean curved meshes sit below the clean threshold: the residual is O(e^2) shape error, and
  // their curvature scale t = e kappa is e / R on the sphere
  Mesh sphere;
  study::make_icosphere(1.0, 4, sphere);
  EXPECT_LT(HF::internal::estimate_noise_ratio(sphere, sphere.points()), HF::internal::clean_noise_ratio);
  const auto scale = HF::internal::estimate_noise_and_curvature_scale(sphere, CGAL::parameters::default_values());
  EXPECT_NEAR(scale.t, mesh_mean_edge(sphere), 0.1 * mesh_mean_edge(sphere));
  Mesh tin;
  study::make_height_field_mesh(study::franke_height_field(), 48, 1.0, 3, tin);
  EXPECT_LT(HF::internal::estimate_noise_ratio(tin, tin.points()), HF::internal::clean_noise_ratio);
  // the per-vertex query sees the same level from the 2-ring around one vertex (~19 residuals)
  Mesh noisy = grid_mesh(30, [](double, double) { return 0.0; });
  add_normal_noise(noisy, 0.1, 12);
  std::vector<double> near;
  for(V v : noisy.vertices())
    if(!noisy.is_border(v)) near.push_back(HF::internal::estimate_noise_ratio_near(v, noisy, noisy.points()));
  EXPECT_NEAR(percentile(near, 0.5), 0.1, 0.02);
}

TEST(ScaleSelection, RulesGrowWithNoiseFromTheCleanScale)
{
  using namespace HF::internal;
  // the study's finest torus has t = e kappa ~ 0.15
  EXPECT_EQ(automatic_jet_rings(0, 0.15), 2u);
  EXPECT_EQ(automatic_jet_rings(clean_noise_ratio, 0.15), 2u);
  EXPECT_EQ(automatic_jet_rings(0.02, 0.15), 4u);
  EXPECT_EQ(automatic_jet_rings(0.05, 0.15), 6u);
  EXPECT_EQ(automatic_jet_rings(0.1, 0.15), 6u);
  EXPECT_EQ(automatic_jet_rings(0.2, 0.15), 7u);
  EXPECT_EQ(automatic_jet_rings(100, 0.01), 12u);
  EXPECT_EQ(automatic_jet_rings(0.1, std::numeric_limits<double>::quiet_NaN()), 2u);  // no curvature scale
  EXPECT_DOUBLE_EQ(automatic_ball_radius_factor(0, 0.15), 1.0);
  EXPECT_NEAR(automatic_ball_radius_factor(0.1, 0.15), 6.4, 0.1);
  EXPECT_DOUBLE_EQ(automatic_mls_width(0), 0.3);
  EXPECT_DOUBLE_EQ(automatic_mls_width(0.5), 1.0);
  for(double rho = 0; rho < 0.3; rho += 0.01) {
    // more noise: larger scales; a coarser mesh against its curvature (larger t): smaller ones
    EXPECT_LE(automatic_jet_rings(rho, 0.15), automatic_jet_rings(rho + 0.01, 0.15));
    EXPECT_GE(automatic_jet_rings(rho, 0.15), automatic_jet_rings(rho, 0.3));
    EXPECT_LE(automatic_ball_radius_factor(rho, 0.15), automatic_ball_radius_factor(rho + 0.01, 0.15));
    EXPECT_LE(automatic_mls_width(rho), automatic_mls_width(rho + 0.01));
  }
}

TEST(ScaleSelection, AutomaticScaleConvergesAtSecondOrderOnCleanSurfaces)
{
  // clean input: the automatic scale is the 2-ring (and icc's ball of one edge), so the cubic
  // fits keep their O(h^(d-1)) = O(h^2) bias; asserted as an observed order above 1.6 on the
  // regular torus, the jittered icosphere (jet, mls) and on a paraboloid height field
  std::array<L1_errors, 2> jet_torus, mls_torus, icc_torus, jet_sphere, mls_sphere, jet_field, mls_field;
  for(int i = 0; i < 2; ++i) {
    Mesh sphere;  // the study's jittered icosphere, Loop levels 3 and 4
    const Exact exact_sphere = study::make_jittered_icosphere(1.0, 3 + i, 0.5, 7, sphere);
    jet_sphere[i] = normalised_l1(estimate(sphere, jet_defaults()), exact_sphere, all_vertices(sphere));
    mls_sphere[i] = normalised_l1(estimate(sphere, mls_defaults()), exact_sphere, all_vertices(sphere));
    const std::size_t n = 24u << i;
    Mesh torus;
    const Exact exact = study::make_torus(2.0, 0.5, 4 * n, n, 0.0, 1, torus);
    jet_torus[i] = normalised_l1(estimate(torus, jet_defaults()), exact, all_vertices(torus));
    mls_torus[i] = normalised_l1(estimate(torus, mls_defaults()), exact, all_vertices(torus));
    icc_torus[i] = normalised_l1(estimate(torus, icc(0.0)), exact, all_vertices(torus));
    Mesh field;
    const Exact exact_field = study::make_height_field_mesh(study::paraboloid_height_field(0.8, -0.3), 12u << i, 0.0, 1, field);
    const auto mask = interior_mask(field);
    jet_field[i] = normalised_l1(estimate(field, jet_defaults()), exact_field, mask);
    mls_field[i] = normalised_l1(estimate(field, mls_defaults()), exact_field, mask);
  }
  const auto order = [](double coarse, double fine) { return std::log2(coarse / fine); };
  std::printf("[ measured ] clean orders K/H: jet torus %.2f %.2f, mls torus %.2f %.2f; errors at n = 48: jet %.3g %.3g, "
              "mls %.3g %.3g\n",
              order(jet_torus[0].gauss, jet_torus[1].gauss), order(jet_torus[0].mean, jet_torus[1].mean),
              order(mls_torus[0].gauss, mls_torus[1].gauss), order(mls_torus[0].mean, mls_torus[1].mean),
              jet_torus[1].gauss, jet_torus[1].mean, mls_torus[1].gauss, mls_torus[1].mean);
  // (measured in the study: 1.9-2.9 for the three on the torus and the jittered sphere)
  for(const auto* e : {&jet_torus, &mls_torus, &icc_torus, &jet_sphere, &mls_sphere}) {
    EXPECT_GT(order((*e)[0].gauss, (*e)[1].gauss), 1.6);
    EXPECT_GT(order((*e)[0].mean, (*e)[1].mean), 1.6);
  }
  // a quadric height field is inside the cubic's space: the fit is exact up to rounding and the
  // frame (the normal is not the z axis), so only an absolute bar
  for(const auto* e : {&jet_field, &mls_field}) {
    EXPECT_LT((*e)[1].gauss, 1e-2);
    EXPECT_LT((*e)[1].mean, 1e-2);
  }
}

TEST(ScaleSelection, AutomaticScaleBeatsTheOldFixedDefaultsUnderNoise)
{
  // the jittered torus of the study's finest level (9216 vertices, e ~ 0.076), noise s = 0.1 along
  // the normals
  Mesh clean;
  const Exact exact = study::make_torus(2.0, 0.5, 192, 48, 0.5, 3, clean);
  Mesh noisy = clean;
  add_normal_noise(noisy, 0.1, 5);
  const auto mask = all_vertices(clean);
  // the old defaults: jet and mls on the 3-ring (mls with the seed's one-edge Gaussian), icc's
  // ball of one mean edge
  const std::vector<std::tuple<const char*, Runner, Runner>> cases{
    {"jet", jet_defaults(), jet(3, 3)},
    {"mls", mls_defaults(), mls(3, 3)},
    {"icc", icc(0.0), icc(1.0)},
  };
  for(const auto& [name, automatic, fixed] : cases) {
    const L1_errors a = normalised_l1(estimate(noisy, automatic), exact, mask);
    const L1_errors f = normalised_l1(estimate(noisy, fixed), exact, mask);
    const L1_errors a0 = normalised_l1(estimate(clean, automatic), exact, mask);
    const L1_errors f0 = normalised_l1(estimate(clean, fixed), exact, mask);
    std::printf("[ measured ] %s K/H noisy: auto %.3g %.3g, fixed %.3g %.3g; clean: auto %.3g %.3g, fixed %.3g %.3g\n",
                name, a.gauss, a.mean, f.gauss, f.mean, a0.gauss, a0.mean, f0.gauss, f0.mean);
    EXPECT_LT(a.gauss, 0.7 * f.gauss) << name;
    EXPECT_LT(a.mean, f.mean) << name;
    // and without noise the automatic scale is no worse
    EXPECT_LE(a0.gauss, 1.01 * f0.gauss) << name;
  }
}

TEST(ScaleSelection, RegistryListsTheOptionsStructsDefaults)
{
  // `--list` reads the defaults from the options structs (one source of truth)
  const auto listed = [](const char* name) { return std::string(HF::find_estimator(name)->parameters); };
  EXPECT_NE(listed("jet").find("rings=" + std::to_string(HF::Jet_fitting_options().rings) + " "), std::string::npos);
  EXPECT_NE(listed("mls").find("degree=" + std::to_string(HF::Weighted_mls_options().degree) + " "), std::string::npos);
  EXPECT_NE(listed("icc").find("ball_radius_factor=0 "), std::string::npos);
  EXPECT_NE(listed("jet").find("max_condition_number=1e8 "), std::string::npos);
  // every listed key=value is accepted back as a parameter
  Mesh m;
  study::make_icosphere(1.0, 2, m);
  auto out = m.add_property_map<V, Estimate>("v:e").first;
  for(const HF::Estimator_info& info : HF::estimator_registry()) {
    HF::Parameter_list parameters;
    std::istringstream in{std::string(info.parameters)};
    for(std::string item; in >> item;) parameters[item.substr(0, item.find('='))] = item.substr(item.find('=') + 1);
    EXPECT_NO_THROW(HF::run_estimator(info.name, m, out, parameters)) << info.name;
  }
}
