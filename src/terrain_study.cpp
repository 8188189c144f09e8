// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include "terrain_study.h"

#include "estimator_registry.h"
#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/terrain/rasterize.h>
#include <CGAL_Head_features/terrain/terrain_tin.h>

#include "atomic_output.h"
#include "estimator_study.h"
#include "plot.h"

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>

namespace CGAL_Head_features {
namespace study {
namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t no_index = std::numeric_limits<std::size_t>::max();
using Clock = std::chrono::steady_clock;

std::string format_number(double x, int digits = 6)
{
  if(std::isnan(x)) return "nan";
  std::ostringstream out;
  out << std::setprecision(digits) << x;
  return out.str();
}

std::string format_cell(double x, int digits = 3) { return std::isnan(x) ? "–" : format_number(x, digits); }

std::vector<std::string> chosen_methods(const std::vector<std::string>& requested)
{
  std::vector<std::string> wanted;
  for(const std::string& name : requested) {
    const Estimator_info* info = find_estimator(name);
    if(!info) throw Invalid_input("compare --terrain: unknown estimator '" + name + "'");
    wanted.emplace_back(info->name);
  }
  std::vector<std::string> ordered;
  for(const Estimator_info& info : estimator_registry())
    if(wanted.empty() || std::find(wanted.begin(), wanted.end(), info.name) != wanted.end())
      ordered.emplace_back(info.name);
  return ordered;
}

/// the convex hull of the xy projection, counter-clockwise.
std::vector<Kernel::Point_2> convex_hull_xy(const std::vector<Eigen::Vector3d>& points)
{
  std::vector<Kernel::Point_2> xy;
  xy.reserve(points.size());
  for(const Eigen::Vector3d& p : points) xy.emplace_back(p.x(), p.y());
  std::vector<Kernel::Point_2> hull;
  CGAL::convex_hull_2(xy.begin(), xy.end(), std::back_inserter(hull));
  return hull;
}

/// the x interval [lo, hi] where the horizontal line at `y` crosses the convex polygon `hull`;
/// empty (lo > hi) when it misses it. A convex polygon meets a line in one interval, so the
/// in-hull test of a whole grid row costs one pass over the hull edges.
std::pair<double, double> hull_span_at(const std::vector<Kernel::Point_2>& hull, double y)
{
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for(std::size_t i = 0; i < hull.size(); ++i) {
    const auto& a = hull[i];
    const auto& b = hull[(i + 1) % hull.size()];
    const double ya = a.y(), yb = b.y();
    if((y < std::min(ya, yb)) || (y > std::max(ya, yb))) continue;
    if(ya == yb) {
      lo = std::min({lo, a.x(), b.x()});
      hi = std::max({hi, a.x(), b.x()});
      continue;
    }
    const double x = a.x() + (y - ya) / (yb - ya) * (b.x() - a.x());
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return {lo, hi};
}

/// flags the cells whose centre lies in the hull.
std::vector<bool> cells_in_hull(const Terrain_grid& layout, const std::vector<Kernel::Point_2>& hull)
{
  std::vector<bool> inside(layout.rows * layout.columns, false);
  if(hull.size() < 3) return inside;
  for(std::size_t row = 0; row < layout.rows; ++row) {
    const auto [lo, hi] = hull_span_at(hull, layout.row_centre_y(row));
    for(std::size_t column = 0; column < layout.columns; ++column) {
      const double x = layout.column_centre_x(column);
      inside[row * layout.columns + column] = x >= lo && x <= hi;
    }
  }
  return inside;
}

/// false on border vertices and their neighbours: the convex-hull slivers of a TIN and the
/// one-sided rings of a grid edge give values that say nothing about the surface.
std::vector<bool> interior_vertices(const Mesh& mesh)
{
  std::vector<bool> interior(num_vertices(mesh), true);
  for(Mesh::Vertex_index v : vertices(mesh))
    if(CGAL::is_border(v, mesh)) {
      interior[v.idx()] = false;
      for(Mesh::Vertex_index w : CGAL::vertices_around_target(v, mesh)) interior[w.idx()] = false;
    }
  return interior;
}

/// runs `info` on `mesh`, returning the message of an exception (empty on success).
std::string run_into(const Estimator_info& info, const Mesh& mesh, Estimate_map map)
{
  for(Mesh::Vertex_index v : vertices(mesh)) map[v] = Estimate();
  try {
    info.run(mesh, map, {});
  } catch(const std::exception& e) {
    return e.what();
  }
  return {};
}

struct Paired_meshes {
  Mesh tin, grid;
  std::vector<std::pair<Mesh::Vertex_index, Mesh::Vertex_index>> pairs;  ///< (TIN vertex, grid vertex) of one cell
};

Paired_meshes build_paired_meshes(const Cell_average& average, const Terrain_grid& layout)
{
  Paired_meshes meshes;
  std::vector<std::size_t> point_of_vertex;
  build_terrain_tin(average.points, meshes.tin, Tin_options{}, &point_of_vertex);

  Terrain_grid heights = layout;
  heights.name = "height";
  std::fill(heights.values.begin(), heights.values.end(), nan_value);
  for(std::size_t i = 0; i < average.points.size(); ++i) heights.values[average.cell[i]] = average.points[i].z();
  std::vector<std::size_t> cell_of_vertex;
  grid_to_mesh(heights, meshes.grid, &cell_of_vertex);

  std::vector<std::size_t> grid_vertex_of_cell(heights.values.size(), no_index);
  for(std::size_t v = 0; v < cell_of_vertex.size(); ++v) grid_vertex_of_cell[cell_of_vertex[v]] = v;
  const std::vector<bool> tin_interior = interior_vertices(meshes.tin);
  const std::vector<bool> grid_interior = interior_vertices(meshes.grid);
  for(Mesh::Vertex_index v : vertices(meshes.tin)) {
    if(!tin_interior[v.idx()]) continue;
    const std::size_t g = grid_vertex_of_cell[average.cell[point_of_vertex[v.idx()]]];
    if(g == no_index || !grid_interior[g]) continue;
    meshes.pairs.emplace_back(v, Mesh::Vertex_index(static_cast<Mesh::size_type>(g)));
  }
  return meshes;
}

void compare_method(const Estimator_info& info, Paired_meshes& meshes, double cell_size, double iqr_factor,
                    Smoothing_study_result& result)
{
  Estimate_map tin_map = meshes.tin.add_property_map<Mesh::Vertex_index, Estimate>("v:hf_smoothing").first;
  Estimate_map grid_map = meshes.grid.add_property_map<Mesh::Vertex_index, Estimate>("v:hf_smoothing").first;
  const auto start = Clock::now();
  std::string failure = run_into(info, meshes.tin, tin_map);
  if(failure.empty()) failure = run_into(info, meshes.grid, grid_map);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if(!failure.empty())
    result.failures.push_back(std::string(info.name) + " at cell " + format_number(cell_size) + ": " + failure);

  for(const std::string& quantity : study_quantities()) {
    const bool mean = quantity == "mean";
    if(!(info.capabilities & (mean ? provides_mean : provides_gauss))) continue;
    Smoothing_row row;
    row.method = std::string(info.name);
    row.quantity = quantity;
    row.cell_size = cell_size;
    row.seconds = seconds;
    std::vector<double> on_tin, on_grid;
    if(failure.empty())
      for(const auto& [t, g] : meshes.pairs) {
        const Estimate &a = tin_map[t], &b = grid_map[g];
        const double va = mean ? a.mean : a.gauss, vb = mean ? b.mean : b.gauss;
        if(a.is_valid() && b.is_valid() && std::isfinite(va) && std::isfinite(vb)) {
          on_tin.push_back(va);
          on_grid.push_back(vb);
        }
      }
    row.n_used = on_tin.size();
    // the grid plays the truth: the seed measures how far the irregular TIN is from it
    set_error_metrics(row, on_tin, on_grid, iqr_factor);
    result.rows.push_back(row);
  }
  meshes.tin.remove_property_map(tin_map);
  meshes.grid.remove_property_map(grid_map);
}

const Smoothing_row* find_row(const Smoothing_study_result& r, const std::string& method, double cell_size,
                              const std::string& quantity)
{
  for(const Smoothing_row& row : r.rows)
    if(row.method == method && row.cell_size == cell_size && row.quantity == quantity) return &row;
  return nullptr;
}

bool method_provides(const std::string& method, const std::string& quantity)
{
  const Estimator_info* info = find_estimator(method);
  return info && (info->capabilities & (quantity == "mean" ? provides_mean : provides_gauss));
}

void write_csv(const Smoothing_study_result& r, std::ostream& out)
{
  out << "method,quantity,cell_size,n_used,l1,correlation,l1_trimmed,correlation_trimmed,n_outliers,seconds\n";
  for(const Smoothing_row& row : r.rows)
    out << row.method << ',' << row.quantity << ',' << format_number(row.cell_size) << ',' << row.n_used << ','
        << format_number(row.l1, 8) << ',' << format_number(row.correlation, 8) << ','
        << format_number(row.l1_trimmed, 8) << ',' << format_number(row.correlation_trimmed, 8) << ','
        << row.n_outliers << ',' << format_number(row.seconds, 4) << '\n';
}

void write_markdown(const Smoothing_study_result& r, std::ostream& out)
{
  out << "# Smoothing study (seed 001, approach 2)\n\n"
      << "Input: " << (r.input.empty() ? "points" : r.input) << ", " << r.n_points << " points. Total time "
      << format_number(r.seconds, 3) << " s.\n\n"
      << "At each cell size the points are averaged per cell; the estimators run on the Delaunay TIN of the cell "
         "means (irregular) and on the regular grid of the same means (vertices at the cell centres), and the TIN "
         "values are compared with the grid values of the same cell. Error: normalised L1, sum |tin - grid| / "
         "sum |grid|; correlation: Pearson. Cells on or next to the border of either mesh, and cells where the "
         "estimator gave no value on one of them, are left out. Trimmed: without the cells whose absolute "
         "difference exceeds Q3 + " << format_number(r.outlier_iqr_factor) << " IQR.\n\n";
  for(const std::string& failure : r.failures) out << "- estimator failed: " << failure << "\n";
  if(!r.failures.empty()) out << "\n";

  out << "## Cell sizes\n\n| cell size | cells in hull | filled | filled fraction | TIN vertices | grid vertices "
         "| compared | used |\n|---|---|---|---|---|---|---|---|\n";
  for(const Smoothing_resolution& s : r.resolutions)
    out << "| " << format_number(s.cell_size) << " | " << s.n_cells_in_hull << " | " << s.n_filled_cells << " | "
        << format_number(s.filled_fraction, 3) << " | " << s.n_tin_vertices << " | " << s.n_grid_vertices << " | "
        << s.n_compared << " | " << (s.used ? "yes" : "no: " + s.dropped_because) << " |\n";
  out << "\n";

  std::vector<double> used;
  for(const Smoothing_resolution& s : r.resolutions)
    if(s.used) used.push_back(s.cell_size);
  for(const std::string& quantity : study_quantities()) {
    out << "## " << (quantity == "mean" ? "Mean curvature H" : "Gaussian curvature K")
        << ": L1 error / correlation (trimmed L1 in brackets)\n\n| method |";
    for(double c : used) out << " cell " << format_number(c) << " |";
    out << "\n|---|";
    for(std::size_t i = 0; i < used.size(); ++i) out << "---|";
    out << "\n";
    for(const std::string& method : r.methods) {
      if(!method_provides(method, quantity)) continue;
      out << "| " << method << " |";
      for(double c : used) {
        const Smoothing_row* row = find_row(r, method, c, quantity);
        if(!row) out << " – |";
        else out << ' ' << format_cell(row->l1) << " / " << format_cell(row->correlation, 2) << " ("
                 << format_cell(row->l1_trimmed) << ") |";
      }
      out << "\n";
    }
    out << "\n";
  }
}

std::vector<render::Plot_panel> smoothing_panels(const Smoothing_study_result& r, const std::string& quantity)
{
  const std::string symbol = quantity == "mean" ? "H" : "K";
  render::Plot_panel error, correlation;
  error.title = "L1 error of " + symbol + ", TIN vs grid";
  correlation.title = "correlation of " + symbol + ", TIN vs grid";
  error.x_label = correlation.x_label = "cell size";
  error.y_label = "L1 error";
  correlation.y_label = "Pearson r";
  correlation.log_y = false;
  for(const std::string& method : r.methods) {
    if(!method_provides(method, quantity)) continue;
    render::Plot_series e{method, {}, {}}, c{method, {}, {}};
    for(const Smoothing_resolution& s : r.resolutions) {
      const Smoothing_row* row = s.used ? find_row(r, method, s.cell_size, quantity) : nullptr;
      if(!row) continue;
      e.x.push_back(s.cell_size);
      e.y.push_back(row->l1);
      c.x.push_back(s.cell_size);
      c.y.push_back(row->correlation);
    }
    error.series.push_back(e);
    correlation.series.push_back(c);
  }
  return {error, correlation};
}

} // namespace

Smoothing_study_result run_smoothing_study(const std::vector<Eigen::Vector3d>& points,
                                           const Smoothing_study_options& options,
                                           const std::string& input_description)
{
  const auto start = Clock::now();
  if(points.size() < 3) throw Invalid_input("smoothing study: needs at least 3 points, got " + std::to_string(points.size()));
  if(options.cell_sizes.empty()) throw Invalid_input("smoothing study: no cell size");
  for(double c : options.cell_sizes)
    if(!(std::isfinite(c) && c > 0)) throw Invalid_input("smoothing study: cell sizes must be positive");
  if(!(options.outlier_iqr_factor >= 0)) throw Invalid_input("smoothing study: the outlier IQR factor must be >= 0");

  Smoothing_study_result result;
  result.input = input_description;
  result.n_points = points.size();
  result.outlier_iqr_factor = options.outlier_iqr_factor;
  result.methods = chosen_methods(options.methods);

  Eigen::Vector3d lo = points.front(), hi = points.front();
  for(const Eigen::Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const std::vector<Kernel::Point_2> hull = convex_hull_xy(points);

  for(double cell_size : options.cell_sizes) {
    Smoothing_resolution s;
    s.cell_size = cell_size;
    const Terrain_grid layout = grid_covering(lo.x(), lo.y(), hi.x(), hi.y(), cell_size, "height");
    const std::vector<bool> inside = cells_in_hull(layout, hull);
    s.n_cells_in_hull = static_cast<std::size_t>(std::count(inside.begin(), inside.end(), true));
    const Cell_average average = average_points_per_cell(points, layout);
    s.n_filled_cells = average.points.size();
    std::size_t filled_inside = 0;
    for(std::size_t cell : average.cell) filled_inside += inside[cell] ? 1 : 0;
    s.filled_fraction = s.n_cells_in_hull ? double(filled_inside) / double(s.n_cells_in_hull) : 0.0;
    if(s.filled_fraction < options.min_filled_fraction)
      s.dropped_because = "only " + format_number(100 * s.filled_fraction, 3) + " % of the cells in the hull hold a point (< " +
                          format_number(100 * options.min_filled_fraction, 3) + " %)";
    else if(s.n_filled_cells < options.min_filled_cells)
      s.dropped_because = "only " + std::to_string(s.n_filled_cells) + " cells hold a point (< " +
                          std::to_string(options.min_filled_cells) + ")";
    s.used = s.dropped_because.empty();
    if(!s.used) {
      result.resolutions.push_back(s);
      continue;
    }
    if(options.progress) options.progress("cell " + format_number(cell_size) + ": TIN and grid of " +
                                          std::to_string(s.n_filled_cells) + " cell means");
    Paired_meshes meshes = build_paired_meshes(average, layout);
    s.n_tin_vertices = num_vertices(meshes.tin);
    s.n_grid_vertices = num_vertices(meshes.grid);
    s.n_compared = meshes.pairs.size();
    result.resolutions.push_back(s);
    for(const std::string& method : result.methods) {
      if(options.progress) options.progress("cell " + format_number(cell_size) + ": " + method);
      compare_method(*find_estimator(method), meshes, cell_size, options.outlier_iqr_factor, result);
    }
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

Smoothing_study_files write_smoothing_study_outputs(const Smoothing_study_result& result,
                                                    const std::filesystem::path& directory,
                                                    const std::vector<std::filesystem::path>& inputs)
{
  const std::filesystem::path output = prepare_output_directory(directory, inputs);
  Smoothing_study_files files;
  files.csv = output / "study.csv";
  files.markdown = output / "study.md";
  write_file_atomically(files.csv, [&](std::ostream& out) { write_csv(result, out); }, false, inputs);
  write_file_atomically(files.markdown, [&](std::ostream& out) { write_markdown(result, out); }, false, inputs);
  const bool any_used = std::any_of(result.resolutions.begin(), result.resolutions.end(),
                                    [](const Smoothing_resolution& s) { return s.used; });
  if(any_used)
    for(const std::string& quantity : study_quantities()) {
      const std::filesystem::path plot = output / ("smoothing_" + quantity + ".png");
      render::save_plot_png(plot, smoothing_panels(result, quantity), 2, 480, 360);
      files.plots.push_back(plot);
    }
  return files;
}

} // namespace study
} // namespace CGAL_Head_features
