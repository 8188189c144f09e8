// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_SELECTION_MORPHOLOGY_H
#define CGAL_HEAD_FEATURES_SELECTION_MORPHOLOGY_H

// k-ring morphology on vertex selections (seed 000 §3.2): with N^k(v) the vertices within edge-graph
// distance k of v,
//   dilate^k(F) = {v | exists u in F: v in N^k(u)},   erode^k(F) = {v | N^k(v) subset of F},
//   open^k = dilate^k o erode^k,                     close^k = erode^k o dilate^k.
// CGAL::expand_vertex_selection / reduce_vertex_selection compute exactly dilate^k / erode^k when
// given the full selection as their range (Facts §1), but they keep every front in a std::set (one
// allocation per touched vertex) and walk the one-ring of every front vertex: on the scattered
// selections that a curvature threshold produces, a k = 15 dilation on 1M vertices cost ~400 ns
// per vertex in our measurement. Both dilation and erosion are the same breadth-first growth of rings from a source
// set (the selection, resp. its complement, since erode^k(F) = not dilate^k(not F)), which we run
// on a per-vertex ring number: a ring is grown top-down from a listed front while the front is
// small, and bottom-up by one sequential sweep over the edges while it is large, because a random
// one-ring walk costs about one cache miss per neighbour whereas a sweep streams the connectivity.
// `Morphology_options::method` can force either way or CGAL's functions; the tests check all of
// them against a brute-force k-ring reference.

#include <CGAL_Head_features/exceptions.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/selection.h>

#include <boost/graph/graph_traits.hpp>

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_selection
/// options of the morphology functions.
struct Morphology_options {
  /// `false` (the seed's definition): the open mesh border is not background, so N^k(v) holds mesh
  /// vertices only and erosion does not eat in from a border; a fully selected open mesh stays fully
  /// selected. `true`: selected border vertices count as background, so erosion first removes them
  /// and then erodes, `erode^k(F \ border)`. Dilation ignores this option.
  bool border_is_background = false;

  /// how the rings are grown; every method gives the same selection.
  enum class Method {
    automatic,  ///< per ring, the cheaper of `front` and `sweep` (by the front size)
    front,      ///< walk the one-rings of the last ring's vertices
    sweep,      ///< one pass over all edges per ring
    cgal        ///< `CGAL::expand_vertex_selection` / `reduce_vertex_selection` (the reference)
  };
  Method method = Method::automatic;
};

