#include "tools/pipeline/key_reduction.h"

#include <algorithm>
#include <cmath>

#include "engine/animation/pose.h"
#include "engine/animation/track_sampler.h"
#include "engine/content/keyframe_list.h"
#include "engine/content/track_evaluator.h"

namespace pipeline {

namespace {

using engine::AnimationData;
using engine::AnimationTrack;
using engine::Interpolation;
using engine::TrackTarget;

// A bone with no vertices or joints below it (a socket that carries a prop, say) still gets a
// reach of this share of the model's size, so its turns are kept.
constexpr float kMinReachOfSize = 0.1f;
// How often a clip is thinned again with halved budgets before the failing chains keep every key.
constexpr int kMaxRounds = 12;
constexpr float kSampleRate = 60.0f;
// Bounds on the work, so a hostile or huge file cannot stall the pipeline: a dropped run is at
// most this many keys long, and the checks of one model, over all clips and rounds, pose at most
// this many bone samples; a clip whose next round would pass it keeps every key.
constexpr uint32_t kMaxDroppedRun = 256;
constexpr double kMaxCheckedBoneSamples = 1e6;

float LargestColumn(const glm::mat4& m) {
  return std::max(
      {glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))});
}

std::vector<glm::mat4> BindAbsolute(const engine::AnimatedModelData& skeleton) {
  const size_t count = skeleton.BoneCount();
  std::vector<glm::mat4> local(count), absolute(count);
  engine::PoseToMatrices(skeleton.BonesBindPose().data(), nullptr, count, local.data());
  engine::LocalToAbsolute(skeleton.BonesParent().data(), local.data(), count, glm::mat4(1.0f),
                          absolute.data());
  return absolute;
}

// How far the points a track's bone carries move when its value is `approx` instead of
// `original` (see the header).
double KeyError(TrackTarget target, const glm::vec4& original, const glm::vec4& approx,
                double parentScale, double reach) {
  switch (target) {
    case TrackTarget::kTranslation: {
      const glm::dvec3 d = glm::dvec3(glm::vec3(original)) - glm::dvec3(glm::vec3(approx));
      return glm::length(d) * parentScale;
    }
    case TrackTarget::kRotation: {
      const glm::dvec4 a(original), b(approx);
      const double la = glm::length(a), lb = glm::length(b);
      if (!(la > 0.0) || !(lb > 0.0)) return la == lb ? 0.0 : 2.0 * reach;
      const double cosHalf = std::min(1.0, std::fabs(glm::dot(a, b)) / (la * lb));
      return 2.0 * std::sqrt(std::max(0.0, 1.0 - cosHalf * cosHalf)) * reach;
    }
    case TrackTarget::kScale: {
      double worst = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double scale = std::max(std::fabs(double(original[k])), 1e-6);
        worst = std::max(worst, std::fabs(double(original[k]) - double(approx[k])) / scale);
      }
      return worst * reach;
    }
  }
  return 0.0;
}

// The indices of the keys a track keeps with `budget` model units of error per key.
std::vector<uint32_t> KeptKeys(const AnimationData& clip, const AnimationTrack& track,
                               double budget, double parentScale, double reach) {
  const uint32_t n = track.keyCount;
  std::vector<uint32_t> kept;
  if (n == 0) return kept;
  kept.push_back(0);
  const float* times = clip.Times(track);
  const glm::vec4* values = clip.Values(track);
  if (track.interpolation == Interpolation::kCubicSpline) {
    for (uint32_t i = 1; i < n; ++i) kept.push_back(i);
    return kept;
  }
  if (track.interpolation == Interpolation::kStep) {
    // Only the keys where the held value changes matter.
    for (uint32_t i = 1; i < n; ++i) {
      if (values[i] != values[kept.back()]) kept.push_back(i);
    }
    return kept;
  }
  // A track that never leaves its first value by more than the budget holds that value: one key,
  // which the sampler does not blend (a loop still closes, on the same value).
  bool holds = true;
  for (uint32_t k = 1; k < n && holds; ++k)
    holds = KeyError(track.target, values[k], values[0], parentScale, reach) <= budget;
  if (holds) return kept;
  for (uint32_t i = 1; i + 1 < n; ++i) {
    // Key i goes when the line from the last kept key to key i + 1 passes every key in between.
    const uint32_t a = kept.back(), b = i + 1;
    const float interval = times[b] - times[a];
    bool droppable = true;
    for (uint32_t k = a + 1; k <= i && droppable; ++k) {
      const float t = interval > 0.0f ? (times[k] - times[a]) / interval : 0.0f;
      const glm::vec4 approx = engine::BlendKeys(track.target, values[a], values[b], t);
      droppable = KeyError(track.target, values[k], approx, parentScale, reach) <= budget;
    }
    if (!droppable || i - a >= kMaxDroppedRun) kept.push_back(i);
  }
  if (n > 1) kept.push_back(n - 1);
  return kept;
}

