// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_MORPHOMETRY_H
#define CGAL_HEAD_FEATURES_MORPHOMETRY_H

// First-order morphometric variables of a terrain TIN, per vertex: slope (how steep) and aspect
// (which way the ground faces). Curvatures, the second-order variables, come from the curvature
// estimators; `curvature_values_by_vertex` lays them out like the slope and aspect vectors so all
// four can be rasterised the same way.

#include <CGAL_Head_features/curvature/Curvature_estimate.h>
#include <CGAL_Head_features/exceptions.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_terrain
/// options of the slope and aspect computation.
struct Morphometry_options {
  /// a vertex with a slope at most this (degrees) is flat: its aspect is NaN, as a direction of a
  /// level surface is meaningless and round-off would otherwise give a random one
  double flat_slope_degrees = 1e-6;
};

/// \ingroup HF_terrain
/// counts of `compute_vertex_slope_aspect`: vertices, flat ones (slope defined, aspect NaN) and
/// undefined ones (isolated, or all incident faces degenerate: slope and aspect NaN).
struct Morphometry_report {
  std::size_t n_vertices = 0, n_flat = 0, n_undefined = 0;
};

/// \ingroup HF_terrain
/// slope and aspect, in degrees, of a surface with upward normal direction `normal` (any length,
/// flipped to +z first): slope = atan2(sqrt(nx^2 + ny^2), nz), 0 for level ground, 90 for a
/// wall; aspect = atan2(nx, ny) in [0, 360), clockwise from north (0 = north, 90 = east), the
/// downslope direction, since the horizontal part of the upward normal points downhill (on
/// z = a x + b y the normal is (-a, -b, 1)). A zero normal gives NaN for both, a slope at most
/// `flat_slope_degrees` a NaN aspect.
inline std::array<double, 2> slope_aspect_of_normal(Eigen::Vector3d normal, double flat_slope_degrees = 1e-6)
{
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  constexpr double degrees = 180.0 / 3.14159265358979323846;
  if(!(normal.norm() > 0) || !normal.allFinite()) return {nan, nan};
  if(normal.z() < 0) normal = -normal;
  const double horizontal = std::hypot(normal.x(), normal.y());
  const double slope = std::atan2(horizontal, normal.z()) * degrees;
  if(!(slope > flat_slope_degrees)) return {slope, nan};
  double aspect = std::atan2(normal.x(), normal.y()) * degrees;
  if(aspect < 0) aspect += 360;
  if(aspect >= 360) aspect -= 360;
  return {slope, aspect};
}

/// \ingroup HF_terrain
/// computes per vertex the slope and aspect (degrees, `slope_aspect_of_normal`) of the
/// area-weighted vertex normal, the sum over the incident faces of (b - a) x (c - a), i.e. twice
/// the face area times its unit normal. Area weighting is the discrete gradient of the linear
/// TIN surface averaged over the one-ring, so on a plane it is exact whatever the triangle
/// shapes, and the thin hull slivers of a TIN weigh next to nothing. Border vertices get the
/// average of their existing faces. The mesh is a terrain, so the normal is flipped to +z if it
/// points down (the TIN's faces are counter-clockwise from above and need no flip).
///
/// `VertexSlopeMap` and `VertexAspectMap` are writable property maps from vertex to `double`.
/// \param np `vertex_point_map` (default: the mesh's internal point map)
/// \throws Invalid_input a non-triangle mesh, or a negative or non-finite `flat_slope_degrees`
template <class TriangleMesh, class VertexSlopeMap, class VertexAspectMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Morphometry_report compute_vertex_slope_aspect(const TriangleMesh& tm, VertexSlopeMap slope_degrees,
                                               VertexAspectMap aspect_degrees, const Morphometry_options& options = {},
                                               const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using VPM = typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type;
  const VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                   get_const_property_map(CGAL::vertex_point, tm));
  if(!CGAL::is_triangle_mesh(tm)) throw Invalid_input("compute_vertex_slope_aspect: the mesh has non-triangle faces");
  if(!(std::isfinite(options.flat_slope_degrees) && options.flat_slope_degrees >= 0))
    throw Invalid_input("compute_vertex_slope_aspect: flat_slope_degrees must be finite and >= 0, got " +
                        std::to_string(options.flat_slope_degrees));

  const auto xyz = [&](auto v) {
    const auto& p = get(vpm, v);
    return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  Morphometry_report report;
  for(auto v : vertices(tm)) {
    ++report.n_vertices;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    if(halfedge(v, tm) != boost::graph_traits<TriangleMesh>::null_halfedge())
      for(auto f : CGAL::faces_around_target(halfedge(v, tm), tm)) {
        if(f == boost::graph_traits<TriangleMesh>::null_face()) continue;
        std::array<Eigen::Vector3d, 3> corner;
        int k = 0;
        for(auto w : CGAL::vertices_around_face(halfedge(f, tm), tm)) corner[k++] = xyz(w);
        normal += (corner[1] - corner[0]).cross(corner[2] - corner[0]);
      }
    const std::array<double, 2> slope_aspect = slope_aspect_of_normal(normal, options.flat_slope_degrees);
    if(std::isnan(slope_aspect[0])) ++report.n_undefined;
    else if(std::isnan(slope_aspect[1])) ++report.n_flat;
    put(slope_degrees, v, slope_aspect[0]);
    put(aspect_degrees, v, slope_aspect[1]);
  }
  return report;
}

/// \ingroup HF_terrain
/// slope and aspect per vertex as vectors, in the order of `vertices(tm)` (the vertex index for a
/// `Surface_mesh`), ready for `rasterize_vertex_values`.
struct Vertex_slope_aspect {
  std::vector<double> slope_degrees, aspect_degrees;
  Morphometry_report report;
};

/// \ingroup HF_terrain
/// returns `compute_vertex_slope_aspect` as vectors in the order of `vertices(tm)`.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Vertex_slope_aspect vertex_slope_aspect_values(const TriangleMesh& tm, const Morphometry_options& options = {},
                                               const NamedParameters& np = CGAL::parameters::default_values())
{
  auto slope = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  auto aspect = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  Vertex_slope_aspect result;
  result.report = compute_vertex_slope_aspect(tm, slope, aspect, options, np);
  for(auto v : vertices(tm)) {
    result.slope_degrees.push_back(get(slope, v));
    result.aspect_degrees.push_back(get(aspect, v));
  }
  return result;
}

/// \ingroup HF_terrain
/// mean and Gaussian curvature per vertex, in the order of `vertices(tm)`, from an estimator's
/// output map; NaN where the estimate is not `ok` (the estimators already write NaN there, this
/// makes it hold for any map).
struct Vertex_curvature_values {
  std::vector<double> mean, gauss;
};

/// \ingroup HF_terrain
/// copies H and K out of `curvatures` (a readable map from vertex to `Curvature_estimate<GT>`)
/// into vectors in the order of `vertices(tm)`, NaN for vertices whose status is not `ok`.
template <class TriangleMesh, class VertexCurvatureMap>
Vertex_curvature_values curvature_values_by_vertex(const TriangleMesh& tm, VertexCurvatureMap curvatures)
{
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  Vertex_curvature_values values;
  for(auto v : vertices(tm)) {
    const auto& estimate = get(curvatures, v);
    const bool ok = estimate.is_valid();
    values.mean.push_back(ok ? CGAL::to_double(estimate.mean) : nan);
    values.gauss.push_back(ok ? CGAL::to_double(estimate.gauss) : nan);
  }
  return values;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_MORPHOMETRY_H
