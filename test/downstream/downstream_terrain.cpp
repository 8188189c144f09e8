// A program outside the project that uses the installed headers: the TIN of a small grid of
// points (terrain.h needs neither GDAL nor OpenCV), written out and read back through io/.
#include <CGAL_Head_features/io/mesh_io.h>
#include <CGAL_Head_features/io/scalar_export.h>
#include <CGAL_Head_features/terrain.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <vector>

int main(int argc, char** argv)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  namespace HF = CGAL_Head_features;
  std::vector<Eigen::Vector3d> points;
  for(int i = 0; i < 5; ++i)
    for(int j = 0; j < 5; ++j) points.emplace_back(i, j, 0.1 * i * j);
  Mesh tin;
  const HF::Tin_report report = HF::build_terrain_tin(points, tin);
  const std::filesystem::path off = std::filesystem::path(argc > 1 ? argv[1] : ".") / "downstream_tin.off";
  if(!CGAL::IO::write_OFF(off.string(), tin)) {
    std::cerr << "cannot write " << off << "\n";
    return EXIT_FAILURE;
  }
  Mesh back;
  HF::read_triangle_mesh(off, back);
  std::cout << "TIN of " << report.n_input << " points: " << report.n_faces << " faces, read back "
            << num_faces(back) << "\n";
  return report.n_faces == 32 && num_faces(back) == 32 ? EXIT_SUCCESS : EXIT_FAILURE;
}