// `original` thinned with budget tolerance * factor[bone] for each bone's tracks.
AnimationData Thin(const AnimationData& original, const std::vector<double>& factor,
                   const std::vector<double>& parentScale, const std::vector<float>& reach,
                   double tolerance) {
  AnimationData thin;
  thin.name = original.name;
  thin.duration = original.duration;
  std::vector<float> times;
  std::vector<glm::vec4> values;
  for (const AnimationTrack& track : original.tracks) {
    const size_t bone = track.bone;
    const std::vector<uint32_t> kept =
        KeptKeys(original, track, tolerance * factor[bone], parentScale[bone], reach[bone]);
    const size_t per = track.ValuesPerKey();
    times.clear();
    values.clear();
    for (uint32_t k : kept) {
      times.push_back(original.Times(track)[k]);
      for (size_t v = 0; v < per; ++v) values.push_back(original.Values(track)[k * per + v]);
    }
    engine::AddTrack(thin, track.bone, track.target, track.interpolation, times, values);
  }
  return thin;
}

// Model-space bone matrices of `clip` at `time`, with the runtime's sampler.
void Pose(engine::TrackSampler& sampler, const engine::AnimatedModelData& skeleton, float time,
          std::vector<engine::BoneTransform>& pose, std::vector<glm::mat4>& local,
          std::vector<glm::mat4>& absolute) {
  pose.assign(skeleton.BonesBindPose().begin(), skeleton.BonesBindPose().end());
  sampler.Sample(time, pose.data(), pose.size());
  engine::PoseToMatrices(pose.data(), nullptr, pose.size(), local.data());
  engine::LocalToAbsolute(skeleton.BonesParent().data(), local.data(), pose.size(), glm::mat4(1.0f),
                          absolute.data());
}

AnimationData ReduceClip(const AnimationData& original, const engine::AnimatedModelData& skeleton,
                         const std::vector<double>& parentScale, const std::vector<float>& reach,
                         double tolerance, double& checkBudget, bool& overBudget) {
  const size_t bones = skeleton.BoneCount();
  // The skeleton was validated when built; quantised tracks are already past reducing.
  bool reducible = !original.tracks.empty();
  for (const AnimationTrack& track : original.tracks) reducible = reducible && !track.Quantised();
  if (!reducible) return original;
  const double grid = std::ceil(double(original.duration) * kSampleRate) + 1.0;
  // Checked before the times below are allocated: a hostile clip's grid alone can be huge.
  overBudget = (grid + double(original.keyTimes.size())) * double(bones) > checkBudget;
  if (overBudget) return original;

  // The times the check looks at: every original key and a 60 Hz grid.
  std::vector<float> times(original.keyTimes);
  const int steps = int(grid) - 1;
  for (int k = 0; k <= steps; ++k) times.push_back(std::min(original.duration, k / kSampleRate));
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());

  std::vector<double> factor(bones, 1.0);
  std::vector<engine::BoneTransform> pose;
  std::vector<glm::mat4> local(bones), expected(bones), actual(bones);
  std::vector<uint8_t> failed(bones);
  engine::TrackSampler originalSampler, thinSampler;
  originalSampler.Bind(&original);
  const double checkedPerRound = double(times.size()) * double(bones);
  for (int round = 0;; ++round) {
    overBudget = checkedPerRound > checkBudget;
    if (overBudget) return original;
    checkBudget -= checkedPerRound;
    AnimationData thin = Thin(original, factor, parentScale, reach, tolerance);
    thinSampler.Bind(&thin);
    std::fill(failed.begin(), failed.end(), 0);
    bool anyFailed = false;
    for (float time : times) {
      Pose(originalSampler, skeleton, time, pose, local, expected);
      Pose(thinSampler, skeleton, time, pose, local, actual);
      for (size_t b = 0; b < bones; ++b) {
        double error = glm::length(glm::dvec3(glm::vec3(expected[b][3] - actual[b][3])));
        double turn = 0.0;
        for (int c = 0; c < 3; ++c) {
          const double column = std::max(double(glm::length(glm::vec3(expected[b][c]))), 1e-9);
          turn = std::max(turn,
                          double(glm::length(glm::vec3(expected[b][c] - actual[b][c]))) / column);
        }
        error += turn * reach[b];
        if (error > tolerance) failed[b] = 1;
      }
    }
    for (size_t b = bones; b-- > 0;) {
      if (!failed[b]) continue;
      anyFailed = true;
      for (int32_t up = skeleton.BonesParent()[b]; up >= 0; up = skeleton.BonesParent()[size_t(up)])
        failed[size_t(up)] = 2;  // the chain above adds to the error too
    }
    if (!anyFailed) return thin;
    for (size_t b = 0; b < bones; ++b) {
      if (!failed[b]) continue;
      // In the last round the chains that still fail keep every key that is not reproduced
      // exactly; the next pass is then the result.
      factor[b] = round + 1 >= kMaxRounds ? 0.0 : factor[b] * 0.5;
    }
    if (round + 1 > kMaxRounds) return Thin(original, factor, parentScale, reach, tolerance);
  }
}

}  // namespace

