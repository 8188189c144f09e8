// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include "estimator_study.h"

#include "estimator_registry.h"
#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/curvature/internal/fitting.h>
#include <CGAL_Head_features/curvature/jet_fitting_curvatures.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include "atomic_output.h"
#include "plot.h"

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <numeric>
#include <ostream>
#include <random>
#include <sstream>

namespace CGAL_Head_features {
namespace study {
namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t number_of_resolutions = 4;

using Clock = std::chrono::steady_clock;


/// a surface family; `make(level, ...)` builds the mesh whose sampling cell is 2^-level of the base.
struct Surface_family {
  std::string name;
  std::function<std::vector<Exact_curvature>(unsigned level, bool quick, unsigned seed, Mesh& mesh)> make;
  /// > 0: only vertices with |x|, |y| <= this are evaluated (height fields on [-1, 1]^2)
  double evaluation_window = 0;
};

// The convex hull of jittered samples is ragged: points a fraction of a cell inside it form
// chains of slivers two or three rings deep, where the angle deficit reaches hundreds of times
// the true K (at |x| = 0.997 with 128 cells). Excluding the border and its 1-ring (the seed's rule)
// does not remove them, so height fields are also evaluated on the fixed window [-0.9, 0.9]^2,
// which moreover keeps the compared region the same at every resolution.
constexpr double height_field_window = 0.9;

/// the coarsest meshes (ratio 1); each finer ratio halves the cell size or edge length.
struct Base_resolution {
  std::size_t height_field_cells;  ///< grid cells per side of [-1, 1]^2
  unsigned icosphere_level;        ///< Loop subdivisions of the icosahedron (level 1 is too symmetric)
  std::size_t torus_minor_segments;
};

// The default run's finest meshes have 9-37 k vertices and takes about 15 s of CPU (45-90 s on a
// busy two-core machine); --quick stops at 4-10 k vertices and takes about 4 s of CPU.
constexpr Base_resolution default_base{24, 2, 6};
constexpr Base_resolution quick_base{12, 2, 4};

const std::vector<Surface_family>& surface_families()
{
  auto base = [](bool quick) { return quick ? quick_base : default_base; };
  auto height_field = [base](Height_field (*field)()) {
    return [field, base](unsigned level, bool quick, unsigned seed, Mesh& mesh) {
      const std::size_t cells = base(quick).height_field_cells << level;
      // jitter 1: one uniformly random point per grid cell, as the seed's pseudo-LiDAR sampling
      return make_height_field_mesh(field(), cells, 1.0, seed + level, mesh);
    };
  };
  auto sphere_level = [base](unsigned level, bool quick) { return base(quick).icosphere_level + level; };
  static const std::vector<Surface_family> families{
    {"gaussian_hills", height_field(&gaussian_hills_height_field), height_field_window},
    {"franke", height_field(&franke_height_field), height_field_window},
    {"saddle", height_field(&saddle_height_field), height_field_window},
    {"sphere",
     [sphere_level](unsigned level, bool quick, unsigned, Mesh& mesh) {
       return make_icosphere(1.0, sphere_level(level, quick), mesh);
     }},
    {"sphere_jittered",
     [sphere_level](unsigned level, bool quick, unsigned seed, Mesh& mesh) {
       return make_jittered_icosphere(1.0, sphere_level(level, quick), 0.5, seed + level, mesh);
     }},
    {"torus",
     [base](unsigned level, bool quick, unsigned seed, Mesh& mesh) {
       // nu = 4 nv balances the edge lengths: the mean circle has radius R = 4 r
       const std::size_t nv = base(quick).torus_minor_segments << level;
       return make_torus(2.0, 0.5, 4 * nv, nv, 0.5, seed + level, mesh);
     }},
    {"ellipsoid",
     [sphere_level](unsigned level, bool quick, unsigned, Mesh& mesh) {
       return make_ellipsoid(1.0, 0.75, 0.5, sphere_level(level, quick), mesh);
     }},
  };
  return families;
}

/// the vertices the statistics use: neither on the border nor adjacent to it (the seed removes
/// border vertices; their neighbours lie on the skinny convex-hull triangles of a TIN), and inside
/// the family's evaluation window if it has one.
std::vector<bool> evaluated_vertices(const Mesh& mesh, double window)
{
  std::vector<bool> evaluated(num_vertices(mesh), true);
  for(Mesh::Vertex_index v : vertices(mesh)) {
    const auto& p = mesh.point(v);
    if(window > 0 && (std::fabs(CGAL::to_double(p.x())) > window || std::fabs(CGAL::to_double(p.y())) > window))
      evaluated[v.idx()] = false;
    if(CGAL::is_border(v, mesh)) {
      evaluated[v.idx()] = false;
      for(Mesh::Vertex_index w : CGAL::vertices_around_target(v, mesh)) evaluated[w.idx()] = false;
    }
  }
  return evaluated;
}

double mean_edge_length(const Mesh& mesh)
{
  double sum = 0;
  for(Mesh::Edge_index e : edges(mesh))
    sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(source(e, mesh)), mesh.point(target(e, mesh)))));
  return num_edges(mesh) ? sum / num_edges(mesh) : nan_value;
}

