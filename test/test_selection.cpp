// Vertex evaluation, thresholds, k-ring morphology and regions (selection/*.h), against hand-made
// values, a brute-force k-ring reference and the morphology laws.
#include <CGAL_Head_features/selection.h>

#include <CGAL_Head_features/curvature/meyer_curvatures.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include "support/brute_force_morphology.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace HF = CGAL_Head_features;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using V = Mesh::Vertex_index;
using Method = HF::Morphology_options::Method;

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

/// the open 8 x 8 triangulated grid of Facts §1 (81 vertices, with border).
Mesh open_grid(std::size_t cells_x = 8, std::size_t cells_y = 8)
{
  Mesh mesh;
  CGAL::make_grid(cells_x, cells_y, mesh, true);
  return mesh;
}

/// the closed Loop-subdivided icosahedron of Facts §1 (162 vertices).
Mesh closed_sphere(unsigned levels = 2)
{
  Mesh mesh;
  HF::study::make_icosphere(1.0, levels, mesh);
  return mesh;
}

brute_force::Vertex_set random_set(std::size_t n, double p, std::mt19937& rng)
{
  std::bernoulli_distribution coin(p);
  brute_force::Vertex_set set(n);
  for(std::size_t i = 0; i < n; ++i) set[i] = coin(rng);
  return set;
}

template <class Map>
void load(const Mesh& mesh, Map map, const brute_force::Vertex_set& set)
{
  for(V v : vertices(mesh)) put(map, v, static_cast<bool>(set[v]));
}

template <class Map>
brute_force::Vertex_set read(const Mesh& mesh, Map map)
{
  brute_force::Vertex_set set(num_vertices(mesh));
  for(V v : vertices(mesh)) set[v] = static_cast<bool>(get(map, v));
  return set;
}

std::size_t count(const brute_force::Vertex_set& set)
{
  std::size_t n = 0;
  for(bool b : set) n += b ? 1 : 0;
  return n;
}

bool is_subset(const brute_force::Vertex_set& a, const brute_force::Vertex_set& b)
{
  for(std::size_t i = 0; i < a.size(); ++i)
    if(a[i] && !b[i]) return false;
  return true;
}

brute_force::Vertex_set complement(brute_force::Vertex_set set)
{
  set.flip();
  return set;
}

const char* method_name(Method m)
{
  return m == Method::automatic ? "automatic" : m == Method::front ? "front" : m == Method::sweep ? "sweep" : "cgal";
}

/// compares every operation and method with the brute-force reference on 30 random sets per k.
template <class Map>
void expect_brute_force_agreement(const Mesh& mesh, Map map, const char* label)
{
  std::mt19937 rng(2026);
  for(unsigned k = 1; k <= 3; ++k) {
    const auto rings = brute_force::all_k_rings(mesh, k);
    for(int trial = 0; trial < 30; ++trial) {
      const double p = 0.2 + 0.6 * (trial % 7) / 6.0;  // sparse to dense selections
      const brute_force::Vertex_set f = random_set(num_vertices(mesh), p, rng);
      const brute_force::Vertex_set expected[] = {brute_force::dilate(rings, f), brute_force::erode(rings, f),
                                                  brute_force::open(rings, f), brute_force::close(rings, f),
                                                  brute_force::erode(rings, brute_force::without_border(mesh, f))};
      for(Method method : {Method::automatic, Method::front, Method::sweep, Method::cgal}) {
        HF::Morphology_options options;
        options.method = method;
        HF::Morphology_options background = options;
        background.border_is_background = true;
        std::size_t sizes[5];
        brute_force::Vertex_set results[5];
        load(mesh, map, f);
        sizes[0] = HF::dilate_vertex_selection(mesh, map, k, options);
        results[0] = read(mesh, map);
        load(mesh, map, f);
        sizes[1] = HF::erode_vertex_selection(mesh, map, k, options);
        results[1] = read(mesh, map);
        load(mesh, map, f);
        sizes[2] = HF::open_vertex_selection(mesh, map, k, options);
        results[2] = read(mesh, map);
        load(mesh, map, f);
        sizes[3] = HF::close_vertex_selection(mesh, map, k, options);
        results[3] = read(mesh, map);
        load(mesh, map, f);
        sizes[4] = HF::erode_vertex_selection(mesh, map, k, background);
        results[4] = read(mesh, map);
        for(int op = 0; op < 5; ++op) {
          const char* op_names[] = {"dilate", "erode", "open", "close", "erode(border_is_background)"};
          ASSERT_EQ(results[op], expected[op]) << label << " " << op_names[op] << " k=" << k << " trial " << trial
                                               << " method " << method_name(method);
          ASSERT_EQ(sizes[op], count(expected[op])) << label << " " << op_names[op] << " returned size";
        }
      }
    }
  }
}

} // namespace

