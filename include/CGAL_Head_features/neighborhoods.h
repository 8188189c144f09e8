// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_NEIGHBORHOODS_H
#define CGAL_HEAD_FEATURES_NEIGHBORHOODS_H

// k-ring neighbourhoods by edge-graph distance, the neighbourhood of the fitting estimators.
// The k-ring of v is every vertex joined to v by a path of at most k edges (the adjacency of
// CGAL's selection functions, Facts §1). Per-vertex queries reuse one `Ring_scratch`, so that a
// loop over all vertices allocates only while the output vector is still growing.

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_neighborhoods
/// the reusable state of k-ring queries on one mesh: a visit stamp per vertex, so that no
/// per-query clearing is needed. Not thread-safe: use one scratch object per thread. Without
/// per-vertex stamps (for a few one-off queries: no O(V) set-up) a visit is checked by a search in
/// the output, which is quadratic in the neighbourhood size.
template <class TriangleMesh>
class Ring_scratch {
public:
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;

  explicit Ring_scratch(const TriangleMesh& tm, bool per_vertex_stamps = true)
    : mesh_(&tm), use_stamps_(per_vertex_stamps)
  {
    if(use_stamps_) {
      stamps_ = get(CGAL::dynamic_vertex_property_t<std::uint32_t>(), tm);
      for(auto v : vertices(tm)) put(stamps_, v, 0u);
    }
  }

  const TriangleMesh& mesh() const { return *mesh_; }

  /// the number of vertices of each collected ring of the last query (ring 0 is the vertex).
  const std::vector<std::size_t>& ring_sizes() const { return ring_sizes_; }

  /// collects rings 0, 1, ... of `v` into `out` (ring by ring, `v` first) and stops after ring
  /// `min_k` once `out` holds at least `n_min` vertices, after ring `max_k`, or when the
  /// component is exhausted; returns the number of rings collected beyond ring 0.
  unsigned collect(vertex_descriptor v, unsigned min_k, std::size_t n_min, unsigned max_k,
                   std::vector<vertex_descriptor>& out)
  {
    const std::uint32_t stamp = use_stamps_ ? next_stamp() : 0;
    out.clear();
    ring_sizes_.clear();
    out.push_back(v);
    if(use_stamps_) put(stamps_, v, stamp);
    ring_sizes_.push_back(1);
    std::size_t ring_begin = 0;
    unsigned k = 0;
    while(k < max_k && (k < min_k || out.size() < n_min)) {
      const std::size_t ring_end = out.size();
      for(std::size_t i = ring_begin; i < ring_end; ++i) {
        for(auto h : CGAL::halfedges_around_target(out[i], *mesh_)) {
          const vertex_descriptor w = source(h, *mesh_);
          if(use_stamps_) {
            if(get(stamps_, w) == stamp) continue;
            put(stamps_, w, stamp);
          } else if(std::find(out.begin(), out.end(), w) != out.end()) {
            continue;
          }
          out.push_back(w);
        }
      }
      if(out.size() == ring_end) break;  // the whole component is already collected
      ++k;
      ring_sizes_.push_back(out.size() - ring_end);
      ring_begin = ring_end;
    }
    return k;
  }

private:
  std::uint32_t next_stamp()
  {
    if(current_ == std::numeric_limits<std::uint32_t>::max()) {
      // wrap-around after 4e9 queries: old stamps could collide with new ones, so reset them
      for(auto w : vertices(*mesh_)) put(stamps_, w, 0u);
      current_ = 0;
    }
    return ++current_;
  }

  using Stamp_map = typename boost::property_map<TriangleMesh,
                                                 CGAL::dynamic_vertex_property_t<std::uint32_t>>::const_type;
  const TriangleMesh* mesh_;
  bool use_stamps_;
  Stamp_map stamps_;
  std::uint32_t current_ = 0;
  std::vector<std::size_t> ring_sizes_;
};

/// \ingroup HF_neighborhoods
/// collects the k-ring of `v` (all vertices at edge-graph distance <= `k`, `v` first, ring by
/// ring) into `out`, reusing `scratch`; returns the number of rings reached (< `k` only when the
/// connected component is smaller than the k-ring).
template <class TriangleMesh>
unsigned k_ring_vertices(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                         const TriangleMesh& /* tm, the scratch's mesh */, unsigned k,
                         std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& out,
                         Ring_scratch<TriangleMesh>& scratch)
{
  return scratch.collect(v, k, 0, k, out);
}

/// \ingroup HF_neighborhoods
/// collects the k-ring of `v` into `out` (a one-off query: it allocates its own scratch).
template <class TriangleMesh>
unsigned k_ring_vertices(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                         const TriangleMesh& tm, unsigned k,
                         std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& out)
{
  Ring_scratch<TriangleMesh> scratch(tm, false);
  return scratch.collect(v, k, 0, k, out);
}

/// \ingroup HF_neighborhoods
/// grows rings around `v` until `out` holds at least `n_min` vertices (`v` included) and at least
/// `min_k` rings, or `max_k` rings are reached; returns the number of rings collected. The caller
/// checks `out.size() >= n_min` to know whether the count was met.
template <class TriangleMesh>
unsigned collect_rings_until(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                             const TriangleMesh& /* tm, the scratch's mesh */, std::size_t n_min,
                             unsigned max_k,
                             std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& out,
                             Ring_scratch<TriangleMesh>& scratch, unsigned min_k = 0)
{
  return scratch.collect(v, min_k, n_min, max_k, out);
}

/// \ingroup HF_neighborhoods
/// grows rings around `v` until `out` holds at least `n_min` vertices or `max_k` rings are reached
/// (a one-off query: it allocates its own scratch).
template <class TriangleMesh>
unsigned collect_rings_until(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                             const TriangleMesh& tm, std::size_t n_min, unsigned max_k,
                             std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& out)
{
  Ring_scratch<TriangleMesh> scratch(tm, false);
  return scratch.collect(v, 0, n_min, max_k, out);
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_NEIGHBORHOODS_H