namespace internal {

/// calls `f(u)` for every vertex u joined to `v` by an edge (the adjacency of CGAL's selection functions).
template <class FaceGraph, class Function>
void for_each_vertex_neighbor(typename boost::graph_traits<FaceGraph>::vertex_descriptor v, const FaceGraph& g,
                              Function&& f)
{
  using Traits = boost::graph_traits<FaceGraph>;
  const typename Traits::halfedge_descriptor start = halfedge(v, g);
  if(start == Traits::null_halfedge()) return;  // isolated vertex
  typename Traits::halfedge_descriptor h = start;
  do {
    f(source(h, g));
    h = opposite(next(h, g), g);  // the next halfedge around target v
  } while(h != start);
}

template <class FaceGraph, class VertexSelectionMap>
std::vector<typename boost::graph_traits<FaceGraph>::vertex_descriptor>
collect_selected_vertices(const FaceGraph& g, VertexSelectionMap selection)
{
  std::vector<typename boost::graph_traits<FaceGraph>::vertex_descriptor> selected;
  for(auto v : vertices(g))
    if(static_cast<bool>(get(selection, v))) selected.push_back(v);
  return selected;
}

/// counts the vertices written to it, instead of storing them.
struct Counting_output {
  std::size_t* count;
  Counting_output& operator*() { return *this; }
  Counting_output& operator++() { return *this; }
  Counting_output operator++(int) { return *this; }
  template <class T>
  Counting_output& operator=(const T&) { ++*count; return *this; }
};

/// a ring grown top-down costs about this many edges of a bottom-up sweep per front vertex: on a
/// 1M-vertex Surface_mesh a one-ring walk from a scattered vertex (~6 dependent cache misses) took
/// 200-400 ns, a sweep ~1.5-2 ns per edge.
constexpr std::size_t front_vertex_cost_in_edges = 128;

struct Ring_growth {
  std::size_t n_vertices = 0;
  std::size_t n_sources = 0;
  std::size_t n_reached = 0;
};

/// grows up to `k` rings from the vertices where `is_source(v)` into the others, calling `reach(u)`
/// once for each vertex u within distance k of a source.
template <class FaceGraph, class IsSource, class Reach>
Ring_growth grow_rings(const FaceGraph& g, unsigned k, Morphology_options::Method method, IsSource is_source,
                       Reach reach)
{
  using vertex_descriptor = typename boost::graph_traits<FaceGraph>::vertex_descriptor;
  using Level = std::uint16_t;  // 0: not reached; 1: source; r + 1: reached by ring r
  constexpr unsigned max_rings_per_pass = (std::numeric_limits<Level>::max)() - 1;
  if(k > max_rings_per_pass) {  // dilate^(a+b) = dilate^b o dilate^a; the reached vertices become sources
    const Ring_growth first = grow_rings(g, max_rings_per_pass, method, is_source, reach);
    const Ring_growth rest = grow_rings(g, k - max_rings_per_pass, method, is_source, reach);
    return {first.n_vertices, first.n_sources, first.n_reached + rest.n_reached};
  }

  auto level = get(CGAL::dynamic_vertex_property_t<Level>(), g);
  Ring_growth result;
  for(vertex_descriptor v : vertices(g)) {
    const bool source = is_source(v);
    put(level, v, Level(source ? 1 : 0));
    ++result.n_vertices;
    result.n_sources += source ? 1 : 0;
  }
  std::size_t front_size = result.n_sources;
  const std::size_t n_edges = static_cast<std::size_t>(num_edges(g));
  std::vector<vertex_descriptor> front, grown;
  bool front_listed = false;  // the sources are counted, and listed only if a top-down ring needs them
  for(unsigned ring = 1; ring <= k && front_size > 0; ++ring) {
    const Level last = Level(ring), next_level = Level(ring + 1);
    const auto try_reach = [&](vertex_descriptor u) {
      if(get(level, u) != 0) return;
      put(level, u, next_level);
      reach(u);
      grown.push_back(u);
    };
    grown.clear();
    const bool sweep = method == Morphology_options::Method::sweep ||
                       (method == Morphology_options::Method::automatic &&
                        front_size > n_edges / front_vertex_cost_in_edges);
    if(sweep) {
      for(auto e : edges(g)) {
        const auto h = halfedge(e, g);
        const vertex_descriptor a = source(h, g), b = target(h, g);
        if(get(level, a) == last) try_reach(b);
        else if(get(level, b) == last) try_reach(a);
      }
    } else {
      if(!front_listed)
        for(vertex_descriptor v : vertices(g))
          if(get(level, v) == last) front.push_back(v);
      for(vertex_descriptor v : front) for_each_vertex_neighbor(v, g, try_reach);
    }
    result.n_reached += grown.size();
    front.swap(grown);
    front_listed = true;
    front_size = front.size();
  }
  return result;
}

template <class FaceGraph, class VertexSelectionMap>
std::size_t count_selected_vertices(const FaceGraph& g, VertexSelectionMap selection)
{
  std::size_t n = 0;
  for(auto v : vertices(g)) n += static_cast<bool>(get(selection, v)) ? 1 : 0;
  return n;
}

template <class FaceGraph, class VertexSelectionMap>
std::size_t dilate_with_rings(const FaceGraph& g, VertexSelectionMap selection, unsigned k,
                              Morphology_options::Method method)
{
  using vertex_descriptor = typename boost::graph_traits<FaceGraph>::vertex_descriptor;
  const Ring_growth growth =
    grow_rings(g, k, method, [&](vertex_descriptor v) { return static_cast<bool>(get(selection, v)); },
               [&](vertex_descriptor v) { put(selection, v, true); });
  return growth.n_sources + growth.n_reached;
}

template <class FaceGraph, class VertexSelectionMap>
std::size_t erode_with_rings(const FaceGraph& g, VertexSelectionMap selection, unsigned k,
                             Morphology_options::Method method)
{
  using vertex_descriptor = typename boost::graph_traits<FaceGraph>::vertex_descriptor;
  // v survives iff no unselected vertex lies within k edges: erode^k(F) = not dilate^k(not F)
  const Ring_growth growth =
    grow_rings(g, k, method, [&](vertex_descriptor v) { return !static_cast<bool>(get(selection, v)); },
               [&](vertex_descriptor v) { put(selection, v, false); });
  return growth.n_vertices - growth.n_sources - growth.n_reached;
}

template <class FaceGraph, class VertexSelectionMap>
std::size_t dilate_with_cgal(const FaceGraph& g, VertexSelectionMap selection, unsigned k)
{
  // the range MUST be the full selection (Facts §1): vertices selected outside it block the front
  const auto selected = collect_selected_vertices(g, selection);
  std::size_t added = 0;
  CGAL::expand_vertex_selection(selected, g, k, selection, Counting_output{&added});
  return selected.size() + added;
}

template <class FaceGraph, class VertexSelectionMap>
std::size_t erode_with_cgal(const FaceGraph& g, VertexSelectionMap selection, unsigned k)
{
  const auto selected = collect_selected_vertices(g, selection);
  std::size_t removed = 0;
  CGAL::reduce_vertex_selection(selected, g, k, selection, Counting_output{&removed});
  return selected.size() - removed;
}

template <class FaceGraph, class VertexSelectionMap>
void deselect_border_vertices(const FaceGraph& g, VertexSelectionMap selection)
{
  for(auto v : vertices(g))
    if(static_cast<bool>(get(selection, v)) && CGAL::is_border(v, g)) put(selection, v, false);
}

} // namespace internal

