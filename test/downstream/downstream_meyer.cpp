// A program outside the project that uses the installed headers: Meyer curvature of a sphere,
// through the curvature and selection packages' convenience headers.
#include <CGAL_Head_features/curvature.h>
#include <CGAL_Head_features/selection.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

int main()
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  namespace HF = CGAL_Head_features;
  Mesh mesh;
  HF::study::make_icosphere(2.0, 3, mesh);
  auto curvature = mesh.add_property_map<Mesh::Vertex_index, HF::Curvature_estimate<Kernel>>("v:hf_curvature").first;
  const HF::Estimation_report report = HF::compute_meyer_curvatures(mesh, curvature);
  double mean = 0;
  for(auto v : vertices(mesh)) mean += curvature[v].mean;
  mean /= num_vertices(mesh);
  std::cout << "valid " << report.n_valid() << " of " << report.n_vertices << ", mean H " << mean << "\n";
  return report.n_valid() == num_vertices(mesh) && std::abs(mean - 0.5) < 0.01 ? EXIT_SUCCESS : EXIT_FAILURE;
}
