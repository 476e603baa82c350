#include "engine/animation/foot_ik.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/animated_model.h"
#include "engine/animation/pose.h"
#include "engine/animation/two_bone_ik.h"

namespace engine {
namespace {

glm::vec3 Translation(const glm::mat4& m) {
  return glm::vec3(m[3]);
}

// A rotation about `pivot`, as a matrix.
glm::mat4 RotationAbout(const glm::vec3& pivot, const glm::quat& rotation) {
  return glm::translate(glm::mat4(1.0f), pivot) * glm::mat4_cast(rotation) *
         glm::translate(glm::mat4(1.0f), -pivot);
}

float SmoothStep(float from, float to, float x) {
  if (!(to > from)) return x >= to ? 1.0f : 0.0f;
  const float t = std::clamp((x - from) / (to - from), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

}  // namespace

bool FootIk::Bind(const AnimatedModelData& skeleton, const LegSet& legs, float floorHeight) {
  legs_ = LegSet{};
  for (bool& written : written_) written = false;
  if (!legs.Found()) return false;
  legs_ = legs;
  floorHeight_ = floorHeight;
  // The bind pose in the space the update's matrices are in (the bones' own chain, which may
  // differ from the inverse bind matrices' space when nodes above the skin turn it).
  const size_t count = skeleton.BoneCount();
  std::vector<glm::mat4> local(count), bind(count);
  PoseToMatrices(skeleton.BonesBindPose().data(), nullptr, count, local.data());
  LocalToAbsolute(skeleton.BonesParent().data(), local.data(), count, glm::mat4(1.0f), bind.data());
  bones_[0] = legs.pelvis;
  for (int leg = 0; leg < 2; ++leg) {
    bones_[1 + 3 * leg] = legs.legs[leg].thigh;
    bones_[2 + 3 * leg] = legs.legs[leg].shin;
    bones_[3 + 3 * leg] = legs.legs[leg].foot;
    // The ankle's bind-pose height above the floor: how high the ankle sits over its sole.
    ankleHeight_[leg] = std::max(0.0f, bind[legs.legs[leg].foot][3].y - floorHeight);
  }
  return true;
}

void FootIk::Advance(float speed, bool grounded, float dt) {
  const float target =
      grounded ? 1.0f - SmoothStep(settings_.fullSpeed, settings_.zeroSpeed, speed) : 0.0f;
  const float rate = grounded ? settings_.blendRate : settings_.airborneRate;
  const float step = rate * std::max(0.0f, dt);
  weight_ += std::clamp(target - weight_, -step, step);
}

void FootIk::BeforePose(AnimatedModel& model) {
  for (int i = 0; i < 7; ++i) {
    if (!written_[i]) continue;
    model.SetBoneTransform(bones_[i], saved_[i]);
    written_[i] = false;
  }
}

void FootIk::Correct(AnimatedModel& model, int bone, int slot, const glm::mat4& correction) {
  const glm::mat4 absolute = model.BoneAbsolute(bone);
  if (!written_[slot]) {
    saved_[slot] = model.CustomBoneTransform(bone);
    written_[slot] = true;
  }
  // absolute' = correction * absolute = parent * local * custom', so
  // custom' = custom * inverse(absolute) * correction * absolute.
  const glm::mat4 custom =
      model.CustomBoneTransform(bone) * glm::inverse(absolute) * correction * absolute;
  // A degenerate bone (zero scale) has no inverse: leave it as animated rather than write NaN.
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(custom[c][r])) return;
    }
  }
  model.SetBoneTransform(bone, custom);
  model.RefreshSubtree(bone);
}