/// \ingroup HF_selection
/// grows the vertex selection by `k` rings, `F <- dilate^k(F)` (seed 000 §3.2, "Dilation").
///
/// Equivalent to `CGAL::expand_vertex_selection(F, g, k, selection, out)` with the full selection as
/// range (Facts §1); adjacency is by edges. O(V) per call plus, per ring, O(front) or O(E).
///
/// \tparam FaceGraph a model of `FaceGraph` (any polygon mesh; on triangle meshes edge and face
///         neighbours coincide)
/// \tparam VertexSelectionMap a `ReadWritePropertyMap`, vertex_descriptor -> `bool` or an integer type
/// \returns the number of selected vertices afterwards
template <class FaceGraph, class VertexSelectionMap>
std::size_t dilate_vertex_selection(const FaceGraph& g, VertexSelectionMap selection, unsigned k,
                                    const Morphology_options& options = {})
{
  return options.method == Morphology_options::Method::cgal ? internal::dilate_with_cgal(g, selection, k)
                                                             : internal::dilate_with_rings(g, selection, k, options.method);
}

/// \ingroup HF_selection
/// shrinks the vertex selection by `k` rings, `F <- erode^k(F)` (seed 000 §3.2, "Erosion"): a vertex
/// stays when every vertex within k edges of it is selected.
///
/// Equivalent to `CGAL::reduce_vertex_selection` with the full selection as range (Facts §1). The open
/// border is not background unless `options.border_is_background` is set (see `Morphology_options`).
/// `k = 0` leaves the selection unchanged.
///
/// \returns the number of selected vertices afterwards
template <class FaceGraph, class VertexSelectionMap>
std::size_t erode_vertex_selection(const FaceGraph& g, VertexSelectionMap selection, unsigned k,
                                   const Morphology_options& options = {})
{
  if(k == 0) return internal::count_selected_vertices(g, selection);
  if(options.border_is_background) internal::deselect_border_vertices(g, selection);
  return options.method == Morphology_options::Method::cgal ? internal::erode_with_cgal(g, selection, k)
                                                             : internal::erode_with_rings(g, selection, k, options.method);
}

/// \ingroup HF_selection
/// applies the opening `F <- dilate^k(erode^k(F))` (seed 000 §3.2), which removes parts of the
/// selection thinner than about 2k+1 rings and keeps the rest.
/// \returns the number of selected vertices afterwards
template <class FaceGraph, class VertexSelectionMap>
std::size_t open_vertex_selection(const FaceGraph& g, VertexSelectionMap selection, unsigned k,
                                  const Morphology_options& options = {})
{
  erode_vertex_selection(g, selection, k, options);
  return dilate_vertex_selection(g, selection, k, options);
}

/// \ingroup HF_selection
/// applies the closing `F <- erode^k(dilate^k(F))` (seed 000 §3.2), which fills holes and bays of
/// the selection narrower than about 2k+1 rings.
/// \returns the number of selected vertices afterwards
template <class FaceGraph, class VertexSelectionMap>
std::size_t close_vertex_selection(const FaceGraph& g, VertexSelectionMap selection, unsigned k,
                                   const Morphology_options& options = {})
{
  dilate_vertex_selection(g, selection, k, options);
  return erode_vertex_selection(g, selection, k, options);
}

/// \ingroup HF_selection
/// a morphological operator.
enum class Morphology_kind { dilate, erode, open, close };

/// \ingroup HF_selection
/// one step of a morphology sequence: an operator and its ring count k.
struct Morphology_op {
  Morphology_kind kind = Morphology_kind::dilate;
  unsigned k = 1;

  friend bool operator==(const Morphology_op& a, const Morphology_op& b) { return a.kind == b.kind && a.k == b.k; }
  friend bool operator!=(const Morphology_op& a, const Morphology_op& b) { return !(a == b); }
};

