// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_INTERNAL_TRIANGLE_GEOMETRY_H
#define CGAL_HEAD_FEATURES_INTERNAL_TRIANGLE_GEOMETRY_H

// The one place where the per-triangle terms of the one-ring operators are computed, with the
// guards against obtuse and degenerate triangles (GUIDE §11).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL_Head_features {
namespace internal {

/// cot(3 deg): the bound of clamped cotangents, the policy of pmp-library (angles in [3, 177] deg).
constexpr double max_abs_cotangent = 19.081136687728211;

/// a triangle is degenerate when |e1 x e2| <= this times |e1| |e2| at some corner (sin < 1e-12).
constexpr double degenerate_sine = 1e-12;

/// whether a triangle with twice the area `twice_area` and squared edge lengths `sq` is
/// degenerate: |e1 x e2| <= `degenerate_sine` |e1| |e2| at some corner, the largest product of two
/// edge lengths being the strictest corner (zero area or a zero-length edge).
inline bool is_degenerate_triangle(double twice_area, double sq0, double sq1, double sq2)
{
  const double largest_product = std::max({sq0 * sq1, sq1 * sq2, sq2 * sq0});
  return !(twice_area > degenerate_sine * std::sqrt(largest_product)) || !(largest_product > 0);
}

/// what one triangle (p, next, prev), counter-clockwise, gives its corner p.
struct Corner_terms {
  double angle = 0;               ///< interior angle at p (radians)
  double cot_next = 0;            ///< cot of the angle at `next` (opposite the edge p-prev)
  double cot_prev = 0;            ///< cot of the angle at `prev` (opposite the edge p-next)
  double mixed_area = 0;          ///< Meyer's A_mixed share of p
  double area = 0;
  Eigen::Vector3d area_normal = Eigen::Vector3d::Zero();  ///< (next - p) x (prev - p) = 2 area n
  bool degenerate = false;        ///< zero area or a zero-length edge: the terms are unusable
};

/// computes the angle at p, the two cotangents opposite p's edges and Meyer's mixed-area share.
///
/// Mixed area (Meyer et al. 2002, Fig. 4): a non-obtuse triangle gives P the Voronoi share
/// (|PR|^2 cot Q + |PQ|^2 cot R) / 8; an obtuse triangle gives area/2 to the obtuse corner and
/// area/4 to the others. Cotangents are dot / |cross|, clamped to +-cot(3 deg) when asked.
inline Corner_terms corner_terms(const Eigen::Vector3d& p, const Eigen::Vector3d& next,
                                 const Eigen::Vector3d& prev, bool clamp_cotangents)
{
  Corner_terms t;
  const Eigen::Vector3d a = next - p, b = prev - p, c = prev - next;
  t.area_normal = a.cross(b);
  const double twice_area = t.area_normal.norm();
  const double sq_a = a.squaredNorm(), sq_b = b.squaredNorm(), sq_c = c.squaredNorm();
  if(is_degenerate_triangle(twice_area, sq_a, sq_b, sq_c)) {
    t.degenerate = true;
    return t;
  }
  t.area = 0.5 * twice_area;
  const double dot_p = a.dot(b), dot_next = -a.dot(c), dot_prev = b.dot(c);
  t.angle = std::atan2(twice_area, dot_p);
  auto cot = [&](double dot) {
    const double value = dot / twice_area;
    return clamp_cotangents ? std::clamp(value, -max_abs_cotangent, max_abs_cotangent) : value;
  };
  t.cot_next = cot(dot_next);
  t.cot_prev = cot(dot_prev);
  if(dot_p < 0) t.mixed_area = 0.5 * t.area;
  else if(dot_next < 0 || dot_prev < 0) t.mixed_area = 0.25 * t.area;
  else t.mixed_area = (sq_b * t.cot_next + sq_a * t.cot_prev) / 8.0;
  return t;
}

/// signed dihedral angle at an edge a -> b, between the unit normals n_left (of the face in which
/// the edge runs a -> b) and n_right; positive where the surface is convex (bends away from n).
inline double signed_dihedral_angle(const Eigen::Vector3d& n_left, const Eigen::Vector3d& n_right,
                                    const Eigen::Vector3d& a_to_b_unit)
{
  return std::atan2(n_left.cross(n_right).dot(a_to_b_unit), n_left.dot(n_right));
}

} // namespace internal
} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_INTERNAL_TRIANGLE_GEOMETRY_H
