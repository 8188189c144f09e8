// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_MESH_IO_H
#define CGAL_HEAD_FEATURES_MESH_IO_H

// Reading triangle meshes with an explicit repair report (GUIDE §7, Facts §4).
//
// CGAL's readers answer `false` without saying why, append to non-empty meshes, and the PMP
// reader repairs silently. `read_triangle_mesh()` runs the soup pipeline step by step so that
// every change is counted, turns every failure into an `Io_error` whose message is one
// self-contained line "<file>: <what is wrong, and where>", and keeps the file's vertex order.

#include <CGAL_Head_features/exceptions.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_io
/// options of `read_triangle_mesh()`.
struct Read_options {
  /// `true`: repair what CGAL's soup repair can (merge duplicate points, drop duplicate faces,
  /// re-orient, duplicate non-manifold vertices, triangulate, drop isolated vertices) and report
  /// it; `false` (strict): throw `Io_error` naming what would have needed repair.
  bool repair = true;
  /// removes zero-area faces with `PMP::remove_degenerate_faces` (may move vertex indices);
  /// by default they are only counted, and estimators flag their vertices.
  bool remove_degenerate_faces = false;
};

/// \ingroup HF_io
/// what `read_triangle_mesh()` found in the file and changed on the way to the mesh.
///
/// "File vertex" means a point as CGAL's soup reader returns it, in file order. For OFF, OBJ,
/// PLY and GOCAD that is the file's vertex list; STL stores corners per facet and CGAL's STL
/// reader already merges identical corners, so there it is the order of first appearance.
struct Read_report {
  static constexpr std::int64_t no_vertex = -1;

  std::string file;    ///< the path as given
  std::string format;  ///< "off", "obj", "ply", "stl" or "ts"
  std::size_t file_vertices = 0, file_faces = 0;  ///< as read, before any repair
  std::size_t n_vertices = 0, n_faces = 0;        ///< of the resulting mesh

  // repairs (all zero when nothing was changed)
  std::size_t points_merged = 0;              ///< exact duplicate coordinates merged into one vertex
  std::size_t faces_simplified = 0;           ///< faces that repeated a point consecutively, shortened
  std::size_t faces_collapsed = 0;            ///< faces left with < 3 distinct vertices by merging, removed
  std::size_t pinched_faces_split = 0;        ///< faces added by splitting faces that visit a point twice
  std::size_t duplicate_faces_removed = 0;    ///< faces with the same vertex set as another (any orientation)
  std::size_t isolated_vertices_removed = 0;  ///< vertices in no face
  std::size_t faces_reoriented = 0;           ///< faces flipped to agree with their neighbours
  std::size_t non_manifold_edges = 0;         ///< edges in more than two faces (cut apart)
  std::size_t non_manifold_vertices = 0;      ///< vertices whose faces form several fans
  std::size_t vertices_duplicated = 0;        ///< copies made to cut non-manifold vertices and edges
  std::size_t faces_triangulated = 0;         ///< polygons with more than 3 vertices split into triangles
  std::size_t triangles_added = 0;            ///< faces added by that triangulation
  std::size_t degenerate_faces_removed = 0;   ///< only with `Read_options::remove_degenerate_faces`

  // diagnostics of the resulting mesh (no change made)
  std::size_t degenerate_faces = 0;      ///< zero-area (collinear) triangles kept in the mesh
  std::size_t border_vertices = 0;       ///< vertices on a boundary (hole or open rim)
  std::size_t boundary_loops = 0;        ///< closed chains of border halfedges
  std::size_t connected_components = 0;  ///< edge-connected components of faces

  /// one human-readable line per repair or notable finding, e.g. "merged 2 duplicate points".
  std::vector<std::string> warnings;

  /// `mesh_to_file[i]` is the file vertex that mesh vertex i comes from (a duplicated vertex
  /// shares the index of its original). Kept vertices keep their relative file order, and
  /// copies made by non-manifold repair come after them.
  std::vector<std::int64_t> mesh_to_file;
  /// `file_to_mesh[j]` is the mesh vertex holding file vertex j (for a merged point, the vertex
  /// it was merged into; for a duplicated one, the first copy), or `no_vertex` if j was removed.
  std::vector<std::int64_t> file_to_mesh;

  /// whether mesh vertex i is file vertex i for every i, so file indices can be used as they are.
  bool vertex_order_preserved() const
  {
    if(mesh_to_file.size() != file_vertices)
      return false;
    for(std::size_t i = 0; i < mesh_to_file.size(); ++i)
      if(mesh_to_file[i] != static_cast<std::int64_t>(i))
        return false;
    return true;
  }

