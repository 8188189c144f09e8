// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_CURVATURE_INTERNAL_ONE_RING_MEASURES_H
#define CGAL_HEAD_FEATURES_CURVATURE_INTERNAL_ONE_RING_MEASURES_H

// What the one-ring operators (Meyer, GB1, cotangent Laplace-Beltrami) gather per vertex from
// its incident faces: angle sum, barycentric and mixed areas, the cotangent Laplacian sum and an
// area-weighted normal. Gathered per vertex, with no temporary per-vertex table: on large meshes
// the fresh pages of such a table cost more than the corner terms computed again.

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>
#include <CGAL_Head_features/internal/triangle_geometry.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <string>

namespace CGAL_Head_features {
namespace internal {

struct One_ring_measures {
  double angle_sum = 0;          ///< sum of the incident corner angles
  double area_third = 0;         ///< S_i / 3, a third of the incident face areas
  double area_mixed = 0;         ///< Meyer's A_mixed
  Eigen::Vector3d cotangent_sum = Eigen::Vector3d::Zero();  ///< sum_j (cot a + cot b)(x_i - x_j)
  Eigen::Vector3d area_normal = Eigen::Vector3d::Zero();    ///< sum of 2 area n over incident faces
  bool degenerate = false;       ///< an incident face is degenerate
  bool has_face = false;

  void add_corner(const Corner_terms& t, const Eigen::Vector3d& p, const Eigen::Vector3d& next,
                  const Eigen::Vector3d& prev)
  {
    has_face = true;
    if(t.degenerate) {
      degenerate = true;
      return;
    }
    angle_sum += t.angle;
    area_third += t.area / 3.0;
    area_mixed += t.mixed_area;
    // edge (p, next) is opposite the corner at prev, edge (p, prev) opposite the one at next
    cotangent_sum += t.cot_prev * (p - next) + t.cot_next * (p - prev);
    area_normal += t.area_normal;
  }

  /// the angle deficit 2 pi - sum theta; meaningful at interior vertices only.
  double angle_deficit() const { return 2.0 * M_PI - angle_sum; }

  /// the status of an interior/border vertex before any method-specific check.
  Estimate_status status(bool on_border) const
  {
    if(!has_face) return Estimate_status::isolated;
    if(on_border) return Estimate_status::boundary;
    if(degenerate || !(area_mixed > 0) || !(area_third > 0) || !(area_normal.squaredNorm() > 0))
      return Estimate_status::degenerate_neighborhood;
    return Estimate_status::ok;
  }
};

/// the one-ring measures of a single vertex, from its incident faces (same terms as above).
template <class TriangleMesh, class VertexPointMap>
One_ring_measures one_ring_measures_at(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                       const TriangleMesh& tm, VertexPointMap vpm,
                                       bool clamp_cotangents)
{
  One_ring_measures m;
  for(auto h : CGAL::halfedges_around_target(v, tm)) {
    if(CGAL::is_border(h, tm)) continue;
    // h ends at v: corner order (v, next vertex, previous vertex) follows the face
    const auto hn = next(h, tm);
    const Eigen::Vector3d p = to_eigen(get(vpm, v)), pn = to_eigen(get(vpm, target(hn, tm))),
                          pp = to_eigen(get(vpm, source(h, tm)));
    m.add_corner(corner_terms(p, pn, pp, clamp_cotangents), p, pn, pp);
  }
  return m;
}


/// an orientation reference normal per vertex: the user's `vertex_normal_map` if given,
/// else the area-weighted normal of the incident faces (free from the same face pass).
template <class TriangleMesh, class NamedParameters>
struct Reference_normal {
  static constexpr bool given =
    !CGAL::parameters::is_default_parameter<NamedParameters, CGAL::internal_np::vertex_normal_map_t>::value;

  template <class VertexDescriptor>
  static Eigen::Vector3d at(VertexDescriptor v, const One_ring_measures& m, const NamedParameters& np)
  {
    if constexpr(given) {
      const auto vnm = CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_normal_map);
      return to_eigen(get(vnm, v));
    } else {
      (void)v; (void)np;
      return m.area_normal;
    }
  }
};

/// throws `Invalid_input` unless every face of `tm` is a triangle.
template <class TriangleMesh>
void require_triangle_mesh(const TriangleMesh& tm, const char* function)
{
  if(!CGAL::is_triangle_mesh(tm))
    throw Invalid_input(std::string(function) + ": the mesh has non-triangular faces");
}

/// the estimate at one vertex from its measures (GUIDE §3.4): status checks, then
/// `evaluate(measures, unit_normal, estimate)` where the vertex is valid.
template <class GeomTraits, class TriangleMesh, class NamedParameters, class Evaluate>
Curvature_estimate<GeomTraits>
one_ring_estimate(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                  const TriangleMesh& tm, const One_ring_measures& m, const NamedParameters& np,
                  Evaluate& evaluate)
{
  Curvature_estimate<GeomTraits> e;
  e.status = m.status(static_cast<bool>(CGAL::is_border(v, tm)));
  if(e.status != Estimate_status::ok) return e;
  const Eigen::Vector3d n = Reference_normal<TriangleMesh, NamedParameters>::at(v, m, np);
  const double n_norm = n.norm();
  if(n_norm > 0 && std::isfinite(n_norm))
    evaluate(v, m, Eigen::Vector3d(n / n_norm), e);
  else
    e.status = Estimate_status::degenerate_neighborhood;
  return e;
}

/// the skeleton shared by the one-ring estimators: every vertex is evaluated from its incident
/// faces and written, failures included.
template <class GeomTraits, class TriangleMesh, class VertexCurvatureMap, class NamedParameters,
          class Evaluate>
Estimation_report run_one_ring_estimator(const TriangleMesh& tm, VertexCurvatureMap out,
                                         bool clamp_cotangents, const NamedParameters& np,
                                         Evaluate evaluate)
{
  const auto vpm = Mesh_geometry<TriangleMesh, NamedParameters>::vertex_point_map(tm, np);
  Estimation_report report;
  for(auto v : vertices(tm)) {
    const auto e = one_ring_estimate<GeomTraits>(v, tm, one_ring_measures_at(v, tm, vpm, clamp_cotangents), np,
                                                 evaluate);
    put(out, v, e);
    report.add(e.status);
  }
  return report;
}

/// the same estimate at the single vertex `v`, from its incident faces only.
template <class GeomTraits, class TriangleMesh, class NamedParameters, class Evaluate>
Curvature_estimate<GeomTraits>
one_ring_estimate_at(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                     const TriangleMesh& tm, bool clamp_cotangents, const NamedParameters& np,
                     Evaluate evaluate)
{
  const auto vpm = Mesh_geometry<TriangleMesh, NamedParameters>::vertex_point_map(tm, np);
  return one_ring_estimate<GeomTraits>(v, tm, one_ring_measures_at(v, tm, vpm, clamp_cotangents),
                                       np, evaluate);
}

} // namespace internal
} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_CURVATURE_INTERNAL_ONE_RING_MEASURES_H
