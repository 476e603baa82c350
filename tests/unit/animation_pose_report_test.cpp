// The pose report on the arm rig: matrices and skinned vertices at chosen times, and its JSON form.

#include <cstdio>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tools/inspect/pose_report.h"
#include "unit/animation_rig.h"

namespace {

std::shared_ptr<engine::ModelData> ArmWithVertices() {
  auto model = rig::ArmModel();
  model->vertices.resize(2);
  model->vertices[0].position = {0, 2, 0};  // on the root bone
  model->vertices[0].joints[0] = 0;
  model->vertices[1].position = {2, 3, 0};  // a unit along the lower bone
  model->vertices[1].joints[0] = 2;
  return model;
}

TEST(AnimationPoseReport, MatricesAndVerticesAtEachTime) {
  auto model = ArmWithVertices();
  const std::vector<inspect::PoseFrame> frames =
      inspect::ComputePoseReport(*model, 0, {0.0f, 1.0f, 7.0f});
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_NEAR(frames[0].positions[1].x, 2.0f, 1e-5f);  // bind pose
  EXPECT_NEAR(frames[0].positions[1].y, 3.0f, 1e-5f);
  EXPECT_NEAR(frames[1].positions[1].x, 0.0f, 1e-5f);  // bent a quarter turn at t=1
  EXPECT_NEAR(frames[1].positions[1].y, 5.0f, 1e-5f);
  EXPECT_NEAR(frames[1].absolute[2][3].y, 4.0f, 1e-5f);
  EXPECT_NEAR(frames[2].positions[1].x, 2.0f, 1e-5f);  // past the end clamps to the last key
  EXPECT_NEAR(frames[1].positions[0].y, 2.0f, 1e-5f);  // the root never moves in "bend"

  EXPECT_THROW(inspect::ComputePoseReport(*model, 9, {0.0f}), std::invalid_argument);
  model->vertices[1].joints[0] = 40;
  EXPECT_THROW(inspect::ComputePoseReport(*model, 0, {0.0f}), std::invalid_argument);
}

TEST(AnimationPoseReport, JsonListsJointsByNameColumnMajor) {
  auto model = ArmWithVertices();
  const std::vector<inspect::PoseFrame> frames =
      inspect::ComputePoseReport(*model, 0, {0.5f, 1.0f});
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  const std::vector<uint8_t> isJoint = {0, 1, 1};  // the root as a non-joint ancestor
  inspect::WritePoseReportJson(file, *model, 0, frames, &isJoint);
  std::rewind(file);
  std::string text;
  char buffer[4096];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;) text.append(buffer, n);
  std::fclose(file);

  const nlohmann::json report = nlohmann::json::parse(text);
  EXPECT_EQ(report["clip"], "bend");
  ASSERT_EQ(report["poses"].size(), 2u);
  const nlohmann::json& pose = report["poses"][1];
  EXPECT_FLOAT_EQ(pose["time"].get<float>(), 1.0f);
  EXPECT_FALSE(pose["joints"].contains("root"));
  ASSERT_TRUE(pose["joints"].contains("lower"));
  const std::vector<float> lower = pose["joints"]["lower"].get<std::vector<float>>();
  ASSERT_EQ(lower.size(), 16u);
  EXPECT_NEAR(lower[12], 0.0f, 1e-5f);  // translation is the fourth column
  EXPECT_NEAR(lower[13], 4.0f, 1e-5f);
  EXPECT_NEAR(lower[1], 1.0f, 1e-5f);  // +X turned to +Y: first column is (0,1,0)
  ASSERT_EQ(pose["vertices"].size(), 2u);
  EXPECT_NEAR(pose["vertices"][1][1].get<float>(), 5.0f, 1e-5f);
}

}  // namespace
