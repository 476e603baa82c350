// Foot IK: the two-bone solver on hand-made legs, and FootIk placing a hand-made skeleton's feet
// on steps inside the AnimatedModel's update.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/animated_model.h"
#include "engine/animation/foot_ik.h"
#include "engine/animation/leg_finder.h"
#include "engine/animation/two_bone_ik.h"
#include "unit/animation_rig.h"

namespace {

bool Finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool Finite(const glm::quat& q) {
  return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}

// Applies the solver's rotations to the joints as a caller does: upper about the root, then lower
// about where the middle joint went.
void Apply(const engine::TwoBoneIkResult& ik, const glm::vec3& root, glm::vec3* middle,
           glm::vec3* end) {
  const glm::vec3 newMiddle = root + ik.upper * (*middle - root);
  const glm::vec3 endAfterUpper = root + ik.upper * (*end - root);
  *middle = newMiddle;
  *end = newMiddle + ik.lower * (endAfterUpper - newMiddle);
}

const glm::vec3 kHip(0.1f, 0.95f, 0.0f), kKnee(0.1f, 0.5f, 0.05f), kAnkle(0.1f, 0.08f, 0.0f);
const glm::vec3 kForward(0.0f, 0.0f, 1.0f);

TEST(TwoBoneIk, ReachableTargetIsHitWithinAMillimetre) {
  const glm::vec3 targets[] = {
      {0.1f, 0.25f, 0.0f}, {0.25f, 0.3f, 0.2f}, {0.0f, 0.6f, 0.3f}, {0.1f, 0.6f, -0.2f}};
  for (const glm::vec3& target : targets) {
    const engine::TwoBoneIkResult ik =
        engine::SolveTwoBoneIk(kHip, kKnee, kAnkle, target, kForward);
    glm::vec3 middle = kKnee, end = kAnkle;
    Apply(ik, kHip, &middle, &end);
    EXPECT_TRUE(ik.reached);
    EXPECT_LT(glm::length(end - target), 1e-3f) << target.x << "," << target.y << "," << target.z;
    EXPECT_LT(glm::length(ik.end - end), 1e-4f);
    EXPECT_LT(glm::length(ik.middle - middle), 1e-4f);
    // The bones keep their lengths.
    EXPECT_NEAR(glm::length(middle - kHip), glm::length(kKnee - kHip), 1e-4f);
    EXPECT_NEAR(glm::length(end - middle), glm::length(kAnkle - kKnee), 1e-4f);
  }
}

TEST(TwoBoneIk, KneeStaysInThePlaneOfHipTargetAndCurrentKnee) {
  const glm::vec3 target(0.18f, 0.3f, 0.1f);
  const engine::TwoBoneIkResult ik = engine::SolveTwoBoneIk(kHip, kKnee, kAnkle, target, kForward);
  const glm::vec3 normal = glm::normalize(glm::cross(target - kHip, kKnee - kHip));
  EXPECT_LT(std::abs(glm::dot(ik.middle - kHip, normal)), 1e-4f);
  // On the same side as before: a knee bent forward stays forward of the hip-target line.
  const glm::vec3 line = glm::normalize(target - kHip);
  const glm::vec3 before = (kKnee - kHip) - glm::dot(kKnee - kHip, line) * line;
  const glm::vec3 after = (ik.middle - kHip) - glm::dot(ik.middle - kHip, line) * line;
  EXPECT_GT(glm::dot(before, after), 0.0f);
}

TEST(TwoBoneIk, StraightLegBendsTowardThePole) {
  const glm::vec3 knee(0.1f, 0.5f, 0.0f);  // hip, knee and ankle in one line
  const engine::TwoBoneIkResult ik =
      engine::SolveTwoBoneIk(kHip, knee, kAnkle, glm::vec3(0.1f, 0.3f, 0.0f), kForward);
  EXPECT_TRUE(ik.reached);
  EXPECT_GT(ik.middle.z, 0.05f);  // forward, toward the pole
}

TEST(TwoBoneIk, UnreachableTargetStraightensTheLegWithoutNaN) {
  const float length = glm::length(kKnee - kHip) + glm::length(kAnkle - kKnee);
  const glm::vec3 targets[] = {{0.1f, -2.0f, 0.0f}, {3.0f, 0.95f, 0.0f}, {0.1f, 0.95f, 40.0f}};
  for (const glm::vec3& target : targets) {
    const engine::TwoBoneIkResult ik =
        engine::SolveTwoBoneIk(kHip, kKnee, kAnkle, target, kForward);
    ASSERT_TRUE(Finite(ik.upper) && Finite(ik.lower) && Finite(ik.middle) && Finite(ik.end));
    EXPECT_FALSE(ik.reached);
    const glm::vec3 direction = glm::normalize(target - kHip);
    // Straight: the knee on the line to the target, the ankle at full length along it.
    EXPECT_LT(glm::length(ik.end - (kHip + length * direction)), 1e-4f);
    EXPECT_LT(glm::length(glm::cross(ik.middle - kHip, direction)), 1e-4f);
  }
  // Too close: folded as far as the bones allow, still finite.
  const engine::TwoBoneIkResult folded =
      engine::SolveTwoBoneIk(kHip, kKnee, kAnkle, kHip + glm::vec3(0.0f, -0.01f, 0.0f), kForward);
  EXPECT_TRUE(Finite(folded.middle) && Finite(folded.end));
  EXPECT_NEAR(glm::length(folded.end - kHip),
              std::abs(glm::length(kKnee - kHip) - glm::length(kAnkle - kKnee)), 1e-4f);
}

TEST(TwoBoneIk, ZeroLengthBonesAndBadTargetsGiveFiniteResults) {
  const glm::vec3 target(0.2f, 0.4f, 0.1f);
  struct Case {
    glm::vec3 middle, end;
  };
  const Case cases[] = {
      {kHip, kAnkle},  // upper bone of zero length: only the lower one turns
      {kKnee, kKnee},  // lower bone of zero length
      {kHip, kHip},    // both
  };
  for (const Case& c : cases) {
    const engine::TwoBoneIkResult ik =
        engine::SolveTwoBoneIk(kHip, c.middle, c.end, target, kForward);
    ASSERT_TRUE(Finite(ik.upper) && Finite(ik.lower) && Finite(ik.middle) && Finite(ik.end));
    glm::vec3 middle = c.middle, end = c.end;
    Apply(ik, kHip, &middle, &end);
    EXPECT_LT(glm::length(end - ik.end), 1e-4f);
  }
  // Upper zero: the lower bone alone points at the target.
  const engine::TwoBoneIkResult lowerOnly =
      engine::SolveTwoBoneIk(kHip, kHip, kAnkle, target, kForward);
  EXPECT_LT(glm::length(glm::normalize(lowerOnly.end - kHip) - glm::normalize(target - kHip)),
            1e-4f);
  // A target on the hip, and a NaN target.
  for (const glm::vec3& bad : {kHip, glm::vec3(NAN, 0.0f, 0.0f), glm::vec3(INFINITY)}) {
    const engine::TwoBoneIkResult ik = engine::SolveTwoBoneIk(kHip, kKnee, kAnkle, bad, kForward);
    EXPECT_TRUE(Finite(ik.upper) && Finite(ik.lower) && Finite(ik.middle) && Finite(ik.end));
  }
}

TEST(TwoBoneIk, RotationBetweenHandlesOppositeAndZero) {
  const glm::quat half = engine::RotationBetween(glm::vec3(0, 1, 0), glm::vec3(0, -1, 0));
  EXPECT_LT(glm::length(half * glm::vec3(0, 1, 0) - glm::vec3(0, -1, 0)), 1e-5f);
  const glm::quat none = engine::RotationBetween(glm::vec3(0.0f), glm::vec3(1, 0, 0));
  EXPECT_FLOAT_EQ(none.w, 1.0f);
}

// Two steps: ground at `left` for x > 0 and at `right` for x <= 0, flat.
class StepGround : public engine::GroundQuery {
 public:
  StepGround(float left, float right) : left_(left), right_(right) {}
  engine::GroundSample Below(const glm::vec3& point, float maxDrop) const override {
    const float height = point.x > 0.0f ? left_ : right_;
    engine::GroundSample sample;
    sample.hit = height <= point.y && height >= point.y - maxDrop;
    sample.height = height;
    return sample;
  }
  mutable int calls = 0;

