// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_SRC_ESTIMATOR_REGISTRY_H
#define CGAL_HEAD_FEATURES_SRC_ESTIMATOR_REGISTRY_H

// The estimators by name, for the concrete mesh type of the tools: the CLI, the contract tests,
// the study and the benchmark all iterate over this one table. Definitions in
// estimator_registry.cpp. A header of the tools library (CGAL_Head_features_tools), not one of the
// installed headers: its functions are defined only in that library.

#include <CGAL_Head_features/curvature/Curvature_estimate.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL_Head_features {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Estimate = Curvature_estimate<Kernel>;
using Estimate_map = Mesh::Property_map<Mesh::Vertex_index, Estimate>;
/// estimator parameters as text, "key" -> "value" (from `--param key=value`).
using Parameter_list = std::map<std::string, std::string>;

/// what an estimator computes natively or derives.
enum Capability : unsigned {
  provides_mean = 1,
  provides_gauss = 2,
  provides_principal = 4,
  provides_directions = 8,
  provides_laplacian = 16
};

struct Estimator_info {
  std::string_view name;         ///< stable id: "meyer", "gb1", "laplacian", ...
  std::string_view aliases;      ///< space-separated other ids ("gb2" for meyer)
  std::string_view description;  ///< one line
  std::string_view source;       ///< the paper
  std::string_view parameters;   ///< accepted keys with defaults, "rings=3 degree=3"
  unsigned capabilities;
  Estimation_report (*run)(const Mesh&, Estimate_map, const Parameter_list&);
};

/// every registered estimator, in a fixed order.
const std::vector<Estimator_info>& estimator_registry();

/// the estimator called `name` (or one of its aliases), or nullptr.
const Estimator_info* find_estimator(std::string_view name);

/// runs the estimator `name`; throws `Invalid_input` for an unknown name or parameter.
Estimation_report run_estimator(std::string_view name, const Mesh& mesh, Estimate_map out,
                                const Parameter_list& parameters = {});

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_SRC_ESTIMATOR_REGISTRY_H
