// Meyer (GB2), Gauss-Bonnet (GB1) and cotangent Laplace-Beltrami against analytic truth.
#include <CGAL_Head_features/curvature/cotangent_laplacian_curvatures.h>
#include <CGAL_Head_features/curvature/gauss_bonnet_curvatures.h>
#include <CGAL_Head_features/curvature/meyer_curvatures.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

namespace HF = CGAL_Head_features;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

TEST(MeyerCurvatures, SphereHasPositiveMeanCurvature)
{
  Mesh mesh;
  HF::study::make_icosphere(2.0, 3, mesh);
  auto map = mesh.add_property_map<Mesh::Vertex_index, HF::Curvature_estimate<Kernel>>("v:c").first;
  const auto report = HF::compute_meyer_curvatures(mesh, map);
  EXPECT_EQ(report.n_valid(), num_vertices(mesh));
  for(auto v : vertices(mesh)) {
    EXPECT_NEAR(map[v].mean, 0.5, 0.02);
    EXPECT_NEAR(map[v].gauss, 0.25, 0.02);
    EXPECT_GE(map[v].k1, map[v].k2);
  }
}
