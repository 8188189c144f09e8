// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
// `head_features curvature` and `head_features select`: per-vertex evaluation, thresholding and
// k-ring morphology on one mesh, written as PLY (MeshLab reads `quality`) and CSV.
#include "atomic_output.h"
#include "cli_commands.h"
#include "cli_common.h"
#include "colour_maps.h"
#include "mesh_template_instances.h"
#include "parameter_parsing.h"

#include "estimator_registry.h"
#include <CGAL_Head_features/internal/number_parsing.h>
#include <CGAL_Head_features/io/mesh_io.h>
#include <CGAL_Head_features/io/scalar_export.h>
#include <CGAL_Head_features/property_names.h>
#include <CGAL_Head_features/selection.h>

#include <chrono>
#include <iostream>
#include <limits>
#include <sstream>

namespace CGAL_Head_features {
namespace cli {
namespace {

const std::vector<Flag> estimator_flags{
  {"method", true, false, "estimator id (see --list); default meyer"},
  {"param", true, true, "estimator parameter key=value (repeatable, or k1=v1,k2=v2)"},
  {"quantity", true, false, "mean|gaussian|kmax|kmin|laplacian|abs_mean; default mean (laplacian for --method laplacian)"},
  {"o", true, false, "output PLY (binary)"},
  {"ascii", false, false, "write ASCII PLY instead of binary"},
  {"quiet", false, false, "no progress or summary"},
};

struct Evaluated_mesh {
  Mesh mesh;
  Read_report read;
  Estimation_report estimation;
  Estimate_map estimates;
  Mesh::Property_map<Mesh::Vertex_index, double> values;
  Quantity quantity = Quantity::mean;
  std::string method;
  double seconds = 0;
};

Parameter_list collect_parameters(const Arguments& args)
{
  Parameter_list all;
  for(const std::string& text : args.get_all("param"))
    for(const auto& [key, value] : parse_parameter_list(text)) all[key] = value;
  return all;
}

void print_warnings(const Read_report& report, bool quiet)
{
  if(quiet) return;
  for(const std::string& w : report.warnings) std::cerr << "warning: " << report.file << ": " << w << "\n";
}

/// reads IN, runs the estimator, evaluates the quantity: the common first half of both commands.
Evaluated_mesh evaluate(const Arguments& args, const std::string& command, Progress& progress)
{
  Evaluated_mesh out;
  const std::string input = required_input(args, command);
  out.method = args.get_or("method", "meyer");
  const Estimator_info* info = find_estimator(out.method);
  if(!info) {
    std::string known;
    for(const auto& e : estimator_registry()) known += (known.empty() ? "" : ", ") + std::string(e.name);
    throw Usage_error("unknown --method '" + out.method + "' (known: " + known + ")");
  }
  const std::string default_quantity = (info->capabilities & provides_mean) ? "mean" : "laplacian";
  try {
    out.quantity = parse_quantity(args.get_or("quantity", info->name == "laplacian" ? "laplacian" : default_quantity));
  } catch(const Invalid_input& e) {
    throw Usage_error(e.what());
  }
  if(!args.get("o")) throw Usage_error(command + ": missing -o OUT.ply");

  progress.step("reading " + input);
  out.read = read_triangle_mesh(input, out.mesh);
  print_warnings(out.read, args.has("quiet"));
  progress.step("estimating curvature (" + std::string(info->name) + ")");
  out.estimates = out.mesh.add_property_map<Mesh::Vertex_index, Estimate>("v:hf_estimate").first;
  const auto start = std::chrono::steady_clock::now();
  out.estimation = info->run(out.mesh, out.estimates, collect_parameters(args));
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.values = out.mesh.add_property_map<Mesh::Vertex_index, double>("v:hf_value").first;
  evaluate_quantity(out.mesh, out.estimates, out.quantity, out.values);
  return out;
}

/// writes the PLY with every exported property, the estimate struct and scratch maps removed.
void write_output_ply(Evaluated_mesh& data, const Arguments& args, const std::string& input)
{
  export_quality(data.mesh, data.values);
  export_file_vertices(data.mesh, data.read.mesh_to_file);
  data.mesh.remove_property_map(data.estimates);
  data.mesh.remove_property_map(data.values);
  const bool binary = !args.has("ascii");
  write_file_atomically(*args.get("o"), [&](std::ostream& os) { write_ply(os, data.mesh, binary); }, binary, {input});
}

std::string status_summary(const Estimation_report& report)
{
  std::ostringstream out;
  out << report.n_valid() << " valid";
  for(std::size_t s = 1; s < number_of_estimate_statuses; ++s)
    if(report.per_status[s] > 0) out << ", " << report.per_status[s] << " " << status_name(static_cast<Estimate_status>(s));
  return out.str();
}

std::vector<double> finite_values(const Mesh& mesh, Mesh::Property_map<Mesh::Vertex_index, double> values)
{
  std::vector<double> all;
  for(auto v : mesh.vertices()) all.push_back(values[v]);
  return all;
}

bool signed_quantity(Quantity q) { return q != Quantity::laplacian && q != Quantity::abs_mean; }

int curvature_command(const std::vector<std::string>& raw)
{
  std::vector<Flag> flags = estimator_flags;
  flags.push_back({"csv", true, false, "also write one CSV row per vertex"});
  flags.push_back({"list", false, false, "list the registered estimators and exit"});
  const Arguments args(raw, flags);
  if(args.help_requested()) {
    std::cout << help_text("head_features curvature IN --method M [--quantity Q] -o OUT.ply [--csv OUT.csv]",
                           "Estimates per-vertex curvature and writes it as PLY properties k1 k2 mean gaussian "
                           "(laplacian) valid status, the chosen quantity as `quality`, and a colour map.",
                           flags);
    return exit_ok;
  }
  if(args.has("list")) {
    for(const Estimator_info& e : estimator_registry()) {
      std::cout << e.name;
      if(!e.aliases.empty()) std::cout << " (" << e.aliases << ")";
      std::cout << "\n    " << e.description << "\n    source: " << e.source;
      if(!e.parameters.empty()) std::cout << "\n    parameters: " << e.parameters;
      std::cout << "\n";
    }
    return exit_ok;
  }
  Progress progress(args.has("quiet"));
  const std::string input = required_input(args, "curvature");
  // both writes would go to one path and the later rename would silently drop the CSV
  if(const auto csv = args.get("csv"); csv && args.get("o") && same_file_path(*csv, *args.get("o")))
    throw Usage_error("--csv and -o name the same file '" + *csv + "'");
  Evaluated_mesh data = evaluate(args, "curvature", progress);
  const bool laplacian = (find_estimator(data.method)->capabilities & provides_laplacian) != 0;
  Scalar_export_options export_options;
  export_options.laplacian = laplacian;
  export_curvature_scalars(data.mesh, data.estimates, export_options);
  const auto values = finite_values(data.mesh, data.values);
  const bool is_signed = signed_quantity(data.quantity);
  const render::Value_range range = render::robust_range(values, 2, 98, is_signed);
  const render::Colour_map map = is_signed ? render::Colour_map::diverging : render::Colour_map::sequential;
  export_colors(data.mesh, [&](Mesh::Vertex_index v) {
    const render::Rgb c = render::map_colour(data.values[v], range, map);
    return CGAL::IO::Color(c.r, c.g, c.b);
  });
  progress.step("writing");
  if(const auto csv = args.get("csv"))
    write_file_atomically(*csv, [&](std::ostream& os) { write_curvature_csv(os, data.mesh, data.estimates, laplacian, data.read.mesh_to_file); },
                          false, {input});
  write_output_ply(data, args, input);
  progress.done();
  if(!args.has("quiet"))
    std::cout << data.method << ": " << data.read.n_vertices << " vertices, " << status_summary(data.estimation)
              << "; " << data.seconds * 1e9 / std::max<std::size_t>(1, data.read.n_vertices) << " ns/vertex\n";
  return exit_ok;
}

/// "A:B", "A:", ":B", "average", "below_average", "pN" (percentile N and above).
Threshold parse_threshold(const std::string& text)
{
  if(text == "average") return Threshold::average();
  if(text == "below_average") return Threshold::below_average();
  const auto colon = text.find(':');
  if(colon == std::string::npos)
    throw Usage_error("--threshold expects A:B, A:, :B, average or below_average, got '" + text + "'");
  auto number = [&text](const std::string& part, double fallback) {
    if(part.empty()) return fallback;
    return internal::checked_number<Usage_error>(part, "--threshold '" + text + "'", true);
  };
  const double inf = std::numeric_limits<double>::infinity();
  const double a = number(text.substr(0, colon), -inf), b = number(text.substr(colon + 1), inf);
  if(a > b) throw Usage_error("--threshold " + text + ": the lower bound exceeds the upper bound");
  return Threshold::interval(a, b);
}

int select_command(const std::vector<std::string>& raw)
{
  std::vector<Flag> flags = estimator_flags;
  flags.push_back({"threshold", true, false, "A:B (open ends allowed: 10: or :-5), average or below_average"});
  flags.push_back({"normalize", false, false, "normalise to percent of the largest |value| first (seed 000 Eq. 10)"});
  flags.push_back({"truncate", true, false, "truncate the top P % of values first (seed 000 §3.1.3)"});
  flags.push_back({"ops", true, false, "morphology, e.g. close:5,open:5,close:5,dilate:5"});
  const Arguments args(raw, flags);
  if(args.help_requested()) {
    std::cout << help_text("head_features select IN --method M --quantity Q (--threshold A:B | --threshold average) "
                           "[--normalize] [--truncate P] [--ops OPS] -o OUT.ply",
                           "Thresholds a per-vertex evaluation into a vertex set, applies k-ring morphology and "
                           "writes the set (`selected`, uint8), its components (`component`, int32, -1 outside) "
                           "and colours as PLY.",
                           flags);
    return exit_ok;
  }
  if(!args.get("threshold")) throw Usage_error("select: missing --threshold");
  const Threshold threshold = parse_threshold(*args.get("threshold"));
  std::vector<Morphology_op> ops;
  try {
    ops = parse_morphology_ops(args.get_or("ops", ""));
  } catch(const Invalid_input& e) {
    throw Usage_error(e.what());
  }
  const double truncate = args.get_number("truncate", 0);
  if(!(truncate >= 0 && truncate < 100)) throw Usage_error("--truncate expects a percentage in [0, 100)");

  Progress progress(args.has("quiet"));
  const std::string input = required_input(args, "select");
  Evaluated_mesh data = evaluate(args, "select", progress);
  if(truncate > 0) truncate_top_percent(data.mesh, data.values, truncate);
  if(args.has("normalize")) normalize_to_percent(data.mesh, data.values);
  progress.step("thresholding and morphology");
  auto selected = data.mesh.add_property_map<Mesh::Vertex_index, std::uint8_t>(property_names::selected, 0).first;
  const std::size_t thresholded = select_vertices(data.mesh, data.values, threshold, selected);
  const std::size_t final_count = apply_morphology(data.mesh, selected, ops);
  auto components = data.mesh.add_property_map<Mesh::Vertex_index, std::int32_t>(property_names::component, -1).first;
  const std::size_t n_components = label_vertex_regions(data.mesh, selected, components);
  export_colors(data.mesh, [&](Mesh::Vertex_index v) {
    const render::Rgb c = render::categorical_colour(components[v]);
    return CGAL::IO::Color(c.r, c.g, c.b);
  });
  progress.step("writing");
  write_output_ply(data, args, input);
  progress.done();
  if(!args.has("quiet"))
    std::cout << "selected " << final_count << " of " << data.read.n_vertices << " vertices (" << thresholded
              << " by the threshold" << (ops.empty() ? "" : ", then " + morphology_ops_to_string(ops)) << ") in "
              << n_components << " components\n";
  return exit_ok;
}

} // namespace

int run_curvature_command(const std::vector<std::string>& args) { return curvature_command(args); }
int run_select_command(const std::vector<std::string>& args) { return select_command(args); }

} // namespace cli
} // namespace CGAL_Head_features