/// \ingroup HF_selection
/// returns the name of `kind` as spelled in operation strings ("dilate", "erode", "open", "close").
inline const char* morphology_kind_name(Morphology_kind kind)
{
  switch(kind) {
  case Morphology_kind::dilate: return "dilate";
  case Morphology_kind::erode: return "erode";
  case Morphology_kind::open: return "open";
  case Morphology_kind::close: return "close";
  }
  return "unknown";
}

/// \ingroup HF_selection
/// parses a comma-separated sequence of `name:k` steps, e.g. "close:5,open:5,close:5,dilate:5"
/// (the important-area sequence of seed 000 §3.3).
///
/// Names are `dilate`, `erode`, `open`, `close`; k is a positive decimal integer; blanks around
/// items are ignored. An empty or all-blank string is the empty sequence. Anything else, such as an
/// empty item, an unknown name, a missing ':' or a k that is zero, negative or not a number, throws
/// `Invalid_input` quoting the faulty item.
inline std::vector<Morphology_op> parse_morphology_ops(std::string_view text)
{
  const auto trim = [](std::string_view s) {
    const auto first = s.find_first_not_of(" \t");
    if(first == std::string_view::npos) return std::string_view();
    return s.substr(first, s.find_last_not_of(" \t") - first + 1);
  };
  std::vector<Morphology_op> ops;
  if(trim(text).empty()) return ops;
  const auto fail = [text](std::string_view item, const std::string& reason) {
    throw Invalid_input("invalid morphology step \"" + std::string(item) + "\" in \"" + std::string(text) +
                        "\": " + reason + " (expected name:k with name dilate, erode, open or close and k >= 1, "
                        "e.g. \"close:5,open:5\")");
  };
  std::size_t begin = 0;
  while(true) {
    const std::size_t comma = text.find(',', begin);
    const std::string_view item = trim(text.substr(begin, comma == std::string_view::npos ? text.npos : comma - begin));
    if(item.empty()) fail(item, "empty step");
    const std::size_t colon = item.find(':');
    if(colon == std::string_view::npos) fail(item, "missing ':'");
    const std::string_view name = trim(item.substr(0, colon)), count = trim(item.substr(colon + 1));
    Morphology_op op;
    if(name == "dilate") op.kind = Morphology_kind::dilate;
    else if(name == "erode") op.kind = Morphology_kind::erode;
    else if(name == "open") op.kind = Morphology_kind::open;
    else if(name == "close") op.kind = Morphology_kind::close;
    else fail(item, "unknown operator \"" + std::string(name) + "\"");
    unsigned k = 0;
    const auto [end, error] = std::from_chars(count.data(), count.data() + count.size(), k);
    if(count.empty() || error != std::errc() || end != count.data() + count.size())
      fail(item, "the ring count \"" + std::string(count) + "\" is not a positive integer");
    if(k == 0) fail(item, "the ring count must be at least 1");
    op.k = k;
    ops.push_back(op);
    if(comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return ops;
}

/// \ingroup HF_selection
/// returns `ops` in the syntax of `parse_morphology_ops()`, e.g. "close:5,open:5".
inline std::string morphology_ops_to_string(const std::vector<Morphology_op>& ops)
{
  std::string text;
  for(const Morphology_op& op : ops) {
    if(!text.empty()) text += ',';
    text += morphology_kind_name(op.kind);
    text += ':' + std::to_string(op.k);
  }
  return text;
}

/// \ingroup HF_selection
/// applies one morphology step to the vertex selection.
/// \returns the number of selected vertices afterwards
template <class FaceGraph, class VertexSelectionMap>
std::size_t apply_morphology(const FaceGraph& g, VertexSelectionMap selection, const Morphology_op& op,
                             const Morphology_options& options = {})
{
  switch(op.kind) {
  case Morphology_kind::dilate: return dilate_vertex_selection(g, selection, op.k, options);
  case Morphology_kind::erode: return erode_vertex_selection(g, selection, op.k, options);
  case Morphology_kind::open: return open_vertex_selection(g, selection, op.k, options);
  case Morphology_kind::close: return close_vertex_selection(g, selection, op.k, options);
  }
  return internal::count_selected_vertices(g, selection);
}

/// \ingroup HF_selection
/// applies the steps of `ops` in order (e.g. from `parse_morphology_ops("close:5,open:5")`).
/// \returns the number of selected vertices afterwards
template <class FaceGraph, class VertexSelectionMap>
std::size_t apply_morphology(const FaceGraph& g, VertexSelectionMap selection, const std::vector<Morphology_op>& ops,
                             const Morphology_options& options = {})
{
  if(ops.empty()) return internal::count_selected_vertices(g, selection);
  std::size_t size = 0;
  for(const Morphology_op& op : ops) size = apply_morphology(g, selection, op, options);
  return size;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_SELECTION_MORPHOLOGY_H
