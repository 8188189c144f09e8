// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_VERTEX_REGIONS_H
#define CGAL_HEAD_FEATURES_VERTEX_REGIONS_H

// Connected regions of a vertex selection (the important areas of seed 000 §3.3). Regions are
// vertex-based with the edge adjacency of the morphology; PMP::connected_components is face-based
// (Facts §4), so it would split a region joined only through a vertex or merge nothing for
// selections without whole faces.

#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>
#include <CGAL_Head_features/selection/selection_morphology.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_selection
/// labels the connected regions of the selected vertices (edge-connected, as in the morphology),
/// writing a region id to every vertex: -1 where unselected, 0 for the largest region, 1 for the
/// next, and so on.
///
/// Regions of equal size are ordered by their first vertex in `vertices(tm)` order (the vertex
/// index for Surface_mesh), so the labelling is deterministic. One breadth-first pass: O(V + E).
///
/// \tparam FaceGraph a model of `FaceGraph`
/// \tparam VertexSelectionMap a `ReadablePropertyMap`, vertex_descriptor -> `bool` or an integer type
/// \tparam VertexRegionMap a `ReadWritePropertyMap`, vertex_descriptor -> a signed integer type
///         (`std::int32_t` exports to PLY; Facts §3)
/// \returns the number of regions
template <class FaceGraph, class VertexSelectionMap, class VertexRegionMap>
std::size_t label_vertex_regions(const FaceGraph& tm, VertexSelectionMap selection, VertexRegionMap region_ids)
{
  using vertex_descriptor = typename boost::graph_traits<FaceGraph>::vertex_descriptor;
  using Id = typename boost::property_traits<VertexRegionMap>::value_type;
  constexpr Id unlabelled = -2;  // selected but not reached yet
  for(auto v : vertices(tm))
    put(region_ids, v, static_cast<bool>(get(selection, v)) ? unlabelled : Id(-1));

  // the vertices of region r, in discovery order, are order[offsets[r] .. offsets[r+1])
  std::vector<vertex_descriptor> order;
  std::vector<std::size_t> offsets{0};
  for(auto seed : vertices(tm)) {
    if(get(region_ids, seed) != unlabelled) continue;
    const Id discovery_id = static_cast<Id>(offsets.size() - 1);
    put(region_ids, seed, discovery_id);
    order.push_back(seed);
    for(std::size_t i = offsets.back(); i < order.size(); ++i)
      internal::for_each_vertex_neighbor(order[i], tm, [&](vertex_descriptor u) {
        if(get(region_ids, u) == unlabelled) {
          put(region_ids, u, discovery_id);
          order.push_back(u);
        }
      });
    offsets.push_back(order.size());
  }

  const std::size_t n_regions = offsets.size() - 1;
  if(n_regions > static_cast<std::size_t>((std::numeric_limits<Id>::max)()))
    throw Invalid_input("label_vertex_regions: more regions than the region id type can hold");
  std::vector<std::size_t> by_size(n_regions);
  std::iota(by_size.begin(), by_size.end(), std::size_t(0));
  // discovery order is the order of the regions' first vertices, so a stable sort breaks ties by it
  std::stable_sort(by_size.begin(), by_size.end(), [&offsets](std::size_t a, std::size_t b) {
    return offsets[a + 1] - offsets[a] > offsets[b + 1] - offsets[b];
  });
  for(std::size_t rank = 0; rank < n_regions; ++rank) {
    const std::size_t r = by_size[rank];
    for(std::size_t i = offsets[r]; i < offsets[r + 1]; ++i) put(region_ids, order[i], static_cast<Id>(rank));
  }
  return n_regions;
}

/// \ingroup HF_selection
/// the summary of one region, as returned by `region_statistics()`.
template <class GeomTraits>
struct Region_statistics {
  using Point_3 = typename GeomTraits::Point_3;

  std::size_t size = 0;       ///< number of vertices
  double area = 0;            ///< sum over its vertices of 1/3 of the incident face areas
  Point_3 centroid = Point_3(CGAL::ORIGIN);  ///< the mean of its vertex positions
  CGAL::Bbox_3 bbox;          ///< bounding box of its vertices (empty box for an empty region)
  std::size_t n_finite_values = 0;  ///< vertices with a finite scalar value
  double mean_value = std::numeric_limits<double>::quiet_NaN();  ///< of the finite values, NaN if none
  double min_value = std::numeric_limits<double>::quiet_NaN();
  double max_value = std::numeric_limits<double>::quiet_NaN();
};

