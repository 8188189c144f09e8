// Brute-force k-ring morphology, the reference of test_selection.cpp: N^k(v) is computed by an
// independent breadth-first search from every vertex, and the seed 000 §3.2 definitions are
// applied literally, without any front or sweep.
#ifndef CGAL_HEAD_FEATURES_TEST_BRUTE_FORCE_MORPHOLOGY_H
#define CGAL_HEAD_FEATURES_TEST_BRUTE_FORCE_MORPHOLOGY_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <cstddef>
#include <deque>
#include <vector>

namespace brute_force {

/// a vertex set as one flag per vertex index (Surface_mesh indices, no garbage).
using Vertex_set = std::vector<bool>;

/// N^k(v): the vertex indices within edge-graph distance k of v, by BFS over vertices_around_target.
template <class Mesh>
Vertex_set k_ring(const Mesh& mesh, typename Mesh::Vertex_index v, unsigned k)
{
  Vertex_set in_ring(num_vertices(mesh), false);
  std::vector<unsigned> distance(num_vertices(mesh), 0);
  std::deque<typename Mesh::Vertex_index> queue{v};
  in_ring[v] = true;
  while(!queue.empty()) {
    const auto u = queue.front();
    queue.pop_front();
    if(distance[u] == k || mesh.is_isolated(u)) continue;
    for(auto w : vertices_around_target(halfedge(u, mesh), mesh))
      if(!in_ring[w]) {
        in_ring[w] = true;
        distance[w] = distance[u] + 1;
        queue.push_back(w);
      }
  }
  return in_ring;
}

/// all k-rings, computed once per test mesh and k.
template <class Mesh>
std::vector<Vertex_set> all_k_rings(const Mesh& mesh, unsigned k)
{
  std::vector<Vertex_set> rings;
  for(auto v : vertices(mesh)) rings.push_back(k_ring(mesh, v, k));
  return rings;
}

/// dilate^k(F) = {v | exists u in F: v in N^k(u)}; N^k is symmetric, so v's own ring is searched.
inline Vertex_set dilate(const std::vector<Vertex_set>& rings, const Vertex_set& f)
{
  Vertex_set out(f.size(), false);
  for(std::size_t v = 0; v < f.size(); ++v)
    for(std::size_t u = 0; u < f.size() && !out[v]; ++u) out[v] = rings[u][v] && f[u];
  return out;
}

/// erode^k(F) = {v | N^k(v) subset of F}.
inline Vertex_set erode(const std::vector<Vertex_set>& rings, const Vertex_set& f)
{
  Vertex_set out(f.size(), true);
  for(std::size_t v = 0; v < f.size(); ++v)
    for(std::size_t u = 0; u < f.size() && out[v]; ++u) out[v] = !rings[v][u] || f[u];
  return out;
}

inline Vertex_set open(const std::vector<Vertex_set>& rings, const Vertex_set& f) { return dilate(rings, erode(rings, f)); }
inline Vertex_set close(const std::vector<Vertex_set>& rings, const Vertex_set& f) { return erode(rings, dilate(rings, f)); }

/// F without the mesh border vertices (the input of erosion with `border_is_background`).
template <class Mesh>
Vertex_set without_border(const Mesh& mesh, Vertex_set f)
{
  for(auto v : vertices(mesh))
    if(CGAL::is_border(v, mesh)) f[v] = false;
  return f;
}

} // namespace brute_force

#endif // CGAL_HEAD_FEATURES_TEST_BRUTE_FORCE_MORPHOLOGY_H
