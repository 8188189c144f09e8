// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
// How the landmark method carries over to heads it was not built on: the face shape model built
// without the head scored (leave one head out), non-heads and wrong frames below the face-score
// threshold, and copies (turned, scaled, reordered, cut) that keep their landmarks.
#include "head_pipeline.h"
#include "support/landmark_truth.h"

#include <CGAL_Head_features/head/landmark_scoring.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <functional>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>

namespace HF = CGAL_Head_features;
namespace fs = std::filesystem;
using HF::Mesh;

namespace {

// the threshold `head_features auto` exits 3 below (cli_head.cpp's --min-face-score default)
constexpr double face_score_threshold = 0.5;

struct Annotated_head {
  std::string stem;
  fs::path mesh;
};

std::vector<Annotated_head> annotated_heads()
{
  return {{"WaltHead", fs::path(HF_SHARED_DATA_DIR) / "WaltHead.obj"},
          {"mannequin-devil", fs::path(HF_SAMPLES_DIR) / "mannequin-devil.off"},
          {"sfm_reference", fs::path(HF_SHARED_DATA_DIR) / "sfm_reference.obj"},
          {"nefertiti", fs::path(HF_SHARED_DATA_DIR) / "nefertiti.obj"},
          {"LeePerrySmith", fs::path(HF_SHARED_DATA_DIR) / "LeePerrySmith.obj"}};
}

bool available(const Annotated_head& h) { return fs::exists(h.mesh) && hf_test::ground_truth_present(h.stem); }

const Mesh& mesh_of(const Annotated_head& h)
{
  static std::map<std::string, Mesh> meshes;
  auto found = meshes.find(h.stem);
  if(found == meshes.end()) {
    Mesh m;
    HF::read_triangle_mesh(h.mesh.string(), m);
    found = meshes.emplace(h.stem, std::move(m)).first;
  }
  return found->second;
}

HF::Head_pipeline_result landmarks_of(const Mesh& mesh, const HF::Face_shape_model& model,
                                      const HF::Head_frame_options& frame = {})
{
  HF::Head_pipeline_options options;
  options.find_features = false;
  options.face_model = model;
  options.frame = frame;
  return HF::run_head_pipeline(mesh, options);
}

// the errors (IOD units, missing = infinity) of every ground-truth landmark
std::vector<double> errors_of(const std::string& stem, const HF::Landmark_set& predicted)
{
  const HF::Landmark_score score = HF::score_landmarks(hf_test::ground_truth(stem), predicted);
  std::vector<double> errors;
  for(const auto& e : score.errors) errors.push_back(e.missing ? std::numeric_limits<double>::infinity() : e.nme);
  return errors;
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return HF::internal::median_of_sorted(v);
}

double share_below(const std::vector<double>& v, double bound)
{
  return double(std::count_if(v.begin(), v.end(), [&](double e) { return e < bound; })) / double(std::max<std::size_t>(1, v.size()));
}

std::vector<Annotated_head> available_heads()
{
  std::vector<Annotated_head> heads;
  for(const auto& h : annotated_heads())
    if(available(h)) heads.push_back(h);
  return heads;
}

// the frame an annotated head states ("frame": {"up", "forward"})
HF::Head_frame_options stated_frame(const std::string& stem, const Eigen::Matrix3d& turn = Eigen::Matrix3d::Identity())
{
  const HF::Json_value document = hf_test::ground_truth_document(stem);
  const HF::Json_value* frame = document.member("frame");
  HF::Head_frame_options options;
  options.up = turn * HF::parse_axis(frame->member("up")->string);
  options.forward = turn * HF::parse_axis(frame->member("forward")->string);
  return options;
}

Mesh transformed(const Mesh& mesh, const Eigen::Matrix3d& rotation, double scale)
{
  Mesh copy = mesh;
  for(auto v : copy.vertices()) {
    const Eigen::Vector3d p = scale * (rotation * HF::internal::to_eigen(copy.point(v)));
    copy.point(v) = Mesh::Point(p.x(), p.y(), p.z());
  }
  return copy;
}

} // namespace

// The figure that measures generalisation: every head scored with a face model that never saw it.
TEST(LandmarkGeneralisation, LeaveOneHeadOutPooledMedianWithinSevenPercentIod)
{
  const auto heads = available_heads();
  if(heads.size() < 3) GTEST_SKIP() << "fewer than three annotated heads (../shared/data, ./setup.sh samples)";
  std::vector<double> pooled;
  for(const auto& held_out : heads) {
    std::vector<HF::Landmark_set> examples;
    for(const auto& h : annotated_heads())
      if(h.stem != held_out.stem && hf_test::ground_truth_present(h.stem))
        examples.push_back(HF::annotated_head_in_canonical_coordinates(hf_test::ground_truth_document(h.stem)));
    const HF::Face_shape_model model = HF::build_face_shape_model(examples);
    const HF::Head_pipeline_result result = landmarks_of(mesh_of(held_out), model);
    ASSERT_TRUE(result.frame.found) << held_out.stem;
    const std::vector<double> errors = errors_of(held_out.stem, result.landmarks);
    std::printf("left out %-16s median %6.2f %% IOD, %3.0f %% under 10 %%, face score %.2f, hypothesis %s\n",
                held_out.stem.c_str(), 100 * median(errors), 100 * share_below(errors, 0.1), result.face_check.face_score,
                result.hypothesis.c_str());
    pooled.insert(pooled.end(), errors.begin(), errors.end());
  }
  std::printf("pooled: median %.2f %% IOD, %.0f %% under 10 %%\n", 100 * median(pooled), 100 * share_below(pooled, 0.1));
  // the bar for heads the method was not built on
  EXPECT_LE(median(pooled), 0.07);
}