// ---------------------------------------------------------------------------------------------
// morphology

TEST(SelectionMorphology, MatchesBruteForceOnOpenGridWithUint8Map)
{
  Mesh mesh = open_grid();
  ASSERT_EQ(num_vertices(mesh), 81u);
  auto map = mesh.add_property_map<V, std::uint8_t>("v:selected", 0).first;
  expect_brute_force_agreement(mesh, map, "grid/uint8");
}

TEST(SelectionMorphology, MatchesBruteForceOnOpenGridWithBoolMap)
{
  Mesh mesh = open_grid();
  auto map = mesh.add_property_map<V, bool>("v:selected_bool", false).first;
  expect_brute_force_agreement(mesh, map, "grid/bool");
}

TEST(SelectionMorphology, MatchesBruteForceOnClosedSphereWithUint8Map)
{
  Mesh mesh = closed_sphere();
  ASSERT_EQ(num_vertices(mesh), 162u);
  auto map = mesh.add_property_map<V, std::uint8_t>("v:selected", 0).first;
  expect_brute_force_agreement(mesh, map, "sphere/uint8");
}

TEST(SelectionMorphology, MatchesBruteForceWithDynamicBoolMapOnConstMesh)
{
  const Mesh mesh = closed_sphere();
  auto map = get(CGAL::dynamic_vertex_property_t<bool>(), mesh);
  expect_brute_force_agreement(mesh, map, "sphere/dynamic bool");
}

TEST(SelectionMorphology, LawsHoldOnRandomSelections)
{
  // erode(F) <= F <= dilate(F), open(F) <= F <= close(F), idempotence of open and close, and the
  // duality erode(F) = not dilate(not F); these follow from N^k being reflexive and symmetric.
  for(const bool closed : {false, true}) {
    Mesh mesh = closed ? closed_sphere(3) : open_grid(20, 20);
    auto map = mesh.add_property_map<V, std::uint8_t>("v:selected", 0).first;
    std::mt19937 rng(7);
    const auto apply = [&](const brute_force::Vertex_set& f, auto operation) {
      load(mesh, map, f);
      operation();
      return read(mesh, map);
    };
    for(unsigned k = 1; k <= 3; ++k)
      for(int trial = 0; trial < 10; ++trial) {
        const brute_force::Vertex_set f = random_set(num_vertices(mesh), 0.3 + 0.05 * trial, rng);
        const auto eroded = apply(f, [&] { HF::erode_vertex_selection(mesh, map, k); });
        const auto dilated = apply(f, [&] { HF::dilate_vertex_selection(mesh, map, k); });
        const auto opened = apply(f, [&] { HF::open_vertex_selection(mesh, map, k); });
        const auto closed_set = apply(f, [&] { HF::close_vertex_selection(mesh, map, k); });
        EXPECT_TRUE(is_subset(eroded, f) && is_subset(f, dilated)) << "k=" << k;
        EXPECT_TRUE(is_subset(opened, f) && is_subset(f, closed_set)) << "k=" << k;
        EXPECT_EQ(apply(opened, [&] { HF::open_vertex_selection(mesh, map, k); }), opened) << "open not idempotent";
        EXPECT_EQ(apply(closed_set, [&] { HF::close_vertex_selection(mesh, map, k); }), closed_set)
          << "close not idempotent";
        const auto dilated_complement = apply(complement(f), [&] { HF::dilate_vertex_selection(mesh, map, k); });
        EXPECT_EQ(eroded, complement(dilated_complement)) << "duality, closed=" << closed << " k=" << k;
      }
  }
}

TEST(SelectionMorphology, ErosionKeepsFullySelectedOpenGridUnlessBorderIsBackground)
{
  Mesh mesh = open_grid();
  auto map = mesh.add_property_map<V, std::uint8_t>("v:selected", 0).first;
  for(Method method : {Method::automatic, Method::front, Method::sweep, Method::cgal}) {
    HF::Morphology_options options;
    options.method = method;
    for(unsigned k = 1; k <= 3; ++k) {
      for(V v : vertices(mesh)) map[v] = 1;
      EXPECT_EQ(HF::erode_vertex_selection(mesh, map, k, options), 81u) << method_name(method) << " k=" << k;
    }
    // border vertices are background: the 9 x 9 vertices lose the border ring and one more per k,
    // leaving a (7 - 2k) x (7 - 2k) block
    options.border_is_background = true;
    for(unsigned k = 1; k <= 3; ++k) {
      for(V v : vertices(mesh)) map[v] = 1;
      const std::size_t side = 7 - 2 * k;
      EXPECT_EQ(HF::erode_vertex_selection(mesh, map, k, options), side * side) << method_name(method) << " k=" << k;
      for(V v : vertices(mesh)) {
        const Point& p = mesh.point(v);
        const bool inside = p.x() > k && p.x() < 8 - k && p.y() > k && p.y() < 8 - k;
        EXPECT_EQ(map[v] != 0, inside) << "vertex at " << p;
      }
    }
  }
}

