// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_ANALYTIC_SURFACES_H
#define CGAL_HEAD_FEATURES_ANALYTIC_SURFACES_H

// Triangulated analytic surfaces with their exact curvatures at every vertex: the ground truth
// of the tests, the estimator study and the benchmark. Curvature follows doc/conventions.md
// (outward normal, convex positive; for height fields the normal points to +z, so a cap
// z = -(x^2 + y^2)/2 has H = +1 at its top).

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/graph_traits_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/squared_distance_3.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Projection_traits_xy_3.h>
#include <CGAL/subdivision_method_3.h>

#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace CGAL_Head_features {
namespace study {

/// exact curvatures at a point; k1 >= k2, H = (k1 + k2)/2, K = k1 k2.
struct Exact_curvature {
  double k1 = 0, k2 = 0, mean = 0, gauss = 0;
  static Exact_curvature from_principal(double a, double b)
  {
    Exact_curvature c;
    c.k1 = std::max(a, b);
    c.k2 = std::min(a, b);
    c.mean = 0.5 * (a + b);
    c.gauss = a * b;
    return c;
  }
  static Exact_curvature from_mean_gauss(double h, double k)
  {
    const double root = std::sqrt(std::max(0.0, h * h - k));
    Exact_curvature c;
    c.k1 = h + root;
    c.k2 = h - root;
    c.mean = h;
    c.gauss = k;
    return c;
  }
};

/// a smooth height field z = f(x, y) with its first and second derivatives.
struct Height_field {
  std::string name;
  std::function<double(double, double)> f;
  /// returns {fx, fy, fxx, fxy, fyy}
  std::function<std::array<double, 5>(double, double)> derivatives;

  Exact_curvature curvature(double x, double y) const
  {
    const auto [fx, fy, fxx, fxy, fyy] = derivatives(x, y);
    const double w = 1 + fx * fx + fy * fy;
    const double gauss = (fxx * fyy - fxy * fxy) / (w * w);
    // sign: convex towards +z normal is positive, i.e. minus the usual graph formula
    const double mean = -((1 + fx * fx) * fyy - 2 * fx * fy * fxy + (1 + fy * fy) * fxx) / (2 * std::pow(w, 1.5));
    return Exact_curvature::from_mean_gauss(mean, gauss);
  }
};

/// the saddle z = (x^2 - y^2)/2.
inline Height_field saddle_height_field()
{
  return {"saddle", [](double x, double y) { return 0.5 * (x * x - y * y); },
          [](double x, double y) { return std::array<double, 5>{x, -y, 1, 0, -1}; }};
}

/// the paraboloid cap z = -(a x^2 + b y^2)/2 (H = (a + b)/2, K = a b at the origin).
inline Height_field paraboloid_height_field(double a, double b)
{
  return {"paraboloid", [a, b](double x, double y) { return -0.5 * (a * x * x + b * y * y); },
          [a, b](double x, double y) { return std::array<double, 5>{-a * x, -b * y, -a, 0, -b}; }};
}

/// Franke's function on [0, 1]^2, the standard scattered-data test surface; it is evaluated
/// here on (x, y) in [-1, 1]^2 mapped to [0, 1]^2.
inline Height_field franke_height_field()
{
  // g(u, v) = 0.75 e^{-((9u-2)^2 + (9v-2)^2)/4} + 0.75 e^{-(9u+1)^2/49 - (9v+1)/10}
  //         + 0.5 e^{-((9u-7)^2 + (9v-3)^2)/4} - 0.2 e^{-(9u-4)^2 - (9v-7)^2}
  struct Term { double c, ax, bx, sx, ay, by, sy; bool linear_y; };
  // each term: c exp(-(ax u + bx)^2 / sx - q(v)), q(v) = (ay v + by)^2 / sy or (ay v + by)/sy
  static const std::array<Term, 4> terms{{{0.75, 9, -2, 4, 9, -2, 4, false},
                                          {0.75, 9, 1, 49, 9, 1, 10, true},
                                          {0.5, 9, -7, 4, 9, -3, 4, false},
                                          {-0.2, 9, -4, 1, 9, -7, 1, false}}};
  auto eval = [](double x, double y) {
    const double u = 0.5 * (x + 1), v = 0.5 * (y + 1);
    std::array<double, 6> r{};  // g, gu, gv, guu, guv, gvv
    for(const Term& t : terms) {
      const double px = t.ax * u + t.bx;
      const double p = px * px / t.sx, pu = 2 * px * t.ax / t.sx, puu = 2 * t.ax * t.ax / t.sx;
      double q, qv, qvv;
      if(t.linear_y) { q = (t.ay * v + t.by) / t.sy; qv = t.ay / t.sy; qvv = 0; }
      else { const double py = t.ay * v + t.by; q = py * py / t.sy; qv = 2 * py * t.ay / t.sy; qvv = 2 * t.ay * t.ay / t.sy; }
      const double g = t.c * std::exp(-p - q);
      r[0] += g;
      r[1] += -pu * g;
      r[2] += -qv * g;
      r[3] += (pu * pu - puu) * g;
      r[4] += pu * qv * g;
      r[5] += (qv * qv - qvv) * g;
    }
    return r;
  };
  // d/dx = 1/2 d/du
  return {"franke", [eval](double x, double y) { return eval(x, y)[0]; },
          [eval](double x, double y) {
            const auto r = eval(x, y);
            return std::array<double, 5>{0.5 * r[1], 0.5 * r[2], 0.25 * r[3], 0.25 * r[4], 0.25 * r[5]};
          }};
}

/// a smooth terrain-like sum of four Gaussian hills and hollows on [-1, 1]^2.
inline Height_field gaussian_hills_height_field()
{
  struct Bump { double a, cx, cy, s; };
  static const std::array<Bump, 4> bumps{{{0.35, -0.4, -0.3, 0.35},
                                          {0.25, 0.45, 0.35, 0.3},
                                          {-0.2, 0.3, -0.5, 0.25},
                                          {0.15, -0.35, 0.5, 0.4}}};
  auto eval = [](double x, double y) {
    std::array<double, 6> r{};
    for(const Bump& b : bumps) {
      const double dx = x - b.cx, dy = y - b.cy, s2 = b.s * b.s;
      const double g = b.a * std::exp(-(dx * dx + dy * dy) / (2 * s2));
      r[0] += g;
      r[1] += -dx / s2 * g;
      r[2] += -dy / s2 * g;
      r[3] += (dx * dx / (s2 * s2) - 1 / s2) * g;
      r[4] += dx * dy / (s2 * s2) * g;
      r[5] += (dy * dy / (s2 * s2) - 1 / s2) * g;
    }
    return r;
  };
  return {"gaussian_hills", [eval](double x, double y) { return eval(x, y)[0]; },
          [eval](double x, double y) {
            const auto r = eval(x, y);
            return std::array<double, 5>{r[1], r[2], r[3], r[4], r[5]};
          }};
}

namespace internal {
template <class Mesh>
void mesh_from_soup(const std::vector<typename Mesh::Point>& points,
                    const std::vector<std::array<std::size_t, 3>>& triangles, Mesh& mesh)
{
  mesh.clear();
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, mesh);
}
} // namespace internal

