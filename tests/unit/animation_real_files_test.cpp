// Poses of real exported characters (robot.glb, greenman.glb and its hat from the shared test
// assets) through the content pipeline and the runtime: plausibility checks that a wrong axis,
// order or space would break. Skipped when the assets folder or the pipeline is absent.

#include <gtest/gtest.h>

#if __has_include("tools/pipeline/pipeline.h")
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/animated_model.h"
#include "engine/animation/bone_attachment.h"
#include "engine/animation/cpu_skinning.h"
#include "engine/animation/ground_speed.h"
#include "engine/app/game.h"
#include "engine/content/content_manager.h"
#include "tools/pipeline/pipeline.h"

namespace {

// Compiled with every key, as exported: the chapter's sampler agrees with the interpolating one at
// key times only while every bone keys at the same times, which key reduction does not keep
// (key_reduction_test.cpp checks the reduced poses).
std::shared_ptr<const engine::ModelData> LoadAsset(const std::string& name) {
  const std::filesystem::path path = std::filesystem::path(WALKER_SHARED_ASSETS) / name;
  if (!std::filesystem::exists(path)) return nullptr;
  pipeline::CompileOptions everyKey;
  everyKey.keyTolerance = 0.0f;
  return std::make_shared<const engine::ModelData>(
      pipeline::CompileModel(path.string(), nullptr, everyKey));
}

#define LOAD_OR_SKIP(variable, name)                                         \
  const std::shared_ptr<const engine::ModelData> variable = LoadAsset(name); \
  if (!variable)                                                             \
  GTEST_SKIP() << name << " not found in " << WALKER_SHARED_ASSETS           \
               << " (the shared test assets are not part of the project)"

glm::vec3 Position(const glm::mat4& m) {
  return glm::vec3(m[3]);
}

float Height(const engine::ModelData& model) {
  return model.boundsMax.y - model.boundsMin.y;
}

TEST(AnimationRealFiles, RobotWalkingFeetAlternateAndHipsStayUp) {
  LOAD_OR_SKIP(robot, "robot.glb");
  engine::AnimatedModel model(nullptr);
  model.Load(robot);
  ASSERT_EQ(model.BoneCount() >= 43, true);
  const int hips = model.BoneIndex("Hips");
  const int left = model.BoneIndex("Foot.L");
  const int right = model.BoneIndex("Foot.R");
  ASSERT_GE(hips, 0);
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  ASSERT_TRUE(model.Play("Robot_Walking"));
  const float duration = model.ClipData(model.CurrentClip())->duration;
  ASSERT_GT(duration, 0.2f);
  const float height = Height(*robot);
  ASSERT_GT(height, 0.0f);

  // Along the walking direction the feet take turns in front; vertically they take turns lower.
  const int head = model.BoneIndex("Head");
  ASSERT_GE(head, 0);
  float lowestHip = 1e9f, highestHip = -1e9f;
  int leftLower = 0, rightLower = 0;
  float maxLead = -1e9f, minLead = 1e9f;
  glm::vec3 firstGap(0.0f);
  const int samples = 40;
  for (int s = 0; s < samples; ++s) {
    model.Seek(duration * s / samples);
    model.UpdateAnimation();
    const glm::vec3 hip = Position(model.BoneAbsolute(hips));
    const glm::vec3 l = Position(model.BoneAbsolute(left));
    const glm::vec3 r = Position(model.BoneAbsolute(right));
    // The robot's bounds include a raised antenna: its hips sit about a quarter of the way up.
    EXPECT_GT(hip.y - robot->boundsMin.y, 0.15f * height) << "t=" << model.CurrentTime();
    EXPECT_LT(hip.y - robot->boundsMin.y, 0.6f * height) << "t=" << model.CurrentTime();
    lowestHip = std::min(lowestHip, hip.y);
    highestHip = std::max(highestHip, hip.y);
    EXPECT_LT(hip.y, Position(model.BoneAbsolute(head)).y);
    EXPECT_LT(std::min(l.y, r.y) - robot->boundsMin.y, 0.2f * height);  // a foot near the ground
    EXPECT_LT(std::max(l.y, r.y), hip.y);
    (l.y < r.y ? leftLower : rightLower)++;
    glm::vec3 gap = l - r;
    gap.y = 0.0f;
    if (s == 0) firstGap = gap;
    const float lead = glm::dot(gap, glm::normalize(firstGap + glm::vec3(1e-6f)));
    maxLead = std::max(maxLead, lead);
    minLead = std::min(minLead, lead);
  }
  EXPECT_LT(highestHip - lowestHip, 0.1f * height);  // the hips bob, they do not jump
  EXPECT_GT(leftLower, samples / 6);
  EXPECT_GT(rightLower, samples / 6);
  EXPECT_GT(maxLead, 0.05f * height);   // the left foot leads...
  EXPECT_LT(minLead, -0.05f * height);  // ...and then the right one

  const int32_t feet[] = {left, right};
  const float speed =
      engine::FootContactSpeed(model.Rig(), model.CurrentClip(), feet, 2, glm::vec3(0, 1, 0));
  EXPECT_GT(speed, 0.1f * height);  // a walk covers between a tenth and two heights a second
  EXPECT_LT(speed, 2.0f * height);
  // Running covers more ground than walking; idling covers none.
  const float running =
      engine::EstimateGroundSpeed(model.Rig(), model.ClipIndex("Robot_Running"), hips, feet, 2);
  const float idle =
      engine::EstimateGroundSpeed(model.Rig(), model.ClipIndex("Robot_Idle"), hips, feet, 2);
  EXPECT_GT(running, speed);
  EXPECT_LT(idle, 0.05f * height);
}

TEST(AnimationRealFiles, RobotLoopSeamAndSkinnedVerticesArePlausible) {
  LOAD_OR_SKIP(robot, "robot.glb");
  engine::AnimatedModel model(nullptr);
  model.Load(robot);
  ASSERT_TRUE(model.Play("Robot_Walking", true));
  const float duration = model.ClipData(model.CurrentClip())->duration;
  const float height = Height(*robot);
  model.Seek(duration - 1e-3f);
  model.UpdateAnimation();
  const std::vector<glm::mat4> beforeSeam = model.BonesAbsolute();
  model.Seek(duration + 1e-3f);  // wraps to just after the start
  model.UpdateAnimation();
  for (size_t bone = 0; bone < model.BoneCount(); ++bone) {
    EXPECT_LT(glm::length(Position(beforeSeam[bone]) - Position(model.BonesAbsolute()[bone])),
              0.02f * height)
        << robot->skeleton.BoneNames()[bone];
  }

  std::vector<glm::vec3> positions(robot->vertices.size());
  const glm::vec3 size = robot->boundsMax - robot->boundsMin;
  for (float t : {0.0f, 0.3f * duration, 0.7f * duration}) {
    model.Seek(t);
    model.UpdateAnimation();
    engine::SkinVertices(robot->vertices.data(), robot->vertices.size(),
                         model.BonesAnimation().data(), model.BoneCount(), positions.data(),
                         nullptr);
    glm::vec3 low(1e9f), high(-1e9f);
    for (const glm::vec3& p : positions) {
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
      low = glm::min(low, p);
      high = glm::max(high, p);
    }
    // The walking mesh stays about as tall as the bind pose and near it.
    EXPECT_GT(high.y - low.y, 0.8f * size.y) << "t=" << t;
    EXPECT_LT(high.y - low.y, 1.2f * size.y) << "t=" << t;
    EXPECT_LT(glm::length(low - robot->boundsMin), 0.5f * glm::length(size));
    EXPECT_LT(glm::length(high - robot->boundsMax), 0.5f * glm::length(size));
  }
}

TEST(AnimationRealFiles, RobotSamplersAgreeAtKeyTimes) {
  LOAD_OR_SKIP(robot, "robot.glb");
  engine::AnimatedModel reference(nullptr), interpolating(nullptr);
  reference.Load(robot);
  interpolating.Load(robot);
  reference.SetSampler(engine::SamplerKind::kReference);
  const int clip = reference.ClipIndex("Robot_Walking");
  ASSERT_GE(clip, 0);
  reference.Play(clip, false);
  interpolating.Play(clip, false);
  const std::vector<engine::Keyframe>& keys = robot->skeleton.Animations()[clip].keyframes;
  ASSERT_FALSE(keys.empty());
  const float height = Height(*robot);
  for (size_t k = 0; k < keys.size(); k += std::max<size_t>(1, keys.size() / 12)) {
    reference.Seek(keys[k].time);
    interpolating.Seek(keys[k].time);
    reference.UpdateAnimation();
    interpolating.UpdateAnimation();
    for (size_t bone = 0; bone < reference.BoneCount(); ++bone) {
      EXPECT_LT(glm::length(Position(reference.BonesAbsolute()[bone]) -
                            Position(interpolating.BonesAbsolute()[bone])),
                1e-3f * height)
          << "t=" << keys[k].time << " " << robot->skeleton.BoneNames()[bone];
    }
  }
}

TEST(AnimationRealFiles, GreenmanHatFollowsTheHead) {
  LOAD_OR_SKIP(greenman, "greenman.glb");
  LOAD_OR_SKIP(hat, "greenman_hat.glb");
  engine::AnimatedModel model(nullptr);
  model.Load(greenman);
  // The greenman props are modelled in their socket bone's frame, so the offset is identity.
  const engine::BoneAttachment attachment =
      engine::AttachToBone(model, "socket_hat", glm::mat4(1.0f));
  ASSERT_GE(attachment.bone, 0);
  const int hips = model.BoneIndex("body_low");
  ASSERT_GE(hips, 0);
  const float height = Height(*greenman);
  const glm::vec3 hatCentre = 0.5f * (hat->boundsMin + hat->boundsMax);
  const glm::vec3 hatTop(hatCentre.x, hat->boundsMax.y, hatCentre.z);

  // At the bind pose the hat crowns the character: its top near the top of the body.
  glm::vec3 top = glm::vec3(attachment.World(model, glm::mat4(1.0f)) * glm::vec4(hatTop, 1.0f));
  EXPECT_NEAR(top.y, greenman->boundsMax.y, 0.1f * height);
  EXPECT_LT(std::fabs(top.x), 0.1f * height);

  ASSERT_TRUE(model.Play("2_move"));
  const float duration = model.ClipData(model.CurrentClip())->duration;
  const glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(3, 0, 1));
  float lowest = 1e9f, highest = -1e9f;
  for (int s = 0; s < 16; ++s) {
    model.Seek(duration * s / 16.0f);
    model.UpdateAnimation();
    const glm::vec3 placed = glm::vec3(attachment.World(model, world) * glm::vec4(hatCentre, 1.0f));
    const glm::vec3 body = glm::vec3(world * model.BoneAbsolute(hips)[3]);
    EXPECT_GT(placed.y, body.y + 0.4f * height) << "t=" << model.CurrentTime();
    EXPECT_LT(glm::length(glm::vec2(placed.x - body.x, placed.z - body.z)), 0.5f * height);
    lowest = std::min(lowest, placed.y);
    highest = std::max(highest, placed.y);
  }
  EXPECT_GT(highest - lowest, 0.005f * height) << "the hat never moved during 2_move";
}