double quantile_of_sorted(const std::vector<double>& sorted, double p)
{
  if(sorted.empty()) return nan_value;
  const double position = p * (sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (position - below) * (sorted[above] - sorted[below]);
}

std::pair<double, double> l1_and_correlation(const std::vector<double>& est, const std::vector<double>& exact,
                                             const std::vector<bool>& keep)
{
  double error = 0, magnitude = 0, n = 0, se = 0, st = 0;
  for(std::size_t i = 0; i < est.size(); ++i)
    if(keep[i]) {
      error += std::fabs(est[i] - exact[i]);
      magnitude += std::fabs(exact[i]);
      se += est[i];
      st += exact[i];
      ++n;
    }
  if(n == 0) return {nan_value, nan_value};
  const double me = se / n, mt = st / n;
  double cov = 0, ve = 0, vt = 0;
  for(std::size_t i = 0; i < est.size(); ++i)
    if(keep[i]) {
      cov += (est[i] - me) * (exact[i] - mt);
      ve += (est[i] - me) * (est[i] - me);
      vt += (exact[i] - mt) * (exact[i] - mt);
    }
  // a constant truth (a sphere) has no correlation; relative to the mean square, a variance at
  // rounding level is constant too
  const bool constant = !(vt > 1e-24 * n * (mt * mt + 1e-300)) || !(ve > 0);
  const double l1 = magnitude > 0 ? error / magnitude : nan_value;
  return {l1, constant ? nan_value : cov / std::sqrt(ve * vt)};
}

std::string format_number(double x, int digits = 6)
{
  if(std::isnan(x)) return "nan";
  std::ostringstream out;
  out << std::setprecision(digits) << x;
  return out.str();
}

std::string format_cell(double x, int digits = 3)
{
  return std::isnan(x) ? "–" : format_number(x, digits);
}

std::string format_order(double x)
{
  if(std::isnan(x)) return "–";
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << x;
  return out.str();
}

std::vector<std::string> split_names(const std::vector<std::string>& items)
{
  std::vector<std::string> names;
  for(const std::string& item : items) {
    std::stringstream in(item);
    for(std::string name; std::getline(in, name, ',');)
      if(!name.empty()) names.push_back(name);
  }
  return names;
}

std::vector<std::string> chosen_methods(const std::vector<std::string>& requested)
{
  std::vector<std::string> methods;
  const auto names = split_names(requested);
  if(names.empty()) {
    for(const Estimator_info& info : estimator_registry()) methods.emplace_back(info.name);
    return methods;
  }
  for(const std::string& name : names) {
    const Estimator_info* info = find_estimator(name);
    if(!info) {
      std::string known;
      for(const Estimator_info& e : estimator_registry()) known += (known.empty() ? "" : ", ") + std::string(e.name);
      throw Invalid_input("compare: unknown estimator '" + name + "' (known: " + known + ")");
    }
    if(std::find(methods.begin(), methods.end(), info->name) == methods.end()) methods.emplace_back(info->name);
  }
  // registry order, so that tables and plots list the methods the same way in every run
  std::vector<std::string> ordered;
  for(const Estimator_info& info : estimator_registry())
    if(std::find(methods.begin(), methods.end(), info.name) != methods.end()) ordered.emplace_back(info.name);
  return ordered;
}

std::vector<std::string> chosen_surfaces(const std::vector<std::string>& requested)
{
  const auto names = split_names(requested);
  const auto& all = study_surface_names();
  if(names.empty()) return all;
  for(const std::string& name : names)
    if(std::find(all.begin(), all.end(), name) == all.end()) {
      std::string known;
      for(const std::string& s : all) known += (known.empty() ? "" : ", ") + s;
      throw Invalid_input("compare: unknown surface '" + name + "' (known: " + known + ")");
    }
  std::vector<std::string> ordered;
  for(const std::string& s : all)
    if(std::find(names.begin(), names.end(), s) != names.end()) ordered.push_back(s);
  return ordered;
}

/// runs `info` with `parameters` on `mesh` and appends one row per quantity (copies of `base`
/// with the metrics against `exact` over the `evaluated` vertices); a throwing run is a failure
/// and its rows have no values.
template <class Row>
void measure_estimator(const Estimator_info& info, const Mesh& mesh, Estimate_map map, const Parameter_list& parameters,
                       const std::vector<Exact_curvature>& exact, const std::vector<bool>& evaluated, Row base,
                       double iqr_factor, const std::string& where, std::vector<Row>& rows,
                       std::vector<std::string>& failures)
{
  for(Mesh::Vertex_index v : vertices(mesh)) map[v] = Estimate();
  std::string failure;
  const auto start = Clock::now();
  try {
    info.run(mesh, map, parameters);
  } catch(const std::exception& e) {
    failure = e.what();
  }
  base.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if(!failure.empty()) failures.push_back(std::string(info.name) + " on " + where + ": " + failure);

  for(const std::string& quantity : study_quantities()) {
    Row row = base;
    row.quantity = quantity;
    const bool mean = quantity == "mean";
    const bool provided = failure.empty() && (info.capabilities & (mean ? provides_mean : provides_gauss));
    std::vector<double> est, truth;
    for(Mesh::Vertex_index v : vertices(mesh)) {
      if(!evaluated[v.idx()]) continue;
      const Estimate& e = map[v];
      const double value = mean ? e.mean : e.gauss;
      if(!provided || !e.is_valid() || !std::isfinite(value)) {
        ++row.n_invalid;
        continue;
      }
      est.push_back(value);
      truth.push_back(mean ? exact[v.idx()].mean : exact[v.idx()].gauss);
    }
    set_error_metrics(row, est, truth, iqr_factor);
    rows.push_back(row);
  }
}

/// the study of one estimator on one mesh with its defaults: one row per quantity.
void evaluate_estimator(const Estimator_info& info, const Mesh& mesh, Estimate_map map,
                        const std::vector<Exact_curvature>& exact, const std::vector<bool>& evaluated,
                        Study_row base, double iqr_factor, Study_result& result)
{
  const std::string where = base.surface + "@" + format_number(base.resolution_ratio);
  measure_estimator(info, mesh, map, {}, exact, evaluated, base, iqr_factor, where, result.rows, result.failures);
}

std::vector<std::string> chosen_noise_surfaces(const Study_options& options, const std::vector<std::string>& chosen)
{
  if(!options.noise_surfaces.empty()) return chosen_surfaces(options.noise_surfaces);
  std::vector<std::string> surfaces;
  for(const std::string& s : chosen)
    if(s == "torus" || s == "franke") surfaces.push_back(s);
  return surfaces.empty() ? chosen : surfaces;
}

/// the noise part of the study (see `Study_options::noise_levels`).
void run_noise_study(const Study_options& options, Study_result& result)
{
  for(const Surface_family& family : surface_families()) {
    if(std::find(result.noise_surfaces.begin(), result.noise_surfaces.end(), family.name) == result.noise_surfaces.end())
      continue;
    Mesh clean;
    const std::vector<Exact_curvature> exact = family.make(options.noise_resolution, options.quick, options.seed, clean);
    const std::vector<bool> evaluated = evaluated_vertices(clean, family.evaluation_window);
    const double edge = mean_edge_length(clean);
    std::vector<Eigen::Vector3d> normals(num_vertices(clean), Eigen::Vector3d::Zero());
    for(Mesh::Vertex_index v : vertices(clean)) {
      const Eigen::Vector3d n = CGAL_Head_features::internal::area_weighted_normal(v, clean, get(CGAL::vertex_point, clean));
      if(n.norm() > 0) normals[v.idx()] = n.normalized();
    }
    // one draw per vertex, shared by the levels: the curves against s are not blurred by resampling
    const std::vector<double> z = standard_normal_draws(num_vertices(clean), options.seed + 7919u);
    Noise_row base;
    base.surface = family.name;
    base.resolution_ratio = result.noise_resolution_ratio;
    base.n_vertices = num_vertices(clean);
    base.n_evaluated = static_cast<std::size_t>(std::count(evaluated.begin(), evaluated.end(), true));
    base.mean_edge_length = edge;
    for(double s : result.noise_levels) {
      Mesh mesh = clean;
      for(Mesh::Vertex_index v : vertices(mesh)) {
        const Eigen::Vector3d d = (s * edge * z[v.idx()]) * normals[v.idx()];
        mesh.point(v) = mesh.point(v) + Kernel::Vector_3(d.x(), d.y(), d.z());
      }
      base.noise = s;
      const auto scale = CGAL_Head_features::internal::estimate_noise_and_curvature_scale(mesh, CGAL::parameters::default_values());
      base.noise_estimate = scale.rho;
      base.curvature_scale = scale.t;
      const std::string where = family.name + "@" + format_number(base.resolution_ratio) + " noise " + format_number(s);
      Estimate_map map = mesh.add_property_map<Mesh::Vertex_index, Estimate>("v:hf_study_estimate").first;
      for(const std::string& method : result.methods) {
        const Estimator_info& info = *find_estimator(method);
        Noise_row row = base;
        row.method = method;
        if(options.progress) options.progress(method + " on " + where);
        measure_estimator(info, mesh, map, {}, exact, evaluated, row, options.outlier_iqr_factor, where,
                          result.noise_rows, result.failures);
        if(!options.bandwidth_sweep) continue;
        for(const Bandwidth_sweep& sweep : study_bandwidth_sweeps()) {
          if(sweep.method != method) continue;
          for(double value : sweep.values) {
            row.parameter = sweep.parameter;
            row.value = value;
            const std::string text = format_number(value);
            if(options.progress) options.progress(method + " " + sweep.parameter + "=" + text + " on " + where);
            measure_estimator(info, mesh, map, {{sweep.parameter, text}}, exact, evaluated, row,
                              options.outlier_iqr_factor, where + " " + sweep.parameter + "=" + text,
                              result.noise_rows, result.failures);
          }
        }
      }
      mesh.remove_property_map(map);
    }
  }
}

void compute_convergence(Study_result& result)
{
  for(const std::string& method : result.methods)
    for(const std::string& surface : result.surfaces)
      for(const std::string& quantity : study_quantities()) {
        std::vector<double> h, l1, l1_trimmed;
        for(const Study_row& row : result.rows)
          if(row.method == method && row.surface == surface && row.quantity == quantity) {
            h.push_back(row.mean_edge_length);
            l1.push_back(row.l1);
            l1_trimmed.push_back(row.l1_trimmed);
          }
        Convergence_row c;
        c.method = method;
        c.surface = surface;
        c.quantity = quantity;
        c.order = observed_order(h, l1);
        c.order_trimmed = observed_order(h, l1_trimmed);
        c.n_resolutions = static_cast<std::size_t>(
          std::count_if(l1.begin(), l1.end(), [](double e) { return std::isfinite(e) && e > 0; }));
        result.convergence.push_back(c);
      }
}

const Study_row* find_row(const Study_result& r, const std::string& method, const std::string& surface,
                          double ratio, const std::string& quantity)
{
  for(const Study_row& row : r.rows)
    if(row.method == method && row.surface == surface && row.resolution_ratio == ratio && row.quantity == quantity)
      return &row;
  return nullptr;
}

const Convergence_row* find_convergence(const Study_result& r, const std::string& method,
                                        const std::string& surface, const std::string& quantity)
{
  for(const Convergence_row& c : r.convergence)
    if(c.method == method && c.surface == surface && c.quantity == quantity) return &c;
  return nullptr;
}

std::string quantity_symbol(const std::string& quantity) { return quantity == "mean" ? "H" : "K"; }

void write_csv(const Study_result& r, std::ostream& out)
{
  out << "method,surface,resolution_ratio,n_vertices,mean_edge_length,quantity,l1,correlation,l1_trimmed,"
         "correlation_trimmed,n_outliers,n_invalid,seconds,n_evaluated\n";
  for(const Study_row& row : r.rows)
    out << row.method << ',' << row.surface << ',' << format_number(row.resolution_ratio) << ',' << row.n_vertices
        << ',' << format_number(row.mean_edge_length, 8) << ',' << row.quantity << ',' << format_number(row.l1, 8)
        << ',' << format_number(row.correlation, 8) << ',' << format_number(row.l1_trimmed, 8) << ','
        << format_number(row.correlation_trimmed, 8) << ',' << row.n_outliers << ',' << row.n_invalid << ','
        << format_number(row.seconds, 4) << ',' << row.n_evaluated << '\n';
}

void write_convergence_csv(const Study_result& r, std::ostream& out)
{
  out << "method,surface,quantity,order,order_trimmed,n_resolutions\n";
  for(const Convergence_row& c : r.convergence)
    out << c.method << ',' << c.surface << ',' << c.quantity << ',' << format_number(c.order, 6) << ','
        << format_number(c.order_trimmed, 6) << ',' << c.n_resolutions << '\n';
}

void write_markdown(const Study_result& r, std::ostream& out)
{
  const double finest = r.resolution_ratios.back();
  out << "# Estimator comparison" << (r.quick ? " (quick run)" : "") << "\n\n"
      << "Estimators: " << [&] {
           std::string s;
           for(const std::string& m : r.methods) s += (s.empty() ? "`" : ", `") + m + "`";
           return s;
         }()
      << ". Seed " << r.seed << ". Total time " << format_number(r.seconds, 3) << " s.\n\n"
      << "Error: normalised L1, sum |est - true| / sum |true|, over the evaluated vertices (not on the border, "
         "not next to it, and for the height fields inside |x|, |y| <= " << format_number(height_field_window)
      << ") where the estimator returned a value. Trimmed: without the outliers, the vertices whose "
         "absolute error exceeds Q3 + " << format_number(r.outlier_iqr_factor) << " IQR of that estimator's errors "
         "on that mesh. Order: the least-squares slope of log error against log mean edge length over the "
         << r.resolution_ratios.size() << " resolutions (error ~ h^order; 0 means no convergence). "
         "Correlation: Pearson; `–` where the truth is constant (sphere) or no value exists.\n\n";
  for(const std::string& failure : r.failures) out << "- estimator failed: " << failure << "\n";
  if(!r.failures.empty()) out << "\n";

  out << "## Meshes\n\n| surface | ratio | vertices | evaluated | mean edge length |\n|---|---|---|---|---|\n";
  for(const std::string& surface : r.surfaces)
    for(double ratio : r.resolution_ratios)
      if(!r.methods.empty())
        if(const Study_row* row = find_row(r, r.methods.front(), surface, ratio, "mean"))
          out << "| " << surface << " | " << format_number(ratio) << " | " << row->n_vertices << " | "
              << row->n_evaluated << " | " << format_number(row->mean_edge_length, 4) << " |\n";
  out << "\n";

  for(const std::string& quantity : study_quantities()) {
    const std::string q = quantity_symbol(quantity);
    out << "## " << (quantity == "mean" ? "Mean curvature H" : "Gaussian curvature K") << "\n\n";
    out << "### Summary: L1 error of " << q << " at ratio " << format_number(finest) << " (order in brackets)\n\n"
        << "| method |";
    for(const std::string& surface : r.surfaces) out << ' ' << surface << " |";
    out << "\n|---|";
    for(std::size_t i = 0; i < r.surfaces.size(); ++i) out << "---|";
    out << "\n";
    for(const std::string& method : r.methods) {
      out << "| " << method << " |";
      for(const std::string& surface : r.surfaces) {
        const Study_row* row = find_row(r, method, surface, finest, quantity);
        const Convergence_row* c = find_convergence(r, method, surface, quantity);
        out << ' ' << format_cell(row ? row->l1 : nan_value) << " (" << format_order(c ? c->order : nan_value)
            << ") |";
      }
      out << "\n";
    }
    out << "\n";
    for(const std::string& surface : r.surfaces) {
      out << "### " << q << " on " << surface << "\n\n| method |";
      for(double ratio : r.resolution_ratios) out << " L1 @" << format_number(ratio) << " |";
      out << " order | L1 trimmed @" << format_number(finest) << " | order trimmed | corr @" << format_number(finest)
          << " | corr trimmed | outliers | no value | seconds |\n|---|";
      for(std::size_t i = 0; i < r.resolution_ratios.size() + 8; ++i) out << "---|";
      out << "\n";
      for(const std::string& method : r.methods) {
        out << "| " << method << " |";
        for(double ratio : r.resolution_ratios) {
          const Study_row* row = find_row(r, method, surface, ratio, quantity);
          out << ' ' << format_cell(row ? row->l1 : nan_value) << " |";
        }
        const Study_row* row = find_row(r, method, surface, finest, quantity);
        const Convergence_row* c = find_convergence(r, method, surface, quantity);
        if(!row || !c) {
          out << "\n";
          continue;
        }
        out << ' ' << format_order(c->order) << " | " << format_cell(row->l1_trimmed) << " | "
            << format_order(c->order_trimmed) << " | " << format_cell(row->correlation) << " | "
            << format_cell(row->correlation_trimmed) << " | " << row->n_outliers << " | " << row->n_invalid << " | "
            << format_number(row->seconds, 2) << " |\n";
      }
      out << "\n";
    }
  }
}

const Noise_row* find_noise_row(const Study_result& r, const std::string& method, const std::string& surface, double s,
                                const std::string& parameter, double value, const std::string& quantity)
{
  for(const Noise_row& row : r.noise_rows)
    if(row.method == method && row.surface == surface && row.noise == s && row.parameter == parameter
       && row.quantity == quantity && (parameter.empty() || row.value == value))
      return &row;
  return nullptr;
}

void write_noise_csv(const Study_result& r, std::ostream& out)
{
  out << "method,surface,resolution_ratio,n_vertices,mean_edge_length,noise,parameter,value,quantity,l1,correlation,"
         "l1_trimmed,correlation_trimmed,n_outliers,n_invalid,seconds,n_evaluated,noise_estimate,curvature_scale\n";
  for(const Noise_row& row : r.noise_rows)
    out << row.method << ',' << row.surface << ',' << format_number(row.resolution_ratio) << ',' << row.n_vertices
        << ',' << format_number(row.mean_edge_length, 8) << ',' << format_number(row.noise) << ','
        << (row.parameter.empty() ? "default" : row.parameter) << ','
        << (row.parameter.empty() ? "" : format_number(row.value)) << ',' << row.quantity << ','
        << format_number(row.l1, 8) << ',' << format_number(row.correlation, 8) << ','
        << format_number(row.l1_trimmed, 8) << ',' << format_number(row.correlation_trimmed, 8) << ','
        << row.n_outliers << ',' << row.n_invalid << ',' << format_number(row.seconds, 4) << ',' << row.n_evaluated
        << ',' << format_number(row.noise_estimate, 4) << ',' << format_number(row.curvature_scale, 4) << '\n';
}

void write_noise_markdown(const Study_result& r, std::ostream& out)
{
  if(r.noise_levels.empty()) return;
  out << "## Noise\n\nEvery vertex moved along its normal by N(0, (s e)^2), e the mean edge length, at ratio "
      << format_number(r.noise_resolution_ratio) << ". L1 error with the defaults (correlation in brackets).\n\n";
  for(const std::string& quantity : study_quantities()) {
    const std::string q = quantity_symbol(quantity);
    for(const std::string& surface : r.noise_surfaces) {
      out << "### " << q << " on " << surface << " against s\n\nEstimated s (the automatic scale's noise estimate):";
      for(double s : r.noise_levels) {
        const Noise_row* row = r.methods.empty() ? nullptr : find_noise_row(r, r.methods.front(), surface, s, "", 0, quantity);
        out << ' ' << format_cell(row ? row->noise_estimate : nan_value);
      }
      out << ".\n\n| method |";
      for(double s : r.noise_levels) out << " s = " << format_number(s) << " |";
      out << "\n|---|";
      for(std::size_t i = 0; i < r.noise_levels.size(); ++i) out << "---|";
      out << "\n";
      for(const std::string& method : r.methods) {
        out << "| " << method << " |";
        for(double s : r.noise_levels) {
          const Noise_row* row = find_noise_row(r, method, surface, s, "", 0, quantity);
          out << ' ' << format_cell(row ? row->l1 : nan_value) << " (" << format_cell(row ? row->correlation : nan_value, 2)
              << ") |";
        }
        out << "\n";
      }
      out << "\n";
    }
  }
  bool any_sweep = false;
  for(const Noise_row& row : r.noise_rows) any_sweep = any_sweep || !row.parameter.empty();
  if(!any_sweep) return;
  out << "## Bandwidth\n\nL1 error of the fitting estimators with one scale parameter set (the others at their "
         "defaults), per noise level s; `default` is the estimator's own choice.\n\n";
  for(const std::string& quantity : study_quantities())
    for(const std::string& surface : r.noise_surfaces)
      for(const Bandwidth_sweep& sweep : study_bandwidth_sweeps()) {
        if(std::find(r.methods.begin(), r.methods.end(), sweep.method) == r.methods.end()) continue;
        out << "### " << quantity_symbol(quantity) << " on " << surface << ": " << sweep.method << " against "
            << sweep.parameter << "\n\n| " << sweep.parameter << " |";
        for(double s : r.noise_levels) out << " s = " << format_number(s) << " |";
        out << "\n|---|";
        for(std::size_t i = 0; i < r.noise_levels.size(); ++i) out << "---|";
        out << "\n";
        auto line = [&](const std::string& label, const std::string& parameter, double value) {
          out << "| " << label << " |";
          for(double s : r.noise_levels) {
            const Noise_row* row = find_noise_row(r, sweep.method, surface, s, parameter, value, quantity);
            out << ' ' << format_cell(row ? row->l1 : nan_value) << " |";
          }
          out << "\n";
        };
        line("default", "", 0);
        for(double value : sweep.values) line(format_number(value), sweep.parameter, value);
        out << "\n";
      }
}

/// L1 against s with the defaults, one panel per noise surface.
std::vector<render::Plot_panel> noise_panels(const Study_result& r, const std::string& quantity)
{
  std::vector<render::Plot_panel> panels;
  for(const std::string& surface : r.noise_surfaces) {
    render::Plot_panel panel;
    panel.title = surface + " @" + format_number(r.noise_resolution_ratio);
    panel.x_label = "noise s (sigma / mean edge)";
    panel.y_label = "L1 error of " + quantity_symbol(quantity);
    panel.log_x = false;
    for(const std::string& method : r.methods) {
      render::Plot_series series;
      series.label = method;
      for(double s : r.noise_levels)
        if(const Noise_row* row = find_noise_row(r, method, surface, s, "", 0, quantity))
          if(std::isfinite(row->l1) && row->l1 > 0) {
            series.x.push_back(s);
            series.y.push_back(row->l1);
          }
      if(!series.x.empty()) panel.series.push_back(std::move(series));
    }
    panels.push_back(std::move(panel));
  }
  return panels;
}

/// L1 against the swept parameter, one panel per noise surface and fitting estimator, one curve
/// per noise level.
std::vector<render::Plot_panel> bandwidth_panels(const Study_result& r, const std::string& quantity)
{
  std::vector<render::Plot_panel> panels;
  for(const std::string& surface : r.noise_surfaces)
    for(const Bandwidth_sweep& sweep : study_bandwidth_sweeps()) {
      if(std::find(r.methods.begin(), r.methods.end(), sweep.method) == r.methods.end()) continue;
      render::Plot_panel panel;
      panel.title = sweep.method + " on " + surface;
      panel.x_label = sweep.parameter;
      panel.y_label = "L1 error of " + quantity_symbol(quantity);
      panel.log_x = false;
      for(double s : r.noise_levels) {
        render::Plot_series series;
        series.label = "s = " + format_number(s);
        for(double value : sweep.values)
          if(const Noise_row* row = find_noise_row(r, sweep.method, surface, s, sweep.parameter, value, quantity))
            if(std::isfinite(row->l1) && row->l1 > 0) {
              series.x.push_back(value);
              series.y.push_back(row->l1);
            }
        if(!series.x.empty()) panel.series.push_back(std::move(series));
      }
      if(!panel.series.empty()) panels.push_back(std::move(panel));
    }
  return panels;
}

std::vector<render::Plot_panel> error_panels(const Study_result& r, const std::string& quantity)
{
  std::vector<render::Plot_panel> panels;
  for(const std::string& surface : r.surfaces) {
    render::Plot_panel panel;
    panel.title = surface;
    panel.x_label = "mean edge length";
    panel.y_label = "L1 error of " + quantity_symbol(quantity);
    for(const std::string& method : r.methods) {
      render::Plot_series series;
      series.label = method;
      for(double ratio : r.resolution_ratios)
        if(const Study_row* row = find_row(r, method, surface, ratio, quantity))
          if(std::isfinite(row->l1) && row->l1 > 0) {
            series.x.push_back(row->mean_edge_length);
            series.y.push_back(row->l1);
          }
      if(!series.x.empty()) panel.series.push_back(std::move(series));
    }
    panels.push_back(std::move(panel));
  }
  return panels;
}

} // namespace

