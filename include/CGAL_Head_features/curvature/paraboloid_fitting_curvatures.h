// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_PARABOLOID_FITTING_CURVATURES_H
#define CGAL_HEAD_FEATURES_PARABOLOID_FITTING_CURVATURES_H

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/curvature/internal/vertex_frame.h>
#include <CGAL_Head_features/exceptions.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Named_function_parameters.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_curvature
/// options of `compute_paraboloid_fitting_curvatures()`.
struct Paraboloid_fitting_options {
  /// a fit whose 3x3 normal matrix has a reciprocal condition number (LDLT estimate) or a pivot
  /// ratio below this is singular: e.g. four neighbours on two orthogonal lines leave the xy
  /// coefficient undetermined.
  double min_reciprocal_condition = 1e-8;
  /// refit on the 2-ring where the 1-ring has fewer than 3 neighbours or a singular fit
  /// (flag `grown_neighborhood`); `false` reports such vertices at once.
  bool grow_to_two_ring = true;
};

namespace internal {

/// the least-squares fit of the height h = a x^2 + b xy + c y^2 over tangent-plane samples.
class Paraboloid_fit {
public:
  /// `scale`: a length of the neighbourhood, so that the normal matrix is O(1) for any mesh unit.
  Paraboloid_fit(const Tangent_frame& frame, double scale) : frame_(frame), inverse_scale_(1.0 / scale) {}

  /// adds the neighbour at offset `e` from the vertex; its height is below the tangent plane,
  /// h = -<e, n>, so that a surface bending away from the outward normal has a, c > 0.
  void add(const Eigen::Vector3d& e)
  {
    const Eigen::Vector2d t = inverse_scale_ * frame_.tangent_coordinates(e);
    const double h = -inverse_scale_ * e.dot(frame_.n);
    const double xx = t.x() * t.x(), xy = t.x() * t.y(), yy = t.y() * t.y();
    // the upper triangle entry by entry: an Eigen outer product here stalls on store forwarding
    xx_xx_ += xx * xx;
    xx_xy_ += xx * xy;
    xx_yy_ += xx * yy;
    xy_yy_ += xy * yy;
    yy_yy_ += yy * yy;
    right_side_ += Eigen::Vector3d(h * xx, h * xy, h * yy);
    ++count_;
  }

  std::size_t count() const { return count_; }

  /// solves for (a, b, c) in the units of the mesh; false when there are fewer than 3 samples
  /// or the normal matrix is singular.
  bool solve(double min_reciprocal_condition, Eigen::Vector3d& coefficients) const
  {
    if(count_ < 3) return false;
    // rows (x^2, xy, y^2): the (xy, xy) entry equals the (x^2, y^2) one
    Eigen::Matrix3d normal_matrix;
    normal_matrix << xx_xx_, xx_xy_, xx_yy_,
                     xx_xy_, xx_yy_, xy_yy_,
                     xx_yy_, xy_yy_, yy_yy_;
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(normal_matrix);
    if(ldlt.info() != Eigen::Success) return false;
    // Eigen's LDLT solves a singular system as a pseudo-inverse (zero pivots skipped), which keeps
    // rcond() finite: check the pivot ratio too
    const Eigen::Vector3d pivots = ldlt.vectorD();
    if(!(pivots.minCoeff() > min_reciprocal_condition * pivots.maxCoeff()) ||
       !(ldlt.rcond() >= min_reciprocal_condition))
      return false;
    // h/s = a' (x/s)^2 + ... gives a = a'/s
    coefficients = inverse_scale_ * ldlt.solve(right_side_);
    return coefficients.allFinite();
  }

private:
  const Tangent_frame& frame_;
  double inverse_scale_;
  double xx_xx_ = 0, xx_xy_ = 0, xx_yy_ = 0, xy_yy_ = 0, yy_yy_ = 0;
  Eigen::Vector3d right_side_ = Eigen::Vector3d::Zero();
  std::size_t count_ = 0;
};

/// the vertices at graph distance 1 or 2 from v, without v.
template <class TriangleMesh>
std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
two_ring_vertices(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v, const TriangleMesh& tm)
{
  using Vertex = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  std::vector<Vertex> ring;
  for(Vertex w : CGAL::vertices_around_target(v, tm)) ring.push_back(w);
  const std::size_t one_ring_size = ring.size();
  for(std::size_t i = 0; i < one_ring_size; ++i)
    for(Vertex w : CGAL::vertices_around_target(ring[i], tm))
      if(w != v && std::find(ring.begin(), ring.end(), w) == ring.end()) ring.push_back(w);
  return ring;
}

template <class GT, class TriangleMesh, class VertexPointMap>
struct Paraboloid_fitting_evaluation {
  static constexpr bool needs_angles = false;
  const TriangleMesh& tm;
  VertexPointMap vpm;
  Paraboloid_fitting_options options;