  /// whether file vertex j is mesh vertex j for every j, so file indices (landmark ground truth)
  /// can be used as they are; copies made by non-manifold repair may follow the file's vertices.
  bool file_indices_unchanged() const
  {
    if(file_to_mesh.size() != file_vertices || mesh_to_file.size() < file_vertices)
      return false;
    for(std::size_t j = 0; j < file_to_mesh.size(); ++j)
      if(file_to_mesh[j] != static_cast<std::int64_t>(j) || mesh_to_file[j] != static_cast<std::int64_t>(j))
        return false;
    return true;
  }

  /// the number of changes made to the file's content (degenerate faces only counted, not changes).
  std::size_t number_of_repairs() const
  {
    return points_merged + faces_simplified + faces_collapsed + pinched_faces_split + duplicate_faces_removed +
           isolated_vertices_removed + faces_reoriented + non_manifold_edges + vertices_duplicated +
           faces_triangulated;
  }
};

namespace internal {

inline std::string lower_case(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

inline const char* accepted_mesh_extensions() { return ".off, .obj, .ply, .stl, .ts"; }

inline bool is_accepted_mesh_format(const std::string& format)
{
  return format == "off" || format == "obj" || format == "ply" || format == "stl" || format == "ts";
}

inline std::string format_name(const std::string& format)
{
  if(format == "ts")
    return "GOCAD TSurf";
  std::string upper = format;
  std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return char(std::toupper(c)); });
  return upper;
}

/// the first `n` bytes of a file (fewer if it is shorter).
inline std::string read_file_head(const std::filesystem::path& path, std::size_t n)
{
  std::ifstream in(path, std::ios::binary);
  std::string head(n, '\0');
  in.read(&head[0], static_cast<std::streamsize>(n));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
  return head;
}

