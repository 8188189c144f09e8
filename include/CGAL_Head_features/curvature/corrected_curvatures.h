// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_CORRECTED_CURVATURES_H
#define CGAL_HEAD_FEATURES_CORRECTED_CURVATURES_H

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/curvature/internal/fitting.h>
#include <CGAL_Head_features/curvature/jet_fitting_curvatures.h>
#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/property_map/property_map.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_curvature
/// options of `compute_corrected_curvatures()`.
struct Corrected_curvature_options {
  /// the integration ball has radius this times the mesh's mean edge length; 0 (the default):
  /// chosen from the mesh's noise level (`automatic_ball_radius_factor`: 1 on clean meshes, 4 at
  /// noise 0.1 mean edge)
  double ball_radius_factor = 0;
  /// the corrected normals are the normals of a jet fit on this ring (when no `vertex_normal_map`)
  unsigned normal_rings = 2;
  /// degree of that jet fit: 3 (2, a quadric, gave 3-7x larger errors on the jittered TINs)
  unsigned normal_degree = 3;
  bool skip_boundary = false;    ///< `true`: border vertices get status `boundary` and NaN
  unsigned threads = 1;          ///< the per-vertex loops on this many threads (same results)
};

namespace internal {

/// the ball radius factor that `ball_radius_factor = 0` chooses for noise rho (sigma / mean edge)
/// and curvature scale t (`estimate_noise_and_curvature_scale`):
/// `scale_for_noise_and_curvature(rho, t, 1, 3.3)`, at most 10: one mean edge on clean meshes, and
/// e.g. 3.9 / 4.8 / 5.6 / 6.4 at rho = 0.02 / 0.05 / 0.1 / 0.2 on the study's finest torus (t ~ 0.2).
inline double automatic_ball_radius_factor(double rho, double t)
{
  return std::min(10.0, scale_for_noise_and_curvature(rho, t, 1, 3.3));
}

/// the interpolated corrected curvature measures of one triangle with corner normals u0, u1, u2
/// (Lachaud, Coeurjolly, Levallois, Romon 2020, the triangle formulas of §4):
/// mu0 = 1/2 <u_bar, (x1 - x0) x (x2 - x0)>, mu1 = 1/2 <u_bar, (u2 - u1) x x0 + (u0 - u2) x x1
/// + (u1 - u0) x x2>, mu2 = 1/2 <u0, u1 x u2>, with u_bar = (u0 + u1 + u2) / 3.
struct Corrected_measures {
  double mu0 = 0, mu1 = 0, mu2 = 0;

  static Corrected_measures of_triangle(const std::array<Eigen::Vector3d, 3>& x,
                                        const std::array<Eigen::Vector3d, 3>& u)
  {
    const Eigen::Vector3d u_bar = (u[0] + u[1] + u[2]) / 3.0;
    Corrected_measures m;
    m.mu0 = 0.5 * u_bar.dot((x[1] - x[0]).cross(x[2] - x[0]));
    m.mu1 = 0.5 * u_bar.dot((u[2] - u[1]).cross(x[0]) + (u[0] - u[2]).cross(x[1]) + (u[1] - u[0]).cross(x[2]));
    m.mu2 = 0.5 * u[0].dot(u[1].cross(u[2]));
    return m;
  }
};

/// the fraction of triangle x inside the ball (c, r): 1 or 0 when all corners are on one side
/// and the triangle is small against the ball, else the fraction of the 16 centroids of its 4 x 4
/// regular subdivision that are inside (a midpoint-rule area estimate, error O(1/16) per cut face).
inline double fraction_in_ball(const std::array<Eigen::Vector3d, 3>& x, const Eigen::Vector3d& c, double r)
{
  const double r2 = r * r;
  int inside = 0;
  double longest2 = 0;
  for(int i = 0; i < 3; ++i) {
    if((x[i] - c).squaredNorm() <= r2) ++inside;
    longest2 = std::max(longest2, (x[(i + 1) % 3] - x[i]).squaredNorm());
  }
  if(inside == 3) return 1.0;  // the ball is convex
  if(inside == 0) {
    // no corner inside: the triangle can still cut the ball if it is large against it
    double nearest2 = std::numeric_limits<double>::infinity();
    for(int i = 0; i < 3; ++i) nearest2 = std::min(nearest2, (x[i] - c).squaredNorm());
    if(nearest2 > r2 + longest2 + 2 * r * std::sqrt(longest2)) return 0.0;
  }
  int count = 0;
  constexpr int n = 4;
  for(int i = 0; i < n; ++i)
    for(int j = 0; i + j < n; ++j) {
      // upward sub-triangle (i, j) and, where it exists, the downward one next to it
      const double a = (i + 1.0 / 3), b = (j + 1.0 / 3);
      Eigen::Vector3d p = x[0] + (a / n) * (x[1] - x[0]) + (b / n) * (x[2] - x[0]);
      if((p - c).squaredNorm() <= r2) ++count;
      if(i + j + 1 < n) {
        const double a2 = (i + 2.0 / 3), b2 = (j + 2.0 / 3);
        p = x[0] + (a2 / n) * (x[1] - x[0]) + (b2 / n) * (x[2] - x[0]);
        if((p - c).squaredNorm() <= r2) ++count;
      }
    }
  return count / double(n * n);
}

} // namespace internal