 private:
  float left_, right_;
};

glm::vec3 Joint(const engine::AnimatedModel& model, const char* name) {
  return glm::vec3(model.BoneAbsolute(model.BoneIndex(name))[3]);
}

TEST(FootIk, FeetLandOnBothStepsInsideTheSameUpdate) {
  auto data = rig::LegsModel();
  engine::AnimatedModel model(nullptr);
  model.Load(data);
  const engine::LegSet legs = engine::FindLegs(data->skeleton);
  ASSERT_TRUE(legs.Found());
  engine::FootIk ik;
  ASSERT_TRUE(ik.Bind(data->skeleton, legs, 0.0f));
  const StepGround ground(0.2f, 0.0f);  // the left foot over a 20 cm step
  ik.SetGround(&ground);
  model.SetPoseSolver(&ik);
  const glm::vec3 ankleBefore = Joint(model, "foot_l");
  model.UpdateAnimation();
  // The left ankle is raised by the step, the right one stays, in this very update.
  EXPECT_NEAR(Joint(model, "foot_l").y, ankleBefore.y + 0.2f, 1e-3f);
  EXPECT_NEAR(Joint(model, "foot_r").y, ankleBefore.y, 1e-3f);
  EXPECT_NEAR(Joint(model, "foot_l").x, ankleBefore.x, 1e-3f);
  EXPECT_NEAR(ik.Foot(0).sole.y, 0.2f, 1e-3f);
  EXPECT_NEAR(ik.Foot(0).ground, 0.2f, 1e-6f);
  EXPECT_FLOAT_EQ(ik.PelvisOffset(), 0.0f);
  // The palette agrees with the corrected matrices: palette = absolute * inverse bind.
  const int foot = model.BoneIndex("foot_l");
  const glm::mat4 palette = model.BonesAnimation()[foot];
  EXPECT_LT(rig::MaxDifference(
                palette, model.BoneAbsolute(foot) * data->skeleton.BonesInverseBindPose()[foot]),
            1e-5f);
  // A second update starts from the animation again: the same result, no drift.
  model.UpdateAnimation();
  EXPECT_NEAR(Joint(model, "foot_l").y, ankleBefore.y + 0.2f, 1e-3f);
}

TEST(FootIk, ReferenceSamplerGetsTheSameFeet) {
  // The chapter's sampler bakes custom transforms into its local matrices; RefreshSubtree samples
  // again there, and the result is the interpolating path's.
  auto data = rig::LegsModel();
  glm::vec3 ankles[2][2];
  for (engine::SamplerKind kind :
       {engine::SamplerKind::kInterpolating, engine::SamplerKind::kReference}) {
    engine::AnimatedModel model(nullptr);
    model.Load(data);
    model.SetSampler(kind);
    engine::FootIk ik;
    ASSERT_TRUE(ik.Bind(data->skeleton, engine::FindLegs(data->skeleton), 0.0f));
    const StepGround ground(0.2f, -0.1f);
    ik.SetGround(&ground);
    model.SetPoseSolver(&ik);
    model.UpdateAnimation();
    const int k = kind == engine::SamplerKind::kReference;
    ankles[k][0] = Joint(model, "foot_l");
    ankles[k][1] = Joint(model, "foot_r");
  }
  for (int leg = 0; leg < 2; ++leg) {
    EXPECT_LT(glm::length(ankles[0][leg] - ankles[1][leg]), 1e-4f) << leg;
  }
  EXPECT_NEAR(ankles[1][0].y, 0.08f + 0.2f, 1e-3f);
  EXPECT_NEAR(ankles[1][1].y, 0.08f - 0.1f, 1e-3f);
}

TEST(FootIk, PelvisGoesDownSoTheLowerFootReaches) {
  auto data = rig::LegsModel();
  engine::AnimatedModel model(nullptr);
  model.Load(data);
  const glm::vec3 hipsBefore = Joint(model, "hips"), ankleBefore = Joint(model, "foot_r");
  engine::FootIk ik;
  ASSERT_TRUE(ik.Bind(data->skeleton, engine::FindLegs(data->skeleton), 0.0f));
  const StepGround ground(0.0f, -0.25f);  // the right foot over a 25 cm drop
  ik.SetGround(&ground);
  model.SetPoseSolver(&ik);
  model.UpdateAnimation();
  EXPECT_NEAR(ik.PelvisOffset(), -0.25f, 1e-5f);
  EXPECT_NEAR(Joint(model, "hips").y, hipsBefore.y - 0.25f, 1e-4f);
  EXPECT_NEAR(Joint(model, "spine").y, hipsBefore.y - 0.25f + 0.2f, 1e-4f);
  EXPECT_NEAR(Joint(model, "foot_r").y, ankleBefore.y - 0.25f, 1e-3f);
  EXPECT_NEAR(Joint(model, "foot_l").y, ankleBefore.y, 1e-3f);  // its knee bends instead
}

TEST(FootIk, WorldTransformAndSoleTurnWithinTheClamp) {
  auto data = rig::LegsModel();
  engine::AnimatedModel model(nullptr);
  model.Load(data);
  engine::FootIk ik;
  ASSERT_TRUE(ik.Bind(data->skeleton, engine::FindLegs(data->skeleton), 0.0f));
  // A ramp's normal tilted 45 degrees, over the whole ground at 0.1 m.
  class Slope : public engine::GroundQuery {
   public:
    engine::GroundSample Below(const glm::vec3&, float) const override {
      return {true, 0.1f, glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f))};
    }
  } slope;
  ik.SetGround(&slope);
  engine::FootIkSettings settings;
  settings.soleClamp = glm::radians(20.0f);
  ik.SetSettings(settings);
  // Placed in the world: 3 m along x, turned 90 degrees.
  const glm::mat4 world = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(3, 0, 0)),
                                      glm::radians(90.0f), glm::vec3(0, 1, 0));
  ik.SetWorld(world);
  model.SetPoseSolver(&ik);
  const glm::mat3 footBefore(model.BoneAbsolute(model.BoneIndex("foot_l")));
  model.UpdateAnimation();
  const int foot = model.BoneIndex("foot_l");
  EXPECT_NEAR((world * model.BoneAbsolute(foot))[3].y, 0.08f + 0.1f, 1e-3f);
  // The foot turned by the clamp (20 degrees), not the surface's 45.
  const glm::mat3 footAfter(model.BoneAbsolute(foot));
  const glm::vec3 upBefore = footBefore * glm::vec3(0, 1, 0),
                  upAfter = footAfter * glm::vec3(0, 1, 0);
  EXPECT_NEAR(glm::degrees(std::acos(glm::dot(glm::normalize(upBefore), glm::normalize(upAfter)))),
              20.0f, 0.5f);
}