const std::vector<std::string>& study_surface_names()
{
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for(const Surface_family& f : surface_families()) n.push_back(f.name);
    return n;
  }();
  return names;
}

const std::vector<Bandwidth_sweep>& study_bandwidth_sweeps()
{
  static const std::vector<Bandwidth_sweep> sweeps{
    {"jet", "rings", {2, 3, 4, 6, 8, 10}},
    {"mls", "rings", {2, 3, 4, 6, 8, 10}},
    {"mls", "radius_bandwidth_factor", {0.3, 0.5, 0.7, 1}},
    {"icc", "ball_radius_factor", {1, 2, 3, 4, 6}},
  };
  return sweeps;
}

std::vector<double> standard_normal_draws(std::size_t n, unsigned seed)
{
  std::mt19937 random(seed);
  const auto uniform = [&random] { return (double(random()) + 0.5) / 4294967296.0; };  // in (0, 1)
  std::vector<double> z(n);
  for(std::size_t i = 0; i < n; i += 2) {
    const double radius = std::sqrt(-2 * std::log(uniform())), angle = 2 * M_PI * uniform();
    z[i] = radius * std::cos(angle);
    if(i + 1 < n) z[i + 1] = radius * std::sin(angle);
  }
  return z;
}

const std::vector<std::string>& study_quantities()
{
  static const std::vector<std::string> quantities{"mean", "gaussian"};
  return quantities;
}