/// a triangulated height field over [-1, 1]^2: an n x n grid of cells, each holding one sample.
/// `jitter = 0` samples the cell corners of a regular grid (triangulated along one diagonal);
/// `jitter > 0` takes one uniformly random point per cell (displaced by up to jitter/2 cell from
/// its centre, fixed `seed`) and triangulates by 2.5D Delaunay. Returns the exact curvatures per
/// vertex, in the mesh's vertex order.
template <class Mesh>
std::vector<Exact_curvature> make_height_field_mesh(const Height_field& field, std::size_t n,
                                                    double jitter, unsigned seed, Mesh& mesh)
{
  using Point = typename Mesh::Point;
  using Kernel = typename CGAL::Kernel_traits<Point>::Kernel;
  std::vector<Exact_curvature> exact;
  const double cell = 2.0 / n;
  if(jitter <= 0) {
    std::vector<Point> points;
    std::vector<std::array<std::size_t, 3>> triangles;
    for(std::size_t j = 0; j <= n; ++j)
      for(std::size_t i = 0; i <= n; ++i) {
        const double x = -1 + i * cell, y = -1 + j * cell;
        points.emplace_back(x, y, field.f(x, y));
      }
    const auto id = [n](std::size_t i, std::size_t j) { return j * (n + 1) + i; };
    for(std::size_t j = 0; j < n; ++j)
      for(std::size_t i = 0; i < n; ++i) {
        triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    internal::mesh_from_soup(points, triangles, mesh);
  } else {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.5 * jitter, 0.5 * jitter);
    std::vector<Point> points;
    for(std::size_t j = 0; j < n; ++j)
      for(std::size_t i = 0; i < n; ++i) {
        const double x = -1 + (i + 0.5 + u(rng)) * cell, y = -1 + (j + 0.5 + u(rng)) * cell;
        points.emplace_back(x, y, field.f(x, y));
      }
    CGAL::Delaunay_triangulation_2<CGAL::Projection_traits_xy_3<Kernel>> dt(points.begin(), points.end());
    mesh.clear();
    CGAL::copy_face_graph(dt, mesh);
  }
  for(auto v : vertices(mesh)) {
    const Point& p = mesh.point(v);
    exact.push_back(field.curvature(CGAL::to_double(p.x()), CGAL::to_double(p.y())));
  }
  return exact;
}