TEST(SelectionMorphology, ZeroRingsAndEmptySelectionsAreFixedPoints)
{
  Mesh mesh = closed_sphere();
  auto map = mesh.add_property_map<V, bool>("v:selected", false).first;
  std::mt19937 rng(3);
  const auto f = random_set(num_vertices(mesh), 0.5, rng);
  load(mesh, map, f);
  EXPECT_EQ(HF::dilate_vertex_selection(mesh, map, 0), count(f));
  EXPECT_EQ(HF::erode_vertex_selection(mesh, map, 0), count(f));
  EXPECT_EQ(read(mesh, map), f);
  load(mesh, map, brute_force::Vertex_set(num_vertices(mesh), false));
  EXPECT_EQ(HF::dilate_vertex_selection(mesh, map, 5), 0u);
  EXPECT_EQ(HF::close_vertex_selection(mesh, map, 5), 0u);
  load(mesh, map, brute_force::Vertex_set(num_vertices(mesh), true));
  EXPECT_EQ(HF::erode_vertex_selection(mesh, map, 5), num_vertices(mesh));
}

TEST(SelectionMorphology, IsolatedVertexIsItsOwnNeighbourhood)
{
  // N^k of an isolated vertex is the vertex itself: it survives erosion and reaches nothing
  Mesh mesh = open_grid(3, 3);
  const V isolated = mesh.add_vertex(Point(10, 10, 0));
  auto map = mesh.add_property_map<V, std::uint8_t>("v:selected", 0).first;
  for(Method method : {Method::automatic, Method::front, Method::sweep, Method::cgal}) {
    HF::Morphology_options options;
    options.method = method;
    for(V v : vertices(mesh)) map[v] = (v == isolated);
    EXPECT_EQ(HF::dilate_vertex_selection(mesh, map, 2, options), 1u) << method_name(method);
    EXPECT_EQ(HF::erode_vertex_selection(mesh, map, 2, options), 1u) << method_name(method);
    EXPECT_EQ(map[isolated], 1) << method_name(method);
  }
}

TEST(SelectionMorphology, WorksOnPolyhedron)
{
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  using PV = boost::graph_traits<Polyhedron>::vertex_descriptor;
  Polyhedron poly;
  CGAL::make_icosahedron(poly, Point(0, 0, 0), 1.0);
  std::set<PV> selected_set{*vertices(poly).begin()};
  CGAL::Boolean_property_map<std::set<PV>> selected(selected_set);
  // an icosahedron vertex has 5 neighbours, and every vertex is within 3 edges of any other;
  // eroding the 1-ring keeps only its centre, the one vertex whose whole 1-ring is selected
  EXPECT_EQ(HF::dilate_vertex_selection(poly, selected, 1), 6u);
  EXPECT_EQ(HF::erode_vertex_selection(poly, selected, 1), 1u);
  EXPECT_EQ(selected_set, std::set<PV>{*vertices(poly).begin()});
  selected_set = {*vertices(poly).begin()};
  EXPECT_EQ(HF::close_vertex_selection(poly, selected, 1), 1u);
  EXPECT_EQ(HF::dilate_vertex_selection(poly, selected, 3), 12u);
}

TEST(SelectionMorphology, ParsesOperationStrings)
{
  const auto ops = HF::parse_morphology_ops("close:5,open:5,close:5,dilate:5");
  const std::vector<HF::Morphology_op> expected{{HF::Morphology_kind::close, 5},
                                                {HF::Morphology_kind::open, 5},
                                                {HF::Morphology_kind::close, 5},
                                                {HF::Morphology_kind::dilate, 5}};
  EXPECT_EQ(ops, expected);
  EXPECT_EQ(HF::morphology_ops_to_string(ops), "close:5,open:5,close:5,dilate:5");
  EXPECT_EQ(HF::parse_morphology_ops(" erode:2 , open : 13 "),
            (std::vector<HF::Morphology_op>{{HF::Morphology_kind::erode, 2}, {HF::Morphology_kind::open, 13}}));
  EXPECT_TRUE(HF::parse_morphology_ops("").empty());
  EXPECT_TRUE(HF::parse_morphology_ops("  ").empty());
}

