#include "tools/pipeline/animation_writer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "engine/content/key_quantisation.h"
#include "tools/pipeline/key_quantiser.h"
#include "tools/pipeline/key_reduction.h"

namespace pipeline {

namespace {

// The pose error a quantised track may cause at most, as a fraction of the model's size; a track
// whose quantisation would move the points it carries more keeps its floats. Chains add their
// tracks' errors, so this is a fifth of the 5e-5 the poses are held to.
constexpr float kQuantisedTrackTolerance = 2.5e-5f;

// How far a quantised track's largest component error moves the points it carries, in model
// units: a rotation component error e turns the bone by about 4e (2 for the component, 2 for the
// rebuilt one), which moves its reach by that times the reach; a translation moves them by the
// error's length; a scale by that times the reach. A cubic curve's tangent errors enter through
// the Hermite tangent weights (at most 0.15 each) times the key interval.
float PoseErrorOf(const QuantisedTrack& q, const engine::AnimationTrack& track, const float* times,
                  float reach) {
  float interval = 0.0f;
  for (uint32_t k = 1; k < track.keyCount; ++k)
    interval = std::max(interval, times[k] - times[k - 1]);
  const float error = q.valueError + 0.3f * interval * q.tangentError;
  switch (track.target) {
    case engine::TrackTarget::kRotation:
      return 4.0f * error * reach;
    case engine::TrackTarget::kTranslation:
      return std::sqrt(3.0f) * error;
    case engine::TrackTarget::kScale:
      return std::sqrt(3.0f) * error * reach;
  }
  return error;
}

// Bytes of a quantised track as stored: its ranges' floats, then its words.
size_t QuantisedBytes(const QuantisedTrack& q, engine::TrackTarget target) {
  size_t bytes = q.words.size() * 2;
  for (size_t r = 0; r < q.ranges.size(); ++r)
    bytes += 4 * (r < 2 ? engine::RangeComponents(target) : engine::TangentWords(target));
  return bytes;
}

}  // namespace

void AnimationWriter::Write(ByteWriter& out, const engine::ModelData& model) {
  const engine::AnimatedModelData& skeleton = model.skeleton;
  const float budget = kQuantisedTrackTolerance * ModelSize(model);
  const std::vector<float> reach = BoneReach(model);
  out.U32(uint32_t(skeleton.Animations().size()));
  for (const engine::AnimationData& clip : skeleton.Animations()) {
    out.String(clip.name);
    out.F32(clip.duration);
    // Tracks that share their key times (exporters usually sample every channel of a clip at the
    // same times) share one stored array.
    std::map<std::vector<float>, uint32_t> arrayOf;
    std::vector<uint32_t> arrayOfTrack;
    for (const engine::AnimationTrack& track : clip.tracks) {
      const float* times = clip.Times(track);
      auto added = arrayOf.emplace(std::vector<float>(times, times + track.KeyCount()),
                                   uint32_t(arrayOf.size()));
      arrayOfTrack.push_back(added.first->second);
    }
    std::vector<const std::vector<float>*> arrays(arrayOf.size());
    for (const auto& [times, index] : arrayOf) arrays[index] = &times;
    out.U32(uint32_t(arrays.size()));
    for (const std::vector<float>* times : arrays) {
      out.U32(uint32_t(times->size()));
      for (float t : *times) out.F32(t);
    }
    out.U32(uint32_t(clip.tracks.size()));
    for (size_t t = 0; t < clip.tracks.size(); ++t) {
      const engine::AnimationTrack& track = clip.tracks[t];
      const bool rotation = track.target == engine::TrackTarget::kRotation;
      const std::vector<glm::vec4> values = engine::TrackValues(clip, track);
      // Quantised where that is smaller than floats (a track of a key or two is not, with its
      // ranges in front) and keeps the pose within budget; Step tracks keep floats, since a held
      // pose shows any error for as long as it is held.
      QuantisedTrack quantised;
      bool quantise = track.interpolation != engine::Interpolation::kStep;
      if (quantise) {
        quantised =
            QuantiseTrack(track.target, track.interpolation, values.data(), track.KeyCount());
        const float boneReach = track.bone < reach.size() ? reach[track.bone] : ModelSize(model);
        const size_t floatBytes = values.size() * engine::RangeComponents(track.target) * 4;
        quantise = QuantisedBytes(quantised, track.target) < floatBytes &&
                   PoseErrorOf(quantised, track, clip.Times(track), boneReach) <= budget;
      }
      out.U32(track.bone);
      out.U8(uint8_t(track.target));
      out.U8(uint8_t(track.interpolation));
      out.U8(uint8_t(quantise ? engine::KeyEncoding::kQuantised : engine::KeyEncoding::kFloat));
      out.U8(0);
      out.U32(arrayOfTrack[t]);
      if (quantise) {
        for (size_t r = 0; r < quantised.ranges.size(); ++r) {
          const size_t components =
              r < 2 ? engine::RangeComponents(track.target) : engine::TangentWords(track.target);
          for (size_t c = 0; c < components; ++c) out.F32(quantised.ranges[r][int(c)]);
        }
        for (uint16_t w : quantised.words) out.U16(w);
        continue;
      }
      for (const glm::vec4& v : values) {
        if (rotation) {
          out.Vec(v);
        } else {
          out.Vec(glm::vec3(v));
        }
      }
    }
  }
}

}  // namespace pipeline
