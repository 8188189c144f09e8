// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_RASTERIZE_H
#define CGAL_HEAD_FEATURES_RASTERIZE_H

// Between TINs and regular grids: per-vertex values of a TIN sampled on a grid, point clouds
// thinned to one averaged point per cell, and a grid turned back into a triangle mesh, so that
// curvature can be compared on the TIN and on grids of several resolutions.

#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/terrain/terrain_types.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_terrain
/// how `rasterize_vertex_values` turns vertex values into cell values.
enum class Raster_method {
  cell_mean,          ///< mean of the values of the vertices lying in the cell; NaN in a cell without vertex
  tin_interpolation   ///< the linear interpolation, on the TIN face containing the cell centre, of its 3 vertex values
};

namespace internal {
// More cells than this is a unit mistake (millimetres for metres), not a terrain.
constexpr double max_grid_cells = 4.0e8;
} // namespace internal

/// \ingroup HF_terrain
/// returns an all-NaN grid of square cells of side `cell_size` covering [x_min, x_max] x [y_min,
/// y_max], its corners snapped outwards to multiples of `cell_size` (lower-left corner
/// (floor(x_min / c) c, floor(y_min / c) c), so grids of one cell size computed from different
/// clouds align), with at least one cell per direction; a point on the east or north edge belongs
/// to the last cell (`Terrain_grid::cell_of`).
/// \throws Invalid_input non-finite bounds, x_max < x_min or y_max < y_min, cell_size <= 0 or not
///         finite, or more than 4e8 cells
inline Terrain_grid grid_covering(double x_min, double y_min, double x_max, double y_max, double cell_size,
                                  std::string name = {})
{
  if(!(std::isfinite(x_min) && std::isfinite(y_min) && std::isfinite(x_max) && std::isfinite(y_max)))
    throw Invalid_input("grid_covering: the extent has a non-finite bound");
  if(!(x_max >= x_min && y_max >= y_min))
    throw Invalid_input("grid_covering: empty extent, x_max < x_min or y_max < y_min");
  if(!(std::isfinite(cell_size) && cell_size > 0))
    throw Invalid_input("grid_covering: cell_size must be finite and > 0, got " + std::to_string(cell_size));
  const double x0 = std::floor(x_min / cell_size) * cell_size, y0 = std::floor(y_min / cell_size) * cell_size;
  const auto cells_to_cover = [cell_size](double from, double to) {
    double n = std::max(1.0, std::ceil((to - from) / cell_size));
    if(from + n * cell_size < to) n += 1;  // (to - from) / c rounded down below an integer
    return n;
  };
  const double columns = cells_to_cover(x0, x_max), rows = cells_to_cover(y0, y_max);
  if(columns * rows > internal::max_grid_cells)
    throw Invalid_input("grid_covering: " + std::to_string(columns) + " x " + std::to_string(rows) +
                        " cells of size " + std::to_string(cell_size) + " is too many (limit 4e8); check the units");
  return Terrain_grid(x0, y0, cell_size, std::size_t(columns), std::size_t(rows), std::move(name));
}

namespace internal {

template <class TriangleMesh>
void check_vertex_values(const TriangleMesh& tm, const std::vector<double>& value_of_vertex, const char* caller)
{
  if(value_of_vertex.size() != num_vertices(tm))
    throw Invalid_input(std::string(caller) + ": " + std::to_string(value_of_vertex.size()) + " values for " +
                        std::to_string(num_vertices(tm)) + " vertices");
  if(!CGAL::is_triangle_mesh(tm)) throw Invalid_input(std::string(caller) + ": the mesh has non-triangle faces");
}

inline void check_layout(const Terrain_grid& layout, const char* caller)
{
  if(!(std::isfinite(layout.cell_size) && layout.cell_size > 0 && std::isfinite(layout.x_min) &&
       std::isfinite(layout.y_min)))
    throw Invalid_input(std::string(caller) + ": the grid layout has a non-finite corner or a cell size <= 0");
}

// Cell centres are sampled where every barycentric coordinate is >= -tolerance, so that a centre
// on an edge shared by two faces (common on regular point patterns) is not lost between them.
constexpr double barycentric_tolerance = 1e-12;

} // namespace internal

