// Important areas and control points of a head with the header-only API: frame, Meyer
// curvature, the seed's important areas, their separation into eyes / nose / lips / ears, and
// the control points (seed 000 §3.3-3.4).
//
//   important_areas_example [HEAD.off|.obj|.ply]
//
// Without arguments it uses the CGAL sample mannequin-devil.off (./setup.sh samples) and, when
// that is missing, says so and exits 0 (there is no analytic head to fall back on).
#include <CGAL_Head_features/curvature/meyer_curvatures.h>
#include <CGAL_Head_features/head.h>
#include <CGAL_Head_features/io/mesh_io.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace HF = CGAL_Head_features;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
try {
  const std::string path = argc > 1 ? argv[1] : std::string(HF_SAMPLES_DIR) + "/mannequin-devil.off";
  if(argc <= 1 && !std::filesystem::exists(path)) {
    std::cout << path << " is missing (run ./setup.sh samples); nothing to do\n";
    return EXIT_SUCCESS;
  }
  Mesh mesh;
  HF::read_triangle_mesh(path, mesh);

  const HF::Head_frame_estimate frame = HF::estimate_head_frame(mesh);
  if(!frame.found) {
    std::cerr << frame.reason << "\n";
    return 3;
  }
  auto curvatures = mesh.add_property_map<Mesh::Vertex_index, HF::Curvature_estimate<Kernel>>("v:curvature").first;
  HF::compute_meyer_curvatures(mesh, curvatures);
  auto selected = mesh.add_property_map<Mesh::Vertex_index, std::uint8_t>("v:selected", 0).first;
  const HF::Important_area_report areas = HF::detect_important_areas(mesh, curvatures, frame.frame.scale, selected);
  auto area = mesh.add_property_map<Mesh::Vertex_index, std::int32_t>("v:area", 0).first;
  const HF::Area_separation_report separation =
      HF::separate_head_areas(mesh, frame.frame, frame.nose_tip_vertex, selected, area);

  std::cout << "k " << areas.k << " (" << areas.k_rule << "), " << separation.n_components << " components\n";
  for(int a = 1; a < HF::number_of_head_areas; ++a)
    std::cout << "  " << HF::head_area_name(a) << ": " << separation.vertex_count[a] << " vertices\n";

  std::vector<std::int32_t> areas_by_index(mesh.number_of_vertices());
  std::vector<double> abs_mean(mesh.number_of_vertices(), std::nan(""));
  for(auto v : mesh.vertices()) {
    areas_by_index[v.idx()] = area[v];
    if(curvatures[v].is_valid()) abs_mean[v.idx()] = std::abs(curvatures[v].mean);
  }
  const HF::Landmark_set landmarks =
      HF::find_control_points(mesh, frame.frame, separation.profile, areas_by_index, abs_mean);
  HF::write_landmarks_csv(std::cout, landmarks);
  for(const auto& m : landmarks.missing) std::cout << "missing " << m.name << ": " << m.reason << "\n";
  return EXIT_SUCCESS;
} catch(const std::exception& e) {
  std::cerr << "important_areas_example: " << e.what() << "\n";
  return EXIT_FAILURE;
}