TEST(FootIk, FlatGroundInAScaledWorldKeepsThePose) {
  // A model in centimetres drawn at a hundredth: up in the model and the ground's normal are the
  // same direction, which must not turn the sole about a zero axis (NaN).
  auto data = rig::LegsModel();
  engine::AnimatedModel model(nullptr);
  model.Load(data);
  const glm::mat4 world = glm::scale(glm::mat4(1.0f), glm::vec3(0.01f));
  std::vector<glm::vec3> before;
  for (int i = 0; i < static_cast<int>(model.BoneCount()); ++i) {
    before.push_back(glm::vec3(model.BoneAbsolute(i)[3]));
  }
  engine::FootIk ik;
  ASSERT_TRUE(ik.Bind(data->skeleton, engine::FindLegs(data->skeleton), 0.0f));
  const StepGround flat(0.0f, 0.0f);
  ik.SetGround(&flat);
  ik.SetWorld(world);
  model.SetPoseSolver(&ik);
  model.UpdateAnimation();
  for (int i = 0; i < static_cast<int>(model.BoneCount()); ++i) {
    const glm::vec3 after(model.BoneAbsolute(i)[3]);
    ASSERT_TRUE(Finite(after)) << i;
    EXPECT_LT(glm::length(after - before[i]), 1e-4f) << i;
  }
}

