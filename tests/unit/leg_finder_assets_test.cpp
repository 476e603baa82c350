// Leg finding and foot IK on real skeletons: the project's hero, and the models in
// ../shared/assets (skipped with a message when that folder is absent).

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/animated_model.h"
#include "engine/animation/foot_ik.h"
#include "engine/animation/leg_finder.h"
#include "engine/content/content_manager.h"
#include "tools/pipeline/pipeline.h"

namespace {

// In the bones' own chain, the space of the update's matrices.
glm::vec3 BindPosition(const engine::AnimatedModelData& skeleton, int bone) {
  glm::mat4 absolute(1.0f);
  for (int b = bone; b >= 0; b = skeleton.BonesParent()[b]) {
    absolute = skeleton.BonesBindPose()[b].ToMatrix() * absolute;
  }
  return glm::vec3(absolute[3]);
}

// Each leg hangs down: thigh above shin above foot, and the two legs are different bones.
void ExpectLegsHangDown(const engine::AnimatedModelData& skeleton, const engine::LegSet& legs,
                        const std::string& name) {
  ASSERT_TRUE(legs.Found()) << name;
  for (const engine::LegChain& leg : legs.legs) {
    const float thigh = BindPosition(skeleton, leg.thigh).y;
    const float shin = BindPosition(skeleton, leg.shin).y;
    const float foot = BindPosition(skeleton, leg.foot).y;
    EXPECT_GT(thigh, shin) << name << ": " << engine::DescribeLegs(skeleton, legs);
    EXPECT_GT(shin, foot) << name << ": " << engine::DescribeLegs(skeleton, legs);
  }
  EXPECT_NE(legs.legs[0].foot, legs.legs[1].foot) << name;
}

// Ground 10 cm higher on foot 0's side of the midline between the feet.
class RaisedSide : public engine::GroundQuery {
 public:
  RaisedSide(float middle, float side) : middle_(middle), side_(side) {}
  engine::GroundSample Below(const glm::vec3& point, float) const override {
    return {true, (point.x - middle_) * side_ > 0.0f ? 0.1f : 0.0f, glm::vec3(0, 1, 0)};
  }

 private:
  float middle_, side_;
};

// Stands the model 1.8 m tall on the ground at 0 and raises foot 0's ground by 10 cm: that ankle
// goes up by 10 cm and the other stays, in the same update.
void ExpectFootRaised(std::shared_ptr<const engine::ModelData> data, const engine::LegSet& legs,
                      const std::string& name) {
  const float height = data->boundsMax.y - data->boundsMin.y;
  ASSERT_GT(height, 0.0f) << name;
  const float scale = 1.8f / height;
  const glm::mat4 world =
      glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0, -data->boundsMin.y * scale, 0)),
                 glm::vec3(scale));
  engine::AnimatedModel model(nullptr);
  model.Load(data);
  const glm::vec3 ankles[2] = {glm::vec3(world * model.BoneAbsolute(legs.legs[0].foot)[3]),
                               glm::vec3(world * model.BoneAbsolute(legs.legs[1].foot)[3])};
  const float middle = 0.5f * (ankles[0].x + ankles[1].x);
  ASSERT_GT(std::abs(ankles[0].x - middle), 0.01f) << name << ": the feet share an x";
  const RaisedSide ground(middle, ankles[0].x > middle ? 1.0f : -1.0f);
  engine::FootIk ik;
  ASSERT_TRUE(ik.Bind(data->skeleton, legs, data->boundsMin.y));
  ik.SetGround(&ground);
  ik.SetWorld(world);
  model.SetPoseSolver(&ik);
  model.UpdateAnimation();
  EXPECT_NEAR(ik.Foot(0).ankle.y, ankles[0].y + 0.1f, 2e-3f) << name;
  EXPECT_NEAR(ik.Foot(1).ankle.y, ankles[1].y, 2e-3f) << name;
  EXPECT_NEAR(ik.Foot(0).ground, 0.1f, 1e-6f) << name;
}

TEST(LegFinderAssets, HeroLegsByName) {
  const std::string file = std::string(WALKER_CONTENT_DIR) + "/hero.model";
  if (!std::filesystem::exists(file))
    GTEST_SKIP() << "the default hero was not built (" << file << ")";
  engine::ContentManager content(WALKER_CONTENT_DIR);
  const auto hero = content.Load<engine::ModelData>("hero");
  const engine::LegSet legs = engine::FindLegs(hero->skeleton);
  ExpectLegsHangDown(hero->skeleton, legs, "hero");
  EXPECT_EQ(legs.method, "names");
  EXPECT_EQ(hero->skeleton.BoneNames()[legs.legs[0].thigh], "upper_leg_l");
  EXPECT_EQ(hero->skeleton.BoneNames()[legs.legs[0].shin], "lower_leg_l");
  EXPECT_EQ(hero->skeleton.BoneNames()[legs.legs[0].foot], "foot_l");  // not toes_l
  EXPECT_EQ(hero->skeleton.BoneNames()[legs.legs[1].foot], "foot_r");
  EXPECT_EQ(hero->skeleton.BoneNames()[legs.pelvis], "hips");
  // By shape alone the same joints come out, toes aside.
  const engine::LegSet shape = engine::FindLegsByShape(hero->skeleton);
  ExpectLegsHangDown(hero->skeleton, shape, "hero by shape");
  ExpectFootRaised(hero, legs, "hero");
}

struct AssetCase {
  const char* file;
  bool legs;  // whether the model has legs foot IK can drive
};

// robot.glb is an IK rig: its feet hang from the root, not below the shins, so no chain holds
// thigh, shin and foot; greenman.glb's legs are two bones (hip, leg) without a foot. Both must
// come out as no legs (the game then plays them without IK), whatever their names suggest.
const AssetCase kAssets[] = {
    {"robot.glb", false},
    {"girl.glb", true},
    {"greenman.glb", false},
    {"rigged_figure.glb", true},
};

class SharedAssetLegs : public ::testing::TestWithParam<AssetCase> {};

TEST_P(SharedAssetLegs, FoundAndPlacedOrNone) {
  const AssetCase& asset = GetParam();
  const std::filesystem::path path = std::filesystem::path(WALKER_SHARED_ASSETS) / asset.file;
  if (!std::filesystem::exists(path)) {
    GTEST_SKIP() << asset.file << " not found in " << WALKER_SHARED_ASSETS
                 << " (the shared test assets are not part of the project)";
  }
  const auto data =
      std::make_shared<const engine::ModelData>(pipeline::CompileModel(path.string()));
  const engine::LegSet legs = engine::FindLegs(data->skeleton);
  std::printf("%s: %s\n", asset.file, engine::DescribeLegs(data->skeleton, legs).c_str());
  if (!asset.legs) {
    EXPECT_FALSE(legs.Found()) << engine::DescribeLegs(data->skeleton, legs);
    engine::FootIk ik;
    EXPECT_FALSE(ik.Bind(data->skeleton, legs, data->boundsMin.y));
    return;
  }
  ExpectLegsHangDown(data->skeleton, legs, asset.file);
  ExpectFootRaised(data, legs, asset.file);
}

INSTANTIATE_TEST_SUITE_P(Assets, SharedAssetLegs, ::testing::ValuesIn(kAssets),
                         [](const auto& info) {
                           std::string name = info.param.file;
                           return name.substr(0, name.find('.'));
                         });

}  // namespace