inline std::string read_whole_file(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline bool looks_binary(const std::string& head)
{
  std::size_t control = 0;
  for(unsigned char c : head) {
    if(c == 0)
      return true;
    if(c < 32 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v')
      ++control;
  }
  return control * 20 > head.size();  // more than 5% control bytes: not a text file
}

/// the first whitespace-separated word of `text` after leading comment lines ('#').
inline std::string first_word(const std::string& text)
{
  std::istringstream in(text);
  std::string line;
  while(std::getline(in, line)) {
    std::istringstream words(line);
    std::string word;
    if(words >> word && word[0] != '#')
      return word;
  }
  return {};
}

/// what a file looks like from its first bytes: "PLY", "OFF", "ASCII STL", "OBJ", "GOCAD TSurf",
/// "binary" or "text"; and for a file of `size` bytes whether it has a binary STL's exact size.
inline std::string sniff_mesh_format(const std::string& head, std::uintmax_t size)
{
  const std::string word = first_word(head);
  if(head.compare(0, 3, "ply") == 0 && head.size() > 3 && (head[3] == '\n' || head[3] == '\r'))
    return "PLY";
  if(head.compare(0, 5, "solid") == 0 && !looks_binary(head))
    return "ASCII STL";
  if(head.compare(0, 11, "GOCAD TSurf") == 0)
    return "GOCAD TSurf";
  if(word.size() >= 3 && word.compare(word.size() - 3, 3, "OFF") == 0)
    return "OFF";
  if(size >= 84 && head.size() >= 84) {
    std::uint32_t facets = 0;
    for(int b = 3; b >= 0; --b)  // little-endian facet count after the 80-byte header
      facets = (facets << 8) | static_cast<unsigned char>(head[80 + b]);
    if(size == 84 + 50 * std::uintmax_t(facets))
      return "binary STL";
  }
  if(looks_binary(head))
    return "binary";
  if(word == "v" || word == "vn" || word == "vt" || word == "f" || word == "o" || word == "g" ||
     word == "mtllib" || word == "usemtl" || word == "s")
    return "OBJ";
  return "text";
}

/// the phrase "it looks like ..." for the sniffed kind.
inline std::string describe_sniffed(const std::string& kind)
{
  if(kind == "binary")
    return "it contains binary data";
  if(kind == "text")
    return "it is text in no known mesh format";
  const bool vowel = kind[0] == 'O' || kind[0] == 'A';
  return std::string("it looks like ") + (vowel ? "an " : "a ") + kind + " file";
}

/// a message when the content clearly is not what the extension says, else nothing.
inline std::optional<std::string> content_mismatch(const std::string& format, const std::string& kind,
                                                   std::uintmax_t size)
{
  const std::string expected = format_name(format);
  const auto mismatch = [&](const std::string& why) {
    return std::optional<std::string>("not a valid " + expected + " file: " + why);
  };
  if(format == "ply" && kind != "PLY")
    return mismatch("a PLY file starts with the line 'ply', but " + describe_sniffed(kind));
  if(format == "stl" && kind != "ASCII STL" && kind != "binary STL") {
    std::ostringstream why;
    why << "it neither starts with 'solid' (ASCII STL) nor has a binary STL's size 84 + 50 x facets ("
        << size << " bytes)";
    if(kind != "binary" && kind != "text")
      why << "; " << describe_sniffed(kind);
    return mismatch(why.str());
  }
  if(format == "off" && (kind == "PLY" || kind == "ASCII STL" || kind == "binary STL" || kind == "binary" ||
                         kind == "OBJ" || kind == "GOCAD TSurf"))
    return mismatch(describe_sniffed(kind));
  if(format == "obj" && (kind == "PLY" || kind == "OFF" || kind == "ASCII STL" || kind == "binary STL" ||
                         kind == "binary" || kind == "GOCAD TSurf"))
    return mismatch(describe_sniffed(kind));
  if(format == "ts" && kind != "GOCAD TSurf")
    return mismatch("a GOCAD file starts with 'GOCAD TSurf', but " + describe_sniffed(kind));
  return std::nullopt;
}

inline std::string non_finite_word(double x) { return std::isnan(x) ? "a NaN" : "an infinite"; }

/// the words of `line` with a '#' comment stripped.
inline std::vector<std::string> split_words(const std::string& line)
{
  std::istringstream in(line.substr(0, line.find('#')));
  std::vector<std::string> words{std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
  return words;
}

inline bool parse_number(const std::string& word, double& value)
{
  char* end = nullptr;
  value = std::strtod(word.c_str(), &end);
  return end != word.c_str() && *end == '\0';
}

inline bool parse_integer(const std::string& word, long long& value)
{
  char* end = nullptr;
  value = std::strtoll(word.c_str(), &end, 10);
  return end != word.c_str() && *end == '\0';
}

/// the first problem in an ASCII OFF file that CGAL's reader rejected, as "<what> (line L)".
inline std::optional<std::string> find_off_problem(const std::string& text)
{
  std::istringstream in(text);
  std::string line;
  std::size_t line_number = 0;
  auto next_words = [&](std::vector<std::string>& words) {
    while(std::getline(in, line)) {
      ++line_number;
      words = split_words(line);
      if(!words.empty())
        return true;
    }
    return false;
  };
  const auto at = [&] { return " (line " + std::to_string(line_number) + ")"; };
  std::vector<std::string> words;
  if(!next_words(words))
    return std::string("the file has no OFF header");
  std::size_t first = 0;
  if(words[0].size() >= 3 && words[0].compare(words[0].size() - 3, 3, "OFF") == 0) {
    if(words.size() > 1 && words[1] == "BINARY")
      return std::nullopt;  // binary OFF: nothing to scan as text
    first = 1;
  }
  if(first == words.size()) {  // the counts are on the next line
    if(!next_words(words))
      return "the OFF header has no vertex and face counts" + at();
    first = 0;
  }
  long long nv = 0, nf = 0;
  if(words.size() < first + 2 || !parse_integer(words[first], nv) || !parse_integer(words[first + 1], nf) ||
     nv < 0 || nf < 0)
    return "the OFF header has no valid vertex and face counts" + at();
  for(long long i = 0; i < nv; ++i) {
    if(!next_words(words))
      return "the file ends after " + std::to_string(i) + " of the " + std::to_string(nv) +
             " vertices its header announces (truncated?)";
    if(words.size() < 3)
      return "vertex " + std::to_string(i) + " has fewer than 3 coordinates" + at();
    for(int c = 0; c < 3; ++c) {
      double x = 0;
      if(!parse_number(words[c], x))
        return "vertex " + std::to_string(i) + " has a coordinate '" + words[c] + "' that is not a number" + at();
      if(!std::isfinite(x))
        return "vertex " + std::to_string(i) + " has " + non_finite_word(x) + " coordinate" + at();
    }
  }
  for(long long f = 0; f < nf; ++f) {
    if(!next_words(words))
      return "the file ends after " + std::to_string(f) + " of the " + std::to_string(nf) +
             " faces its header announces (truncated?)";
    long long size = 0;
    if(!parse_integer(words[0], size) || size < 0)
      return "face " + std::to_string(f) + " does not start with its vertex count" + at();
    if(size < 3)
      return "face " + std::to_string(f) + " has only " + std::to_string(size) +
             " vertices; a face needs at least 3" + at();
    if(words.size() < std::size_t(size) + 1)
      return "face " + std::to_string(f) + " lists fewer vertex indices than its count " + std::to_string(size) + at();
    for(long long j = 1; j <= size; ++j) {
      long long index = 0;
      if(!parse_integer(words[j], index))
        return "face " + std::to_string(f) + " has a vertex index '" + words[j] + "' that is not an integer" + at();
      if(index < 0 || index >= nv)
        return "face " + std::to_string(f) + " refers to vertex " + std::to_string(index) + ", out of range: the file has " +
               std::to_string(nv) + " vertices (0.." + std::to_string(nv - 1) + ")" + at();
    }
  }
  return std::nullopt;
}

/// the first problem in an OBJ file that CGAL's reader rejected, as "<what> (line L)".
inline std::optional<std::string> find_obj_problem(const std::string& text)
{
  long long total_vertices = 0;
  {
    std::istringstream in(text);
    std::string line;
    while(std::getline(in, line)) {
      const std::vector<std::string> words = split_words(line);
      if(!words.empty() && words[0] == "v")
        ++total_vertices;
    }
  }
  std::istringstream in(text);
  std::string line;
  std::size_t line_number = 0;
  long long vertices_so_far = 0, faces_so_far = 0;
  while(std::getline(in, line)) {
    ++line_number;
    const std::string at = " (line " + std::to_string(line_number) + ")";
    const std::vector<std::string> words = split_words(line);
    if(words.empty())
      continue;
    if(words[0] == "v") {
      if(words.size() < 4)
        return "vertex " + std::to_string(vertices_so_far) + " has fewer than 3 coordinates" + at;
      for(int c = 1; c <= 3; ++c) {
        double x = 0;
        if(!parse_number(words[c], x))
          return "vertex " + std::to_string(vertices_so_far) + " has a coordinate '" + words[c] +
                 "' that is not a number" + at;
        if(!std::isfinite(x))
          return "vertex " + std::to_string(vertices_so_far) + " has " + non_finite_word(x) + " coordinate" + at;
      }
      ++vertices_so_far;
    } else if(words[0] == "f") {
      if(words.size() < 4)
        return "face " + std::to_string(faces_so_far) + " has only " + std::to_string(words.size() - 1) +
               " vertices; a face needs at least 3" + at;
      for(std::size_t j = 1; j < words.size(); ++j) {
        long long index = 0;
        const std::string first = words[j].substr(0, words[j].find('/'));
        if(!parse_integer(first, index) || index == 0)
          return "face " + std::to_string(faces_so_far) + " has an invalid vertex reference '" + words[j] + "'" + at;
        // negative OBJ indices count back from the last vertex read so far
        const long long resolved = index < 0 ? vertices_so_far + index + 1 : index;
        if(resolved < 1 || resolved > total_vertices)
          return "face " + std::to_string(faces_so_far) + " refers to vertex " + std::to_string(index) +
                 ", out of range: the file has " + std::to_string(total_vertices) +
                 " vertices (OBJ indices are 1-based: 1.." + std::to_string(total_vertices) + ")" + at;
      }
      ++faces_so_far;
    }
  }
  return std::nullopt;
}

/// the first non-finite number in the data lines of an ASCII PLY or STL file.
inline std::optional<std::string> find_non_finite_number(const std::string& text, const std::string& format)
{
  std::istringstream in(text);
  std::string line;
  std::size_t line_number = 0;
  bool in_ply_header = format == "ply";
  bool vertex_element_first = false, seen_element = false;
  std::size_t first_data_line = 0;
  while(std::getline(in, line)) {
    ++line_number;
    const std::vector<std::string> words = split_words(line);
    if(in_ply_header) {
      if(!words.empty() && words[0] == "format" && words.size() > 1 && words[1] != "ascii")
        return std::nullopt;  // binary PLY: CGAL read it or it is truncated; nothing to scan as text
      if(!words.empty() && words[0] == "element" && !seen_element) {
        seen_element = true;
        vertex_element_first = words.size() > 1 && words[1] == "vertex";
      }
      if(!words.empty() && words[0] == "end_header") {
        in_ply_header = false;
        first_data_line = line_number + 1;
      }
      continue;
    }
    for(const std::string& word : words) {
      double x = 0;
      if(parse_number(word, x) && !std::isfinite(x)) {
        const std::string at = " (line " + std::to_string(line_number) + ")";
        if(format == "ply" && vertex_element_first)
          return "vertex " + std::to_string(line_number - first_data_line) + " has " + non_finite_word(x) +
                 " coordinate" + at;
        return "the file contains " + non_finite_word(x) + " number '" + word + "'" + at;
      }
    }
  }
  return std::nullopt;
}

/// silences, and keeps, what CGAL's readers print to std::cerr while it lives. Not thread-safe
/// with respect to other writers to std::cerr (swapping a stream buffer is process-global).
class Captured_cerr {
public:
  Captured_cerr() : previous_(std::cerr.rdbuf(buffer_.rdbuf())) {}
  ~Captured_cerr() { std::cerr.rdbuf(previous_); }
  Captured_cerr(const Captured_cerr&) = delete;
  Captured_cerr& operator=(const Captured_cerr&) = delete;
  /// the first non-empty line printed, without surrounding blanks.
  std::string first_line() const
  {
    std::istringstream in(buffer_.str());
    std::string line;
    while(std::getline(in, line)) {
      const auto b = line.find_first_not_of(" \t\r");
      if(b != std::string::npos)
        return line.substr(b, line.find_last_not_of(" \t\r") - b + 1);
    }
    return {};
  }

private:
  std::ostringstream buffer_;
  std::streambuf* previous_;
};

/// the orientation visitor of `PMP::orient_polygon_soup`, counting into a caller's counters
/// (CGAL copies the visitor, so the counters live outside it).
struct Orientation_counts {
  std::set<std::pair<std::size_t, std::size_t>> non_manifold_edges;
  std::size_t non_manifold_vertices = 0;
  std::size_t faces_reversed = 0;
  std::vector<std::pair<std::size_t, std::size_t>> duplicates;  // (original point, new point)
  std::size_t first_non_manifold_vertex = std::size_t(-1);
};

struct Counting_orientation_visitor : CGAL::Polygon_mesh_processing::Default_orientation_visitor {
  Orientation_counts* counts = nullptr;
  void non_manifold_edge(std::size_t a, std::size_t b, std::size_t)
  {
    counts->non_manifold_edges.insert(std::minmax(a, b));
  }
  void non_manifold_vertex(std::size_t v, std::size_t)
  {
    if(counts->non_manifold_vertices++ == 0)
      counts->first_non_manifold_vertex = v;
  }
  void duplicated_vertex(std::size_t original, std::size_t copy) { counts->duplicates.emplace_back(original, copy); }
  void polygon_orientation_reversed(std::size_t) { ++counts->faces_reversed; }
};

inline std::string plural(std::size_t n, const std::string& singular, const std::string& plural_form = "")
{
  return std::to_string(n) + " " + (n == 1 ? singular : plural_form.empty() ? singular + "s" : plural_form);
}

/// counts border vertices and boundary loops of `tm`, and its edge-connected face components.
template <class TriangleMesh>
void measure_mesh_topology(const TriangleMesh& tm, Read_report& report)
{
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;

  report.border_vertices = 0;
  for(vertex_descriptor v : vertices(tm))
    if(CGAL::is_border(v, tm))
      ++report.border_vertices;

  std::set<halfedge_descriptor> walked;
  report.boundary_loops = 0;
  for(halfedge_descriptor h : halfedges(tm)) {
    if(!CGAL::is_border(h, tm) || walked.count(h) != 0)
      continue;
    ++report.boundary_loops;
    halfedge_descriptor g = h;
    do {
      walked.insert(g);
      g = next(g, tm);
    } while(g != h);
  }

  // union-find over faces through their shared edges
  std::map<face_descriptor, std::size_t> face_id;
  for(face_descriptor f : faces(tm))
    face_id.emplace(f, face_id.size());
  std::vector<std::size_t> parent(face_id.size());
  for(std::size_t i = 0; i < parent.size(); ++i)
    parent[i] = i;
  const auto root = [&](std::size_t i) {
    while(parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  };
  for(halfedge_descriptor h : halfedges(tm)) {
    const halfedge_descriptor o = opposite(h, tm);
    if(CGAL::is_border(h, tm) || CGAL::is_border(o, tm))
      continue;
    parent[root(face_id[face(h, tm)])] = root(face_id[face(o, tm)]);
  }
  report.connected_components = 0;
  for(std::size_t i = 0; i < parent.size(); ++i)
    if(root(i) == i)
      ++report.connected_components;
}

} // namespace internal

/// \ingroup HF_io
/// reads a triangle mesh from an OFF, OBJ, PLY (ASCII or binary), STL (ASCII or binary) or GOCAD
/// TSurf file into the empty `mesh`, repairing it as CGAL's soup repair does and reporting every
/// change.
///
/// Pipeline (Facts §4, GUIDE §7): `CGAL::IO::read_polygon_soup` -> checks (finite coordinates,
/// indices in range, faces of >= 3 vertices) -> the steps of `PMP::repair_polygon_soup` one by one
/// (merge duplicate points, simplify and split pinched polygons, drop collapsed and duplicate
/// faces) -> drop isolated points -> `PMP::orient_polygon_soup` (re-orients, cuts non-manifold
/// edges and vertices) -> `PMP::polygon_soup_to_polygon_mesh` -> `PMP::triangulate_faces` ->
/// optional `PMP::remove_degenerate_faces` -> `PMP::duplicate_non_manifold_vertices` ->
/// `PMP::remove_isolated_vertices`. The mesh is filled only at the end, so on an exception it
/// stays empty.
///
/// Vertex order: when no point is merged or removed, mesh vertex i is file vertex i. Otherwise the
/// kept vertices keep their relative file order (isolated points are removed without CGAL's
/// swap-with-last) and copies made by non-manifold repair come last; `Read_report::mesh_to_file`
/// and `file_to_mesh` translate indices either way.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal `vertex_point` map whose
///         point type has a CGAL kernel (e.g. `CGAL::Surface_mesh<K::Point_3>`)
/// \param path the file; the format is chosen by its extension, case-insensitively
/// \param mesh the output; \pre empty (checked: CGAL readers would append; throws `Io_error`)
/// \throws Io_error "<path>: <reason>" for a missing, unreadable or malformed file, an unknown
///         extension, a file whose content does not match its extension, a mesh without faces,
///         non-finite coordinates, out-of-range indices, faces of fewer than 3 vertices, and, with
///         `options.repair == false`, anything that would need repair
template <class TriangleMesh>
Read_report read_triangle_mesh(const std::filesystem::path& path, TriangleMesh& mesh, const Read_options& options = {})
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  namespace fs = std::filesystem;
  using Vertex_point_map = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type;
  using Point = typename boost::property_traits<Vertex_point_map>::value_type;
  using Traits = typename CGAL::Kernel_traits<Point>::Kernel;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using Polygon = std::vector<std::size_t>;

  Read_report report;
  report.file = path.string();
  const auto fail = [&](const std::string& what) { throw Io_error(report.file + ": " + what); };

  if(!CGAL::is_empty(mesh))
    fail("read_triangle_mesh needs an empty target mesh (CGAL readers append to existing content)");

  // ---- the file itself ----
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if(!fs::exists(status))
    fail("no such file");
  if(fs::is_directory(status))
    fail("is a directory, not a mesh file");
  if(!fs::is_regular_file(status))
    fail("is not a regular file");
  std::string extension = path.extension().string();
  if(extension.empty())
    fail(std::string("has no file extension; accepted: ") + internal::accepted_mesh_extensions());
  report.format = internal::lower_case(extension.substr(1));
  if(!internal::is_accepted_mesh_format(report.format))
    fail("unknown mesh extension '" + extension + "'; accepted: " + internal::accepted_mesh_extensions());
  {
    std::ifstream probe(path, std::ios::binary);
    if(!probe)
      fail("cannot be opened for reading (permission denied?)");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if(ec)
    fail("cannot determine the file size: " + ec.message());
  if(size == 0)
    fail("the file is empty (0 bytes)");
  const std::string sniffed = internal::sniff_mesh_format(internal::read_file_head(path, 1024), size);
  if(auto mismatch = internal::content_mismatch(report.format, sniffed, size))
    fail(*mismatch);

  // ---- the polygon soup ----
  std::vector<Point> points;
  std::vector<Polygon> polygons;
  bool read_ok = false;
  std::string cgal_said;
  {
    internal::Captured_cerr quiet;
    read_ok = CGAL::IO::read_polygon_soup(path.string(), points, polygons);
    cgal_said = quiet.first_line();
  }
  if(!read_ok) {
    std::optional<std::string> problem;
    if(report.format == "off")
      problem = internal::find_off_problem(internal::read_whole_file(path));
    else if(report.format == "obj")
      problem = internal::find_obj_problem(internal::read_whole_file(path));
    else if(report.format == "ply" || (report.format == "stl" && sniffed == "ASCII STL"))
      problem = internal::find_non_finite_number(internal::read_whole_file(path), report.format);
    if(problem)
      fail(*problem);
    fail("CGAL's " + internal::format_name(report.format) + " reader rejected the file (malformed or truncated?)" +
         (cgal_said.empty() ? std::string() : ": " + cgal_said));
  }
  report.file_vertices = points.size();
  report.file_faces = polygons.size();
  if(polygons.empty())
    fail("contains no faces (" + internal::plural(points.size(), "vertex", "vertices") +
         ", 0 faces); a surface mesh is needed");
  for(std::size_t i = 0; i < points.size(); ++i) {
    const Point& p = points[i];
    for(int c = 0; c < 3; ++c) {
      const double x = CGAL::to_double(p[c]);
      if(!std::isfinite(x))
        fail("vertex " + std::to_string(i) + " has " + internal::non_finite_word(x) + " coordinate");
    }
  }
  for(std::size_t f = 0; f < polygons.size(); ++f) {
    if(polygons[f].size() < 3)
      fail("face " + std::to_string(f) + " has only " + std::to_string(polygons[f].size()) +
           " vertices; a face needs at least 3");
    for(std::size_t index : polygons[f])
      if(index >= points.size())
        fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(index) +
             ", out of range: the file has " + internal::plural(points.size(), "vertex", "vertices") + " (0-based)");
  }

  // ---- soup repair, step by step (what PMP::repair_polygon_soup does, with counts) ----
  const Traits traits;
  // origin[i]: the file vertex of soup point i. CGAL's merge keeps the first occurrence of each
  // coordinate triple in order, so the same map computed here gives the merged points' origins.
  std::vector<std::int64_t> origin;
  std::vector<std::size_t> representative(points.size());
  {
    std::map<Point, std::size_t, typename Traits::Less_xyz_3> first_index(traits.less_xyz_3_object());
    for(std::size_t i = 0; i < points.size(); ++i) {
      const auto inserted = first_index.emplace(points[i], i);
      representative[i] = inserted.first->second;
      if(inserted.second)
        origin.push_back(static_cast<std::int64_t>(i));
    }
  }
  report.points_merged = PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
  CGAL_assertion(origin.size() == points.size());
  report.faces_simplified = PMP::internal::simplify_polygons_in_polygon_soup(points, polygons, traits);
  report.pinched_faces_split = PMP::internal::split_pinched_polygons_in_polygon_soup(points, polygons, traits);
  report.faces_collapsed = PMP::internal::remove_invalid_polygons_in_polygon_soup(points, polygons);
  report.duplicate_faces_removed = PMP::merge_duplicate_polygons_in_polygon_soup(points, polygons);
  {
    // remove unused points keeping the order (CGAL's version swaps them with the last points)
    std::vector<std::size_t> new_index(points.size(), std::size_t(-1));
    for(const Polygon& polygon : polygons)
      for(std::size_t i : polygon)
        new_index[i] = 0;
    std::size_t kept = 0;
    for(std::size_t i = 0; i < points.size(); ++i) {
      if(new_index[i] == std::size_t(-1))
        continue;
      new_index[i] = kept;
      points[kept] = points[i];
      origin[kept] = origin[i];
      ++kept;
    }
    report.isolated_vertices_removed = points.size() - kept;
    points.resize(kept);
    origin.resize(kept);
    for(Polygon& polygon : polygons)
      for(std::size_t& i : polygon)
        i = new_index[i];
  }
  if(polygons.empty())
    fail("no faces left after removing collapsed and duplicate faces");

  internal::Orientation_counts orientation;
  {
    internal::Counting_orientation_visitor visitor;
    visitor.counts = &orientation;
    PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(visitor));
  }
  for(const auto& [original, copy] : orientation.duplicates) {
    CGAL_assertion(copy == origin.size());
    origin.push_back(origin[original]);
  }
  report.faces_reoriented = orientation.faces_reversed;
  report.non_manifold_edges = orientation.non_manifold_edges.size();
  report.non_manifold_vertices = orientation.non_manifold_vertices;
  report.vertices_duplicated = orientation.duplicates.size();
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    fail("the faces do not form a polygon mesh even after orientation repair");

  // ---- the mesh ----
  TriangleMesh work;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, work);
  // vertices are created in point order (PS_to_PM_converter), so they line up with `origin`
  auto work_origin = get(CGAL::dynamic_vertex_property_t<std::int64_t>(), work);
  {
    std::size_t i = 0;
    for(vertex_descriptor v : vertices(work))
      put(work_origin, v, origin[i++]);
  }

  std::vector<face_descriptor> polygons_to_split;
  for(face_descriptor f : faces(work))
    if(CGAL::halfedges_around_face(halfedge(f, work), work).size() > 3)
      polygons_to_split.push_back(f);
  if(!polygons_to_split.empty()) {
    const std::size_t faces_before = num_faces(work);
    report.faces_triangulated = polygons_to_split.size();
    if(!PMP::triangulate_faces(work))
      fail("could not triangulate its " + internal::plural(polygons_to_split.size(), "non-triangular face"));
    report.triangles_added = num_faces(work) - faces_before;
  }

  const auto count_degenerate_faces = [](const TriangleMesh& tm) {
    std::size_t n = 0;
    for(face_descriptor f : faces(tm))
      if(PMP::is_degenerate_triangle_face(f, tm))
        ++n;
    return n;
  };
  if(options.remove_degenerate_faces) {
    // PMP removes needles by collapsing and caps by flipping, so count faces fixed, not deleted
    const std::size_t before = count_degenerate_faces(work);
    if(before > 0) {
      PMP::remove_degenerate_faces(work);
      report.degenerate_faces_removed = before - std::min(before, count_degenerate_faces(work));
    }
  }

  std::vector<std::vector<vertex_descriptor>> copies;
  report.vertices_duplicated +=
      PMP::duplicate_non_manifold_vertices(work, CGAL::parameters::output_iterator(std::back_inserter(copies)));
  for(const std::vector<vertex_descriptor>& group : copies) {
    report.non_manifold_vertices += 1;
    for(vertex_descriptor v : group)
      put(work_origin, v, get(work_origin, group.front()));  // group.front() is the original vertex
  }
  report.isolated_vertices_removed += PMP::remove_isolated_vertices(work);
  if(faces(work).empty())
    fail("no faces left after repair");

  // ---- warnings, strict mode ----
  auto& w = report.warnings;
  if(report.points_merged)
    w.push_back("merged " + internal::plural(report.points_merged, "duplicate point"));
  if(report.faces_simplified)
    w.push_back("removed repeated consecutive points from " + internal::plural(report.faces_simplified, "face"));
  if(report.faces_collapsed)
    w.push_back("removed " + internal::plural(report.faces_collapsed, "face") +
                " with fewer than 3 distinct vertices");
  if(report.pinched_faces_split)
    w.push_back("split pinched faces into " + internal::plural(report.pinched_faces_split, "extra face"));
  if(report.duplicate_faces_removed)
    w.push_back("removed " + internal::plural(report.duplicate_faces_removed, "duplicate face"));
  if(report.isolated_vertices_removed)
    w.push_back("removed " + internal::plural(report.isolated_vertices_removed, "isolated vertex", "isolated vertices"));
  if(report.faces_reoriented)
    w.push_back("re-oriented " + internal::plural(report.faces_reoriented, "face") +
                " to agree with their neighbours");
  if(report.non_manifold_edges)
    w.push_back("cut " + internal::plural(report.non_manifold_edges, "non-manifold edge") +
                " (shared by more than 2 faces)");
  if(report.non_manifold_vertices)
    w.push_back("found " + internal::plural(report.non_manifold_vertices, "non-manifold vertex", "non-manifold vertices") +
                (orientation.non_manifold_vertices
                     ? " (first: file vertex " + std::to_string(origin[orientation.first_non_manifold_vertex]) + ")"
                     : std::string()));
  if(report.vertices_duplicated)
    w.push_back("duplicated " + internal::plural(report.vertices_duplicated, "vertex", "vertices") +
                " to make the mesh manifold");
  if(report.faces_triangulated)
    w.push_back("triangulated " + internal::plural(report.faces_triangulated, "polygon") + " into " +
                internal::plural(report.faces_triangulated + report.triangles_added, "triangle"));
  if(!options.repair && report.number_of_repairs() > 0) {
    std::string reasons;
    for(const std::string& warning : w)
      reasons += (reasons.empty() ? "" : "; ") + warning;
    fail("needs repair, which strict reading (repair disabled) does not do: would have " + reasons);
  }
  if(report.degenerate_faces_removed)
    w.push_back("removed " + internal::plural(report.degenerate_faces_removed, "degenerate face") +
                " (collapsed or flipped away)");

  // ---- copy into `mesh` in vertex order, which also compacts removed elements ----
  {
    std::vector<Point> final_points;
    std::vector<Polygon> final_faces;
    auto final_index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), work);
    auto vpm = get(CGAL::vertex_point, work);
    for(vertex_descriptor v : vertices(work)) {
      put(final_index, v, final_points.size());
      final_points.push_back(get(vpm, v));
      report.mesh_to_file.push_back(get(work_origin, v));
    }
    for(face_descriptor f : faces(work)) {
      Polygon polygon;
      for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, work), work))
        polygon.push_back(get(final_index, v));
      final_faces.push_back(std::move(polygon));
    }
    PMP::polygon_soup_to_polygon_mesh(final_points, final_faces, mesh);
  }

  report.file_to_mesh.assign(report.file_vertices, Read_report::no_vertex);
  for(std::size_t m = 0; m < report.mesh_to_file.size(); ++m) {
    std::int64_t& slot = report.file_to_mesh[static_cast<std::size_t>(report.mesh_to_file[m])];
    if(slot == Read_report::no_vertex)
      slot = static_cast<std::int64_t>(m);
  }
  for(std::size_t j = 0; j < report.file_vertices; ++j)
    if(report.file_to_mesh[j] == Read_report::no_vertex && representative[j] != j)
      report.file_to_mesh[j] = report.file_to_mesh[representative[j]];

  // ---- diagnostics ----
  report.n_vertices = static_cast<std::size_t>(vertices(mesh).size());
  report.n_faces = static_cast<std::size_t>(faces(mesh).size());
  report.degenerate_faces = count_degenerate_faces(mesh);
  if(report.degenerate_faces)
    w.push_back((options.remove_degenerate_faces ? "could not remove " : "kept ") +
                internal::plural(report.degenerate_faces, "zero-area face") + " (estimators flag their vertices)");
  internal::measure_mesh_topology(mesh, report);
  return report;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_MESH_IO_H
