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

#include <iomanip>
#include <sstream>
#include <string>

namespace CGAL_Head_features {
namespace {

// Each estimator's `--param` keys are listed once, in a `visit_*` function over its options
// struct: the same list reads the parameters and prints them with the struct's defaults for
// `--list`, so a default lives only in the options struct.

template <class Field>
void visit_meyer(Meyer_options& o, const Field& field)
{
  field("clamp_cotangents", o.clamp_cotangents);
  field("project_on_normal", o.project_on_normal);
}

template <class Field>
void visit_laplacian(Cotangent_laplacian_options& o, const Field& field)
{
  field("clamp_cotangents", o.clamp_cotangents);
}

template <class Field>
void visit_et(Watanabe_belyaev_options& o, const Field& field)
{
  field("normalize_angle_weights", o.normalize_angle_weights);
}

template <class Field>
void visit_pf(Paraboloid_fitting_options& o, const Field& field)
{
  field("min_reciprocal_condition", o.min_reciprocal_condition);
  field("grow_to_two_ring", o.grow_to_two_ring);
}

template <class Field>
void visit_jet(Jet_fitting_options& o, const Field& field)
{
  field("rings", o.rings);
  field("max_rings", o.max_rings);
  field("degree_fitting", o.degree_fitting);
  field("degree_monge", o.degree_monge);
  field("extra_points", o.extra_points);
  field("max_condition_number", o.max_condition_number);
  field("exact_condition_number", o.exact_condition_number);
  field("skip_boundary", o.skip_boundary);
  field("threads", o.threads);
}

template <class Field>
void visit_mls(Weighted_mls_options& o, const Field& field)
{
  field("rings", o.rings);
  field("max_rings", o.max_rings);
  field("degree", o.degree);
  field("extra_points", o.extra_points);
  field("radius_bandwidth_factor", o.radius_bandwidth_factor);
  field("edge_bandwidth", o.edge_bandwidth);
  field("bandwidth_factor", o.bandwidth_factor);
  field("max_condition_number", o.max_condition_number);
  field("skip_boundary", o.skip_boundary);
  field("threads", o.threads);
}

template <class Field>
void visit_icc(Corrected_curvature_options& o, const Field& field)
{
  field("ball_radius_factor", o.ball_radius_factor);
  field("normal_rings", o.normal_rings);
  field("normal_degree", o.normal_degree);
  field("skip_boundary", o.skip_boundary);
  field("threads", o.threads);
}

std::string format_default(bool value) { return value ? "true" : "false"; }
std::string format_default(unsigned value) { return std::to_string(value); }
std::string format_default(double value)
{
  std::ostringstream out;
  out << std::setprecision(6) << value;
  std::string text = out.str();  // 1e+08 -> 1e8, 1e-08 -> 1e-8
  for(const char* from : {"e+0", "e+", "e-0"}) {
    const std::size_t at = text.find(from);
    if(at != std::string::npos) text.replace(at, std::string(from).size(), std::string(from)[1] == '-' ? "e-" : "e");
  }
  return text;
}

/// "key=default key=default ..." from a default-constructed options struct.
template <class Options, class Visit>
std::string list_parameters(Visit visit)
{
  Options defaults;
  std::string text;
  visit(defaults, [&text](const char* key, auto& value) {
    text += (text.empty() ? "" : " ") + std::string(key) + "=" + format_default(value);
  });
  return text;
}

/// the options struct with the given parameters read into it; throws `Invalid_input`.
template <class Options, class Visit>
Options read_parameters(const char* owner, const Parameter_list& parameters, Visit visit)
{
  Options options;
  Parameter_reader reader(owner, parameters);
  visit(options, [&reader](const char* key, auto& value) { reader.read(key, value); });
  reader.finish();
  return options;
}

#define CGAL_HEAD_FEATURES_VISITOR(name) [](auto& o, const auto& field) { name(o, field); }

Estimation_report run_meyer(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  return compute_meyer_curvatures(
    mesh, out, read_parameters<Meyer_options>("meyer", parameters, CGAL_HEAD_FEATURES_VISITOR(visit_meyer)));
}

Estimation_report run_gb1(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  Parameter_reader("gb1", parameters).finish();
  return compute_gauss_bonnet_curvatures(mesh, out);
}

Estimation_report run_laplacian(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  return compute_cotangent_laplacian_curvatures(
    mesh, out,
    read_parameters<Cotangent_laplacian_options>("laplacian", parameters, CGAL_HEAD_FEATURES_VISITOR(visit_laplacian)));
}

Estimation_report run_et(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  return compute_watanabe_belyaev_curvatures(
    mesh, out, read_parameters<Watanabe_belyaev_options>("et", parameters, CGAL_HEAD_FEATURES_VISITOR(visit_et)));
}

Estimation_report run_ta(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  Parameter_reader("ta", parameters).finish();
  return compute_taubin_curvatures(mesh, out);
}

Estimation_report run_pf(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  return compute_paraboloid_fitting_curvatures(
    mesh, out, read_parameters<Paraboloid_fitting_options>("pf", parameters, CGAL_HEAD_FEATURES_VISITOR(visit_pf)));
}

Estimation_report run_so(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  Parameter_reader("so", parameters).finish();
  return compute_hildebrandt_polthier_curvatures(mesh, out);
}

Estimation_report run_jet(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  return compute_jet_fitting_curvatures(
    mesh, out, read_parameters<Jet_fitting_options>("jet", parameters, CGAL_HEAD_FEATURES_VISITOR(visit_jet)));
}

Estimation_report run_mls(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  return compute_weighted_mls_curvatures(
    mesh, out, read_parameters<Weighted_mls_options>("mls", parameters, CGAL_HEAD_FEATURES_VISITOR(visit_mls)));
}

Estimation_report run_icc(const Mesh& mesh, Estimate_map out, const Parameter_list& parameters)
{
  return compute_corrected_curvatures(
    mesh, out,
    read_parameters<Corrected_curvature_options>("icc", parameters, CGAL_HEAD_FEATURES_VISITOR(visit_icc)));
}

// estimator runners: add one function per estimator here

} // namespace

const std::vector<Estimator_info>& estimator_registry()
{
  // the `--list` strings, from the options structs' defaults (kept alive for the string_views)
  static const std::string meyer = list_parameters<Meyer_options>(CGAL_HEAD_FEATURES_VISITOR(visit_meyer));
  static const std::string laplacian =
    list_parameters<Cotangent_laplacian_options>(CGAL_HEAD_FEATURES_VISITOR(visit_laplacian));
  static const std::string et = list_parameters<Watanabe_belyaev_options>(CGAL_HEAD_FEATURES_VISITOR(visit_et));
  static const std::string pf = list_parameters<Paraboloid_fitting_options>(CGAL_HEAD_FEATURES_VISITOR(visit_pf));
  static const std::string jet = list_parameters<Jet_fitting_options>(CGAL_HEAD_FEATURES_VISITOR(visit_jet));
  static const std::string mls = list_parameters<Weighted_mls_options>(CGAL_HEAD_FEATURES_VISITOR(visit_mls));
  static const std::string icc = list_parameters<Corrected_curvature_options>(CGAL_HEAD_FEATURES_VISITOR(visit_icc));
  static const std::vector<Estimator_info> registry{
    {"meyer", "gb2", "Meyer mixed-area mean-curvature normal and angle deficit (seed 000 §3.1.1, seed 001 GB2)",
     "Meyer, Desbrun, Schroeder, Barr, Discrete Differential-Geometry Operators for Triangulated 2-Manifolds, 2002",
     meyer, provides_mean | provides_gauss | provides_principal, &run_meyer},
    {"gb1", "", "Gauss-Bonnet with barycentric area: angle deficit and dihedral angles (seed 001 GB1)",
     "Dyn, Hormann, Kim, Levin, Optimizing 3D triangulations using discrete curvature analysis, 2001",
     "", provides_mean | provides_gauss | provides_principal, &run_gb1},
    {"laplacian", "lb cotangent", "modified cotangent Laplace-Beltrami |delta| with barycentric area (seed 000 §3.1.3)",
     "Meyer et al. 2002; seed 000 Eq. 8-9", laplacian,
     provides_laplacian | provides_mean | provides_gauss | provides_principal, &run_laplacian},
    {"et", "watanabe_belyaev", "Watanabe-Belyaev: Euler-theorem integrals of edge normal curvatures (seed 001 ET)",
     "Watanabe, Belyaev, Detection of salient curvature features on polygonal surfaces, 2001",
     et, provides_mean | provides_gauss | provides_principal, &run_et},
    {"ta", "taubin", "Taubin tensor of edge normal curvatures, principal directions (seed 001 TA)",
     "Taubin, Estimating the tensor of curvature of a surface from a polyhedral approximation, 1995", "",
     provides_mean | provides_gauss | provides_principal | provides_directions, &run_ta},
    {"pf", "paraboloid", "least-squares paraboloid z = ax^2 + bxy + cy^2 on the 1-ring (2-ring fallback) (seed 001 PF)",
     "Hamann, Curvature approximation for triangulated surfaces, 1993",
     pf,
     provides_mean | provides_gauss | provides_principal | provides_directions, &run_pf},
    {"so", "hildebrandt_polthier", "Hildebrandt-Polthier edge-based discrete shape operator (seed 001 SO)",
     "Hildebrandt, Polthier, Anisotropic filtering of non-linear surface features, 2004", "",
     provides_mean | provides_gauss | provides_principal | provides_directions, &run_so},
    {"jet", "", "CGAL Monge_via_jet_fitting on the k-ring, oriented by the vertex normal (issue 3 item 5)",
     "Cazals, Pouget, Estimating differential quantities using polynomial fitting of osculating jets, 2005",
     jet,
     provides_mean | provides_gauss | provides_principal | provides_directions, &run_jet},
    {"mls", "", "Gaussian-weighted cubic MLS height fit on the k-ring (seed 000 §3.1.2)",
     "seed 000 §3.1.2 after Yoshizawa, Belyaev, Seidel, Fast and robust detection of crest lines on meshes, 2005",
     mls,
     provides_mean | provides_gauss | provides_principal | provides_directions, &run_mls},
    {"icc", "corrected", "interpolated corrected curvature measures over a ball, jet-fitted normals (issue 3 item 7)",
     "Lachaud, Coeurjolly, Levallois, Romon, Interpolated corrected curvature measures for polygonal surfaces, 2020",
     icc,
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
