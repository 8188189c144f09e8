// Speed of the module on a generated ~1M-vertex mesh (a jittered torus, 1024 x 1024 vertices):
// reading, every registered estimator, evaluation + thresholding, and k = 15 morphology.
// Single-threaded, Release. Reports ns per vertex and the peak resident memory.
//   benchmark_estimators [--benchmark_filter=...] [--side=N]   (N x N vertices, default 1024)
#include "estimator_registry.h"
#include <CGAL_Head_features/io/mesh_io.h>
#include <CGAL_Head_features/selection.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include "mesh_template_instances.h"

#include <CGAL/IO/OFF.h>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sys/resource.h>

namespace HF = CGAL_Head_features;

namespace {

std::size_t side = 1024;

double peak_rss_mib()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}

const HF::Mesh& benchmark_mesh()
{
  static const HF::Mesh mesh = [] {
    HF::Mesh m;
    HF::study::make_torus(2.0, 0.5, side, side, 0.5, 42, m);
    return m;
  }();
  return mesh;
}

// "time_per_vertex" is shown in seconds with an SI prefix ("150n" = 150 ns per vertex)
void finish(benchmark::State& state, std::size_t n_vertices)
{
  state.counters["vertices"] = static_cast<double>(n_vertices);
  state.counters["time_per_vertex"] = benchmark::Counter(
    static_cast<double>(n_vertices), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}

void bm_estimator(benchmark::State& state, const HF::Estimator_info* info)
{
  HF::Mesh mesh = benchmark_mesh();
  auto out = mesh.add_property_map<HF::Mesh::Vertex_index, HF::Estimate>("v:bench").first;
  for(auto _ : state) {
    const HF::Estimation_report report = info->run(mesh, out, {});
    benchmark::DoNotOptimize(report.n_vertices);
  }
  finish(state, num_vertices(mesh));
}

void bm_read_off(benchmark::State& state)
{
  const auto path = std::filesystem::temp_directory_path() / "hf_benchmark_mesh.off";
  {
    std::ofstream out(path);
    out.precision(17);
    CGAL::IO::write_OFF(out, benchmark_mesh());
  }
  std::size_t n = 0;
  for(auto _ : state) {
    HF::Mesh mesh;
    HF::read_triangle_mesh(path.string(), mesh);
    n = num_vertices(mesh);
  }
  std::filesystem::remove(path);
  finish(state, n);
}

void bm_evaluate_normalize_threshold(benchmark::State& state)
{
  HF::Mesh mesh = benchmark_mesh();
  auto estimates = mesh.add_property_map<HF::Mesh::Vertex_index, HF::Estimate>("v:bench").first;
  HF::run_estimator("meyer", mesh, estimates);
  auto values = mesh.add_property_map<HF::Mesh::Vertex_index, double>("v:value").first;
  auto selected = mesh.add_property_map<HF::Mesh::Vertex_index, std::uint8_t>("v:sel", 0).first;
  for(auto _ : state) {
    HF::evaluate_quantity(mesh, estimates, HF::Quantity::mean, values);
    HF::normalize_to_percent(mesh, values);
    benchmark::DoNotOptimize(HF::select_vertices(mesh, values, HF::Threshold::average(), selected));
  }
  finish(state, num_vertices(mesh));
}

// a 10 % selection: the vertices whose normalised mean curvature is in the top decile
template <bool dilate>
void bm_morphology_k15(benchmark::State& state)
{
  HF::Mesh mesh = benchmark_mesh();
  auto selected = mesh.add_property_map<HF::Mesh::Vertex_index, std::uint8_t>("v:sel", 0).first;
  std::vector<std::uint8_t> initial(num_vertices(mesh), 0);
  // stripes of 10 % of the vertices in parameter space (blobs, as curvature selections are)
  for(auto v : vertices(mesh)) {
    const std::size_t i = v.idx() / side, j = v.idx() % side;
    initial[v.idx()] = ((i / 32) % 10 == 0 && (j / 32) % 2 == 0) || ((i / 32) % 10 == 5 && (j / 32) % 2 == 1) ? 1 : 0;
  }
  std::size_t count = 0;
  for(auto _ : state) {
    state.PauseTiming();
    for(auto v : vertices(mesh)) selected[v] = initial[v.idx()];
    state.ResumeTiming();
    count = dilate ? HF::dilate_vertex_selection(mesh, selected, 15) : HF::erode_vertex_selection(mesh, selected, 15);
  }
  state.counters["selected_after"] = static_cast<double>(count);
  finish(state, num_vertices(mesh));
}

} // namespace

int main(int argc, char** argv)
{
  for(int i = 1; i < argc; ++i)
    if(std::strncmp(argv[i], "--side=", 7) == 0) side = std::strtoul(argv[i] + 7, nullptr, 10);
  const double bare_before = peak_rss_mib();
  const std::size_t n = num_vertices(benchmark_mesh());
  const double bare_mesh = peak_rss_mib() - bare_before;
  benchmark::AddCustomContext("mesh", "jittered torus, " + std::to_string(n) + " vertices");
  benchmark::AddCustomContext("bare_mesh_MiB", std::to_string(bare_mesh));

  benchmark::RegisterBenchmark("read_off", bm_read_off)->Unit(benchmark::kMillisecond)->Iterations(2);
  for(const HF::Estimator_info& info : HF::estimator_registry())
    benchmark::RegisterBenchmark(("estimator/" + std::string(info.name)).c_str(), bm_estimator, &info)
      ->Unit(benchmark::kMillisecond)->Iterations(info.capabilities & HF::provides_directions ? 1 : 3);
  benchmark::RegisterBenchmark("evaluate_normalize_threshold", bm_evaluate_normalize_threshold)
    ->Unit(benchmark::kMillisecond)->Iterations(5);
  benchmark::RegisterBenchmark("dilate_k15_10pc", bm_morphology_k15<true>)->Unit(benchmark::kMillisecond)->Iterations(3);
  benchmark::RegisterBenchmark("erode_k15_10pc", bm_morphology_k15<false>)->Unit(benchmark::kMillisecond)->Iterations(3);

  std::vector<char*> args;
  for(int i = 0; i < argc; ++i)
    if(std::strncmp(argv[i], "--side=", 7) != 0) args.push_back(argv[i]);
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