TEST(SelectionMorphology, RejectsMalformedOperationStrings)
{
  const std::pair<const char*, const char*> cases[] = {
    {"close5", "missing ':'"},         {"shrink:3", "unknown operator \"shrink\""},
    {"open:-1", "not a positive integer"}, {"open:0", "at least 1"},
    {"open:abc", "not a positive integer"}, {"open:3x", "not a positive integer"},
    {"open:", "not a positive integer"},    {"close:5,", "empty step"},
    {",open:1", "empty step"},              {"close:5,,open:1", "empty step"},
    {"open:99999999999", "not a positive integer"}};
  for(const auto& [text, reason] : cases) {
    try {
      HF::parse_morphology_ops(text);
      ADD_FAILURE() << "no exception for \"" << text << "\"";
    } catch(const HF::Invalid_input& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(reason), std::string::npos) << message;
      EXPECT_NE(message.find(std::string("\"") + text + "\""), std::string::npos) << message;
      EXPECT_NE(message.find("expected name:k"), std::string::npos) << message;
    }
  }
}

TEST(SelectionMorphology, ApplyMorphologyRunsTheStepsInOrder)
{
  Mesh mesh = closed_sphere(3);
  auto map = mesh.add_property_map<V, std::uint8_t>("v:selected", 0).first;
  std::mt19937 rng(11);
  const auto f = random_set(num_vertices(mesh), 0.4, rng);
  load(mesh, map, f);
  HF::close_vertex_selection(mesh, map, 2);
  HF::open_vertex_selection(mesh, map, 1);
  const std::size_t dilated = HF::dilate_vertex_selection(mesh, map, 1);
  const auto expected = read(mesh, map);
  load(mesh, map, f);
  EXPECT_EQ(HF::apply_morphology(mesh, map, HF::parse_morphology_ops("close:2,open:1,dilate:1")), dilated);
  EXPECT_EQ(read(mesh, map), expected);
  EXPECT_EQ(HF::apply_morphology(mesh, map, std::vector<HF::Morphology_op>{}), dilated);
}

// ---------------------------------------------------------------------------------------------
// evaluation

TEST(VertexEvaluation, QuantityNamesRoundTrip)
{
  for(HF::Quantity q : HF::all_quantities) EXPECT_EQ(HF::parse_quantity(HF::quantity_name(q)), q);
  try {
    HF::parse_quantity("curvedness");
    ADD_FAILURE() << "no exception";
  } catch(const HF::Invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("mean, gaussian, kmax, kmin, laplacian, abs_mean"), std::string::npos)
      << e.what();
  }
}

TEST(VertexEvaluation, EvaluateQuantityGivesNanForInvalidOrMissingValues)
{
  Mesh mesh = open_grid(2, 1);  // 6 vertices
  using Estimate = HF::Curvature_estimate<Kernel>;
  auto curvatures = mesh.add_property_map<V, Estimate>("v:curvature").first;
  auto values = mesh.add_property_map<V, double>("v:value", 0).first;
  Estimate ok;
  ok.status = HF::Estimate_status::ok;
  ok.k1 = 3;
  ok.k2 = -1;
  ok.mean = 1;
  ok.gauss = -3;  // laplacian stays NaN, as for an estimator that does not provide it
  Estimate boundary = ok;
  boundary.status = HF::Estimate_status::boundary;
  Estimate negative = ok;
  negative.mean = -2;
  for(V v : vertices(mesh)) curvatures[v] = ok;
  curvatures[V(0)] = boundary;
  curvatures[V(1)] = negative;
  const std::vector<std::pair<HF::Quantity, double>> expected{{HF::Quantity::mean, 1}, {HF::Quantity::gaussian, -3},
                                                              {HF::Quantity::kmax, 3}, {HF::Quantity::kmin, -1},
                                                              {HF::Quantity::abs_mean, 1}};
  for(const auto& [q, value] : expected) {
    EXPECT_EQ(HF::evaluate_quantity(mesh, curvatures, q, values), 5u) << HF::quantity_name(q);
    EXPECT_TRUE(std::isnan(values[V(0)])) << HF::quantity_name(q);
    for(std::size_t i = 2; i < 6; ++i) EXPECT_EQ(values[V(i)], value) << HF::quantity_name(q);
  }
  HF::evaluate_quantity(mesh, curvatures, HF::Quantity::abs_mean, values);
  EXPECT_EQ(values[V(1)], 2);
  EXPECT_EQ(HF::evaluate_quantity(mesh, curvatures, HF::Quantity::laplacian, values), 0u);
  for(V v : vertices(mesh)) EXPECT_TRUE(std::isnan(values[v]));
}

