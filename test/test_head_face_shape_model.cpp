// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
// The face shape model: Procrustes mean of examples, robust similarity fit, outlier handling.
#include <CGAL_Head_features/head/default_face_shape_model.h>
#include <CGAL_Head_features/head/face_shape_model.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <map>
#include <random>
#include <sstream>

namespace HF = CGAL_Head_features;

namespace {

HF::Landmark_set transformed(const HF::Face_shape_model& model, const HF::Similarity_3& s)
{
  HF::Landmark_set set;
  for(std::size_t i = 0; i < model.names.size(); ++i) set.landmarks.push_back({model.names[i], s(model.mean[i]), -1, ""});
  return set;
}

HF::Similarity_3 some_similarity(double degrees, double scale)
{
  HF::Similarity_3 s;
  s.rotation = Eigen::AngleAxisd(degrees * M_PI / 180, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix();
  s.scale = scale;
  s.translation = Eigen::Vector3d(10, -4, 2.5);
  return s;
}

} // namespace

TEST(FaceShapeModel, BuiltInModelIsNormalisedToUnitEyeDistance)
{
  const HF::Face_shape_model& model = HF::default_face_shape_model();
  ASSERT_GE(model.names.size(), 20u);
  const int r = model.index_of("right_eye_outer"), l = model.index_of("left_eye_outer");
  ASSERT_GE(r, 0);
  ASSERT_GE(l, 0);
  EXPECT_NEAR((model.mean[std::size_t(r)] - model.mean[std::size_t(l)]).norm(), 1.0, 1e-3);
  // canonical coordinates: the subject's right on +x, the nose in front (+y) of the eyes, the
  // chin below (-z) them
  EXPECT_GT(model.mean[std::size_t(r)].x(), model.mean[std::size_t(l)].x());
  const auto& tip = model.mean[std::size_t(model.index_of("nose_tip"))];
  EXPECT_GT(tip.y(), model.mean[std::size_t(r)].y());
  EXPECT_LT(model.mean[std::size_t(model.index_of("chin"))].z(), tip.z());
  for(double s : model.spread) EXPECT_GE(s, HF::Face_shape_model_options{}.min_spread);
}

TEST(FaceShapeModel, ProcrustesMeanOfSimilarCopiesIsTheShape)
{
  const HF::Face_shape_model& truth = HF::default_face_shape_model();
  std::vector<HF::Landmark_set> examples;
  for(int k = 0; k < 4; ++k) examples.push_back(transformed(truth, some_similarity(4.0 * k, 0.5 + k)));
  examples[2].landmarks.erase(examples[2].landmarks.begin() + 5);  // examples may lack landmarks
  HF::Face_shape_model_options without_population;
  without_population.shape_variation = 0;
  const HF::Face_shape_model model = HF::build_face_shape_model(examples, without_population);
  ASSERT_EQ(model.names.size(), truth.names.size());
  // the same shape up to the gauge (rotation): compare by a fit
  const HF::Face_shape_fit fit = HF::fit_face_shape_model(model, transformed(truth, HF::Similarity_3{}));
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.transform.scale, 1.0, 1e-6);
  for(std::size_t i = 0; i < model.names.size(); ++i) {
    EXPECT_LT(fit.standardized_residual[i], 1e-6) << model.names[i];
    EXPECT_DOUBLE_EQ(model.spread[i], without_population.min_spread) << model.names[i];
  }
  // with the population's variation, a landmark's spread grows with its distance from the centroid
  const HF::Face_shape_model_options defaults;
  const HF::Face_shape_model with_population = HF::build_face_shape_model(examples);
  for(std::size_t i = 0; i < with_population.names.size(); ++i)
    EXPECT_NEAR(with_population.spread[i],
                std::max(defaults.min_spread, defaults.shape_variation * with_population.mean[i].norm()), 1e-6)
        << with_population.names[i];
}

