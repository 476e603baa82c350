#include "hero_clips.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "skin_weights.h"

namespace herogen {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kTwoPi = 2.0f * kPi;
const glm::vec3 kX(1.0f, 0.0f, 0.0f), kY(0.0f, 1.0f, 0.0f), kZ(0.0f, 0.0f, 1.0f);

float Rad(float degrees) {
  return degrees * kPi / 180.0f;
}
glm::quat Axis(float degrees, const glm::vec3& axis) {
  return glm::angleAxis(Rad(degrees), axis);
}
// Pitch of a foot or toe: positive lifts the toes (a negative turn about X).
glm::quat ToesUp(float degrees) {
  return Axis(-degrees, kX);
}
float Wrap(float phase) {
  return phase - std::floor(phase);
}

// Rotation taking unit vector `from` onto unit vector `to` by the shortest arc.
glm::quat Between(const glm::vec3& from, const glm::vec3& to) {
  const float d = glm::dot(from, to);
  if (d < -0.9999f) return glm::angleAxis(kPi, kX);
  const glm::vec3 c = glm::cross(from, to);
  return glm::normalize(glm::quat(1.0f + d, c.x, c.y, c.z));
}

// Eased piecewise curve through (time, value) keys: cosine easing between neighbours.
float Ease(std::initializer_list<std::pair<float, float>> keys, float t) {
  const auto* k = keys.begin();
  if (t <= k->first) return k->second;
  for (const auto* n = k + 1; n != keys.end(); ++k, ++n) {
    if (t <= n->first) {
      const float s = (t - k->first) / (n->first - k->first);
      return k->second + (n->second - k->second) * (0.5f - 0.5f * std::cos(s * kPi));
    }
  }
  return (keys.end() - 1)->second;
}

// Foot geometry in the foot joint's frame (rest rotation is the identity).
const glm::vec3 kHeelContact(0.0f, -0.08f, -0.06f);  // under the back of the heel
const glm::vec3 kToeJoint(0.0f, -0.05f, 0.13f);      // the ball, where the toes bend
constexpr float kThigh = 0.44f, kShin = 0.40f;
constexpr float kMaxReach = 0.985f * (kThigh + kShin);  // keep a little knee bend always

struct FootTarget {
  glm::vec3 ankle;     // model space
  float pitch = 0.0f;  // degrees, toes up positive, relative to the ground
  float toes = 0.0f;   // degrees the toes bend up relative to the foot
};

int Side(int left, int right, int side) {
  return side == 0 ? left : right;
}

// Two-bone IK: turns the thigh and shin so the ankle reaches the target (knee pointing forward),
// then turns the foot and toes to the target pitch in model space.
void SolveLeg(Pose& pose, int side, const FootTarget& target) {
  const int upper = Side(kUpperLegL, kUpperLegR, side), lower = Side(kLowerLegL, kLowerLegR, side);
  const int foot = Side(kFootL, kFootR, side), toes = Side(kToesL, kToesR, side);
  const glm::quat hips_rotation = pose.rotation[kHips];
  const glm::vec3 local_target =
      glm::inverse(hips_rotation) * (target.ankle - pose.hips_translation);
  const glm::vec3 hip = Joints()[upper].rest_offset;
  glm::vec3 d = local_target - hip;
  const float dist = std::clamp(glm::length(d), kThigh - kShin + 0.02f, kThigh + kShin - 0.001f);
  const glm::vec3 n = glm::normalize(d);
  const glm::vec3 pole = glm::normalize(kZ - n * glm::dot(kZ, n));
  const float hip_angle = std::acos(std::clamp(
      (kThigh * kThigh + dist * dist - kShin * kShin) / (2.0f * kThigh * dist), -1.0f, 1.0f));
  const glm::vec3 thigh = n * std::cos(hip_angle) + pole * std::sin(hip_angle);
  const glm::quat q_upper = Between(-kY, thigh);
  const glm::vec3 knee = hip + thigh * kThigh;
  const glm::vec3 shin = glm::normalize(hip + n * dist - knee);
  const glm::quat q_lower = Between(-kY, glm::inverse(q_upper) * shin);
  pose.rotation[upper] = q_upper;
  pose.rotation[lower] = q_lower;
  pose.rotation[foot] =
      glm::normalize(glm::inverse(hips_rotation * q_upper * q_lower) * ToesUp(target.pitch));
  pose.rotation[toes] = ToesUp(target.toes);
}

// Highest hips height at which a leg still reaches its ankle target without overstretching.
float ReachableHipsHeight(const Pose& pose, int side, const glm::vec3& ankle) {
  const int upper = Side(kUpperLegL, kUpperLegR, side);
  const glm::vec3 hip_offset = pose.rotation[kHips] * Joints()[upper].rest_offset;
  const glm::vec3 hip = pose.hips_translation + hip_offset;
  const float dx = ankle.x - hip.x, dz = ankle.z - hip.z;
  const float vertical = std::sqrt(std::max(0.0f, kMaxReach * kMaxReach - dx * dx - dz * dz));
  return ankle.y + vertical - hip_offset.y;
}

// --- Gait: walk and run -------------------------------------------------------------------

struct Gait {
  float cycle;          // seconds for a full stride (two steps)
  float speed;          // ground speed, m/s
  float stance;         // fraction of the cycle a foot is on the ground
  float strike_pitch;   // foot pitch at first contact (toes up)
  float push_pitch;     // foot pitch at toe-off (negative: heel up)
  float heel_roll;      // fraction of stance spent rolling onto the flat foot
  float push_start;     // fraction of stance at which the heel starts to rise
  float contact_ahead;  // heel contact at strike, metres ahead of the hips
  float lift;           // ankle lift at mid-swing
  float hips_height;    // highest the hips ride
  float bob;            // extra dip of the hips at mid-stance (running)
  float lean;           // forward lean of the hips, degrees
  float pelvis_yaw;     // degrees
  float arm_swing;      // degrees either side
  float arm_forward;    // mean forward offset of the arm swing, degrees
  float elbow;          // mean elbow bend, degrees
  float elbow_swing;    // extra bend on the forward swing, degrees
  float finger_curl;    // degrees
};

constexpr float kFootX = 0.095f;
// Heel contact to ball contact along the sole, when the foot is flat.
const glm::vec3 kHeelToToeJoint = kToeJoint - kHeelContact;

// Where the foot is at a phase of its own cycle (0 = heel strike). During stance every ground
// contact point moves backwards at exactly the gait speed.
FootTarget GaitFoot(const Gait& g, float phase, float x) {
  const float travel =
      g.speed * g.cycle * g.stance;  // distance the ground moves under a planted foot
  auto planted = [&](float s) {
    // s in [0, 1] through stance: pivot on the heel, then flat, then on the ball.
    const float heel_z = g.contact_ahead - travel * s;
    FootTarget f;
    if (s < g.heel_roll) {
      f.pitch = g.strike_pitch * (1.0f - SmoothStep(0.0f, 1.0f, s / g.heel_roll));
      const glm::vec3 pivot(x, 0.0f, heel_z);
      f.ankle = pivot - ToesUp(f.pitch) * kHeelContact;
    } else {
      const float rise = s > g.push_start ? (s - g.push_start) / (1.0f - g.push_start) : 0.0f;
      f.pitch = g.push_pitch * SmoothStep(0.0f, 1.0f, rise);
      const glm::vec3 pivot = glm::vec3(x, 0.0f, heel_z) + kHeelToToeJoint;
      f.ankle = pivot - ToesUp(f.pitch) * kToeJoint;
      f.toes = -f.pitch;  // the toes stay flat on the ground
    }
    return f;
  };
  if (phase < g.stance) return planted(phase / g.stance);

  // Swing: from the toe-off pose forward to the next strike, lifting the foot clear.
  const float s = (phase - g.stance) / (1.0f - g.stance);
  const FootTarget off = planted(1.0f), strike = planted(0.0f);
  FootTarget f;
  const float ease = 0.5f - 0.5f * std::cos(s * kPi);
  f.ankle = off.ankle + (strike.ankle - off.ankle) * ease;
  f.ankle.y += g.lift * std::pow(std::sin(kPi * std::pow(s, 0.75f)), 1.2f);
  f.pitch = off.pitch + (strike.pitch - off.pitch) * SmoothStep(0.0f, 0.7f, s);
  f.toes = off.toes * (1.0f - SmoothStep(0.0f, 0.35f, s));
  return f;
}

void PoseArm(Pose& pose, int side, float swing, float elbow, float spread) {
  // swing > 0 takes the arm back; spread > 0 lifts it away from the body.
  const float out = side == 0 ? spread : -spread;
  pose.rotation[Side(kUpperArmL, kUpperArmR, side)] = Axis(swing, kX) * Axis(out, kZ);
  pose.rotation[Side(kLowerArmL, kLowerArmR, side)] = Axis(-elbow, kX);
}

// Curls the fingers towards the palm (the palms face the thighs in the bind pose).
void CurlFingers(Pose& pose, int side, float degrees) {
  pose.rotation[Side(kFingersL, kFingersR, side)] = Axis(side == 0 ? -degrees : degrees, kZ);
}

Pose GaitPose(const Gait& g, float t) {
  const float phase = Wrap(t / g.cycle);
  const float c = std::cos(kTwoPi * phase);  // +1 when the left foot strikes, -1 for the right
  Pose pose = BindPose();
  const FootTarget left = GaitFoot(g, phase, kFootX);
  const FootTarget right = GaitFoot(g, Wrap(phase + 0.5f), -kFootX);

  // The pelvis turns the leading leg forward; the chest turns against it, the head looks ahead.
  const float yaw = -g.pelvis_yaw * c;
  const float sway = 0.012f * std::sin(kTwoPi * (phase + 0.15f));
  pose.rotation[kHips] = Axis(yaw, kY) * Axis(g.lean, kX);
  pose.rotation[kSpine] = Axis(-yaw, kY) * Axis(-0.3f * g.lean, kX);
  pose.rotation[kChest] = Axis(-yaw * 0.9f, kY) * Axis(0.15f * g.lean, kX);
  pose.rotation[kNeck] = Axis(yaw * 0.5f, kY) * Axis(-0.4f * g.lean, kX);
  pose.rotation[kHead] = Axis(yaw * 0.4f, kY) * Axis(-0.4f * g.lean, kX);

  // Hips ride as high as both legs allow: the inverted-pendulum rise of walking comes for free,
  // and running adds a dip at each mid-stance.
  auto stance_arc = [&](float p) { return p < g.stance ? std::sin(kPi * p / g.stance) : 0.0f; };
  const float dip = stance_arc(phase) + stance_arc(Wrap(phase + 0.5f));
  pose.hips_translation = glm::vec3(sway, g.hips_height - g.bob * dip, 0.0f);
  const float reach =
      std::min(ReachableHipsHeight(pose, 0, left.ankle), ReachableHipsHeight(pose, 1, right.ankle));
  pose.hips_translation.y = std::min(pose.hips_translation.y, reach);
  SolveLeg(pose, 0, left);
  SolveLeg(pose, 1, right);

  // Arms swing against the legs: the left arm goes back as the left foot strikes.
  for (int side = 0; side < 2; ++side) {
    const float cs = side == 0 ? c : -c;
    const float elbow = g.elbow + g.elbow_swing * std::max(0.0f, -cs);
    PoseArm(pose, side, g.arm_swing * cs - g.arm_forward, elbow, 2.0f);
    pose.rotation[Side(kShoulderL, kShoulderR, side)] = Axis(2.0f * cs, kX);
    CurlFingers(pose, side, g.finger_curl);
  }
  return pose;
}

// --- Clip assembly --------------------------------------------------------------------------

std::vector<int> AllJoints() {
  std::vector<int> joints;
  for (int j = 0; j < kJointCount; ++j) joints.push_back(j);
  return joints;
}

template <typename PoseAt>
Clip Sample(std::string name, float duration, int key_count, bool looping, float speed,
            PoseAt pose_at) {
  Clip clip;
  clip.name = std::move(name);
  clip.duration = duration;
  clip.ground_speed = speed;
  clip.looping = looping;
  clip.joints = AllJoints();
  for (int i = 0; i <= key_count; ++i) {
    const float t = duration * static_cast<float>(i) / key_count;
    clip.times.push_back(i == key_count ? duration : t);
    clip.poses.push_back(looping && i == key_count ? clip.poses.front() : pose_at(t));
  }
  return clip;
}

Clip Idle() {
  const float duration = 4.0f;
  return Sample("idle", duration, 60, true, 0.0f, [&](float t) {
    const float shift = std::sin(kTwoPi * t / duration);          // weight from foot to foot
    const float breath = std::sin(kTwoPi * 2.0f * t / duration);  // two breaths per loop
    Pose pose = BindPose();
    pose.hips_translation = glm::vec3(0.018f * shift, 0.972f - 0.004f * std::abs(shift), 0.0f);
    pose.rotation[kHips] = Axis(-2.0f * shift, kZ) * Axis(1.5f * shift, kY);
    pose.rotation[kSpine] = Axis(1.2f * shift, kZ) * Axis(-0.6f * breath, kX);
    pose.rotation[kChest] = Axis(0.8f * shift, kZ) * Axis(-1.2f * breath, kX);
    pose.rotation[kNeck] = Axis(0.5f * breath, kX);
    pose.rotation[kHead] =
        Axis(6.0f * std::sin(kTwoPi * t / duration + 1.0f), kY) * Axis(0.5f * breath, kX);
    for (int side = 0; side < 2; ++side) {
      const float s = side == 0 ? 1.0f : -1.0f;
      pose.rotation[Side(kShoulderL, kShoulderR, side)] = Axis(s * 1.5f * (breath + 1.0f), kZ);
      PoseArm(pose, side, 2.0f * std::sin(kTwoPi * t / duration + side), 10.0f + 2.0f * breath,
              -3.0f);
      pose.rotation[Side(kHandL, kHandR, side)] = Axis(-8.0f, kX);
      CurlFingers(pose, side, 15.0f + 3.0f * breath);
      SolveLeg(pose, side, FootTarget{glm::vec3(s * kFootX, 0.08f, 0.0f), 0.0f, 0.0f});
    }
    return pose;
  });
}

Gait WalkGait() {
  Gait g{};
  g.cycle = 1.0f;
  g.speed = 1.4f;
  g.stance = 0.6f;
  g.strike_pitch = 18.0f;
  g.push_pitch = -38.0f;
  g.heel_roll = 0.15f;
  g.push_start = 0.45f;
  g.contact_ahead = 0.30f;
  g.lift = 0.07f;
  g.hips_height = 0.96f;
  g.bob = 0.0f;
  g.lean = 3.0f;
  g.pelvis_yaw = 6.0f;
  g.arm_swing = 18.0f;
  g.arm_forward = 3.0f;
  g.elbow = 12.0f;
  g.elbow_swing = 14.0f;
  g.finger_curl = 20.0f;
  return g;
}

Gait RunGait() {
  Gait g{};
  g.cycle = 0.7f;
  g.speed = 3.5f;
  g.stance = 0.34f;
  g.strike_pitch = 6.0f;
  g.push_pitch = -45.0f;
  g.heel_roll = 0.12f;
  g.push_start = 0.35f;
  g.contact_ahead = 0.27f;
  g.lift = 0.26f;
  g.hips_height = 0.95f;
  g.bob = 0.04f;
  g.lean = 10.0f;
  g.pelvis_yaw = 9.0f;
  g.arm_swing = 36.0f;
  g.arm_forward = 8.0f;
  g.elbow = 80.0f;
  g.elbow_swing = 15.0f;
  g.finger_curl = 75.0f;  // loose fists
  return g;
}

Clip Jump() {
  const float duration = 1.3f;
  const float takeoff = 0.55f, touchdown = 0.95f;
  const float gravity = 9.81f;
  const float flight = touchdown - takeoff;
  const float launch_height = 1.0f;
  return Sample("jump", duration, 39, false, 0.0f, [=](float t) {
    Pose pose = BindPose();
    float hips_y;
    if (t < takeoff) {
      hips_y = Ease({{0.0f, 0.975f}, {0.38f, 0.80f}, {takeoff, launch_height}}, t);
    } else if (t < touchdown) {
      const float dt = t - takeoff;  // ballistic: up and down in the flight time
      hips_y = launch_height + 0.5f * gravity * flight * dt - 0.5f * gravity * dt * dt;
    } else {
      hips_y = Ease({{touchdown, launch_height}, {1.08f, 0.82f}, {duration, 0.975f}}, t);
    }
    const float crouch = Ease({{0.0f, 0.0f},
                               {0.38f, 1.0f},
                               {0.52f, 0.0f},
                               {touchdown, 0.0f},
                               {1.08f, 0.8f},
                               {duration, 0.0f}},
                              t);
    pose.hips_translation = glm::vec3(0.0f, hips_y, 0.02f * crouch);
    pose.rotation[kHips] = Axis(22.0f * crouch, kX);
    pose.rotation[kSpine] = Axis(8.0f * crouch, kX);
    pose.rotation[kChest] = Axis(4.0f * crouch, kX);
    pose.rotation[kNeck] = Axis(-14.0f * crouch, kX);
    pose.rotation[kHead] = Axis(-12.0f * crouch, kX);
    // Arms: back in the crouch, flung up at launch, forward for balance on landing.
    const float swing = Ease({{0.0f, 0.0f},
                              {0.38f, 45.0f},
                              {0.60f, -140.0f},
                              {0.85f, -90.0f},
                              {1.05f, -35.0f},
                              {duration, 0.0f}},
                             t);
    const float elbow =
        Ease({{0.0f, 8.0f}, {0.38f, 15.0f}, {0.60f, 25.0f}, {1.05f, 35.0f}, {duration, 8.0f}}, t);
    const float spread = Ease({{0.0f, 0.0f}, {0.60f, 12.0f}, {duration, 0.0f}}, t);
    // Feet: planted, then pushing off the balls, pointing down in the air, landing toes first.
    const float pitch = Ease({{0.0f, 0.0f},
                              {0.42f, 0.0f},
                              {takeoff, -32.0f},
                              {0.75f, -20.0f},
                              {touchdown, -30.0f},
                              {1.02f, 0.0f},
                              {duration, 0.0f}},
                             t);
    const float tuck =
        t > takeoff && t < touchdown ? 0.14f * std::sin(kPi * (t - takeoff) / flight) : 0.0f;
    std::array<FootTarget, 2> feet;
    for (int side = 0; side < 2; ++side) {
      PoseArm(pose, side, swing, elbow, spread);
      CurlFingers(pose, side, 15.0f);
      FootTarget& foot = feet[side];
      const glm::vec3 toe_joint(side == 0 ? kFootX : -kFootX, 0.03f, kToeJoint.z);
      foot.pitch = pitch;
      foot.ankle = toe_joint - ToesUp(pitch) * kToeJoint;  // pivoting on the ball, or flat
      foot.toes = -pitch;                                  // toes flat on the ground
      if (t > takeoff && t < touchdown) {
        // In the air the feet hang under the hips, the knees drawn up by the tuck.
        const float s = (t - takeoff) / flight;
        foot.ankle.y += hips_y - launch_height + tuck;
        foot.toes = 32.0f * (1.0f - SmoothStep(0.0f, 0.5f, s)) + 30.0f * SmoothStep(0.5f, 1.0f, s);
      }
      pose.hips_translation.y =
          std::min(pose.hips_translation.y, ReachableHipsHeight(pose, side, foot.ankle));
    }
    for (int side = 0; side < 2; ++side) SolveLeg(pose, side, feet[side]);
    return pose;
  });
}

Clip Wave() {
  const float duration = 2.4f;
  Clip clip = Sample("wave", duration, 72, false, 0.0f, [=](float t) {
    const float raise = Ease({{0.0f, 0.0f}, {0.5f, 1.0f}, {1.9f, 1.0f}, {duration, 0.0f}}, t);
    const float waving =
        Ease({{0.0f, 0.0f}, {0.45f, 0.0f}, {0.6f, 1.0f}, {1.8f, 1.0f}, {1.95f, 0.0f}}, t);
    const float beat = std::sin(kTwoPi * 2.0f * (t - 0.5f));  // two waves a second
    Pose pose = BindPose();
    pose.rotation[kShoulderR] = Axis(-12.0f * raise, kZ);
    pose.rotation[kUpperArmR] = Axis(-15.0f * raise, kX) * Axis(-72.0f * raise, kZ);
    pose.rotation[kLowerArmR] = Axis(-(88.0f * raise + 24.0f * beat * waving), kZ);
    pose.rotation[kHandR] = Axis(-10.0f * beat * waving, kZ) * Axis(-90.0f * raise, kY);
    pose.rotation[kFingersR] = Axis(-8.0f * beat * waving + 10.0f * (1.0f - raise), kZ);
    return pose;
  });
  // Upper body only: the right arm's chain, so the clip layers over a walk.
  clip.joints = {kShoulderR, kUpperArmR, kLowerArmR, kHandR, kFingersR};
  clip.moves_hips = false;
  return clip;
}

}  // namespace

std::vector<Clip> AuthorClips() {
  const Gait walk = WalkGait(), run = RunGait();
  std::vector<Clip> clips;
  clips.push_back(Idle());
  clips.push_back(
      Sample("walk", walk.cycle, 30, true, walk.speed, [&](float t) { return GaitPose(walk, t); }));
  clips.push_back(
      Sample("run", run.cycle, 28, true, run.speed, [&](float t) { return GaitPose(run, t); }));
  clips.push_back(Jump());
  clips.push_back(Wave());
  return clips;
}

}  // namespace herogen
