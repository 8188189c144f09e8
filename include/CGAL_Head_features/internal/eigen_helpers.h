// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_INTERNAL_EIGEN_HELPERS_H
#define CGAL_HEAD_FEATURES_INTERNAL_EIGEN_HELPERS_H

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace CGAL_Head_features {
namespace internal {

template <class Point>
Eigen::Vector3d to_eigen(const Point& p)
{
  return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

template <class Vector_3>
Vector_3 to_cgal_vector(const Eigen::Vector3d& v)
{
  return Vector_3(v.x(), v.y(), v.z());
}

/// the geometric traits and the vertex point map of `tm` from CGAL named parameters.
template <class TriangleMesh, class NamedParameters>
struct Mesh_geometry {
  using Geom_traits = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Vertex_point_map = typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type;

  static Vertex_point_map vertex_point_map(const TriangleMesh& tm, const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    return choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                            get_const_property_map(CGAL::vertex_point, tm));
  }
};

} // namespace internal
} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_INTERNAL_EIGEN_HELPERS_H