TEST(AnimationRealFiles, LoadByNameThroughTheContentManager) {
  const std::filesystem::path source = std::filesystem::path(WALKER_SHARED_ASSETS) / "greenman.glb";
  if (!std::filesystem::exists(source)) GTEST_SKIP() << source << " not found";
  const std::filesystem::path root =
      std::filesystem::temp_directory_path() / "walker_animation_content_test";
  std::filesystem::create_directories(root / "chars");
  pipeline::BuildModelFile(source.string(), (root / "chars" / "greenman.model").string());

  engine::ContentManager content(root.string());
  engine::AnimatedModel model(nullptr);
  model.Load(content, "chars/greenman");
  EXPECT_EQ(model.ClipCount(), 4);
  EXPECT_GE(model.BoneIndex("socket_hat"), 0);
  ASSERT_TRUE(model.Play("1_idle"));
  // The same cached instance backs a second character.
  engine::AnimatedModel second(nullptr);
  second.Load(content, "chars/greenman.model");
  EXPECT_EQ(second.Model(), model.Model());
  EXPECT_THROW(second.Load(content, "chars/nobody"), engine::ContentError);
  // Without a Game there is no content service to ask.
  EXPECT_THROW(second.Load(std::string("chars/greenman")), std::logic_error);
  std::filesystem::remove_all(root);
}

}  // namespace

#else
TEST(AnimationRealFiles, NeedsThePipeline) {
  GTEST_SKIP() << "the content pipeline (tools/pipeline) is not in this build";
}
#endif
