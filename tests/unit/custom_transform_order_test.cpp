// The custom bone matrix is applied in the bone's own frame here (local = key * custom), where the
// chapter's row-vector `Transform * bonesTransform` applies it in the parent's frame
// (local = custom * key in column form). docs/guide.md (section 14) and docs/animation.md give a
// worked example; this checks its numbers on a real AnimatedModel, and the guide's recipe for the
// chapter's effect (pass K^-1 C K).

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/animated_model.h"

namespace {

// A root at the origin, a bone whose joint is one unit above it (K = translate(0, 1, 0)), and a
// child joint at (0, 1, 0) in that bone's frame.
std::shared_ptr<engine::ModelData> Chain() {
  auto model = std::make_shared<engine::ModelData>();
  engine::RawAnimatedModel s;
  s.boneNames = {"root", "bone", "child"};
  s.bonesParent = {engine::kNoParent, 0, 1};
  engine::BoneTransform up;
  up.translation = glm::vec3(0, 1, 0);
  s.bonesBindPose = {engine::BoneTransform(), up, up};
  for (float y : {0.0f, 1.0f, 2.0f}) {
    s.bonesInverseBindPose.push_back(glm::translate(glm::mat4(1.0f), glm::vec3(0, -y, 0)));
  }
  model->skeleton = engine::AnimatedModelData::Build(std::move(s), "chain");
  return model;
}

void ExpectAt(const glm::mat4& m, const glm::vec3& want) {
  EXPECT_NEAR(m[3].x, want.x, 1e-5f);
  EXPECT_NEAR(m[3].y, want.y, 1e-5f);
  EXPECT_NEAR(m[3].z, want.z, 1e-5f);
}

TEST(CustomTransformOrder, ThisProjectTurnsTheBoneAboutItsOwnJoint) {
  const glm::mat4 key = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0));
  const glm::mat4 custom = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 0, 1));
  engine::AnimatedModel model(nullptr);
  model.Load(Chain());
  model.SetBoneTransform(1, custom);
  model.UpdateAnimation();
  ExpectAt(model.BoneAbsolute(1), {0, 1, 0});   // the guide's "here" row: the joint stays put
  ExpectAt(model.BoneAbsolute(2), {-1, 1, 0});  // and the child swings about it

  // The chapter's order, C K, carries the joint itself round the parent's joint.
  const glm::mat4 chapter = custom * key;
  ExpectAt(chapter, {-1, 0, 0});
  ExpectAt(chapter * key, {-2, 0, 0});

  // Passing K^-1 C K here reproduces the chapter's pose.
  model.SetBoneTransform(1, glm::inverse(key) * custom * key);
  model.UpdateAnimation();
  ExpectAt(model.BoneAbsolute(1), {-1, 0, 0});
  ExpectAt(model.BoneAbsolute(2), {-2, 0, 0});
}

}  // namespace