/// \ingroup HF_terrain
/// returns the grid of `layout` (its corner, cell size and size; the values are ignored) holding
/// the per-vertex values of the TIN `tm`, by `method`:
/// - `cell_mean`: the mean of the finite values of the vertices whose (x, y) lies in the cell;
/// - `tin_interpolation`: at each cell centre, the linear (barycentric) interpolation of the
///   values at the corners of the face containing the centre in xy projection. Each face's xy
///   bounding box is scan-converted over the cell centres it spans and every centre in it is
///   tested, which is O(faces + covered cells) without point location. A face with a NaN corner
///   value or a zero xy area gives nothing.
///
/// Cells that get no value are NaN (outside the TIN, in trimmed areas, in cells without vertex).
/// \param value_of_vertex one value per vertex, in the order of `vertices(tm)`; NaN = no value
/// \throws Invalid_input a value count different from the vertex count, a non-triangle mesh, or a
///         layout with a non-finite corner or a cell size <= 0
template <class TriangleMesh>
Terrain_grid rasterize_vertex_values(const TriangleMesh& tm, const std::vector<double>& value_of_vertex,
                                     const Terrain_grid& layout,
                                     Raster_method method = Raster_method::tin_interpolation)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  internal::check_vertex_values(tm, value_of_vertex, "rasterize_vertex_values");
  internal::check_layout(layout, "rasterize_vertex_values");
  Terrain_grid grid(layout.x_min, layout.y_min, layout.cell_size, layout.columns, layout.rows, layout.name);
  if(grid.values.empty()) return grid;

  const auto vpm = get(CGAL::vertex_point, tm);
  auto position = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  std::size_t n = 0;
  for(vertex_descriptor v : vertices(tm)) put(position, v, n++);
  const auto xyz = [&](vertex_descriptor v) {
    const auto& p = get(vpm, v);
    return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };

  if(method == Raster_method::cell_mean) {
    std::vector<double> sum(grid.values.size(), 0.0);
    std::vector<std::size_t> count(grid.values.size(), 0);
    for(vertex_descriptor v : vertices(tm)) {
      const double value = value_of_vertex[get(position, v)];
      const Eigen::Vector3d p = xyz(v);
      std::size_t column, row;
      if(!std::isfinite(value) || !grid.cell_of(p.x(), p.y(), column, row)) continue;
      sum[row * grid.columns + column] += value;
      ++count[row * grid.columns + column];
    }
    for(std::size_t i = 0; i < sum.size(); ++i)
      if(count[i] > 0) grid.values[i] = sum[i] / double(count[i]);
    return grid;
  }

  const double c = grid.cell_size, top = grid.y_max();
  for(auto f : faces(tm)) {
    std::array<Eigen::Vector3d, 3> corner;
    std::array<double, 3> value;
    int k = 0;
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm), tm)) {
      corner[k] = xyz(v);
      value[k] = value_of_vertex[get(position, v)];
      ++k;
    }
    if(!(std::isfinite(value[0]) && std::isfinite(value[1]) && std::isfinite(value[2]))) continue;
    const Eigen::Vector2d a = corner[0].head<2>(), b = corner[1].head<2>(), d = corner[2].head<2>();
    const double twice_area = (b - a).x() * (d - a).y() - (b - a).y() * (d - a).x();
    if(!(std::abs(twice_area) > 0)) continue;
    const double lo_x = std::min({a.x(), b.x(), d.x()}), hi_x = std::max({a.x(), b.x(), d.x()});
    const double lo_y = std::min({a.y(), b.y(), d.y()}), hi_y = std::max({a.y(), b.y(), d.y()});
    // centre of column i is x_min + (i + 1/2) c; of row j, top - (j + 1/2) c
    const double first_column = std::max(0.0, std::ceil((lo_x - grid.x_min) / c - 0.5));
    const double last_column = std::min(double(grid.columns) - 1, std::floor((hi_x - grid.x_min) / c - 0.5));
    const double first_row = std::max(0.0, std::ceil((top - hi_y) / c - 0.5));
    const double last_row = std::min(double(grid.rows) - 1, std::floor((top - lo_y) / c - 0.5));
    for(double row = first_row; row <= last_row; ++row)
      for(double column = first_column; column <= last_column; ++column) {
        const Eigen::Vector2d q(grid.x_min + (column + 0.5) * c, top - (row + 0.5) * c);
        const double l1 = ((d - b).x() * (q - b).y() - (d - b).y() * (q - b).x()) / twice_area;
        const double l2 = ((a - d).x() * (q - d).y() - (a - d).y() * (q - d).x()) / twice_area;
        const double l3 = 1.0 - l1 - l2;
        const double eps = internal::barycentric_tolerance;
        if(l1 < -eps || l2 < -eps || l3 < -eps) continue;
        grid.at(std::size_t(column), std::size_t(row)) = l1 * value[0] + l2 * value[1] + l3 * value[2];
      }
  }
  return grid;
}

/// \ingroup HF_terrain
/// points thinned to one per grid cell: `points[i]` is the mean (x, y, z) of the input points in
/// cell `cell[i]` (index `row * columns + column` of the layout), in increasing cell order.
struct Cell_average {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::size_t> cell;
};

/// \ingroup HF_terrain
/// averages `points` per cell of `layout` (its values are ignored): one point per non-empty cell,
/// at the mean of the x, y and z of its points, so a cloud can be triangulated at grid resolution
/// without the bias of a fixed point at the cell centre. Points outside the grid or with a
/// non-finite coordinate are ignored.
/// \throws Invalid_input a layout with a non-finite corner or a cell size <= 0
inline Cell_average average_points_per_cell(const std::vector<Eigen::Vector3d>& points, const Terrain_grid& layout)
{
  internal::check_layout(layout, "average_points_per_cell");
  const std::size_t n_cells = layout.columns * layout.rows;
  std::vector<Eigen::Vector3d> sum(n_cells, Eigen::Vector3d::Zero());
  std::vector<std::size_t> count(n_cells, 0);
  for(const Eigen::Vector3d& p : points) {
    std::size_t column, row;
    if(!p.allFinite() || !layout.cell_of(p.x(), p.y(), column, row)) continue;
    sum[row * layout.columns + column] += p;
    ++count[row * layout.columns + column];
  }
  Cell_average result;
  for(std::size_t i = 0; i < n_cells; ++i)
    if(count[i] > 0) {
      result.points.push_back(sum[i] / double(count[i]));
      result.cell.push_back(i);
    }
  return result;
}

