// Type reader for AnimationData clips: key time arrays (shared by the tracks that use them), the
// chapter's flat keyframe list, and the authored tracks. Bulk runs are copied, then validated.
#include <cmath>

#include "engine/content/content_format.h"
#include "engine/content/type_readers.h"

namespace engine {

namespace cf = content_format;

static_assert(sizeof(Keyframe) == cf::kKeyframeRecordSize, "Keyframe must match its record");
static_assert(sizeof(glm::vec4) == 16, "tracks hold packed vec4 values");

namespace {

void ReadKeyframes(ByteReader& in, AnimationData& clip, uint32_t boneCount) {
  uint32_t count = in.Count("keyframe count", cf::kMaxKeyframesPerClip, cf::kKeyframeRecordSize);
  const uint64_t recordsAt = in.Offset();
  const uint8_t* records = in.Take(size_t(count) * cf::kKeyframeRecordSize, "keyframes");
  clip.keyframes.resize(count);
  // The record is the struct's layout: time, bone, then TRS floats, all 4-byte words.
  CopyWords(clip.keyframes.data(), records, size_t(count) * cf::kKeyframeRecordSize / 4);
  float previousTime = 0.0f;
  for (uint32_t k = 0; k < count; ++k) {
    const Keyframe& key = clip.keyframes[k];
    const uint64_t at = recordsAt + uint64_t(k) * cf::kKeyframeRecordSize;
    if (key.bone >= boneCount) {
      in.FailAt(at + 4, "keyframe bone " + std::to_string(key.bone) + " is out of range");
    }
    const BoneTransform& t = key.transform;
    if (!std::isfinite(key.time) || !AllFinite(&t.translation.x, 3) ||
        !AllFinite(&t.rotation.x, 4) || !AllFinite(&t.scale.x, 3)) {
      in.FailAt(at, "keyframe " + std::to_string(k) + " of clip '" + clip.name + "' is not finite");
    }
    if (key.time < previousTime || key.time > clip.duration) {
      in.FailAt(at, "keyframe " + std::to_string(k) + " of clip '" + clip.name +
                        "' is out of time order or past the clip's duration");
    }
    previousTime = key.time;
  }
}

}  // namespace

void ReadAnimations(ByteReader& in, AnimatedModelData& skeleton) {
  const uint32_t boneCount = uint32_t(skeleton.BoneCount());
  uint32_t clipCount = in.Count("clip count", cf::kMaxClips, 20);
  skeleton.animations.resize(clipCount);
  std::vector<std::vector<float>> timeArrays;
  for (AnimationData& clip : skeleton.animations) {
    clip.name = in.String("clip name");
    const uint64_t durationAt = in.Offset();
    clip.duration = in.FiniteF32("clip duration");
    if (clip.duration < 0.0f)
      in.FailAt(durationAt, "clip '" + clip.name + "' has a negative duration");

    uint32_t arrayCount = in.Count("key time array count", cf::kMaxTracksPerClip, 8);
    timeArrays.resize(arrayCount);
    for (std::vector<float>& times : timeArrays) {
      const uint64_t countAt = in.Offset();
      uint32_t keys = in.Count("key time count", cf::kMaxKeysPerTrack, 4);
      if (keys == 0) in.FailAt(countAt, "key time array is empty");
      const uint64_t timesAt = in.Offset();
      times.resize(keys);
      CopyWords(times.data(), in.Take(size_t(keys) * 4, "key times"), keys);
      for (uint32_t k = 0; k < keys; ++k) {
        const float t = times[k];
        if (!std::isfinite(t) || t < 0.0f || t > clip.duration || (k > 0 && t < times[k - 1])) {
          in.FailAt(timesAt + 4 * uint64_t(k),
                    "key time " + std::to_string(k) + " of clip '" + clip.name +
                        "' is not finite, out of order or past the duration");
        }
      }
    }

    ReadKeyframes(in, clip, boneCount);

    uint32_t trackCount = in.Count("track count", cf::kMaxTracksPerClip, 12);
    clip.tracks.resize(trackCount);
    for (AnimationTrack& track : clip.tracks) {
      const uint64_t trackAt = in.Offset();
      track.bone = in.U32("track bone");
      if (track.bone >= boneCount) {
        in.FailAt(trackAt, "track bone " + std::to_string(track.bone) + " is out of range");
      }
      uint8_t target = in.U8("track target");
      uint8_t interpolation = in.U8("track interpolation");
      if (in.U16("track reserved field") != 0)
        in.FailAt(trackAt + 6, "track reserved field is not 0");
      if (target > uint8_t(TrackTarget::kScale)) in.FailAt(trackAt + 4, "unknown track target");
      if (interpolation > uint8_t(Interpolation::kCubicSpline))
        in.FailAt(trackAt + 5, "unknown track interpolation");
      track.target = TrackTarget(target);
      track.interpolation = Interpolation(interpolation);
      const uint64_t arrayAt = in.Offset();
      uint32_t array = in.U32("track key time array");
      if (array >= arrayCount) {
        in.FailAt(arrayAt, "track key time array " + std::to_string(array) + " is out of range");
      }
      track.times = timeArrays[array];
      // Rotations are stored as 4 floats per value, translations and scales as 3.
      const size_t components = track.target == TrackTarget::kRotation ? 4 : 3;
      const size_t valueCount = track.times.size() * track.ValuesPerKey();
      const uint64_t valuesAt = in.Offset();
      const uint8_t* values = in.Take(valueCount * components * 4, "track values");
      track.values.resize(valueCount);
      if (components == 4) {
        CopyWords(track.values.data(), values, valueCount * 4);
      } else {
        for (size_t v = 0; v < valueCount; ++v) {
          CopyWords(&track.values[v].x, values + 12 * v, 3);
          track.values[v].w = 0.0f;
        }
      }
      if (!AllFinite(&track.values[0].x, valueCount * 4)) {
        in.FailAt(valuesAt, "key value of clip '" + clip.name + "' is not finite");
      }
    }
  }
  in.ExpectEnd("the animation section");
}

}  // namespace engine
