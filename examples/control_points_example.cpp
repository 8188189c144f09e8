// Control points of a head (seed 000 §3.4, §4.6) through the tools library: run_head_pipeline()
// finds the frame, the important areas and the per-area features; find_control_points() then
// takes the features as its evaluation, so that each eye, lips and ear point is a feature vertex.
// The pipeline's own control points (from |H|) are printed beside them for comparison.
//
//   control_points_example [HEAD.off|.obj|.ply]
//
// Without arguments it uses the CGAL sample mannequin-devil.off (./setup.sh samples) and, when
// that is missing, says so and exits 0.
#include "head_pipeline.h"

#include <CGAL_Head_features/head/control_points.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

namespace HF = CGAL_Head_features;

int main(int argc, char** argv)
try {
  const std::string path = argc > 1 ? argv[1] : std::string(HF_SAMPLES_DIR) + "/mannequin-devil.off";
  if(argc <= 1 && !std::filesystem::exists(path)) {
    std::cout << path << " is missing (run ./setup.sh samples); nothing to do\n";
    return EXIT_SUCCESS;
  }
  HF::Mesh mesh;
  const HF::Read_report read = HF::read_triangle_mesh(path, mesh);
  const HF::Head_pipeline_result result = HF::run_head_pipeline(mesh);  // features and landmarks on by default
  if(!result.frame.found) {
    std::cerr << "no head found: " << result.frame.reason << "\n";
    return 3;
  }

  // a 0/1 feature indicator: "at or above the area's average" keeps exactly the feature vertices
  const std::vector<double> indicator(result.features.begin(), result.features.end());
  const HF::Landmark_set from_features = HF::find_control_points(mesh, result.frame.frame, result.separation.profile,
                                                                 result.area_of_vertex, indicator);

  std::printf("%-20s %8s %8s %10s\n", "control point", "vertex", "|H| run", "moved by");
  for(const HF::Landmark& l : from_features.landmarks) {
    const HF::Landmark* other = nullptr;
    for(const HF::Landmark& m : result.landmarks.landmarks)
      if(m.name == l.name) other = &m;
    std::printf("%-20s %8lld %8lld %10.4f\n", l.name.c_str(), static_cast<long long>(HF::file_vertex_of(read, l.vertex)),
                other ? static_cast<long long>(HF::file_vertex_of(read, other->vertex)) : -1LL,
                other ? (l.position - other->position).norm() / result.frame.frame.scale : -1.0);
  }
  for(const HF::Missing_landmark& m : from_features.missing) std::cout << "missing " << m.name << ": " << m.reason << "\n";
  std::cout << "(moved by: distance to the |H|-based point in head sizes)\n";
  return EXIT_SUCCESS;
} catch(const std::exception& e) {
  std::cerr << "control_points_example: " << e.what() << "\n";
  return EXIT_FAILURE;
}
