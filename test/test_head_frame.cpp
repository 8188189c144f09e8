// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include <CGAL_Head_features/head/head_frame.h>

#include "estimator_registry.h"
#include <CGAL_Head_features/io/mesh_io.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include "mesh_template_instances.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace HF = CGAL_Head_features;
using HF::Mesh;

namespace {

struct Sample_head {
  std::string mesh_path, truth_path;
  Eigen::Vector3d up, forward;  // from /work/shared/data/README.md
  std::size_t nose_tip_vertex;  // from NAME.landmarks.json
  double iod;
};

// the three heads with ground truth; frames, nose tips and IODs as the data README and JSON state
std::vector<Sample_head> sample_heads()
{
  return {{std::string(HF_SAMPLES_DIR) + "/mannequin-devil.off", std::string(HF_SHARED_DATA_DIR) + "/mannequin-devil.landmarks.json",
           Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY(), 571, 13.39},
          {std::string(HF_SHARED_DATA_DIR) + "/WaltHead.obj", std::string(HF_SHARED_DATA_DIR) + "/WaltHead.landmarks.json",
           Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 4257, 21.38},
          {std::string(HF_SHARED_DATA_DIR) + "/sfm_reference.obj", std::string(HF_SHARED_DATA_DIR) + "/sfm_reference.landmarks.json",
           Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 114, 91.51}};
}

bool read_if_present(const std::string& path, Mesh& mesh)
{
  if(!std::filesystem::exists(path)) return false;
  HF::read_triangle_mesh(path, mesh);
  return true;
}

Eigen::Vector3d point(const Mesh& mesh, std::size_t v)
{
  return HF::internal::to_eigen(mesh.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(v))));
}

} // namespace

TEST(HeadFrame, ParsesAxesAndRejectsNonsense)
{
  EXPECT_EQ(HF::parse_axis("+x"), Eigen::Vector3d::UnitX());
  EXPECT_EQ(HF::parse_axis("-Y"), -Eigen::Vector3d::UnitY());
  EXPECT_EQ(HF::parse_axis("z"), Eigen::Vector3d::UnitZ());
  EXPECT_THROW(HF::parse_axis("+w"), HF::Invalid_input);
  EXPECT_THROW(HF::parse_axis("xy"), HF::Invalid_input);
  EXPECT_EQ(HF::axis_name(-Eigen::Vector3d::UnitZ()), "-z");
}

TEST(HeadFrame, GivenAxesAreTakenAsStated)
{
  Mesh mesh;
  HF::study::make_icosphere(2.0, 3, mesh);
  HF::Head_frame_options options;
  options.up = HF::parse_axis("+y");
  options.forward = HF::parse_axis("+z");
  const HF::Head_frame_estimate e = HF::estimate_head_frame(mesh, options);
  EXPECT_TRUE(e.found);
  EXPECT_EQ(e.method, "given");
  EXPECT_EQ(e.frame.up, Eigen::Vector3d::UnitY());
  EXPECT_EQ(e.frame.forward, Eigen::Vector3d::UnitZ());
  // right = forward x up: with +y up and +z forward the subject's right is -x (WaltHead's frame)
  EXPECT_EQ(e.frame.right, -Eigen::Vector3d::UnitX());
  // a canonical round trip is exact up to rounding
  const Eigen::Vector3d p(0.3, -1.2, 0.7);
  EXPECT_LT((e.frame.from_canonical(e.frame.to_canonical(p)) - p).norm(), 1e-12);

  options.forward = HF::parse_axis("-y");
  EXPECT_THROW(HF::estimate_head_frame(mesh, options), HF::Invalid_input);
  options.forward.reset();
  EXPECT_THROW(HF::estimate_head_frame(mesh, options), HF::Invalid_input);
}

