// Facial landmarks of a head with the header library alone: detect_facial_landmarks() finds the
// frame, the important areas and the control points, chooses among frame and nose-root
// hypotheses with the face shape model, and says how face-like the result is. Prints each
// landmark with its source and confidence, and exits 3 when the mesh is not found to be a head.
//
//   facial_landmarks_example [HEAD.off|.obj|.ply]
//
// Without arguments it uses the CGAL sample mannequin-devil.off (./setup.sh samples) and, when
// that is missing, says so and exits 0.
#include <CGAL_Head_features/head/facial_landmarks.h>
#include <CGAL_Head_features/io/mesh_io.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

namespace HF = CGAL_Head_features;

int main(int argc, char** argv)
try {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  const std::string path = argc > 1 ? argv[1] : std::string(HF_SAMPLES_DIR) + "/mannequin-devil.off";
  if(argc <= 1 && !std::filesystem::exists(path)) {
    std::cout << path << " is missing (run ./setup.sh samples); nothing to do\n";
    return EXIT_SUCCESS;
  }
  Mesh mesh;
  HF::read_triangle_mesh(path, mesh);
  const HF::Facial_landmark_result head = HF::detect_facial_landmarks(mesh);
  if(!head.frame.found) {
    std::cerr << "no head found: " << head.frame.reason << "\n";
    return 3;
  }
  const double score = head.face_check.face_score;
  std::printf("face score %.2f (hypothesis: %s, %zu scored)\n", score, head.hypothesis.c_str(), head.n_hypotheses);
  for(const HF::Landmark& l : head.landmarks.landmarks)
    std::printf("%-32s %12.5g %12.5g %12.5g  %-9s %s\n", l.name.c_str(), l.position.x(), l.position.y(), l.position.z(),
                l.source.c_str(), std::isnan(l.confidence) ? "-" : std::to_string(l.confidence).c_str());
  for(const HF::Missing_landmark& m : head.landmarks.missing) std::printf("missing %s: %s\n", m.name.c_str(), m.reason.c_str());
  if(score < 0.5) {
    std::cerr << "no head found: face score " << score << " < 0.5\n";
    return 3;
  }
  return EXIT_SUCCESS;
} catch(const std::exception& e) {
  std::cerr << "facial_landmarks_example: " << e.what() << "\n";
  return EXIT_FAILURE;
}