/// \ingroup HF_curvature
/// computes the mean and Gaussian curvatures at every vertex from interpolated corrected curvature
/// measures integrated over a ball (ICC; what CGAL only gained in 6.0).
///
/// Method: Lachaud, Coeurjolly, Levallois, Romon, "Interpolated corrected curvature measures for
/// polygonal surfaces", CGF 2020. Each triangle carries mu0, mu1, mu2 of the normal field linearly
/// interpolated from corrected vertex normals u_i (`internal::Corrected_measures`); at vertex v the
/// measures of the faces in the ball B(v, r), r = `ball_radius_factor` times the mean edge length,
/// are summed with the fraction of each face inside the ball, and H = mu1(B) / (2 mu0(B)),
/// K = mu2(B) / mu0(B). The u_i are the normals of a jet fit on the `normal_rings`-ring (degree
/// `normal_degree` = 3; the area-weighted normal where that fit fails), or the given
/// `vertex_normal_map` (normalised). Native: H, K. Derived: k1, k2 (seed 000 Eq. 5, flag
/// `clamped_discriminant`). Directions: no. Boundary vertices: the ball is truncated by the border
/// but mu1/mu0 and mu2/mu0 stay ratios over the same region, so they are computed (status ok)
/// unless `skip_boundary`; mu0(B) <= 0 (slivers, folded normals): `degenerate_neighborhood`.
/// O(F) for the face measures, then O(faces in the ball) per vertex.
///
/// \tparam TriangleMesh a model of `FaceListGraph` (triangulated)
/// \tparam VertexCurvatureMap a `WritablePropertyMap`, vertex_descriptor -> `Curvature_estimate<GT>`
/// \param np optional: `vertex_point_map`, `geom_traits`, `vertex_normal_map` (the corrected normals
///        and orientation reference; default: fitted as above)
/// \returns counts per status
template <class TriangleMesh, class VertexCurvatureMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Estimation_report compute_corrected_curvatures(const TriangleMesh& tm, VertexCurvatureMap curvatures,
                                               const Corrected_curvature_options& options = {},
                                               const NamedParameters& np = CGAL::parameters::default_values())
{
  using Geometry = internal::Mesh_geometry<TriangleMesh, NamedParameters>;
  using GT = typename Geometry::Geom_traits;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  if(!CGAL::is_triangle_mesh(tm))
    throw Invalid_input("compute_corrected_curvatures: the mesh has non-triangular faces");
  if(!(options.ball_radius_factor >= 0) || !std::isfinite(options.ball_radius_factor))
    throw Invalid_input("compute_corrected_curvatures: ball_radius_factor must be >= 0");
  const auto vpm = Geometry::vertex_point_map(tm, np);
  const double ball_radius_factor = options.ball_radius_factor > 0
                                      ? options.ball_radius_factor
                                      : [&] {
                                          const auto scale = internal::estimate_noise_and_curvature_scale(tm, np);
                                          return internal::automatic_ball_radius_factor(scale.rho, scale.t);
                                        }();

  // 1. corrected vertex normals
  auto normals = get(CGAL::dynamic_vertex_property_t<Eigen::Vector3d>(), tm);
  {
    Jet_fitting_options jet;
    jet.rings = options.normal_rings;
    jet.degree_fitting = options.normal_degree;
    jet.degree_monge = 2;
    jet.threads = 1;
    internal::check_jet_fitting_options(jet, "compute_corrected_curvatures");
    const internal::Jet_fitter<TriangleMesh, NamedParameters> fitter(tm, jet, np);
    const auto normal_at = [&](vertex_descriptor v, auto& state) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      if constexpr(internal::has_vertex_normal_map<NamedParameters>()) {
        (void)state;
        n = internal::reference_normal(v, tm, vpm, np);
      } else {
        const auto fit = fitter.fit(v, state);
        n = fit.estimate.is_valid() ? fit.normal : internal::area_weighted_normal(v, tm, vpm);
      }
      const double length = n.norm();
      put(normals, v, (length > 0 && std::isfinite(length)) ? Eigen::Vector3d(n / length)
                                                              : Eigen::Vector3d::Zero());
      // the loop helper wants an estimate per vertex; it is only counted, never stored
      return Curvature_estimate<GT>();
    };
    // the estimates of this pass are not results: they go to a sink
    internal::for_each_vertex_estimate<GT>(tm, boost::dummy_property_map(), options.threads,
                                           [&] { return fitter.make_state(); }, normal_at);
  }

  // 2. the measures of every face, and the mean edge length that sets the ball
  auto face_measures = get(CGAL::dynamic_face_property_t<internal::Corrected_measures>(), tm);
  double edge_sum = 0;
  std::size_t edge_count = 0;
  for(auto e : edges(tm)) {
    edge_sum += (internal::to_eigen(get(vpm, target(e, tm))) - internal::to_eigen(get(vpm, source(e, tm)))).norm();
    ++edge_count;
  }
  const double radius = ball_radius_factor * (edge_count > 0 ? edge_sum / edge_count : 0.0);
  const auto corners = [&](face_descriptor f) {
    const auto h = halfedge(f, tm);
    return std::array<vertex_descriptor, 3>{source(h, tm), target(h, tm), target(next(h, tm), tm)};
  };
  for(face_descriptor f : faces(tm)) {
    const auto c = corners(f);
    put(face_measures, f,
        internal::Corrected_measures::of_triangle(
          {internal::to_eigen(get(vpm, c[0])), internal::to_eigen(get(vpm, c[1])), internal::to_eigen(get(vpm, c[2]))},
          {get(normals, c[0]), get(normals, c[1]), get(normals, c[2])}));
  }

  // 3. per vertex: the faces met by the ball, by a breadth-first search over vertices inside it
  struct State {
    decltype(get(CGAL::dynamic_vertex_property_t<std::uint32_t>(), tm)) vertex_stamps;
    decltype(get(CGAL::dynamic_face_property_t<std::uint32_t>(), tm)) face_stamps;
    std::uint32_t stamp = 0;
    std::vector<vertex_descriptor> queue;
  };
  const auto make_state = [&] {
    State s{get(CGAL::dynamic_vertex_property_t<std::uint32_t>(), tm),
            get(CGAL::dynamic_face_property_t<std::uint32_t>(), tm), 0, {}};
    for(auto v : vertices(tm)) put(s.vertex_stamps, v, 0u);
    for(auto f : faces(tm)) put(s.face_stamps, f, 0u);
    return s;
  };
  const auto estimate_at = [&](vertex_descriptor v, State& s) {
    Curvature_estimate<GT> e;
    if(halfedge(v, tm) == boost::graph_traits<TriangleMesh>::null_halfedge()) {
      e.status = Estimate_status::isolated;
      return e;
    }
    if(options.skip_boundary && CGAL::is_border(v, tm)) {
      e.status = Estimate_status::boundary;
      return e;
    }
    if(!(get(normals, v).squaredNorm() > 0) || !(radius > 0)) {
      e.status = Estimate_status::degenerate_neighborhood;
      return e;
    }
    ++s.stamp;  // 4e9 vertices per thread before a wrap-around
    const Eigen::Vector3d center = internal::to_eigen(get(vpm, v));
    const double r2 = radius * radius;
    double mu0 = 0, mu1 = 0, mu2 = 0;
    s.queue.clear();
    s.queue.push_back(v);
    put(s.vertex_stamps, v, s.stamp);
    for(std::size_t i = 0; i < s.queue.size(); ++i) {
      for(auto h : CGAL::halfedges_around_target(s.queue[i], tm)) {
        if(!CGAL::is_border(h, tm)) {
          const face_descriptor f = face(h, tm);
          if(get(s.face_stamps, f) != s.stamp) {
            put(s.face_stamps, f, s.stamp);
            const auto c = corners(f);
            const double w = internal::fraction_in_ball(
              {internal::to_eigen(get(vpm, c[0])), internal::to_eigen(get(vpm, c[1])), internal::to_eigen(get(vpm, c[2]))},
              center, radius);
            const internal::Corrected_measures& m = get(face_measures, f);
            mu0 += w * m.mu0;
            mu1 += w * m.mu1;
            mu2 += w * m.mu2;
          }
        }
        const vertex_descriptor w = source(h, tm);
        if(get(s.vertex_stamps, w) == s.stamp) continue;
        put(s.vertex_stamps, w, s.stamp);
        if((internal::to_eigen(get(vpm, w)) - center).squaredNorm() <= r2) s.queue.push_back(w);
      }
    }
    // mu0 is the corrected area; a ball that is mostly slivers or folded normals has none
    if(!(mu0 > 1e-12 * r2) || !std::isfinite(mu0 + mu1 + mu2)) {
      e.status = Estimate_status::degenerate_neighborhood;
      return e;
    }
    e.mean = mu1 / (2 * mu0);
    e.gauss = mu2 / mu0;
    internal::set_principal_from_mean_and_gauss(e);
    e.status = Estimate_status::ok;
    return e;
  };
  return internal::for_each_vertex_estimate<GT>(tm, curvatures, options.threads, make_state, estimate_at);
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_CORRECTED_CURVATURES_H