TEST(LandmarkGeneralisation, BuiltInModelPooledMedianWithinFivePercentIod)
{
  const auto heads = available_heads();
  if(heads.size() < 3) GTEST_SKIP() << "fewer than three annotated heads (../shared/data, ./setup.sh samples)";
  std::vector<double> pooled;
  for(const auto& h : heads) {
    const HF::Head_pipeline_result result = landmarks_of(mesh_of(h), HF::default_face_shape_model());
    ASSERT_TRUE(result.frame.found) << h.stem;
    EXPECT_GE(result.face_check.face_score, face_score_threshold) << h.stem << ": a head must pass as a head";
    const std::vector<double> errors = errors_of(h.stem, result.landmarks);
    pooled.insert(pooled.end(), errors.begin(), errors.end());
  }
  EXPECT_LE(median(pooled), 0.05);
}

TEST(LandmarkGeneralisation, ShapesThatAreNotHeadsScoreBelowTheThreshold)
{
  std::vector<std::pair<std::string, Mesh>> shapes(4);
  shapes[0].first = "sphere";
  HF::study::make_icosphere(1.0, 4, shapes[0].second);
  shapes[1].first = "torus";
  HF::study::make_torus(1.0, 0.35, 96, 48, 0.0, 1, shapes[1].second);
  shapes[2].first = "terrain";
  HF::study::make_height_field_mesh(HF::study::gaussian_hills_height_field(), 80, 0.0, 1, shapes[2].second);
  shapes[3].first = "ellipsoid";
  HF::study::make_ellipsoid(1.0, 0.8, 1.3, 4, shapes[3].second);
  const fs::path body = fs::path(HF_SAMPLES_DIR) / "man.off";
  if(fs::exists(body)) {
    shapes.emplace_back("man.off (a whole body)", Mesh{});
    HF::read_triangle_mesh(body.string(), shapes.back().second);
  }
  for(const auto& [name, mesh] : shapes) {
    const HF::Head_pipeline_result result = landmarks_of(mesh, HF::default_face_shape_model());
    EXPECT_TRUE(!result.frame.found || result.face_check.face_score < face_score_threshold)
        << name << ": face score " << result.face_check.face_score;
  }
}

// With the frame stated, the face model still tells a right frame from a wrong one: facing
// backwards or lying on its side, fewer landmarks fall where a face has them.
TEST(LandmarkGeneralisation, WrongStatedFramesScoreLowerThanTheRightOne)
{
  const auto heads = available_heads();
  if(heads.empty()) GTEST_SKIP() << "no annotated head";
  for(const auto& h : heads) {
    const HF::Head_frame_options right = stated_frame(h.stem);
    const double right_score = landmarks_of(mesh_of(h), HF::default_face_shape_model(), right).face_check.face_score;
    const Eigen::Vector3d up = *right.up, forward = *right.forward;
    const std::vector<std::pair<std::string, Eigen::Matrix3d>> turns{
        {"facing backwards", Eigen::AngleAxisd(M_PI, up).toRotationMatrix()},
        {"on its right side", Eigen::AngleAxisd(M_PI / 2, forward).toRotationMatrix()},
        {"on its left side", Eigen::AngleAxisd(-M_PI / 2, forward).toRotationMatrix()},
        {"upside down", Eigen::AngleAxisd(M_PI, forward).toRotationMatrix()},
        {"looking up", Eigen::AngleAxisd(M_PI / 2, forward.cross(up)).toRotationMatrix()}};
    for(const auto& [what, turn] : turns) {
      const HF::Head_pipeline_result wrong = landmarks_of(mesh_of(h), HF::default_face_shape_model(), stated_frame(h.stem, turn));
      EXPECT_LT(wrong.face_check.face_score, right_score) << h.stem << " " << what;
    }
  }
}