TEST(FootIk, WeightFadesWithSpeedAndWhenAirborne) {
  engine::FootIk ik;
  ik.SetWeight(1.0f);
  for (int i = 0; i < 100; ++i) ik.Advance(1.0f, true, 0.02f);
  EXPECT_FLOAT_EQ(ik.Weight(), 1.0f);  // walking: full
  ik.Advance(4.0f, true, 0.1f);
  EXPECT_NEAR(ik.Weight(), 0.6f, 1e-5f);  // fading at blendRate, not at once
  for (int i = 0; i < 100; ++i) ik.Advance(4.0f, true, 0.02f);
  EXPECT_FLOAT_EQ(ik.Weight(), 0.0f);  // running fast: none
  for (int i = 0; i < 100; ++i) ik.Advance(0.0f, false, 0.02f);
  EXPECT_FLOAT_EQ(ik.Weight(), 0.0f);  // airborne: none
  for (int i = 0; i < 100; ++i) ik.Advance(0.0f, true, 0.02f);
  ik.Advance(0.0f, false, 0.05f);
  EXPECT_NEAR(ik.Weight(), 0.2f, 1e-5f);  // out of a standing jump faster than in
  ik.SetEnabled(false);
  for (int i = 0; i < 100; ++i) ik.Advance(0.0f, true, 0.02f);
  EXPECT_FLOAT_EQ(ik.Weight(), 0.0f);  // --no-ik
}