TEST(HeadFrame, AutoFrameMatchesTheDataFramesAndFindsTheNoseTip)
{
  std::size_t n_tested = 0;
  for(const Sample_head& head : sample_heads()) {
    Mesh mesh;
    if(!read_if_present(head.mesh_path, mesh)) continue;
    ++n_tested;
    const HF::Head_frame_estimate e = HF::estimate_head_frame(mesh);
    std::cout << head.mesh_path << ": symmetry gap " << e.symmetry_residual << ", nose " << e.nose_protrusion
              << ", up margin " << e.up_margin << ", confidence " << e.confidence << ", tip " << e.nose_tip_vertex
              << "\n  up " << e.frame.up.transpose() << "  forward " << e.frame.forward.transpose() << "\n";
    ASSERT_TRUE(e.found) << head.mesh_path << ": " << e.reason;
    EXPECT_GT(e.confidence, 0.1);
    // the data frames are modelling frames, not anatomical ones: the face may lean a few degrees
    // (WaltHead's forward leans 2 degrees, mannequin-devil's 4.4), so 10 degrees is the bound
    const double cos10 = std::cos(10 * M_PI / 180);
    EXPECT_GT(e.frame.up.dot(head.up), cos10) << head.mesh_path;
    EXPECT_GT(e.frame.forward.dot(head.forward), cos10) << head.mesh_path;
    EXPECT_GT(e.frame.right.dot(head.forward.cross(head.up)), cos10) << head.mesh_path;
    // the nose tip: within 5 % of the IOD of the annotated one
    const double tip_error = (point(mesh, e.nose_tip_vertex) - point(mesh, head.nose_tip_vertex)).norm();
    EXPECT_LT(tip_error, 0.05 * head.iod) << head.mesh_path;
  }
  if(n_tested == 0) GTEST_SKIP() << "no sample head found (run ./setup.sh samples; /work/shared/data)";
}

TEST(HeadFrame, RotatedScaledAndMovedHeadGivesTheSameFrameAndTip)
{
  Mesh mesh;
  if(!read_if_present(std::string(HF_SAMPLES_DIR) + "/mannequin-devil.off", mesh))
    GTEST_SKIP() << "mannequin-devil.off not in " << HF_SAMPLES_DIR << " (run ./setup.sh samples)";
  const HF::Head_frame_estimate reference = HF::estimate_head_frame(mesh);
  ASSERT_TRUE(reference.found) << reference.reason;

  for(int trial = 0; trial < 3; ++trial) {
    const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(0.7 + 1.9 * trial, Eigen::Vector3d(1, 2 - trial, 3).normalized())).toRotationMatrix();
    const double scale = trial == 1 ? 1000.0 : 1.0 / (1 + trial);
    const Eigen::Vector3d shift(5.0 * trial, -3.0, 12.0);
    Mesh moved = mesh;
    for(auto v : moved.vertices()) {
      const Eigen::Vector3d p = scale * (rotation * HF::internal::to_eigen(moved.point(v))) + shift;
      moved.point(v) = HF::Kernel::Point_3(p.x(), p.y(), p.z());
    }
    const HF::Head_frame_estimate e = HF::estimate_head_frame(moved);
    ASSERT_TRUE(e.found) << e.reason;
    // every step is equivariant (index-stride samples, lengths relative to the head size), so
    // the axes agree to the ICP's convergence tolerance and the tip is the same vertex
    EXPECT_LT((e.frame.up - rotation * reference.frame.up).norm(), 1e-6) << "trial " << trial;
    EXPECT_LT((e.frame.forward - rotation * reference.frame.forward).norm(), 1e-6) << "trial " << trial;
    EXPECT_EQ(e.nose_tip_vertex, reference.nose_tip_vertex) << "trial " << trial;
    EXPECT_NEAR(e.frame.scale / reference.frame.scale, scale, 1e-9 * scale);
  }
}

TEST(HeadFrame, ShapesThatAreNotHeadsAreRejectedWithAReason)
{
  Mesh sphere;
  HF::study::make_icosphere(1.0, 3, sphere);
  const HF::Head_frame_estimate s = HF::estimate_head_frame(sphere);
  EXPECT_FALSE(s.found);
  EXPECT_NE(s.reason.find("no head found"), std::string::npos) << s.reason;

  Mesh torus;
  HF::study::make_torus(2.0, 0.5, 48, 24, 0.0, 1, torus);
  const HF::Head_frame_estimate t = HF::estimate_head_frame(torus);
  EXPECT_FALSE(t.found);
  EXPECT_NE(t.reason.find("no head found"), std::string::npos) << t.reason;

  Mesh tiny;
  HF::study::make_icosphere(1.0, 0, tiny);
  const HF::Head_frame_estimate few = HF::estimate_head_frame(tiny);
  EXPECT_FALSE(few.found);
  EXPECT_NE(few.reason.find("too few vertices"), std::string::npos) << few.reason;
}