namespace {
/// a 10-vertex mesh (a 4 x 1 grid) holding `w` as its scalar map.
struct Hand_made_values {
  Mesh mesh = open_grid(4, 1);
  Mesh::Property_map<V, double> values = mesh.add_property_map<V, double>("v:value", 0).first;
  // 7 is neither true nor false: select_vertices must overwrite every vertex with 0 or 1
  Mesh::Property_map<V, std::uint8_t> selection = mesh.add_property_map<V, std::uint8_t>("v:selected", 7).first;

  explicit Hand_made_values(const std::vector<double>& w)
  {
    for(std::size_t i = 0; i < w.size(); ++i) values[V(i)] = w[i];
  }
  std::vector<double> values_now() const
  {
    std::vector<double> w;
    for(V v : vertices(mesh)) w.push_back(values[v]);
    return w;
  }
};

void expect_same_values(const std::vector<double>& actual, const std::vector<double>& expected)
{
  ASSERT_EQ(actual.size(), expected.size());
  for(std::size_t i = 0; i < actual.size(); ++i) {
    if(std::isnan(expected[i])) EXPECT_TRUE(std::isnan(actual[i])) << "at " << i;
    else EXPECT_DOUBLE_EQ(actual[i], expected[i]) << "at " << i;
  }
}
} // namespace

TEST(VertexEvaluation, NormalizeToPercentDividesByLargestAbsoluteValue)
{
  Hand_made_values h({-50, 10, 25, nan_value, 0, 5, -5, 40, 1, 2});
  const auto result = HF::normalize_to_percent(h.mesh, h.values);
  EXPECT_TRUE(result.applied);
  EXPECT_EQ(result.max_abs_value, 50);
  EXPECT_EQ(result.n_finite, 9u);
  expect_same_values(h.values_now(), {-100, 20, 50, nan_value, 0, 10, -10, 80, 2, 4});
}

TEST(VertexEvaluation, NormalizeToPercentLeavesAllZeroOrAllNanUnchanged)
{
  Hand_made_values zeros(std::vector<double>(10, 0.0));
  const auto r0 = HF::normalize_to_percent(zeros.mesh, zeros.values);
  EXPECT_FALSE(r0.applied);
  EXPECT_EQ(r0.n_finite, 10u);
  expect_same_values(zeros.values_now(), std::vector<double>(10, 0.0));
  Hand_made_values nans(std::vector<double>(10, nan_value));
  const auto r1 = HF::normalize_to_percent(nans.mesh, nans.values);
  EXPECT_FALSE(r1.applied);
  EXPECT_EQ(r1.n_finite, 0u);
  expect_same_values(nans.values_now(), std::vector<double>(10, nan_value));
}

TEST(VertexEvaluation, NormalizedMeyerCurvatureIsScaleFree)
{
  // Meyer's H and K are homogeneous of degree -1 and -2 in a scale factor s (cotangents and angles
  // are scale-invariant, A_mixed scales by s^2, the cotangent sum by s), so the percentages agree
  // up to rounding: ~1e-15 relative per operation over some tens of operations, on values <= 100,
  // is far below the 1e-9 used here.
  Mesh reference;
  HF::study::make_torus(3.0, 1.0, 48, 24, 0.3, 5, reference);
  const auto normalised = [](const Mesh& mesh, HF::Quantity q) {
    Mesh copy = mesh;
    auto curvatures = copy.add_property_map<V, HF::Curvature_estimate<Kernel>>("v:curvature").first;
    auto values = copy.add_property_map<V, double>("v:value").first;
    HF::compute_meyer_curvatures(copy, curvatures);
    EXPECT_EQ(HF::evaluate_quantity(copy, curvatures, q, values), num_vertices(copy));
    EXPECT_TRUE(HF::normalize_to_percent(copy, values).applied);
    std::vector<double> w;
    for(V v : vertices(copy)) w.push_back(values[v]);
    return w;
  };
  for(HF::Quantity q : {HF::Quantity::mean, HF::Quantity::gaussian, HF::Quantity::kmax}) {
    const std::vector<double> base = normalised(reference, q);
    double largest = 0, smallest = 0;
    for(double w : base) {
      largest = (std::max)(largest, std::abs(w));
      smallest = (std::min)(smallest, w);
    }
    EXPECT_DOUBLE_EQ(largest, 100.0) << HF::quantity_name(q);
    if(q == HF::Quantity::gaussian) {
      EXPECT_LT(smallest, -10.0) << "the torus has K < 0 inside";
    }
    for(double s : {0.37, 8.0, 1250.0}) {
      Mesh scaled = reference;
      for(V v : vertices(scaled)) {
        const Point& p = scaled.point(v);
        scaled.point(v) = Point(s * p.x(), s * p.y(), s * p.z());
      }
      const std::vector<double> w = normalised(scaled, q);
      for(std::size_t i = 0; i < w.size(); ++i) ASSERT_NEAR(w[i], base[i], 1e-9) << HF::quantity_name(q) << " s=" << s;
    }
  }
}

