// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
// Speed of `head_features auto` on a real head: reading, run_head_pipeline (with its own step
// timings as counters) and writing the outputs, on mannequin-devil (12,977 vertices) and on the
// same head Loop-subdivided twice (~207k vertices). Single-threaded, Release. The issue's
// targets: 13k vertices <= 1 s, 200k vertices <= 5 s for the whole pipeline on a 2-core machine.
//   benchmark_head [--benchmark_filter=...] [--mesh=PATH]   (default: .samples/mannequin-devil.off)
#include "head_pipeline.h"

#include <CGAL/IO/OFF.h>
#include <CGAL/subdivision_method_3.h>

#include <benchmark/benchmark.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sys/resource.h>
#include <thread>

namespace HF = CGAL_Head_features;
namespace fs = std::filesystem;

namespace {

// the sample meshes sit at the repository root, two levels above this file
fs::path mesh_path = fs::path(__FILE__).parent_path().parent_path().parent_path() / ".samples" / "mannequin-devil.off";

double peak_rss_mib()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}

struct Head_input {
  std::string name;
  fs::path file;  // what the read benchmark reads
  HF::Mesh mesh;
  HF::Read_report read;
};

// the subdivided head is written to a temporary OFF, so that its read benchmark reads a real file
const Head_input& head_input(int subdivisions)
{
  static std::map<int, Head_input> inputs;
  auto it = inputs.find(subdivisions);
  if(it != inputs.end()) return it->second;
  Head_input input;
  input.read = HF::read_triangle_mesh(mesh_path, input.mesh);
  input.file = mesh_path;
  if(subdivisions > 0) {
    CGAL::Subdivision_method_3::Loop_subdivision(input.mesh, CGAL::parameters::number_of_iterations(subdivisions));
    input.file = fs::temp_directory_path() / ("hf_benchmark_head_loop" + std::to_string(subdivisions) + ".off");
    std::ofstream os(input.file);
    os.precision(17);
    CGAL::IO::write_OFF(os, input.mesh);
    input.read = {};
  }
  input.name = mesh_path.stem().string() + (subdivisions ? " loop x" + std::to_string(subdivisions) : std::string());
  return inputs.emplace(subdivisions, std::move(input)).first->second;
}

// "time_per_vertex" is shown in seconds with an SI prefix ("150n" = 150 ns per vertex)
void finish(benchmark::State& state, std::size_t n_vertices)
{
  state.counters["vertices"] = static_cast<double>(n_vertices);
  state.counters["time_per_vertex"] = benchmark::Counter(
    static_cast<double>(n_vertices), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}

void bm_read(benchmark::State& state, int subdivisions)
{
  const Head_input& input = head_input(subdivisions);
  std::size_t n = 0;
  for(auto _ : state) {
    HF::Mesh mesh;
    HF::read_triangle_mesh(input.file, mesh);
    n = mesh.number_of_vertices();
    benchmark::DoNotOptimize(n);
  }
  finish(state, n);
}

// each step's seconds, averaged over the iterations, as "<step>_ms" and "<step>_ns_per_vertex"
void bm_pipeline(benchmark::State& state, int subdivisions)
{
  const Head_input& input = head_input(subdivisions);
  std::map<std::string, double> step_seconds;
  std::size_t landmarks = 0;
  for(auto _ : state) {
    const HF::Head_pipeline_result result = HF::run_head_pipeline(input.mesh);
    if(!result.frame.found) {
      state.SkipWithError(("no head found: " + result.frame.reason).c_str());
      return;
    }
    for(const auto& [step, seconds] : result.timings) step_seconds[step] += seconds;
    landmarks = result.landmarks.landmarks.size();
  }
  const double n = double(input.mesh.number_of_vertices());
  for(const auto& [step, seconds] : step_seconds) {
    const double mean = seconds / double(state.iterations());
    state.counters[step + "_ms"] = 1e3 * mean;
    state.counters[step + "_ns_per_vertex"] = 1e9 * mean / n;
  }
  state.counters["landmarks"] = double(landmarks);
  finish(state, input.mesh.number_of_vertices());
}

void bm_write_outputs(benchmark::State& state, int subdivisions)
{
  const Head_input& input = head_input(subdivisions);
  const HF::Head_pipeline_result result = HF::run_head_pipeline(input.mesh);
  if(!result.frame.found) {
    state.SkipWithError("no head found");
    return;
  }
  const fs::path out = fs::temp_directory_path() / "hf_benchmark_head_outputs";
  for(auto _ : state) HF::write_head_outputs(out, input.file, input.mesh, input.read, result, {}, true);
  fs::remove_all(out);
  finish(state, input.mesh.number_of_vertices());
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<char*> args;
  for(int i = 0; i < argc; ++i) {
    if(std::strncmp(argv[i], "--mesh=", 7) == 0) mesh_path = argv[i] + 7;
    else args.push_back(argv[i]);
  }
  if(!fs::exists(mesh_path)) {
    std::fprintf(stderr, "benchmark_head: %s is missing (run ./setup.sh samples, or pass --mesh=PATH)\n", mesh_path.c_str());
    return 1;
  }
  benchmark::AddCustomContext("mesh", mesh_path.string());
  benchmark::AddCustomContext("hardware_threads", std::to_string(std::thread::hardware_concurrency()));

  // small head first: peak_rss_MiB is the process's peak so far, so the 13k rows are not hidden by the 207k ones
  for(int subdivisions : {0, 2}) {
    const std::string size = subdivisions == 0 ? "13k" : "207k";
    const int iterations = subdivisions == 0 ? 5 : 2;
    benchmark::RegisterBenchmark(("read/" + size).c_str(), bm_read, subdivisions)->Unit(benchmark::kMillisecond)->Iterations(iterations);
    benchmark::RegisterBenchmark(("run_head_pipeline/" + size).c_str(), bm_pipeline, subdivisions)
      ->Unit(benchmark::kMillisecond)->Iterations(iterations);
    benchmark::RegisterBenchmark(("write_head_outputs/" + size).c_str(), bm_write_outputs, subdivisions)
      ->Unit(benchmark::kMillisecond)->Iterations(iterations);
  }

  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  for(int subdivisions : {2})
    if(fs::path temporary = fs::temp_directory_path() / ("hf_benchmark_head_loop" + std::to_string(subdivisions) + ".off");
       fs::exists(temporary))
      fs::remove(temporary);
  return 0;
}