/// \ingroup HF_terrain
/// builds into `tm` (cleared first) the triangle mesh of the grid `heights`: one vertex at
/// (column centre x, row centre y, value) per finite cell, and two triangles for every 2x2 block
/// of cells whose four values are finite (split along the south-west to north-east diagonal,
/// counter-clockwise seen from above, so normals point to +z). A finite cell in no complete block
/// gets no vertex. Where two blocks touch only at one cell (diagonal neighbours, the two other
/// blocks around the cell incomplete), that cell centre gets one vertex per block, so that `tm`
/// stays manifold.
/// \param cell_of_vertex if not null, receives the cell index `row * columns + column` of each
///        vertex, in the order of `vertices(tm)` (the vertex index for a `Surface_mesh`)
template <class TriangleMesh>
void grid_to_mesh(const Terrain_grid& heights, TriangleMesh& tm, std::vector<std::size_t>* cell_of_vertex = nullptr)
{
  using Mesh_point = typename boost::property_traits<
      typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
  internal::check_layout(heights, "grid_to_mesh");
  if(heights.values.size() != heights.columns * heights.rows)
    throw Invalid_input("grid_to_mesh: the grid holds " + std::to_string(heights.values.size()) + " values for " +
                        std::to_string(heights.columns) + " x " + std::to_string(heights.rows) + " cells");
  const std::size_t nc = heights.columns, nr = heights.rows;
  // block (i, j) has cells (i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1); row j + 1 is south of row j
  const auto block_complete = [&](std::ptrdiff_t i, std::ptrdiff_t j) {
    if(i < 0 || j < 0 || std::size_t(i) + 1 >= nc || std::size_t(j) + 1 >= nr) return false;
    return std::isfinite(heights.at(i, j)) && std::isfinite(heights.at(i + 1, j)) &&
           std::isfinite(heights.at(i, j + 1)) && std::isfinite(heights.at(i + 1, j + 1));
  };

  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  // per cell: the vertex of its blocks, and a second one for the south-east block of a pinched cell
  std::vector<std::size_t> vertex_of_cell(nc * nr, none), second_vertex_of_cell(nc * nr, none);
  std::vector<Mesh_point> points;
  std::vector<std::size_t> cells;
  const auto new_vertex = [&](std::size_t i, std::size_t j) {
    points.emplace_back(heights.column_centre_x(i), heights.row_centre_y(j), heights.at(i, j));
    cells.push_back(j * nc + i);
    return points.size() - 1;
  };
  for(std::size_t j = 0; j < nr; ++j)
    for(std::size_t i = 0; i < nc; ++i) {
      const std::ptrdiff_t x = std::ptrdiff_t(i), y = std::ptrdiff_t(j);
      const bool nw = block_complete(x - 1, y - 1), ne = block_complete(x, y - 1);
      const bool sw = block_complete(x - 1, y), se = block_complete(x, y);
      if(!(nw || ne || sw || se)) continue;
      vertex_of_cell[j * nc + i] = new_vertex(i, j);
      // the four blocks around a cell are circularly edge-adjacent (nw-ne-se-sw); only two
      // opposite blocks alone share nothing but this cell
      if((nw && se && !ne && !sw) || (ne && sw && !nw && !se)) second_vertex_of_cell[j * nc + i] = new_vertex(i, j);
    }

  std::vector<std::array<std::size_t, 3>> triangles;
  for(std::size_t j = 0; j + 1 < nr; ++j)
    for(std::size_t i = 0; i + 1 < nc; ++i) {
      if(!block_complete(std::ptrdiff_t(i), std::ptrdiff_t(j))) continue;
      const std::size_t nw_cell = j * nc + i, ne_cell = nw_cell + 1, sw_cell = nw_cell + nc, se_cell = sw_cell + 1;
      // this block is the se block of its nw cell, the sw of ne, the ne of sw and the nw of se;
      // the second vertex of a pinched cell belongs to that cell's se block, or its sw block
      const auto pick = [&](std::size_t cell, bool second) {
        return second && second_vertex_of_cell[cell] != none ? second_vertex_of_cell[cell] : vertex_of_cell[cell];
      };
      const std::size_t nw_v = pick(nw_cell, true), ne_v = pick(ne_cell, true);
      const std::size_t sw_v = pick(sw_cell, false), se_v = pick(se_cell, false);
      triangles.push_back({sw_v, se_v, ne_v});
      triangles.push_back({sw_v, ne_v, nw_v});
    }

  CGAL::clear(tm);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, tm);
  if(cell_of_vertex) *cell_of_vertex = std::move(cells);
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_RASTERIZE_H