void FootIk::AfterPose(AnimatedModel& model) {
  if (!Bound() || model.BoneCount() == 0) return;
  const glm::mat4& world = world_;
  const glm::mat3 worldLinear(world);
  const glm::mat3 toModelLinear = glm::inverse(worldLinear);
  const glm::mat4 toModel = glm::inverse(world);
  const float scale = glm::length(worldLinear[1]);  // model units to metres along up
  const float base = (world * glm::vec4(0.0f, floorHeight_, 0.0f, 1.0f)).y;
  const float weight = Weight();
  const FootIkSettings& s = settings_;

  // Measure: each animated ankle, the ground under it, and how far that ground is from the base.
  glm::vec3 animatedAnkle[2];
  float delta[2], ankleHeight[2], lift[2];
  for (int leg = 0; leg < 2; ++leg) {
    FootState& foot = feet_[leg];
    animatedAnkle[leg] = glm::vec3(world * model.BoneAbsolute(legs_.legs[leg].foot)[3]);
    ankleHeight[leg] = ankleHeight_[leg] * scale;
    lift[leg] = animatedAnkle[leg].y - ankleHeight[leg] - base;  // the sole above the base
    foot.rayStart = glm::vec3(animatedAnkle[leg].x, base + s.maxRaise, animatedAnkle[leg].z);
    const float reach = s.maxRaise + s.maxDrop;
    const GroundSample sample = ground_ ? ground_->Below(foot.rayStart, reach) : GroundSample{};
    foot.hit = sample.hit && std::isfinite(sample.height);
    foot.ground = foot.hit ? sample.height : base;
    foot.normal = foot.hit && glm::length(sample.normal) > 0.5f ? glm::normalize(sample.normal)
                                                                : glm::vec3(0.0f, 1.0f, 0.0f);
    foot.rayEnd =
        foot.rayStart - glm::vec3(0.0f, foot.hit ? s.maxRaise + base - foot.ground : reach, 0.0f);
    delta[leg] = std::clamp(foot.ground - base, -s.maxDrop, s.maxRaise);
  }

  pelvisOffset_ = 0.0f;
  if (weight > 0.0f) {
    // 1. The pelvis goes down by the lower foot's drop.
    pelvisOffset_ = weight * std::min(0.0f, std::min(delta[0], delta[1]));
    if (pelvisOffset_ < 0.0f) {
      const glm::vec3 down = toModelLinear * glm::vec3(0.0f, pelvisOffset_, 0.0f);
      Correct(model, legs_.pelvis, 0, glm::translate(glm::mat4(1.0f), down));
    }
    // Knees bend forward; a model faces +Z (glTF's convention).
    const glm::vec3 kneePole(0.0f, 0.0f, 1.0f);
    for (int leg = 0; leg < 2; ++leg) {
      const LegChain& chain = legs_.legs[leg];
      FootState& foot = feet_[leg];
      // 2. The leg: the ankle keeps its animated height above the ground under it.
      foot.target = animatedAnkle[leg] + glm::vec3(0.0f, weight * delta[leg], 0.0f);
      const glm::vec3 target = glm::vec3(toModel * glm::vec4(foot.target, 1.0f));
      const glm::vec3 hip = Translation(model.BoneAbsolute(chain.thigh));
      const glm::vec3 knee = Translation(model.BoneAbsolute(chain.shin));
      const glm::vec3 ankle = Translation(model.BoneAbsolute(chain.foot));
      const TwoBoneIkResult ik = SolveTwoBoneIk(hip, knee, ankle, target, kneePole);
      Correct(model, chain.thigh, 1 + 3 * leg, RotationAbout(hip, ik.upper));
      Correct(model, chain.shin, 2 + 3 * leg, RotationAbout(ik.middle, ik.lower));
      // 3. The sole toward the normal, clamped, as far as the foot is planted; the legs' turn is
      // taken back so the foot keeps its animated orientation otherwise.
      const float planted = std::clamp(1.0f - lift[leg] / s.plantedHeight, 0.0f, 1.0f);
      glm::vec3 normalModel = toModelLinear * foot.normal;
      glm::quat sole(1.0f, 0.0f, 0.0f, 0.0f);
      if (glm::length(normalModel) > 0.0f) {
        const glm::vec3 up = glm::normalize(toModelLinear * glm::vec3(0.0f, 1.0f, 0.0f));
        // The angle from the cross product's length: up and a flat ground's normal are the same
        // vector, whose rounded dot product would give a tiny angle about no axis.
        const glm::vec3 axis = glm::cross(up, glm::normalize(normalModel));
        const float sine = glm::length(axis);
        if (sine > 1e-6f) {
          const float angle = std::atan2(sine, glm::dot(up, glm::normalize(normalModel)));
          const float turned = std::min(angle, s.soleClamp) * planted * weight;
          sole = glm::angleAxis(turned, axis / sine);
        }
      }
      const glm::vec3 newAnkle = Translation(model.BoneAbsolute(chain.foot));
      Correct(model, chain.foot, 3 + 3 * leg,
              RotationAbout(newAnkle, sole * glm::inverse(ik.lower * ik.upper)));
    }
  }

  // What was drawn: the leg after all corrections, and its sole.
  for (int leg = 0; leg < 2; ++leg) {
    const LegChain& chain = legs_.legs[leg];
    FootState& foot = feet_[leg];
    foot.hip = glm::vec3(world * model.BoneAbsolute(chain.thigh)[3]);
    foot.knee = glm::vec3(world * model.BoneAbsolute(chain.shin)[3]);
    foot.ankle = glm::vec3(world * model.BoneAbsolute(chain.foot)[3]);
    if (weight <= 0.0f) foot.target = foot.ankle;
    foot.sole = foot.ankle - glm::vec3(0.0f, ankleHeight[leg], 0.0f);
  }
}

}  // namespace engine