TEST(FootIk, DisabledMeasuresButLeavesThePose) {
  auto data = rig::LegsModel();
  engine::AnimatedModel model(nullptr);
  model.Load(data);
  const glm::vec3 before = Joint(model, "foot_l");
  engine::FootIk ik;
  ASSERT_TRUE(ik.Bind(data->skeleton, engine::FindLegs(data->skeleton), 0.0f));
  const StepGround ground(0.2f, 0.0f);
  ik.SetGround(&ground);
  ik.SetEnabled(false);
  model.SetPoseSolver(&ik);
  model.UpdateAnimation();
  EXPECT_LT(glm::length(Joint(model, "foot_l") - before), 1e-6f);
  EXPECT_NEAR(ik.Foot(0).ground, 0.2f, 1e-6f);
  EXPECT_NEAR(ik.Foot(0).sole.y, 0.0f, 1e-5f);  // the sole sinks 20 cm into the step
}

TEST(LegFinder, FindsTheHandMadeLegsByNameThroughExtraBones) {
  auto data = rig::LegsModel();
  const engine::LegSet legs = engine::FindLegsByName(data->skeleton);
  ASSERT_TRUE(legs.Found());
  EXPECT_EQ(legs.method, "names");
  EXPECT_EQ(legs.pelvis, 0);
  EXPECT_EQ(legs.legs[0].thigh, 2);
  EXPECT_EQ(legs.legs[0].shin, 4);  // past thigh_twist_l
  EXPECT_EQ(legs.legs[0].foot, 5);
  EXPECT_EQ(legs.legs[1].thigh, 6);
  EXPECT_EQ(legs.legs[1].foot, 9);
}

