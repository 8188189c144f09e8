// Curvature selection: Meyer mean curvature, normalised to percent, thresholded at its average,
// cleaned by "close:2,open:2" and split into regions (seed 000 §3.2-3.3).
//
//   curvature_selection_example [IN.off|.ply|.obj [OUT.ply [OPS]]]
//
// Without arguments it uses a jittered torus. OUT.ply (default curvature_selection.ply) gets the
// per-vertex properties `mean` (double, percent), `selected` (uchar) and `component` (int, -1 when
// unselected).
#include <CGAL_Head_features/curvature/meyer_curvatures.h>
#include <CGAL_Head_features/property_names.h>
#include <CGAL_Head_features/selection.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/PLY.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdint>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

namespace HF = CGAL_Head_features;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using V = Mesh::Vertex_index;

int main(int argc, char** argv)
{
  try {
    Mesh mesh;
    if(argc > 1) {
      if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || !CGAL::is_triangle_mesh(mesh)) {
        std::cerr << argv[1] << ": cannot read a triangle mesh\n";
        return EXIT_FAILURE;
      }
    } else {
      HF::study::make_torus(3.0, 1.0, 120, 60, 0.4, 1, mesh);
    }
    const std::string output = argc > 2 ? argv[2] : "curvature_selection.ply";
    const auto ops = HF::parse_morphology_ops(argc > 3 ? argv[3] : "close:2,open:2");

    // evaluation: H per vertex, as percent of the largest |H| (seed 000 Eq. 10)
    auto curvatures = mesh.add_property_map<V, HF::Curvature_estimate<Kernel>>("v:hf_estimate").first;
    const HF::Estimation_report report = HF::compute_meyer_curvatures(mesh, curvatures);
    auto mean = mesh.add_property_map<V, double>(HF::property_names::mean).first;
    const std::size_t n_finite = HF::evaluate_quantity(mesh, curvatures, HF::Quantity::mean, mean);
    const HF::Percent_normalization normalisation = HF::normalize_to_percent(mesh, mean);
    mesh.remove_property_map(curvatures);  // struct maps are not exported anyway (Facts §3)

    // thresholding at the average, then morphology
    auto selected = mesh.add_property_map<V, std::uint8_t>(HF::property_names::selected, 0).first;
    const double average = HF::average_of_finite(mesh, mean);
    const std::size_t n_thresholded = HF::select_vertices(mesh, mean, HF::Threshold::average(), selected);
    const std::size_t n_selected = HF::apply_morphology(mesh, selected, ops);

    // regions, largest first
    auto component = mesh.add_property_map<V, std::int32_t>(HF::property_names::component, -1).first;
    const std::size_t n_regions = HF::label_vertex_regions(mesh, selected, component);
    const auto stats = HF::region_statistics(mesh, component, n_regions, mean);

    std::cout << "vertices: " << num_vertices(mesh) << ", valid Meyer estimates: " << report.n_valid()
              << ", finite H: " << n_finite << "\n"
              << "normalised by |H|max = " << normalisation.max_abs_value << "; average = " << average << " %\n"
              << "selected by the average: " << n_thresholded << ", after " << HF::morphology_ops_to_string(ops)
              << ": " << n_selected << "\n"
              << "regions: " << n_regions << "\n";
    for(std::size_t r = 0; r < n_regions && r < 5; ++r)
      std::cout << "  region " << r << ": " << stats[r].size << " vertices, area " << stats[r].area
                << ", mean H " << stats[r].mean_value << " %, centroid " << stats[r].centroid << "\n";

    std::ofstream out(output, std::ios::binary);
    CGAL::IO::set_mode(out, CGAL::IO::BINARY);
    if(!out || !CGAL::IO::write_PLY(out, mesh)) {
      std::cerr << output << ": cannot write the PLY file\n";
      return EXIT_FAILURE;
    }
    std::cout << "wrote " << output << "\n";
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "curvature_selection_example: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