Error_metrics compare_to_truth(const std::vector<double>& estimated, const std::vector<double>& exact,
                               double iqr_factor)
{
  if(estimated.size() != exact.size()) throw Invalid_input("compare_to_truth: sizes differ");
  Error_metrics m{nan_value, nan_value, nan_value, nan_value, estimated.size(), 0};
  if(estimated.empty()) return m;
  std::vector<double> errors(estimated.size());
  for(std::size_t i = 0; i < errors.size(); ++i) errors[i] = std::fabs(estimated[i] - exact[i]);
  std::vector<double> sorted = errors;
  std::sort(sorted.begin(), sorted.end());
  const double q1 = quantile_of_sorted(sorted, 0.25), q3 = quantile_of_sorted(sorted, 0.75);
  const double fence = q3 + iqr_factor * (q3 - q1);
  std::vector<bool> all(errors.size(), true), kept(errors.size());
  for(std::size_t i = 0; i < errors.size(); ++i) {
    kept[i] = errors[i] <= fence;
    if(!kept[i]) ++m.n_outliers;
  }
  std::tie(m.l1, m.correlation) = l1_and_correlation(estimated, exact, all);
  std::tie(m.l1_trimmed, m.correlation_trimmed) = l1_and_correlation(estimated, exact, kept);
  return m;
}