TEST(FaceShapeModel, FitRecoversSimilarityAndFlagsOutliers)
{
  const HF::Face_shape_model& model = HF::default_face_shape_model();
  const HF::Similarity_3 s = some_similarity(12, 40);
  HF::Landmark_set detected = transformed(model, s);
  // a third of the landmarks thrown far off (more than the 3-spread limit of 6 units here)
  std::mt19937 random(7);
  std::uniform_real_distribution<double> offset(-60, 60);
  std::vector<char> thrown(detected.landmarks.size(), 0);
  for(std::size_t i = 0; i < detected.landmarks.size(); i += 3) {
    Eigen::Vector3d d(offset(random), offset(random), offset(random));
    if(d.norm() < 20) d = d.normalized() * 20;
    detected.landmarks[i].position += d;
    thrown[i] = 1;
  }
  const HF::Face_shape_fit fit = HF::fit_face_shape_model(model, detected);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.transform.scale, 40, 1e-6);
  EXPECT_NEAR((fit.transform.rotation - s.rotation).norm(), 0, 1e-8);
  for(std::size_t i = 0; i < model.names.size(); ++i) EXPECT_EQ(!fit.inlier[i], bool(thrown[i])) << model.names[i];
  const auto n_thrown = std::size_t(std::count(thrown.begin(), thrown.end(), 1));
  EXPECT_EQ(fit.n_inliers, model.names.size() - n_thrown);
}

TEST(FaceShapeModel, EachAnatomicalUnitWeighsOnce)
{
  EXPECT_EQ(HF::anatomical_unit_of("right_eye_upper_lid_outer"), "right_eye");
  EXPECT_EQ(HF::anatomical_unit_of("left_nostril"), "nose");
  EXPECT_EQ(HF::anatomical_unit_of("upper_lip_top_mid"), "mouth");
  EXPECT_EQ(HF::anatomical_unit_of("left_mouth_corner"), "mouth");
  EXPECT_EQ(HF::anatomical_unit_of("chin"), "chin");
  const HF::Face_shape_model& model = HF::default_face_shape_model();
  std::map<std::string, double> per_unit;
  for(std::size_t i = 0; i < model.names.size(); ++i) per_unit[HF::anatomical_unit_of(model.names[i])] += model.weight[i];
  for(const auto& [unit, w] : per_unit) EXPECT_NEAR(w, 1.0, 1e-12) << unit;
  // an eye's six points thrown together weigh as much as the chin alone
  const HF::Similarity_3 s = some_similarity(5, 3);
  HF::Landmark_set detected = transformed(model, s);
  for(auto& l : detected.landmarks)
    if(HF::anatomical_unit_of(l.name) == "right_eye") l.position += Eigen::Vector3d(0, 0, 5);
  const HF::Face_shape_fit fit = HF::fit_face_shape_model(model, detected);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.inlier_share, 6.0 / 7.0, 1e-9);
}

TEST(FaceShapeModel, RejectsFramesTurnedBeyondTheLimit)
{
  const HF::Face_shape_model& model = HF::default_face_shape_model();
  // an upside-down frame: the constellation fits only through a 180 degree turn, which the fit
  // does not allow, so almost nothing lies where a face has it
  HF::Similarity_3 upside_down;
  upside_down.rotation = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const HF::Face_shape_fit fit = HF::fit_face_shape_model(model, transformed(model, upside_down));
  EXPECT_LT(fit.inlier_share, 0.5);
  const HF::Face_shape_fit upright = HF::fit_face_shape_model(model, transformed(model, some_similarity(20, 1)));
  EXPECT_DOUBLE_EQ(upright.inlier_share, 1.0);
}

TEST(FaceShapeModel, TooFewLandmarksGiveNoFit)
{
  const HF::Face_shape_model& model = HF::default_face_shape_model();
  HF::Landmark_set two = transformed(model, HF::Similarity_3{});
  two.landmarks.resize(2);
  EXPECT_FALSE(HF::fit_face_shape_model(model, two).valid);
  EXPECT_FALSE(HF::fit_face_shape_model(model, HF::Landmark_set{}).valid);
}

