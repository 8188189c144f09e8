// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include "estimator_registry.h"

#include <CGAL_Head_features/curvature/cotangent_laplacian_curvatures.h>
#include <CGAL_Head_features/curvature/gauss_bonnet_curvatures.h>
#include <CGAL_Head_features/curvature/meyer_curvatures.h>
#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/curvature/hildebrandt_polthier_curvatures.h>
#include <CGAL_Head_features/curvature/paraboloid_fitting_curvatures.h>
#include <CGAL_Head_features/curvature/taubin_curvatures.h>
#include <CGAL_Head_features/curvature/watanabe_belyaev_curvatures.h>
#include <CGAL_Head_features/curvature/jet_fitting_curvatures.h>
#include <CGAL_Head_features/curvature/weighted_mls_curvatures.h>
#include <CGAL_Head_features/curvature/corrected_curvatures.h>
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

Estimation_report run_et(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  Watanabe_belyaev_options options;
  Parameter_reader reader("et", parameters);
  reader.read("normalize_angle_weights", options.normalize_angle_weights);
  reader.finish();
  return compute_watanabe_belyaev_curvatures(mesh, out, options);
}

Estimation_report run_ta(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  Parameter_reader("ta", parameters).finish();
  return compute_taubin_curvatures(mesh, out);
}

Estimation_report run_pf(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  Paraboloid_fitting_options options;
  Parameter_reader reader("pf", parameters);
  reader.read("min_reciprocal_condition", options.min_reciprocal_condition);
  reader.read("grow_to_two_ring", options.grow_to_two_ring);
  reader.finish();
  return compute_paraboloid_fitting_curvatures(mesh, out, options);
}

Estimation_report run_so(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  Parameter_reader("so", parameters).finish();
  return compute_hildebrandt_polthier_curvatures(mesh, out);
}

Estimation_report run_jet(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  Jet_fitting_options options;
  Parameter_reader reader("jet", parameters);
  reader.read("rings", options.rings);
  reader.read("max_rings", options.max_rings);
  reader.read("degree_fitting", options.degree_fitting);
  reader.read("degree_monge", options.degree_monge);
  reader.read("extra_points", options.extra_points);
  reader.read("max_condition_number", options.max_condition_number);
  reader.read("exact_condition_number", options.exact_condition_number);
  reader.read("skip_boundary", options.skip_boundary);
  reader.read("threads", options.threads);
  reader.finish();
  return compute_jet_fitting_curvatures(mesh, out, options);
}

Estimation_report run_mls(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  Weighted_mls_options options;
  Parameter_reader reader("mls", parameters);
  reader.read("rings", options.rings);
  reader.read("max_rings", options.max_rings);
  reader.read("degree", options.degree);
  reader.read("extra_points", options.extra_points);
  reader.read("bandwidth_factor", options.bandwidth_factor);
  reader.read("max_condition_number", options.max_condition_number);
  reader.read("skip_boundary", options.skip_boundary);
  reader.read("threads", options.threads);
  reader.finish();
  return compute_weighted_mls_curvatures(mesh, out, options);
}

Estimation_report run_icc(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  Corrected_curvature_options options;
  Parameter_reader reader("icc", parameters);
  reader.read("ball_radius_factor", options.ball_radius_factor);
  reader.read("normal_rings", options.normal_rings);
  reader.read("normal_degree", options.normal_degree);
  reader.read("skip_boundary", options.skip_boundary);
  reader.read("threads", options.threads);
  reader.finish();
  return compute_corrected_curvatures(mesh, out, options);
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
    {"et", "watanabe_belyaev", "Watanabe-Belyaev: Euler-theorem integrals of edge normal curvatures (seed 001 ET)",
     "Watanabe, Belyaev, Detection of salient curvature features on polygonal surfaces, 2001",
     "normalize_angle_weights=true", provides_mean | provides_gauss | provides_principal, &run_et},
    {"ta", "taubin", "Taubin tensor of edge normal curvatures, principal directions (seed 001 TA)",
     "Taubin, Estimating the tensor of curvature of a surface from a polyhedral approximation, 1995", "",
     provides_mean | provides_gauss | provides_principal | provides_directions, &run_ta},
    {"pf", "paraboloid", "least-squares paraboloid z = ax^2 + bxy + cy^2 on the 1-ring (2-ring fallback) (seed 001 PF)",
     "Hamann, Curvature approximation for triangulated surfaces, 1993",
     "min_reciprocal_condition=1e-8 grow_to_two_ring=true",
     provides_mean | provides_gauss | provides_principal | provides_directions, &run_pf},
    {"so", "hildebrandt_polthier", "Hildebrandt-Polthier edge-based discrete shape operator (seed 001 SO)",
     "Hildebrandt, Polthier, Anisotropic filtering of non-linear surface features, 2004", "",
     provides_mean | provides_gauss | provides_principal | provides_directions, &run_so},
    {"jet", "", "CGAL Monge_via_jet_fitting on the k-ring, oriented by the vertex normal (issue 3 item 5)",
     "Cazals, Pouget, Estimating differential quantities using polynomial fitting of osculating jets, 2005",
     "rings=3 max_rings=6 degree_fitting=3 degree_monge=2 extra_points=3 max_condition_number=1e8 "
     "exact_condition_number=false skip_boundary=false threads=1",
     provides_mean | provides_gauss | provides_principal | provides_directions, &run_jet},
    {"mls", "", "Gaussian-weighted cubic MLS height fit on the k-ring (seed 000 §3.1.2)",
     "seed 000 §3.1.2 after Yoshizawa, Belyaev, Seidel, Fast and robust detection of crest lines on meshes, 2005",
     "rings=3 max_rings=6 degree=3 extra_points=3 bandwidth_factor=1 max_condition_number=1e7 "
     "skip_boundary=false threads=1",
     provides_mean | provides_gauss | provides_principal | provides_directions, &run_mls},
    {"icc", "corrected", "interpolated corrected curvature measures over a ball, jet-fitted normals (issue 3 item 7)",
     "Lachaud, Coeurjolly, Levallois, Romon, Interpolated corrected curvature measures for polygonal surfaces, 2020",
     "ball_radius_factor=1 normal_rings=2 normal_degree=3 skip_boundary=false threads=1",
     provides_mean | provides_gauss | provides_principal, &run_icc},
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