/// a sphere of radius `radius`: an icosahedron Loop-subdivided `levels` times, projected back.
template <class Mesh>
std::vector<Exact_curvature> make_icosphere(double radius, unsigned levels, Mesh& mesh)
{
  using Point = typename Mesh::Point;
  mesh.clear();
  CGAL::make_icosahedron(mesh, Point(0, 0, 0), radius);
  if(levels > 0)
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(levels));
  for(auto v : vertices(mesh)) {
    const Point p = mesh.point(v);
    const double s = radius / std::sqrt(CGAL::to_double(CGAL::squared_distance(p, Point(0, 0, 0))));
    mesh.point(v) = Point(s * p.x(), s * p.y(), s * p.z());
  }
  return std::vector<Exact_curvature>(num_vertices(mesh), Exact_curvature::from_principal(1 / radius, 1 / radius));
}

/// a latitude-longitude sphere: n_lat bands, n_lon sectors; its triangles near the poles are
/// obtuse, the case Meyer's mixed area exists for.
template <class Mesh>
std::vector<Exact_curvature> make_uv_sphere(double radius, std::size_t n_lat, std::size_t n_lon, Mesh& mesh)
{
  using Point = typename Mesh::Point;
  std::vector<Point> points{Point(0, 0, radius)};
  for(std::size_t i = 1; i < n_lat; ++i)
    for(std::size_t j = 0; j < n_lon; ++j) {
      const double t = M_PI * i / n_lat, p = 2 * M_PI * j / n_lon;
      points.emplace_back(radius * std::sin(t) * std::cos(p), radius * std::sin(t) * std::sin(p),
                          radius * std::cos(t));
    }
  points.emplace_back(0, 0, -radius);
  const std::size_t south = points.size() - 1;
  const auto id = [n_lon](std::size_t i, std::size_t j) { return 1 + (i - 1) * n_lon + j % n_lon; };
  std::vector<std::array<std::size_t, 3>> tris;
  for(std::size_t j = 0; j < n_lon; ++j) {
    tris.push_back({0, id(1, j), id(1, j + 1)});
    tris.push_back({south, id(n_lat - 1, j + 1), id(n_lat - 1, j)});
  }
  for(std::size_t i = 1; i + 1 < n_lat; ++i)
    for(std::size_t j = 0; j < n_lon; ++j) {
      tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  internal::mesh_from_soup(points, tris, mesh);
  return std::vector<Exact_curvature>(num_vertices(mesh), Exact_curvature::from_principal(1 / radius, 1 / radius));
}

/// exact curvatures of the torus ((R + r cos v) cos u, (R + r cos v) sin u, r sin v).
inline Exact_curvature torus_curvature(double R, double r, double v)
{
  return Exact_curvature::from_principal(1 / r, std::cos(v) / (R + r * std::cos(v)));
}

/// a torus from an nu x nv parameter grid; `jitter` in [0, 1) moves every vertex by up to
/// +-jitter/2 of a cell in both parameters (fixed `seed`), as in the accuracy bar of the study.
template <class Mesh>
std::vector<Exact_curvature> make_torus(double R, double r, std::size_t nu, std::size_t nv,
                                        double jitter, unsigned seed, Mesh& mesh)
{
  using Point = typename Mesh::Point;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(-0.5 * jitter, 0.5 * jitter);
  std::vector<Point> points;
  std::vector<Exact_curvature> exact;
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * (i + (jitter > 0 ? u01(rng) : 0)) / nu;
      const double v = 2 * M_PI * (j + (jitter > 0 ? u01(rng) : 0)) / nv;
      points.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
      exact.push_back(torus_curvature(R, r, v));
    }
  const auto id = [nu, nv](std::size_t i, std::size_t j) { return (i % nu) * nv + j % nv; };
  std::vector<std::array<std::size_t, 3>> tris;
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  internal::mesh_from_soup(points, tris, mesh);
  return exact;
}