float ModelSize(const engine::ModelData& model) {
  glm::vec3 low = model.boundsMin, high = model.boundsMax;
  if (model.vertices.empty()) {
    const std::vector<glm::mat4> absolute = BindAbsolute(model.skeleton);
    for (size_t i = 0; i < absolute.size(); ++i) {
      const glm::vec3 p(absolute[i][3]);
      low = i == 0 ? p : glm::min(low, p);
      high = i == 0 ? p : glm::max(high, p);
    }
  }
  const glm::vec3 extent = high - low;
  return std::max({extent.x, extent.y, extent.z, 1e-6f});
}

std::vector<float> BoneReach(const engine::ModelData& model) {
  const engine::AnimatedModelData& skeleton = model.skeleton;
  const size_t bones = skeleton.BoneCount();
  const std::vector<glm::mat4> absolute = BindAbsolute(skeleton);
  std::vector<float> reach(bones, kMinReachOfSize * ModelSize(model));
  auto carry = [&](size_t bone, const glm::vec3& point) {
    for (int32_t up = int32_t(bone); up >= 0; up = skeleton.BonesParent()[size_t(up)]) {
      const float distance = glm::length(point - glm::vec3(absolute[size_t(up)][3]));
      reach[size_t(up)] = std::max(reach[size_t(up)], distance);
    }
  };
  for (size_t b = 0; b < bones; ++b) carry(b, glm::vec3(absolute[b][3]));
  for (const engine::SkinnedVertex& v : model.vertices) {
    for (int k = 0; k < 4; ++k) {
      if (v.weights[k] > 0.0f && v.joints[k] < bones) carry(v.joints[k], v.position);
    }
  }
  return reach;
}

KeyReductionCounts ReduceKeys(engine::ModelData& model, float tolerance) {
  KeyReductionCounts counts;
  const engine::AnimatedModelData& skeleton = model.skeleton;
  for (const AnimationData& clip : skeleton.Animations()) {
    for (const AnimationTrack& track : clip.tracks) counts.keysBefore += track.keyCount;
  }
  counts.keysAfter = counts.keysBefore;
  const size_t bones = skeleton.BoneCount();
  if (!(tolerance > 0.0f) || bones == 0) return counts;
  const std::vector<float> reach = BoneReach(model);
  const std::vector<glm::mat4> absolute = BindAbsolute(skeleton);
  std::vector<double> parentScale(bones, 1.0);
  for (size_t b = 0; b < bones; ++b) {
    const int32_t parent = skeleton.BonesParent()[b];
    if (parent >= 0) parentScale[b] = LargestColumn(absolute[size_t(parent)]);
  }
  counts.keysAfter = 0;
  double checkBudget = kMaxCheckedBoneSamples;
  // The reduced clips replace the model's through a new build of it, since the runtime model is
  // read-only; the original stays intact for measuring against until then.
  engine::RawAnimatedModel reduced = skeleton.ToRaw();
  for (AnimationData& clip : reduced.animations) {
    bool overBudget = false;
    clip = ReduceClip(clip, skeleton, parentScale, reach, tolerance, checkBudget, overBudget);
    if (overBudget) counts.clipsKeptWhole.push_back(clip.name);
    engine::BuildKeyframes(clip, reduced.bonesBindPose);
    for (const AnimationTrack& track : clip.tracks) counts.keysAfter += track.keyCount;
  }
  model.skeleton = engine::AnimatedModelData::Build(std::move(reduced), "key reduction");
  return counts;
}

}  // namespace pipeline