TEST(LegFinder, RecognisesCommonNamingSchemes) {
  const std::vector<std::vector<std::string>> schemes = {
      {"Hips", "mixamorig:LeftUpLeg", "mixamorig:LeftLeg", "mixamorig:LeftFoot",
       "mixamorig:RightUpLeg", "mixamorig:RightLeg", "mixamorig:RightFoot"},
      {"Bip01 Pelvis", "Bip01 L Thigh", "Bip01 L Calf", "Bip01 L Foot", "Bip01 R Thigh",
       "Bip01 R Calf", "Bip01 R Foot"},
      {"pelvis", "Thigh.L", "Shin.L", "Foot.L", "Thigh.R", "Shin.R", "Foot.R"},
      {"root", "LeftHip", "LeftKnee", "LeftAnkle", "RightHip", "RightKnee", "RightAnkle"},
      {"hips", "upper_leg_l", "lower_leg_l", "foot_l", "UPPER_LEG_R", "LOWER_LEG_R", "FOOT_R"},
      {"Hips", "L_UpperLeg", "L_LowerLeg", "L_Foot", "R_UpperLeg", "R_LowerLeg", "R_Foot"},
  };
  for (const auto& names : schemes) {
    auto data = rig::LegsModel();
    engine::RawAnimatedModel raw = data->skeleton.ToRaw();
    // Keep the shape (hips, two legs of three), renamed: drop spine and the twist bones.
    raw.boneNames = {names[0], "spine",  names[1],  "extra_l", names[2],
                     names[3], names[4], "extra_r", names[5],  names[6]};
    const engine::AnimatedModelData s = engine::AnimatedModelData::Build(std::move(raw), "legs");
    const engine::LegSet legs = engine::FindLegsByName(s);
    ASSERT_TRUE(legs.Found()) << names[1];
    EXPECT_EQ(legs.legs[0].thigh, 2) << names[1];
    EXPECT_EQ(legs.legs[0].shin, 4) << names[2];
    EXPECT_EQ(legs.legs[0].foot, 5) << names[3];
    EXPECT_EQ(legs.legs[1].foot, 9) << names[6];
  }
}

TEST(LegFinder, FindsUnnamedLegsByShape) {
  auto data = rig::LegsModel();
  engine::RawAnimatedModel raw = data->skeleton.ToRaw();
  for (size_t i = 0; i < raw.boneNames.size(); ++i) raw.boneNames[i] = "joint" + std::to_string(i);
  const engine::AnimatedModelData s = engine::AnimatedModelData::Build(std::move(raw), "legs");
  EXPECT_FALSE(engine::FindLegsByName(s).Found());
  const engine::LegSet legs = engine::FindLegs(s);
  ASSERT_TRUE(legs.Found());
  EXPECT_EQ(legs.method, "shape");
  EXPECT_EQ(legs.pelvis, 0);
  EXPECT_EQ(legs.legs[0].thigh, 2);  // +x first
  EXPECT_EQ(legs.legs[0].foot, 5);
  EXPECT_EQ(legs.legs[1].thigh, 6);
  EXPECT_EQ(legs.legs[1].foot, 9);
  // The shins are the joints near half the leg's height: the knee, not the twist bone.
  EXPECT_EQ(legs.legs[0].shin, 4);
  EXPECT_EQ(legs.legs[1].shin, 8);
}

TEST(LegFinder, ArmRigHasNoLegs) {
  const auto arm = rig::ArmModel();
  EXPECT_FALSE(engine::FindLegs(arm->skeleton).Found());
  engine::FootIk ik;
  EXPECT_FALSE(ik.Bind(arm->skeleton, engine::FindLegs(arm->skeleton), 0.0f));
}

TEST(LegFinder, FlagsNameTheLegsOrSayWhatIsWrong) {
  auto data = rig::LegsModel();
  const engine::LegSet legs =
      engine::LegsFromNames(data->skeleton, "thigh_l,shin_l,foot_l;thigh_r,shin_r,foot_r");
  ASSERT_TRUE(legs.Found());
  EXPECT_EQ(legs.method, "flags");
  EXPECT_EQ(legs.legs[1].shin, 8);
  try {
    engine::LegsFromNames(data->skeleton, "thigh_l,shin_l,foot_x;thigh_r,shin_r,foot_r");
    ADD_FAILURE() << "an unknown bone was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("foot_x"), std::string::npos) << e.what();
  }
  EXPECT_THROW(engine::LegsFromNames(data->skeleton, "foot_l,shin_l,thigh_l;thigh_r,shin_r,foot_r"),
               std::invalid_argument);
  EXPECT_THROW(engine::LegsFromNames(data->skeleton, "thigh_l,shin_l,foot_l"),
               std::invalid_argument);
  EXPECT_THROW(engine::LegsFromNames(data->skeleton, ""), std::invalid_argument);
}

}  // namespace