namespace internal {

/// tells CGAL named parameters from a property map, to keep the two `region_statistics()` apart.
template <class T>
struct Is_named_parameters : std::false_type {};
template <class T, class Tag, class Base>
struct Is_named_parameters<CGAL::Named_function_parameters<T, Tag, Base>> : std::true_type {};

/// the result of `region_statistics()`, defined only when `enable` holds, so that the overload is
/// dropped without instantiating the geometry of an argument that is not a named-parameter pack.
template <class FaceGraph, class NamedParameters, bool enable>
struct Region_statistics_result {};
template <class FaceGraph, class NamedParameters>
struct Region_statistics_result<FaceGraph, NamedParameters, true> {
  using type = std::vector<Region_statistics<typename Mesh_geometry<FaceGraph, NamedParameters>::Geom_traits>>;
};

/// a scalar map with no values: the statistics then leave mean/min/max as NaN.
struct No_vertex_scalar {
  template <class Key>
  friend double get(No_vertex_scalar, const Key&) { return std::numeric_limits<double>::quiet_NaN(); }
};

template <class FaceGraph, class VertexRegionMap, class VertexScalarMap, class NamedParameters>
auto compute_region_statistics(const FaceGraph& tm, VertexRegionMap region_ids, std::size_t n_regions,
                               VertexScalarMap values, const NamedParameters& np)
{
  using Geometry = Mesh_geometry<FaceGraph, NamedParameters>;
  using GT = typename Geometry::Geom_traits;
  const auto vpm = Geometry::vertex_point_map(tm, np);

  const auto region_of = [&](auto v) -> long long {
    const long long id = static_cast<long long>(get(region_ids, v));
    if(id < -1 || id >= static_cast<long long>(n_regions))
      throw Invalid_input("region_statistics: region id " + std::to_string(id) + " outside [-1, " +
                          std::to_string(n_regions) + ")");
    return id;
  };

  std::vector<Region_statistics<GT>> stats(n_regions);
  std::vector<Eigen::Vector3d> position_sums(n_regions, Eigen::Vector3d::Zero());
  std::vector<double> value_sums(n_regions, 0.0);
  for(auto v : vertices(tm)) {
    const long long id = region_of(v);
    if(id < 0) continue;
    Region_statistics<GT>& s = stats[static_cast<std::size_t>(id)];
    const Eigen::Vector3d p = to_eigen(get(vpm, v));
    ++s.size;
    position_sums[static_cast<std::size_t>(id)] += p;
    s.bbox += CGAL::Bbox_3(p.x(), p.y(), p.z(), p.x(), p.y(), p.z());
    const double w = get(values, v);
    if(std::isfinite(w)) {
      value_sums[static_cast<std::size_t>(id)] += w;
      s.min_value = s.n_finite_values == 0 ? w : (std::min)(s.min_value, w);
      s.max_value = s.n_finite_values == 0 ? w : (std::max)(s.max_value, w);
      ++s.n_finite_values;
    }
  }
  // a face gives a third of its area to each of its vertices (fan-triangulated if not a triangle)
  for(auto f : faces(tm)) {
    const auto h0 = halfedge(f, tm);
    const Eigen::Vector3d p0 = to_eigen(get(vpm, target(h0, tm)));
    double area = 0;
    std::size_t n_corners = 1;
    for(auto h = next(h0, tm); h != h0; h = next(h, tm)) ++n_corners;
    for(auto h = next(h0, tm); next(h, tm) != h0; h = next(h, tm))
      area += 0.5 * (to_eigen(get(vpm, target(h, tm))) - p0).cross(to_eigen(get(vpm, target(next(h, tm), tm))) - p0).norm();
    const double share = area / static_cast<double>(n_corners);
    auto h = h0;
    do {
      const long long id = region_of(target(h, tm));
      if(id >= 0) stats[static_cast<std::size_t>(id)].area += share;
      h = next(h, tm);
    } while(h != h0);
  }
  for(std::size_t r = 0; r < n_regions; ++r) {
    Region_statistics<GT>& s = stats[r];
    if(s.size > 0) {
      const Eigen::Vector3d c = position_sums[r] / static_cast<double>(s.size);
      s.centroid = typename GT::Point_3(c.x(), c.y(), c.z());
    }
    if(s.n_finite_values > 0) s.mean_value = value_sums[r] / static_cast<double>(s.n_finite_values);
  }
  return stats;
}

} // namespace internal

/// \ingroup HF_selection
/// summarises each region of `region_ids` (as written by `label_vertex_regions()`): size, area
/// (1/3 of the incident face areas per vertex, so the areas of all regions of a fully selected mesh
/// add up to the mesh area), centroid (mean vertex position) and bounding box; the value fields stay NaN.
///
/// \param n_regions the number of regions; ids must lie in [-1, n_regions), else `Invalid_input`
/// \param np optional CGAL named parameters among `vertex_point_map`, `geom_traits`
/// \returns one entry per region id
template <class FaceGraph, class VertexRegionMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
auto region_statistics(const FaceGraph& tm, VertexRegionMap region_ids, std::size_t n_regions,
                       const NamedParameters& np = CGAL::parameters::default_values())
  -> typename internal::Region_statistics_result<FaceGraph, NamedParameters,
                                                internal::Is_named_parameters<NamedParameters>::value>::type
{
  return internal::compute_region_statistics(tm, region_ids, n_regions, internal::No_vertex_scalar(), np);
}

/// \ingroup HF_selection
/// does what the other overload does, and adds the mean, minimum and maximum of the finite values of
/// `values` in each region (NaN for a region without finite value).
///
/// \tparam VertexScalarMap a `ReadablePropertyMap`, vertex_descriptor -> floating point
template <class FaceGraph, class VertexRegionMap, class VertexScalarMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
auto region_statistics(const FaceGraph& tm, VertexRegionMap region_ids, std::size_t n_regions, VertexScalarMap values,
                       const NamedParameters& np = CGAL::parameters::default_values())
  -> typename internal::Region_statistics_result<FaceGraph, NamedParameters,
                                                !internal::Is_named_parameters<VertexScalarMap>::value>::type
{
  return internal::compute_region_statistics(tm, region_ids, n_regions, values, np);
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_VERTEX_REGIONS_H