TEST(VertexEvaluation, TruncateTopPercentClampsTheTopValues)
{
  const std::vector<double> w{3, 9, nan_value, 1, 7, 7, 2, 10, 5, 4};  // 9 finite: 10 9 7 7 5 4 3 2 1
  {
    Hand_made_values h(w);  // floor(0.25 * 9) = 2 values replaced by the third largest, 7
    const auto t = HF::truncate_top_percent(h.mesh, h.values, 25);
    EXPECT_EQ(t.n_top, 2u);
    EXPECT_EQ(t.n_changed, 2u);
    EXPECT_EQ(t.cap, 7);
    expect_same_values(h.values_now(), {3, 7, nan_value, 1, 7, 7, 2, 7, 5, 4});
  }
  {
    Hand_made_values h(w);  // floor(0.34 * 9) = 3: the cap is the second 7, a tie, so only 2 change
    const auto t = HF::truncate_top_percent(h.mesh, h.values, 34);
    EXPECT_EQ(t.n_top, 3u);
    EXPECT_EQ(t.n_changed, 2u);
    EXPECT_EQ(t.cap, 7);
  }
  {
    Hand_made_values h(w);  // floor(0.5 * 9) = 4: cap 5
    const auto t = HF::truncate_top_percent(h.mesh, h.values, 50);
    EXPECT_EQ(t.cap, 5);
    expect_same_values(h.values_now(), {3, 5, nan_value, 1, 5, 5, 2, 5, 5, 4});
  }
  {
    Hand_made_values h(w);
    const auto t = HF::truncate_top_percent(h.mesh, h.values, 0);
    EXPECT_EQ(t.n_changed, 0u);
    EXPECT_EQ(t.cap, 10);
    expect_same_values(h.values_now(), w);
  }
  Hand_made_values h(w);
  for(double bad : {100.0, 150.0, -1.0, nan_value}) EXPECT_THROW(HF::truncate_top_percent(h.mesh, h.values, bad), HF::Invalid_input);
  Hand_made_values nans(std::vector<double>(10, nan_value));
  const auto t = HF::truncate_top_percent(nans.mesh, nans.values, 5);
  EXPECT_EQ(t.n_top, 0u);
  EXPECT_TRUE(std::isnan(t.cap));
}

TEST(VertexEvaluation, AverageOfFiniteIgnoresNanAndHonoursTheSubset)
{
  Hand_made_values h({nan_value, -2, 0, 1, 5, 10, nan_value, 3, 7, 8});
  EXPECT_DOUBLE_EQ(HF::average_of_finite(h.mesh, h.values), 4.0);
  auto subset = h.mesh.add_property_map<V, std::uint8_t>("v:subset", 0).first;
  for(std::size_t i = 0; i < 5; ++i) subset[V(i)] = 1;
  EXPECT_DOUBLE_EQ(HF::average_of_finite(h.mesh, h.values, subset), 1.0);
  for(V v : vertices(h.mesh)) subset[v] = 0;
  subset[V(0)] = 1;
  EXPECT_TRUE(std::isnan(HF::average_of_finite(h.mesh, h.values, subset)));
}

// ---------------------------------------------------------------------------------------------
// thresholds

namespace {
// mean 4, population sigma sqrt(15.5) = 3.937, sorted finite values -2 0 1 3 5 7 8 10
const std::vector<double> threshold_values{nan_value, -2, 0, 1, 5, 10, nan_value, 3, 7, 8};

std::vector<int> selected_indices(const Hand_made_values& h, const HF::Threshold& t)
{
  auto map = h.selection;
  const std::size_t n = HF::select_vertices(h.mesh, h.values, t, map);
  std::vector<int> indices;
  for(V v : vertices(h.mesh)) {
    EXPECT_TRUE(map[v] == 0 || map[v] == 1);
    if(map[v]) indices.push_back(static_cast<int>(v.idx()));
  }
  EXPECT_EQ(n, indices.size());
  return indices;
}
} // namespace

TEST(VertexSelection, IntervalModesNeverSelectNan)
{
  Hand_made_values h(threshold_values);
  EXPECT_EQ(selected_indices(h, HF::Threshold::at_least(5)), (std::vector<int>{4, 5, 8, 9}));
  EXPECT_EQ(selected_indices(h, HF::Threshold::at_most(0)), (std::vector<int>{1, 2}));
  EXPECT_EQ(selected_indices(h, HF::Threshold::interval(1, 7)), (std::vector<int>{3, 4, 7, 8}));
  EXPECT_EQ(selected_indices(h, HF::Threshold()), (std::vector<int>{1, 2, 3, 4, 5, 7, 8, 9}));
  EXPECT_EQ(selected_indices(h, HF::Threshold::interval(20, 30)), std::vector<int>{});
}

