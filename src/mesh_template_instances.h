// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_SRC_MESH_TEMPLATE_INSTANCES_H
#define CGAL_HEAD_FEATURES_SRC_MESH_TEMPLATE_INSTANCES_H

// The library's heaviest function templates, instantiated once for `Mesh` with the default named
// parameters in the tools library (mesh_template_instances.cpp). A translation unit that includes
// this header links those instances instead of compiling its own: reading a mesh alone costs a
// translation unit about 20 s of compile time.

#include "estimator_registry.h"
#include <CGAL_Head_features/head.h>
#include <CGAL_Head_features/io/mesh_io.h>

#define CGAL_HEAD_FEATURES_MESH_TEMPLATE_INSTANCES(PREFIX)                                                            \
  PREFIX Read_report read_triangle_mesh<Mesh>(const std::filesystem::path&, Mesh&, const Read_options&);            \
  PREFIX Head_frame_estimate estimate_head_frame<Mesh, CGAL::parameters::Default_named_parameters>(                  \
      const Mesh&, const Head_frame_options&, const CGAL::parameters::Default_named_parameters&);                   \
  PREFIX Eye_fissure find_eye_fissure<Mesh, CGAL::parameters::Default_named_parameters>(                            \
      const Mesh&, const std::vector<Eigen::Vector3d>&, const Face_profile&, int, const Eye_fissure_options&,       \
      const CGAL::parameters::Default_named_parameters&);                                                           \
  PREFIX Ear_points find_ear_points<Mesh, CGAL::parameters::Default_named_parameters>(                              \
      const Mesh&, const Head_frame&, const Face_profile&, bool, const Ear_point_options&,                          \
      const CGAL::parameters::Default_named_parameters&);                                                           \
  PREFIX void find_secondary_control_points<Mesh, CGAL::parameters::Default_named_parameters>(                      \
      const Mesh&, const Head_frame&, const Face_profile&, const std::vector<std::int32_t>&,                        \
      const std::vector<double>&, Landmark_set&, const Secondary_control_point_options&,                            \
      const CGAL::parameters::Default_named_parameters&);

// A build of a few test programs without the tools library (the sanitizer build of the readers'
// tests) defines CGAL_HEAD_FEATURES_NO_EXTERN_INSTANCES and instantiates what it uses itself.
#ifndef CGAL_HEAD_FEATURES_NO_EXTERN_INSTANCES
namespace CGAL_Head_features {
CGAL_HEAD_FEATURES_MESH_TEMPLATE_INSTANCES(extern template)
} // namespace CGAL_Head_features
#endif

#endif // CGAL_HEAD_FEATURES_SRC_MESH_TEMPLATE_INSTANCES_H