double observed_order(const std::vector<double>& h, const std::vector<double>& error)
{
  std::vector<double> x, y;
  for(std::size_t i = 0; i < std::min(h.size(), error.size()); ++i)
    if(std::isfinite(h[i]) && h[i] > 0 && std::isfinite(error[i]) && error[i] > 0) {
      x.push_back(std::log(h[i]));
      y.push_back(std::log(error[i]));
    }
  if(x.size() < 2) return nan_value;
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / y.size();
  double sxy = 0, sxx = 0;
  for(std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxx > 0 ? sxy / sxx : nan_value;
}

Study_result run_estimator_study(const Study_options& options)
{
  const auto start = Clock::now();
  Study_result result;
  result.quick = options.quick;
  result.seed = options.seed;
  result.outlier_iqr_factor = options.outlier_iqr_factor;
  result.methods = chosen_methods(options.methods);
  result.surfaces = chosen_surfaces(options.surfaces);
  for(std::size_t level = 0; level < number_of_resolutions; ++level)
    result.resolution_ratios.push_back(std::ldexp(1.0, -static_cast<int>(level)));
  if(!(options.outlier_iqr_factor >= 0)) throw Invalid_input("compare: the outlier IQR factor must be >= 0");

  for(const Surface_family& family : surface_families()) {
    if(std::find(result.surfaces.begin(), result.surfaces.end(), family.name) == result.surfaces.end()) continue;
    for(unsigned level = 0; level < number_of_resolutions; ++level) {
      Mesh mesh;
      const std::vector<Exact_curvature> exact = family.make(level, options.quick, options.seed, mesh);
      const std::vector<bool> evaluated = evaluated_vertices(mesh, family.evaluation_window);
      Study_row base;
      base.surface = family.name;
      base.resolution_ratio = result.resolution_ratios[level];
      base.n_vertices = num_vertices(mesh);
      base.n_evaluated = static_cast<std::size_t>(std::count(evaluated.begin(), evaluated.end(), true));
      base.mean_edge_length = mean_edge_length(mesh);
      Estimate_map map = mesh.add_property_map<Mesh::Vertex_index, Estimate>("v:hf_study_estimate").first;
      for(const std::string& method : result.methods) {
        if(options.progress)
          options.progress(method + " on " + family.name + " @" + format_number(base.resolution_ratio) + " ("
                           + std::to_string(base.n_vertices) + " vertices)");
        base.method = method;
        evaluate_estimator(*find_estimator(method), mesh, map, exact, evaluated, base, options.outlier_iqr_factor,
                           result);
      }
      mesh.remove_property_map(map);
    }
  }
  compute_convergence(result);
  for(double s : options.noise_levels)
    if(!(s >= 0) || !std::isfinite(s)) throw Invalid_input("compare: noise levels must be finite and >= 0");
  if(options.noise_resolution >= number_of_resolutions)
    throw Invalid_input("compare: the noise resolution must be 0.." + std::to_string(number_of_resolutions - 1));
  result.noise_levels = options.noise_levels;
  if(!result.noise_levels.empty()) {
    result.noise_surfaces = chosen_noise_surfaces(options, result.surfaces);
    result.noise_resolution_ratio = result.resolution_ratios[options.noise_resolution];
    run_noise_study(options, result);
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

Study_files write_study_outputs(const Study_result& result, const std::filesystem::path& directory)
{
  const std::filesystem::path output = prepare_output_directory(directory);
  Study_files files;
  files.csv = output / "study.csv";
  files.convergence = output / "convergence.csv";
  files.markdown = output / "study.md";
  write_file_atomically(files.csv, [&](std::ostream& out) { write_csv(result, out); }, false);
  write_file_atomically(files.convergence, [&](std::ostream& out) { write_convergence_csv(result, out); }, false);
  write_file_atomically(files.markdown, [&](std::ostream& out) {
    write_markdown(result, out);
    write_noise_markdown(result, out);
  }, false);
  for(const std::string& quantity : study_quantities()) {
    const std::filesystem::path plot = output / ("error_" + quantity + ".png");
    // four columns: seven panels fill two rows of a screen-shaped figure of about 100 kB
    render::save_plot_png(plot, error_panels(result, quantity), 4, 340, 260);
    files.plots.push_back(plot);
  }
  if(!result.noise_levels.empty() && !result.noise_rows.empty()) {
    files.noise = output / "noise.csv";
    write_file_atomically(files.noise, [&](std::ostream& out) { write_noise_csv(result, out); }, false);
    for(const std::string& quantity : study_quantities()) {
      const std::filesystem::path plot = output / ("noise_" + quantity + ".png");
      render::save_plot_png(plot, noise_panels(result, quantity), 2, 420, 320);
      files.plots.push_back(plot);
      const auto panels = bandwidth_panels(result, quantity);
      if(panels.empty()) continue;
      const std::filesystem::path sweep_plot = output / ("bandwidth_" + quantity + ".png");
      render::save_plot_png(sweep_plot, panels, 3, 340, 260);
      files.plots.push_back(sweep_plot);
    }
  }
  return files;
}

} // namespace study
} // namespace CGAL_Head_features
