// A program outside the project that uses the installed headers: the facial landmarks of a head
// (argv[1], when given) and no head on a sphere, through the head package's convenience header.
#include <CGAL_Head_features/head.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  namespace HF = CGAL_Head_features;
  Mesh sphere;
  HF::study::make_icosphere(2.0, 3, sphere);
  if(HF::detect_facial_landmarks(sphere).frame.found) {
    std::cerr << "a sphere was taken for a head\n";
    return EXIT_FAILURE;
  }
  if(argc < 2) return EXIT_SUCCESS;
  Mesh head;
  if(!CGAL::IO::read_polygon_mesh(argv[1], head) || !CGAL::is_triangle_mesh(head)) {
    std::cerr << argv[1] << ": cannot read a triangle mesh\n";
    return EXIT_FAILURE;
  }
  const HF::Facial_landmark_result result = HF::detect_facial_landmarks(head);
  std::cout << "frame found " << result.frame.found << ", " << result.landmarks.landmarks.size() << " landmarks, face score "
            << result.face_check.face_score << "\n";
  return result.frame.found && result.face_check.face_score >= 0.5 && result.landmarks.find("nose_tip") ? EXIT_SUCCESS
                                                                                                        : EXIT_FAILURE;
}