/// a torus whose parameter rows are offset by half a cell every other row, so that its
/// triangles are near-equilateral when `nu / nv` matches the aspect of the radii (nv even); the
/// estimators that average edge curvatures (Watanabe-Belyaev, Taubin) are biased on the
/// right-angled triangles of `make_torus`.
template <class Mesh>
std::vector<Exact_curvature> make_offset_torus(double R, double r, std::size_t nu, std::size_t nv, Mesh& mesh)
{
  using Point = typename Mesh::Point;
  if(nv % 2 != 0) ++nv;
  std::vector<Point> points;
  std::vector<Exact_curvature> exact;
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * (i + 0.5 * (j % 2)) / nu, v = 2 * M_PI * j / nv;
      points.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
      exact.push_back(torus_curvature(R, r, v));
    }
  const auto id = [nu, nv](std::size_t i, std::size_t j) { return (i % nu) * nv + j % nv; };
  std::vector<std::array<std::size_t, 3>> tris;
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      if(j % 2 == 0) {  // row j + 1 is shifted by +1/2
        tris.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        tris.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {           // row j is shifted by +1/2
        tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  internal::mesh_from_soup(points, tris, mesh);
  return exact;
}

/// exact curvatures of the ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 at a point on it.
inline Exact_curvature ellipsoid_curvature(double a, double b, double c, double x, double y, double z)
{
  const double h2 = x * x / (a * a * a * a) + y * y / (b * b * b * b) + z * z / (c * c * c * c);
  const double abc2 = a * a * b * b * c * c;
  const double gauss = 1 / (abc2 * h2 * h2);
  const double mean = (a * a + b * b + c * c - (x * x + y * y + z * z)) / (2 * abc2 * std::pow(h2, 1.5));
  return Exact_curvature::from_mean_gauss(mean, gauss);
}

/// an ellipsoid with semi-axes a, b, c: a unit icosphere (Loop, `levels`) scaled per axis.
template <class Mesh>
std::vector<Exact_curvature> make_ellipsoid(double a, double b, double c, unsigned levels, Mesh& mesh)
{
  using Point = typename Mesh::Point;
  make_icosphere(1.0, levels, mesh);
  std::vector<Exact_curvature> exact;
  for(auto v : vertices(mesh)) {
    const Point p = mesh.point(v);
    const double x = a * CGAL::to_double(p.x()), y = b * CGAL::to_double(p.y()), z = c * CGAL::to_double(p.z());
    mesh.point(v) = Point(x, y, z);
    exact.push_back(ellipsoid_curvature(a, b, c, x, y, z));
  }
  return exact;
}

/// a sphere of radius `radius` with irregular one-rings: the icosphere of `make_icosphere()` with
/// every vertex moved tangentially, uniformly in a disc of radius jitter/2 of its mean incident edge
/// length (fixed `seed`), then projected back. Connectivity is kept; for jitter <= 0.5 no triangle
/// flips, since a vertex moves at most a quarter edge and an equilateral height is 0.87 edge.
template <class Mesh>
std::vector<Exact_curvature> make_jittered_icosphere(double radius, unsigned levels, double jitter,
                                                     unsigned seed, Mesh& mesh)
{
  using Point = typename Mesh::Point;
  auto exact = make_icosphere(radius, levels, mesh);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::array<double, 3>> moved;
  for(auto v : vertices(mesh)) {
    const Point& p = mesh.point(v);
    const std::array<double, 3> x{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    double edge_sum = 0;
    std::size_t degree = 0;
    for(auto h : CGAL::halfedges_around_target(v, mesh)) {
      edge_sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(p, mesh.point(source(h, mesh)))));
      ++degree;
    }
    // a tangent basis (t1, t2) at x: cross x with the coordinate axis least aligned with it
    const int axis = std::fabs(x[0]) < std::fabs(x[1]) ? (std::fabs(x[0]) < std::fabs(x[2]) ? 0 : 2)
                                                        : (std::fabs(x[1]) < std::fabs(x[2]) ? 1 : 2);
    std::array<double, 3> e{0, 0, 0};
    e[axis] = 1;
    std::array<double, 3> t1{x[1] * e[2] - x[2] * e[1], x[2] * e[0] - x[0] * e[2], x[0] * e[1] - x[1] * e[0]};
    const double l1 = std::sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
    for(double& c : t1) c /= l1;
    std::array<double, 3> t2{(x[1] * t1[2] - x[2] * t1[1]) / radius, (x[2] * t1[0] - x[0] * t1[2]) / radius,
                             (x[0] * t1[1] - x[1] * t1[0]) / radius};
    // sqrt of a uniform variate: uniform density over the disc, not clustered at its centre
    const double rho = 0.5 * jitter * (degree ? edge_sum / degree : 0) * std::sqrt(unit(rng));
    const double phi = 2 * M_PI * unit(rng);
    std::array<double, 3> q;
    for(int i = 0; i < 3; ++i) q[i] = x[i] + rho * (std::cos(phi) * t1[i] + std::sin(phi) * t2[i]);
    const double s = radius / std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    moved.push_back({s * q[0], s * q[1], s * q[2]});
  }
  std::size_t i = 0;
  for(auto v : vertices(mesh)) {
    mesh.point(v) = Point(moved[i][0], moved[i][1], moved[i][2]);
    ++i;
  }
  return exact;
}

} // namespace study
} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_ANALYTIC_SURFACES_H
