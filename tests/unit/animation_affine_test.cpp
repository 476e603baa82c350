// The 3x4 affine pass against the 4x4 jobs it replaces: TRS to matrix, products, and the whole
// pose-to-palette pass with custom transforms and a parent matrix, on random skeletons; and the
// AnimatedModel's 4x4 forms built on demand from it.

#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/affine_transform.h"
#include "engine/animation/animated_model.h"
#include "engine/animation/pose.h"
#include "unit/animation_rig.h"

namespace {

engine::BoneTransform RandomPose(std::mt19937& random) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  engine::BoneTransform pose;
  pose.translation = glm::vec3(unit(random), unit(random), unit(random));
  const glm::quat q =
      glm::normalize(glm::quat(unit(random), unit(random), unit(random), unit(random)));
  pose.rotation = glm::vec4(q.x, q.y, q.z, q.w);
  pose.scale =
      glm::vec3(1.0f + 0.5f * unit(random), 1.0f + 0.5f * unit(random), 1.0f + 0.5f * unit(random));
  return pose;
}

TEST(AffineTransform, TrsMatchesToMatrix) {
  std::mt19937 random(7);
  for (int i = 0; i < 100; ++i) {
    const engine::BoneTransform pose = RandomPose(random);
    EXPECT_LT(rig::MaxDifference(engine::ToMat4(engine::ToAffine(pose)), pose.ToMatrix()), 1e-6f);
  }
}

TEST(AffineTransform, ProductMatches4x4) {
  std::mt19937 random(11);
  for (int i = 0; i < 100; ++i) {
    const glm::mat4 a = RandomPose(random).ToMatrix(), b = RandomPose(random).ToMatrix();
    const engine::AffineTransform product = engine::ToAffine(a) * engine::ToAffine(b);
    EXPECT_LT(rig::MaxDifference(engine::ToMat4(product), a * b), 1e-5f);
    engine::AffineTransform aliased = engine::ToAffine(a);
    engine::Multiply(aliased, engine::ToAffine(b), &aliased);  // out aliases a
    EXPECT_EQ(engine::ToMat4(aliased), engine::ToMat4(product));
  }
  // The stored rows are the shaders' rows: row r is (m[0][r], m[1][r], m[2][r], m[3][r]).
  const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(5, 6, 7)) *
                      glm::rotate(glm::mat4(1.0f), 0.3f, glm::vec3(0, 0, 1));
  const engine::AffineTransform rows = engine::ToAffine(m);
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(rows.rows[r], glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]));
  }
}

TEST(AffineTransform, PoseToPaletteMatchesTheFourByFourJobs) {
  std::mt19937 random(3);
  const size_t count = 60;
  std::vector<int32_t> parents(count);
  std::vector<engine::BoneTransform> pose(count);
  std::vector<glm::mat4> custom(count), inverseBind(count);
  std::vector<engine::AffineTransform> customAffine(count), inverseBindAffine(count);
  for (size_t i = 0; i < count; ++i) {
    parents[i] = i == 0 || i == 7 ? engine::kNoParent : int32_t(random() % i);
    pose[i] = RandomPose(random);
    custom[i] = i % 3 == 0 ? RandomPose(random).ToMatrix() : glm::mat4(1.0f);
    inverseBind[i] = glm::inverse(RandomPose(random).ToMatrix());
    customAffine[i] = engine::ToAffine(custom[i]);
    inverseBindAffine[i] = engine::ToAffine(inverseBind[i]);
  }
  const glm::mat4 parent = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)) *
                           glm::rotate(glm::mat4(1.0f), 1.0f, glm::vec3(0, 1, 0));

  std::vector<glm::mat4> local(count), absolute(count), palette(count);
  engine::PoseToMatrices(pose.data(), custom.data(), count, local.data());
  engine::LocalToAbsolute(parents.data(), local.data(), count, parent, absolute.data());
  engine::ComputePalette(absolute.data(), inverseBind.data(), count, palette.data());

  std::vector<engine::AffineTransform> absoluteAffine(count), paletteAffine(count);
  engine::PoseToPalette(pose.data(), customAffine.data(), parents.data(), engine::ToAffine(parent),
                        inverseBindAffine.data(), count, absoluteAffine.data(),
                        paletteAffine.data());
  for (size_t i = 0; i < count; ++i) {
    // Chains of random scales up to 1.5 grow large; compare relative to the matrix's size.
    const float size = 1.0f + rig::MaxDifference(absolute[i], glm::mat4(0.0f));
    EXPECT_LT(rig::MaxDifference(engine::ToMat4(absoluteAffine[i]), absolute[i]), 1e-5f * size)
        << i;
    const float paletteSize = 1.0f + rig::MaxDifference(palette[i], glm::mat4(0.0f));
    EXPECT_LT(rig::MaxDifference(engine::ToMat4(paletteAffine[i]), palette[i]), 1e-5f * paletteSize)
        << i;
  }

  // From local matrices: the same pass.
  std::vector<engine::AffineTransform> localAffine(count), absolute2(count), palette2(count);
  for (size_t i = 0; i < count; ++i) localAffine[i] = engine::ToAffine(local[i]);
  engine::LocalToPalette(localAffine.data(), parents.data(), engine::ToAffine(parent),
                         inverseBindAffine.data(), count, absolute2.data(), palette2.data());
  for (size_t i = 0; i < count; ++i) {
    const float size = 1.0f + rig::MaxDifference(palette[i], glm::mat4(0.0f));
    EXPECT_LT(rig::MaxDifference(engine::ToMat4(palette2[i]), palette[i]), 1e-5f * size) << i;
  }
}

TEST(AffineTransform, AnimatedModelBuildsItsFourByFourFormsOnDemand) {
  engine::AnimatedModel model(nullptr);
  model.Load(rig::ArmModel());
  ASSERT_TRUE(model.Play(1));
  model.SetParent(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 2)));
  for (float time : {0.25f, 0.75f}) {
    model.Seek(time);
    model.UpdateAnimation();
    const std::vector<glm::mat4>& absolute = model.BonesAbsolute();
    const std::vector<glm::mat4>& palette = model.BonesAnimation();
    const std::vector<glm::mat4>& local = model.Bones();
    ASSERT_EQ(absolute.size(), model.BoneCount());
    for (size_t i = 0; i < model.BoneCount(); ++i) {
      EXPECT_EQ(absolute[i], engine::ToMat4(model.AffineAbsolute()[i]));
      EXPECT_EQ(palette[i], engine::ToMat4(model.AffinePalette()[i]));
      EXPECT_EQ(model.BoneAbsolute(int(i)), absolute[i]);
      const int32_t parent = model.Model()->skeleton.BonesParent()[i];
      const glm::mat4 base = parent < 0 ? model.Parent() : absolute[size_t(parent)];
      EXPECT_LT(rig::MaxDifference(base * local[i], absolute[i]), 1e-5f);
    }
  }
}

}  // namespace
