#include "engine/content/animation_reader.h"

#include <cmath>

#include "engine/content/finite_copy.h"
#include "engine/content/keyframe_list.h"

namespace engine {

namespace cf = content_format;

static_assert(sizeof(glm::vec4) == 16, "tracks hold packed vec4 values");

namespace {

// The fast checks below test whole blocks with branch-free loops; only when one fails does a slow
// scan find the first bad item, so every error still names its item and byte offset.

// True when the run is non-decreasing and inside [0, duration].
// The run is already known to be finite.
bool TimesValid(const float* times, size_t count, float duration) {
  if (count == 0) return false;
  bool bad = times[0] < 0.0f || times[count - 1] > duration;
  for (size_t k = 1; k < count; ++k) bad |= times[k] < times[k - 1];
  return !bad;
}

[[noreturn]] void FailOnTimes(const ByteReader& in, const AnimationData& clip, const float* times,
                              uint32_t count, uint64_t timesAt) {
  for (uint32_t k = 0; k < count; ++k) {
    const float t = times[k];
    if (!std::isfinite(t) || t < 0.0f || t > clip.duration || (k > 0 && t < times[k - 1])) {
      in.FailAt(timesAt + 4 * uint64_t(k),
                "key time " + std::to_string(k) + " of clip '" + clip.name +
                    "' is not finite, out of order or past the duration");
    }
  }
  in.FailAt(timesAt, "key times of clip '" + clip.name + "' are invalid");
}

// Sums the values of the track records ahead, so the pool is sized once. It stops quietly at the
// first record it cannot follow; the real pass then reports that record.
size_t CountTrackValues(ByteReader in, uint32_t trackCount, const std::vector<uint32_t>& runKeys) {
  size_t total = 0;
  for (uint32_t i = 0; i < trackCount && in.Remaining() >= 12; ++i) {
    const uint8_t* header = in.Take(12, "track");
    const uint8_t target = header[4], interpolation = header[5];
    const uint32_t run = LoadU32(header + 8);
    if (target > uint8_t(TrackTarget::kScale) ||
        interpolation > uint8_t(Interpolation::kCubicSpline) || run >= runKeys.size())
      break;
    const size_t values =
        size_t(runKeys[run]) * (interpolation == uint8_t(Interpolation::kCubicSpline) ? 3 : 1);
    const size_t bytes = values * (target == uint8_t(TrackTarget::kRotation) ? 16 : 12);
    if (bytes > in.Remaining()) break;
    in.Take(bytes, "track values");
    total += values;
  }
  return total;
}

}  // namespace

void AnimationReader::Read(ByteReader& in, AnimatedModelData& skeleton) {
  const uint32_t boneCount = uint32_t(skeleton.BoneCount());
  uint32_t clipCount = in.Count("clip count", cf::kMaxClips, 20);
  skeleton.animations.resize(clipCount);
  // Per stored key time run: where it starts in the clip's keyTimes and how many keys it has.
  std::vector<uint32_t> runFirst, runKeys;
  for (AnimationData& clip : skeleton.animations) {
    clip.name = in.String("clip name");
    const uint64_t durationAt = in.Offset();
    clip.duration = in.FiniteF32("clip duration");
    if (clip.duration < 0.0f)
      in.FailAt(durationAt, "clip '" + clip.name + "' has a negative duration");

    uint32_t runCount = in.Count("key time array count", cf::kMaxTracksPerClip, 8);
    runFirst.resize(runCount);
    runKeys.resize(runCount);
    for (uint32_t r = 0; r < runCount; ++r) {
      const uint64_t countAt = in.Offset();
      uint32_t keys = in.Count("key time count", cf::kMaxKeysPerTrack, 4);
      if (keys == 0) in.FailAt(countAt, "key time array is empty");
      const uint64_t timesAt = in.Offset();
      const uint8_t* stored = in.Take(size_t(keys) * 4, "key times");
      runFirst[r] = uint32_t(clip.keyTimes.size());
      runKeys[r] = keys;
      clip.keyTimes.resize(clip.keyTimes.size() + keys);
      float* times = clip.keyTimes.data() + runFirst[r];
      if (!CopyFiniteWords(times, stored, keys) || !TimesValid(times, keys, clip.duration))
        FailOnTimes(in, clip, times, keys, timesAt);
    }

    uint32_t trackCount = in.Count("track count", cf::kMaxTracksPerClip, 12);
    clip.tracks.resize(trackCount);
    // Sized once; bounded by the bytes left, so a hostile count cannot make it huge. Should the
    // count fall short, the pool grows as tracks are read, and is trimmed to what they use.
    clip.keyValues.resize(CountTrackValues(in, trackCount, runKeys));
    size_t usedValues = 0;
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
      uint32_t run = in.U32("track key time array");
      if (run >= runCount) {
        in.FailAt(arrayAt, "track key time array " + std::to_string(run) + " is out of range");
      }
      track.firstTime = runFirst[run];
      track.keyCount = runKeys[run];
      // Rotations are stored as 4 floats per value, translations and scales as 3.
      const size_t components = track.target == TrackTarget::kRotation ? 4 : 3;
      const size_t valueCount = track.ValueCount();
      const uint64_t valuesAt = in.Offset();
      const uint8_t* stored = in.Take(valueCount * components * 4, "track values");
      track.firstValue = uint32_t(usedValues);
      usedValues += valueCount;
      if (usedValues > clip.keyValues.size()) clip.keyValues.resize(usedValues);
      glm::vec4* values = clip.keyValues.data() + track.firstValue;
      const bool finite = components == 4 ? CopyFiniteWords(values, stored, valueCount * 4)
                                          : CopyFiniteVec3s(values, stored, valueCount);
      if (!finite) {
        in.FailAt(valuesAt, "key value of clip '" + clip.name + "' is not finite");
      }
    }
    clip.keyValues.resize(usedValues);
    // The derived list has at most one keyframe per track key; the compiler keeps that total
    // within the limit, so a file over it is refused before the list is built.
    uint64_t trackKeys = 0;
    for (const AnimationTrack& track : clip.tracks) trackKeys += track.keyCount;
    if (trackKeys > cf::kMaxKeyframesPerClip) {
      in.Fail("clip '" + clip.name + "' has " + std::to_string(trackKeys) +
              " track keys, more than the keyframe limit");
    }
    BuildKeyframes(clip, skeleton.bonesBindPose);
  }
  in.ExpectEnd("the animation section");
}

}  // namespace engine