TEST(VertexSelection, AverageModeThresholdsAtTheMeanOfFiniteValues)
{
  Hand_made_values h(threshold_values);
  EXPECT_EQ(selected_indices(h, HF::Threshold::average()), (std::vector<int>{4, 5, 8, 9}));
  EXPECT_EQ(selected_indices(h, HF::Threshold::below_average()), (std::vector<int>{1, 2, 3, 7}));
  HF::Threshold offset = HF::Threshold::average();
  offset.lower = 3.5;  // w >= 7.5
  EXPECT_EQ(selected_indices(h, offset), (std::vector<int>{5, 9}));
  Hand_made_values nans(std::vector<double>(10, nan_value));
  EXPECT_EQ(selected_indices(nans, HF::Threshold::average()), std::vector<int>{});
}

TEST(VertexSelection, PercentileAndZScoreModes)
{
  Hand_made_values h(threshold_values);
  // median: position 3.5 between 3 and 5, i.e. 4; 75th percentile: position 5.25, 7.25
  EXPECT_EQ(selected_indices(h, HF::Threshold::percentile(50)), (std::vector<int>{4, 5, 8, 9}));
  EXPECT_EQ(selected_indices(h, HF::Threshold::percentile(75)), (std::vector<int>{5, 9}));
  EXPECT_EQ(selected_indices(h, HF::Threshold::percentile(0, 100)), (std::vector<int>{1, 2, 3, 4, 5, 7, 8, 9}));
  // z >= 1 means w >= 4 + 3.937; |z| <= 1 means w in [0.063, 7.937]
  EXPECT_EQ(selected_indices(h, HF::Threshold::z_score(1)), (std::vector<int>{5, 9}));
  EXPECT_EQ(selected_indices(h, HF::Threshold::z_score(-1, 1)), (std::vector<int>{3, 4, 7, 8}));
  Hand_made_values constant({nan_value, 2, 2, 2, 2, 2, 2, 2, 2, 2});
  EXPECT_EQ(selected_indices(constant, HF::Threshold::z_score(-0.5, 0.5)).size(), 9u);
  EXPECT_EQ(selected_indices(constant, HF::Threshold::z_score(0.5)).size(), 0u);
}

TEST(VertexSelection, RestrictionLimitsSelectionAndStatistics)
{
  Hand_made_values h(threshold_values);
  auto subset = h.mesh.add_property_map<V, bool>("v:subset", false).first;
  for(std::size_t i = 0; i < 5; ++i) subset[V(i)] = true;  // NaN -2 0 1 5: mean 1
  auto selection = h.mesh.add_property_map<V, bool>("v:selected_bool", true).first;
  EXPECT_EQ(HF::select_vertices(h.mesh, h.values, HF::Threshold::average(), selection, subset), 2u);
  for(V v : vertices(h.mesh)) EXPECT_EQ(selection[v], v.idx() == 3 || v.idx() == 4) << v;
  auto dynamic_selection = get(CGAL::dynamic_vertex_property_t<bool>(), h.mesh);
  EXPECT_EQ(HF::select_vertices(h.mesh, h.values, HF::Threshold::at_least(5), dynamic_selection, subset), 1u);
  EXPECT_TRUE(get(dynamic_selection, V(4)));
}

TEST(VertexSelection, RejectsInvalidThresholds)
{
  Hand_made_values h(threshold_values);
  auto selection = h.selection;
  for(const HF::Threshold& t : {HF::Threshold::interval(5, 1), HF::Threshold::at_least(nan_value),
                                HF::Threshold::percentile(-1), HF::Threshold::percentile(50, 101),
                                HF::Threshold::z_score(2, 1)})
    EXPECT_THROW(HF::select_vertices(h.mesh, h.values, t, selection), HF::Invalid_input);
}

// ---------------------------------------------------------------------------------------------
// regions

namespace {
bool in_box(const Point& p, double x0, double x1, double y0, double y1)
{
  return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1;
}
} // namespace

