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

/// per-corner terms of triangle (p[0], p[1], p[2]); corner i is at p[i].
struct Triangle_terms {
  std::array<double, 3> angle{};        ///< interior angle at each corner (radians)
  std::array<double, 3> cotangent{};    ///< cot of the angle at each corner (clamped if asked)
  std::array<double, 3> mixed_area{};   ///< Meyer's A_mixed share of each corner
  Eigen::Vector3d area_normal = Eigen::Vector3d::Zero();  ///< (p1 - p0) x (p2 - p0) = 2 area n
  double area = 0;
  bool degenerate = false;              ///< zero area or a zero-length edge: terms are unusable
};

/// computes the angles, cotangents and Meyer's mixed-area shares of a triangle.
///
/// Mixed area (Meyer et al. 2003, Fig. 4): a non-obtuse triangle gives corner P the Voronoi share
/// (|PR|^2 cot Q + |PQ|^2 cot R) / 8; an obtuse triangle gives area/2 to the obtuse corner and
/// area/4 to the others.
inline Triangle_terms triangle_terms(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                     const Eigen::Vector3d& p2, bool clamp_cotangents)
{
  Triangle_terms t;
  // e[i] is the edge opposite corner i, from p[i+1] to p[i+2].
  const std::array<Eigen::Vector3d, 3> e{p2 - p1, p0 - p2, p1 - p0};
  t.area_normal = e[2].cross(-e[1]);
  const double twice_area = t.area_normal.norm();
  t.area = 0.5 * twice_area;
  const std::array<double, 3> sq{e[0].squaredNorm(), e[1].squaredNorm(), e[2].squaredNorm()};
  for(int i = 0; i < 3; ++i) {
    // at corner i the two edges are -e[(i+2)%3] (towards p[i+1]) and e[(i+1)%3] (towards p[i+2])
    const double lengths = std::sqrt(sq[(i + 1) % 3] * sq[(i + 2) % 3]);
    if(!(twice_area > degenerate_sine * lengths) || !(lengths > 0)) {
      t.degenerate = true;
      return t;
    }
    const double dot = -e[(i + 2) % 3].dot(e[(i + 1) % 3]);
    t.angle[i] = std::atan2(twice_area, dot);
    double c = dot / twice_area;
    if(clamp_cotangents)
      c = std::clamp(c, -max_abs_cotangent, max_abs_cotangent);
    t.cotangent[i] = c;
  }
  int obtuse = -1;
  for(int i = 0; i < 3; ++i)
    if(t.angle[i] > 0.5 * M_PI) obtuse = i;
  for(int i = 0; i < 3; ++i) {
    if(obtuse < 0) {
      // corner i: edge to p[i+2] (squared length sq[i+1]) is opposite corner i+1, and so on
      t.mixed_area[i] = (sq[(i + 1) % 3] * t.cotangent[(i + 1) % 3]
                         + sq[(i + 2) % 3] * t.cotangent[(i + 2) % 3]) / 8.0;
    } else {
      t.mixed_area[i] = (i == obtuse) ? 0.5 * t.area : 0.25 * t.area;
    }
  }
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