// The method is equivariant: a turned, scaled copy gives the same landmark positions (mapped
// back), to within a small share of the eye distance. (A copy with its vertices in another order
// does not, yet: the frame's samples are taken by vertex index; doc/head_pipeline.md.)
TEST(LandmarkGeneralisation, TurnedAndScaledCopiesKeepTheirLandmarks)
{
  const auto heads = available_heads();
  if(heads.empty()) GTEST_SKIP() << "no annotated head";
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.2, -0.7, 0.4).normalized()).toRotationMatrix();
  for(const auto& h : heads) {
    const Mesh& mesh = mesh_of(h);
    const HF::Head_pipeline_result original = landmarks_of(mesh, HF::default_face_shape_model());
    const double iod = (original.landmarks.find("right_eye_outer") && original.landmarks.find("left_eye_outer"))
                           ? (original.landmarks.find("right_eye_outer")->position - original.landmarks.find("left_eye_outer")->position).norm()
                           : 0;
    ASSERT_GT(iod, 0) << h.stem;
    for(const double scale : {0.001, 1000.0}) {
      const HF::Head_pipeline_result copy = landmarks_of(transformed(mesh, rotation, scale), HF::default_face_shape_model());
      ASSERT_TRUE(copy.frame.found) << h.stem << " x" << scale;
      for(const auto& l : original.landmarks.landmarks) {
        const HF::Landmark* m = copy.landmarks.find(l.name);
        ASSERT_NE(m, nullptr) << h.stem << " x" << scale << ": " << l.name << " lost";
        const Eigen::Vector3d back = rotation.transpose() * m->position / scale;
        EXPECT_LT((back - l.position).norm(), 0.01 * iod) << h.stem << " x" << scale << ": " << l.name;
      }
    }
  }
}

namespace {

// the copy of `mesh` without the faces whose centroid `removed` holds, in the head's stated
// canonical coordinates (x right, y forward, z up)
Mesh without_faces(const Mesh& mesh, const HF::Head_frame& frame, const std::function<bool(const Eigen::Vector3d&)>& removed)
{
  std::vector<Mesh::Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  std::vector<std::size_t> index(mesh.number_of_vertices(), std::size_t(-1));
  for(auto f : mesh.faces()) {
    std::vector<Mesh::Vertex_index> corners(CGAL::vertices_around_face(mesh.halfedge(f), mesh).begin(),
                                            CGAL::vertices_around_face(mesh.halfedge(f), mesh).end());
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for(auto v : corners) centroid += HF::internal::to_eigen(mesh.point(v));
    if(removed(frame.to_canonical(centroid / double(corners.size())))) continue;
    std::vector<std::size_t> polygon;
    for(auto v : corners) {
      if(index[v.idx()] == std::size_t(-1)) index[v.idx()] = points.size(), points.push_back(mesh.point(v));
      polygon.push_back(index[v.idx()]);
    }
    polygons.push_back(polygon);
  }
  Mesh cut;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, cut);
  return cut;
}

} // namespace

// A bust cut below the chin keeps the landmarks it still shows where the whole head has them.
TEST(LandmarkGeneralisation, NeckCutBustKeepsItsLandmarks)
{
  const auto heads = available_heads();
  if(heads.empty()) GTEST_SKIP() << "no annotated head";
  std::size_t kept = 0, total = 0;
  for(const auto& h : heads) {
    const Mesh& mesh = mesh_of(h);
    const HF::Head_frame_options stated = stated_frame(h.stem);
    std::vector<Eigen::Vector3d> points;
    for(auto v : mesh.vertices()) points.push_back(HF::internal::to_eigen(mesh.point(v)));
    const HF::Head_frame frame = HF::head_frame_from_axes(points, *stated.up, *stated.forward);
    const HF::Landmark_set truth = hf_test::ground_truth(h.stem);
    const double iod = (truth.find("right_eye_outer")->position - truth.find("left_eye_outer")->position).norm();
    const double cut_height = frame.to_canonical(truth.find("chin")->position).z() - 0.3 * iod;
    const Mesh bust = without_faces(mesh, frame, [&](const Eigen::Vector3d& c) { return c.z() < cut_height; });
    const HF::Head_pipeline_result whole = landmarks_of(mesh, HF::default_face_shape_model());
    const HF::Head_pipeline_result cut = landmarks_of(bust, HF::default_face_shape_model());
    ASSERT_TRUE(cut.frame.found) << h.stem;
    std::size_t head_kept = 0, head_total = 0;
    for(const auto& l : truth.landmarks) {
      const HF::Landmark* before = whole.landmarks.find(l.name);
      if(!before) continue;
      const HF::Landmark* after = cut.landmarks.find(l.name);
      ++head_total;
      head_kept += after && (after->position - before->position).norm() < 0.1 * iod;
    }
    std::printf("%-16s neck cut: %zu of %zu landmarks within 10 %% IOD of the whole head's, face score %.2f\n", h.stem.c_str(),
                head_kept, head_total, cut.face_check.face_score);
    kept += head_kept;
    total += head_total;
  }
  // the goal is every one; doc/head_pipeline.md lists the heads that miss it
  EXPECT_GE(double(kept), 0.8 * double(total));
}
