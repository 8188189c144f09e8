// Automatic feature detection per important area (seed 000 §4.5) with the header-only API:
// frame, important areas and their separation, then one evaluation per area group (k_max and H
// from MLS for eyes and ears, Meyer's H and k_max for lips and nose) thresholded at each area's
// own average. A second run shows an experiment: the eyes by the top 20 % of MLS k_max instead.
//
//   area_features_example [HEAD.off|.obj|.ply]
//
// Without arguments it uses the CGAL sample mannequin-devil.off (./setup.sh samples) and, when
// that is missing, says so and exits 0.
#include <CGAL_Head_features/curvature/meyer_curvatures.h>
#include <CGAL_Head_features/curvature/weighted_mls_curvatures.h>
#include <CGAL_Head_features/head/area_features.h>
#include <CGAL_Head_features/head.h>
#include <CGAL_Head_features/io/mesh_io.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdint>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

namespace HF = CGAL_Head_features;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Scalar_map = Mesh::Property_map<Mesh::Vertex_index, double>;

namespace {

void print_report(const std::string& title, const HF::Area_feature_report& report)
{
  std::cout << title << ": " << report.n_features << " feature vertices\n";
  for(int a = 1; a < HF::number_of_head_areas; ++a) {
    const HF::Area_feature_result& r = report.areas[std::size_t(a)];
    std::cout << "  " << HF::head_area_name(a) << ": " << r.n_features << " of " << r.n_vertices << " (threshold "
              << r.threshold_lower << ", " << r.truncation.n_changed << " values truncated)\n";
  }
}

} // namespace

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

  // the important areas, labelled eyes / nose / lips / ears (seed 000 §3.3)
  auto meyer = mesh.add_property_map<Mesh::Vertex_index, HF::Curvature_estimate<Kernel>>("v:meyer").first;
  HF::compute_meyer_curvatures(mesh, meyer);
  auto selected = mesh.add_property_map<Mesh::Vertex_index, std::uint8_t>("v:selected", 0).first;
  HF::detect_important_areas(mesh, meyer, frame.frame.scale, selected);
  auto area = mesh.add_property_map<Mesh::Vertex_index, std::int32_t>("v:area", 0).first;
  HF::separate_head_areas(mesh, frame.frame, frame.nose_tip_vertex, selected, area);

  // each estimator once, then one evaluation per area group as its recipe asks
  auto mls = mesh.add_property_map<Mesh::Vertex_index, HF::Curvature_estimate<Kernel>>("v:mls").first;
  HF::compute_weighted_mls_curvatures(mesh, mls);
  const HF::Area_feature_configuration seed;  // the defaults are the seed's recipes
  std::array<Scalar_map, HF::number_of_feature_areas> evaluation;
  for(HF::Feature_area group : HF::all_feature_areas) {
    const HF::Area_feature_recipe& recipe = seed.recipe(group);
    evaluation[std::size_t(group)] =
        mesh.add_property_map<Mesh::Vertex_index, double>(std::string("v:evaluation_") + HF::feature_area_name(group)).first;
    if(recipe.method == "mls") HF::evaluate_quantity(mesh, mls, recipe.quantity, evaluation[std::size_t(group)]);
    else HF::evaluate_quantity(mesh, meyer, recipe.quantity, evaluation[std::size_t(group)]);
  }
  const auto evaluation_of = [&](HF::Feature_area group) { return evaluation[std::size_t(group)]; };

  auto feature = mesh.add_property_map<Mesh::Vertex_index, std::uint8_t>("v:feature", 0).first;
  auto used = mesh.add_property_map<Mesh::Vertex_index, double>("v:used_evaluation").first;
  print_report("seed recipes", HF::detect_area_features(mesh, area, seed, evaluation_of, feature, used));

  // the experiment: the same evaluation for the eyes, but the top 20 % and a closing of 1 ring
  HF::Area_feature_configuration experiment = seed;
  experiment.recipe(HF::Feature_area::eyes).threshold = HF::Threshold::percentile(80);
  experiment.recipe(HF::Feature_area::eyes).ops = HF::parse_morphology_ops("close:1");
  print_report("eyes by the 80th percentile, closed",
               HF::detect_area_features(mesh, area, experiment, evaluation_of, feature, used));
  return EXIT_SUCCESS;
} catch(const std::exception& e) {
  std::cerr << "area_features_example: " << e.what() << "\n";
  return EXIT_FAILURE;
}