  template <class V>
  void operator()(V v, const Vertex_fan& fan, const Eigen::Vector3d& n, Curvature_estimate<GT>& e) const
  {
    const Tangent_frame frame(n);
    const double scale = std::sqrt(fan.area / 3.0);
    Eigen::Vector3d abc;
    Paraboloid_fit one_ring(frame, scale);
    for(const Eigen::Vector3d& edge : fan.edges) one_ring.add(edge);
    bool solved = one_ring.solve(options.min_reciprocal_condition, abc);
    std::size_t count = one_ring.count();
    if(!solved && options.grow_to_two_ring) {
      const Eigen::Vector3d p = to_eigen(get(vpm, v));
      Paraboloid_fit two_ring(frame, scale);
      for(auto w : two_ring_vertices(v, tm)) two_ring.add(to_eigen(get(vpm, w)) - p);
      solved = two_ring.solve(options.min_reciprocal_condition, abc);
      count = two_ring.count();
      e.flags |= grown_neighborhood;
    }
    if(!solved) {
      e.status = count < 3 ? Estimate_status::insufficient_points : Estimate_status::ill_conditioned;
      return;
    }
    // the second fundamental form of the height at the origin (no linear terms: n is taken as exact)
    const double a = abc[0], b = abc[1], c = abc[2];
    const Symmetric_2x2_eigen eigen(2.0 * a, b, 2.0 * c);
    set_principal_with_directions(eigen.lambda, eigen.mu, eigen.first_direction, frame, e);
  }
};

inline void check_paraboloid_fitting_options(const Paraboloid_fitting_options& options)
{
  if(!(options.min_reciprocal_condition >= 0 && options.min_reciprocal_condition < 1))
    throw Invalid_input("compute_paraboloid_fitting_curvatures: min_reciprocal_condition must be in [0, 1)");
}

} // namespace internal

/// \ingroup HF_curvature
/// computes principal curvatures and directions by a least-squares fit of the paraboloid
/// z = a x^2 + b xy + c y^2 to the one-ring in the tangent frame of each vertex (seed 001 Method 5, "PF").
///
/// Method: Hamann, "Curvature approximation for triangulated surfaces", Computing Suppl. 8, 1993.
/// With n the area-weighted vertex normal and (x, y) tangent coordinates of v_i - v, the height is
/// taken below the tangent plane, `z_i = -<n, v_i - v>`, so that a convex surface with outward n is
/// positive; then `H = a + c`, `K = 4 a c - b^2`, and k1 >= k2, d1, d2 are the eigenpairs of
/// [[2a, b], [b, 2c]]. Where the 1-ring has fewer than 3 neighbours or a singular normal matrix
/// (LDLT reciprocal condition below `min_reciprocal_condition`), the 2-ring is used (flag
/// `grown_neighborhood`); if that fails too, status `insufficient_points` or `ill_conditioned`.
/// Native: k1, k2, d1, d2 (and H, K). Boundary vertices: status `boundary`, NaN. A degenerate
/// incident face: `degenerate_neighborhood`, NaN. O(V + F).
///
/// \tparam TriangleMesh a model of `FaceListGraph` (triangulated)
/// \tparam VertexCurvatureMap a `WritablePropertyMap`, vertex_descriptor -> `Curvature_estimate<GT>`
/// \param tm the input mesh; non-triangle faces or options out of range throw `Invalid_input`
/// \param np optional: `vertex_point_map`, `geom_traits`, `vertex_normal_map` (replaces the
///        area-weighted normal)
/// \returns counts per status
template <class TriangleMesh, class VertexCurvatureMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Estimation_report compute_paraboloid_fitting_curvatures(const TriangleMesh& tm, VertexCurvatureMap curvatures,
                                                        const Paraboloid_fitting_options& options = {},
                                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  using Geometry = internal::Mesh_geometry<TriangleMesh, NamedParameters>;
  using GT = typename Geometry::Geom_traits;
  using VPM = typename Geometry::Vertex_point_map;
  internal::require_triangle_mesh(tm, "compute_paraboloid_fitting_curvatures");
  internal::check_paraboloid_fitting_options(options);
  return internal::run_vertex_fan_estimator<GT>(
    tm, curvatures, np,
    internal::Paraboloid_fitting_evaluation<GT, TriangleMesh, VPM>{tm, Geometry::vertex_point_map(tm, np), options});
}

/// \ingroup HF_curvature
/// computes the paraboloid-fitting estimate at the single vertex `v`.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
auto paraboloid_fitting_curvatures_at(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                      const TriangleMesh& tm, const Paraboloid_fitting_options& options = {},
                                      const NamedParameters& np = CGAL::parameters::default_values())
{
  using Geometry = internal::Mesh_geometry<TriangleMesh, NamedParameters>;
  using GT = typename Geometry::Geom_traits;
  using VPM = typename Geometry::Vertex_point_map;
  internal::check_paraboloid_fitting_options(options);
  return internal::vertex_fan_estimate_at<GT>(
    v, tm, np,
    internal::Paraboloid_fitting_evaluation<GT, TriangleMesh, VPM>{tm, Geometry::vertex_point_map(tm, np), options});
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_PARABOLOID_FITTING_CURVATURES_H