TEST(VertexRegions, TwoSeparatedPatchesAreTwoRegionsLargestFirst)
{
  // unit-cell grid, each interior vertex has six triangles of area 1/2, i.e. a vertex area of 1
  Mesh mesh = open_grid(20, 10);
  auto selection = mesh.add_property_map<V, std::uint8_t>("v:selected", 0).first;
  auto regions = mesh.add_property_map<V, std::int32_t>("v:component", 0).first;
  auto x = mesh.add_property_map<V, double>("v:x", 0).first;
  for(V v : vertices(mesh)) {
    const Point& p = mesh.point(v);
    selection[v] = in_box(p, 2, 5, 2, 5) || in_box(p, 10, 16, 3, 7);
    x[v] = p.x();
  }
  x[*vertices(mesh).begin()] = nan_value;  // an unselected NaN does not matter
  ASSERT_EQ(HF::label_vertex_regions(mesh, selection, regions), 2u);
  for(V v : vertices(mesh)) {
    const Point& p = mesh.point(v);
    const int expected = in_box(p, 10, 16, 3, 7) ? 0 : in_box(p, 2, 5, 2, 5) ? 1 : -1;
    EXPECT_EQ(regions[v], expected) << p;
  }
  const auto stats = HF::region_statistics(mesh, regions, 2, x);
  ASSERT_EQ(stats.size(), 2u);
  EXPECT_EQ(stats[0].size, 35u);
  EXPECT_NEAR(stats[0].area, 35.0, 1e-12);
  EXPECT_NEAR(stats[0].centroid.x(), 13.0, 1e-12);
  EXPECT_NEAR(stats[0].centroid.y(), 5.0, 1e-12);
  EXPECT_EQ(stats[0].bbox, CGAL::Bbox_3(10, 3, 0, 16, 7, 0));
  EXPECT_DOUBLE_EQ(stats[0].mean_value, 13.0);
  EXPECT_EQ(stats[0].min_value, 10.0);
  EXPECT_EQ(stats[0].max_value, 16.0);
  EXPECT_EQ(stats[1].size, 16u);
  EXPECT_NEAR(stats[1].area, 16.0, 1e-12);
  EXPECT_NEAR(stats[1].centroid.x(), 3.5, 1e-12);
  EXPECT_EQ(stats[1].n_finite_values, 16u);
  const auto no_values = HF::region_statistics(mesh, regions, 2);
  EXPECT_EQ(no_values[1].size, 16u);
  EXPECT_TRUE(std::isnan(no_values[1].mean_value));
  const auto with_np = HF::region_statistics(mesh, regions, 2, CGAL::parameters::vertex_point_map(mesh.points()));
  EXPECT_NEAR(with_np[0].area, 35.0, 1e-12);
}

TEST(VertexRegions, EqualSizesAreOrderedByFirstVertex)
{
  Mesh mesh = open_grid(20, 10);
  auto selection = mesh.add_property_map<V, bool>("v:selected", false).first;
  auto regions = mesh.add_property_map<V, std::int32_t>("v:component", 0).first;
  for(V v : vertices(mesh)) {
    const Point& p = mesh.point(v);
    selection[v] = in_box(p, 12, 14, 2, 4) || in_box(p, 3, 5, 6, 8);
  }
  ASSERT_EQ(HF::label_vertex_regions(mesh, selection, regions), 2u);
  V first_selected;
  for(V v : vertices(mesh))
    if(selection[v]) {
      first_selected = v;
      break;
    }
  EXPECT_EQ(regions[first_selected], 0);
  const auto stats = HF::region_statistics(mesh, regions, 2);
  EXPECT_EQ(stats[0].size, 9u);
  EXPECT_EQ(stats[1].size, 9u);
}

TEST(VertexRegions, FullySelectedSphereIsOneRegionWithTheMeshArea)
{
  const Mesh mesh = closed_sphere(3);
  auto selection = get(CGAL::dynamic_vertex_property_t<bool>(), mesh);
  auto regions = get(CGAL::dynamic_vertex_property_t<std::int32_t>(), mesh);
  for(V v : vertices(mesh)) put(selection, v, true);
  ASSERT_EQ(HF::label_vertex_regions(mesh, selection, regions), 1u);
  const auto stats = HF::region_statistics(mesh, regions, 1);
  EXPECT_EQ(stats[0].size, num_vertices(mesh));
  // the same face areas summed in another order: equal to rounding
  EXPECT_NEAR(stats[0].area, CGAL::Polygon_mesh_processing::area(mesh), 1e-9);
  EXPECT_NEAR(stats[0].centroid.x(), 0.0, 1e-12);
  for(V v : vertices(mesh)) put(selection, v, false);
  EXPECT_EQ(HF::label_vertex_regions(mesh, selection, regions), 0u);
  for(V v : vertices(mesh)) EXPECT_EQ(get(regions, v), -1);
}

TEST(VertexRegions, StatisticsRejectOutOfRangeIds)
{
  Mesh mesh = open_grid(3, 3);
  auto regions = mesh.add_property_map<V, std::int32_t>("v:component", -1).first;
  regions[V(2)] = 1;
  EXPECT_THROW(HF::region_statistics(mesh, regions, 1), HF::Invalid_input);
  regions[V(2)] = -3;
  EXPECT_THROW(HF::region_statistics(mesh, regions, 1), HF::Invalid_input);
}
