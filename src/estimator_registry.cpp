// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include <CGAL_Head_features/Estimator_registry.h>

#include <CGAL_Head_features/curvature/cotangent_laplacian_curvatures.h>
#include <CGAL_Head_features/curvature/gauss_bonnet_curvatures.h>
#include <CGAL_Head_features/curvature/meyer_curvatures.h>
#include <CGAL_Head_features/exceptions.h>
// estimator headers: add one include per estimator here

#include "parameter_parsing.h"

#include <sstream>

namespace CGAL_Head_features {
namespace {

Estimation_report run_meyer(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  Meyer_options options;
  Parameter_reader reader("meyer", parameters);
  reader.read("clamp_cotangents", options.clamp_cotangents);
  reader.read("project_on_normal", options.project_on_normal);
  reader.finish();
  return compute_meyer_curvatures(mesh, out, options);
}

Estimation_report run_gb1(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  Parameter_reader("gb1", parameters).finish();
  return compute_gauss_bonnet_curvatures(mesh, out);
}

Estimation_report run_laplacian(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  Cotangent_laplacian_options options;
  Parameter_reader reader("laplacian", parameters);
  reader.read("clamp_cotangents", options.clamp_cotangents);
  reader.finish();
  return compute_cotangent_laplacian_curvatures(mesh, out, options);
}

// estimator runners: add one function per estimator here

} // namespace

const std::vector<Estimator_info>& estimator_registry()
{
  static const std::vector<Estimator_info> registry{
    {"meyer", "gb2", "Meyer mixed-area mean-curvature normal and angle deficit (seed 000 §3.1.1, seed 001 GB2)",
     "Meyer, Desbrun, Schroeder, Barr, Discrete Differential-Geometry Operators for Triangulated 2-Manifolds, 2002",
     "clamp_cotangents=true project_on_normal=true",
     provides_mean | provides_gauss | provides_principal, &run_meyer},
    {"gb1", "", "Gauss-Bonnet with barycentric area: angle deficit and dihedral angles (seed 001 GB1)",
     "Dyn, Hormann, Kim, Levin, Optimizing 3D triangulations using discrete curvature analysis, 2001",
     "", provides_mean | provides_gauss | provides_principal, &run_gb1},
    {"laplacian", "lb cotangent", "modified cotangent Laplace-Beltrami |delta| with barycentric area (seed 000 §3.1.3)",
     "Meyer et al. 2002; seed 000 Eq. 8-9", "clamp_cotangents=true",
     provides_laplacian | provides_mean | provides_gauss | provides_principal, &run_laplacian},
    // registry entries: add one line per estimator here
  };
  return registry;
}

const Estimator_info* find_estimator(std::string_view name)
{
  for(const Estimator_info& info : estimator_registry()) {
    if(info.name == name) return &info;
    std::istringstream aliases{std::string(info.aliases)};
    for(std::string alias; aliases >> alias;)
      if(alias == name) return &info;
  }
  return nullptr;
}

Estimation_report run_estimator(std::string_view name, const Mesh& mesh, Estimate_map out,
                                const Parameter_list& parameters)
{
  const Estimator_info* info = find_estimator(name);
  if(!info) {
    std::string known;
    for(const Estimator_info& e : estimator_registry()) known += std::string(known.empty() ? "" : ", ") + std::string(e.name);
    throw Invalid_input("unknown estimator '" + std::string(name) + "' (known: " + known + ")");
  }
  return info->run(mesh, out, parameters);
}

} // namespace CGAL_Head_features