TEST(FaceShapeModel, CheckReplacesOutliersOnTheSurfaceAndRemovesThoseOffIt)
{
  const HF::Face_shape_model& model = HF::default_face_shape_model();
  // the "surface": the model's own points plus a far vertex; the nose tip's area is a hole
  std::vector<Eigen::Vector3d> vertices;
  for(std::size_t i = 0; i < model.names.size(); ++i)
    if(model.names[i] != "nose_tip") vertices.push_back(model.mean[i]);
  vertices.emplace_back(50, 50, 50);
  HF::Landmark_set landmarks = transformed(model, HF::Similarity_3{});
  auto find = [&](const std::string& name) {
    return std::find_if(landmarks.landmarks.begin(), landmarks.landmarks.end(), [&](const HF::Landmark& l) { return l.name == name; });
  };
  find("chin")->position = Eigen::Vector3d(0, 0, -3);       // a chin at the bottom of a bust
  find("nose_tip")->position = Eigen::Vector3d(0, 3, 0);    // a nose tip off the face
  landmarks.missing.push_back({"left_mouth_corner", "not found"});
  landmarks.landmarks.erase(find("left_mouth_corner"));
  const auto identity = [](const Eigen::Vector3d& p) { return p; };
  const HF::Face_model_check_report report =
      HF::check_landmarks_with_face_model(model, landmarks, vertices, identity, identity);
  ASSERT_TRUE(report.fit.valid);
  EXPECT_EQ(report.replaced, std::vector<std::string>{"chin"});
  EXPECT_EQ(report.predicted, std::vector<std::string>{"left_mouth_corner"});
  EXPECT_EQ(report.removed, std::vector<std::string>{"nose_tip"});
  EXPECT_EQ(find("nose_tip"), landmarks.landmarks.end());
  ASSERT_NE(find("chin"), landmarks.landmarks.end());
  EXPECT_NEAR((find("chin")->position - model.mean[std::size_t(model.index_of("chin"))]).norm(), 0, 1e-12);
  EXPECT_EQ(find("chin")->source, "face_model");
  EXPECT_EQ(find("right_eye_outer")->source, "detector");
  EXPECT_NEAR(find("right_eye_outer")->confidence, 1.0, 1e-9);
  ASSERT_EQ(landmarks.missing.size(), 1u);
  EXPECT_EQ(landmarks.missing[0].name, "nose_tip");
  // the score weighs each anatomical unit once: the chin is a unit of its own, the nose tip one of
  // the nose's five points, the mouth corner one of the mouth's four
  double total = 0, lost = 0;
  for(std::size_t i = 0; i < model.names.size(); ++i) {
    total += model.weight[i];
    if(model.names[i] == "chin" || model.names[i] == "nose_tip" || model.names[i] == "left_mouth_corner") lost += model.weight[i];
  }
  EXPECT_NEAR(total, 7.0, 1e-12);  // two eyes, nose, mouth, chin, two ears
  EXPECT_NEAR(report.face_score, (total - lost) / total, 1e-12);
}

TEST(FaceShapeModel, JsonRoundTrip)
{
  const HF::Face_shape_model& model = HF::default_face_shape_model();
  std::ostringstream os;
  HF::write_face_shape_model_json(os, model);
  const HF::Face_shape_model back = HF::face_shape_model_from_json(HF::parse_json(os.str()));
  ASSERT_EQ(back.names, model.names);
  for(std::size_t i = 0; i < model.names.size(); ++i) {
    EXPECT_NEAR((back.mean[i] - model.mean[i]).norm(), 0, 1e-8);
    EXPECT_NEAR(back.spread[i], model.spread[i], 1e-8);
  }
  EXPECT_THROW(HF::face_shape_model_from_json(HF::parse_json("{\"landmarks\": []}")), HF::Invalid_input);
  EXPECT_THROW(HF::face_shape_model_from_json(HF::parse_json(
                   "{\"landmarks\": [{\"name\": \"a\", \"mean\": [0, 0], \"spread\": 1}]}")),
               HF::Invalid_input);
}
