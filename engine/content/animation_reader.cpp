#include "engine/content/animation_reader.h"

#include <algorithm>
#include <cmath>

#include "engine/content/finite_copy.h"
#include "engine/content/key_quantisation.h"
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

// What the track records ahead hold, so the pools are sized once. It stops quietly at the first
// record it cannot follow; the real pass then reports that record.
struct PoolSizes {
  size_t values = 0, words = 0, ranges = 0;
};

// Bytes of a track's stored keys and ranges after its 12-byte record.
size_t StoredBytes(TrackTarget target, Interpolation interpolation, KeyEncoding encoding,
                   uint32_t keys) {
  const size_t perKey = interpolation == Interpolation::kCubicSpline ? 3 : 1;
  if (encoding == KeyEncoding::kFloat) return size_t(keys) * perKey * RangeComponents(target) * 4;
  const size_t rangeFloats = interpolation == Interpolation::kCubicSpline
                                 ? 2 * RangeComponents(target) + 2 * TangentWords(target)
                                 : 2 * RangeComponents(target);
  return rangeFloats * 4 + size_t(keys) * QuantisedWordsPerKey(target, interpolation) * 2;
}

PoolSizes CountPools(ByteReader in, uint32_t trackCount, const std::vector<uint32_t>& runKeys) {
  PoolSizes total;
  for (uint32_t i = 0; i < trackCount && in.Remaining() >= 12; ++i) {
    const uint8_t* header = in.Take(12, "track");
    const uint8_t target = header[4], interpolation = header[5], encoding = header[6];
    const uint32_t run = LoadU32(header + 8);
    if (target > uint8_t(TrackTarget::kScale) ||
        interpolation > uint8_t(Interpolation::kCubicSpline) ||
        encoding > uint8_t(KeyEncoding::kQuantised) || run >= runKeys.size())
      break;
    const TrackTarget t = TrackTarget(target);
    const Interpolation n = Interpolation(interpolation);
    const size_t bytes = StoredBytes(t, n, KeyEncoding(encoding), runKeys[run]);
    if (bytes > in.Remaining()) break;
    in.Take(bytes, "track values");
    if (encoding == uint8_t(KeyEncoding::kFloat)) {
      total.values += size_t(runKeys[run]) * (n == Interpolation::kCubicSpline ? 3 : 1);
    } else {
      total.words += size_t(runKeys[run]) * QuantisedWordsPerKey(t, n);
      total.ranges += QuantisedRangeCount(n);
    }
  }
  return total;
}

// Reads one range pair (min, step) of `components` floats; every float finite, every step >= 0,
// and for rotations every kept component within [-1, 1] at both ends.
void ReadRange(ByteReader& in, const AnimationData& clip, size_t components, uint32_t quanta,
               bool unitComponents, glm::vec4* range) {
  const uint64_t at = in.Offset();
  range[0] = range[1] = glm::vec4(0.0f);
  for (size_t c = 0; c < components; ++c) range[0][int(c)] = in.F32("key range minimum");
  for (size_t c = 0; c < components; ++c) range[1][int(c)] = in.F32("key range step");
  for (int c = 0; c < int(components); ++c) {
    const float low = range[0][c], step = range[1][c], high = low + step * float(quanta);
    if (!std::isfinite(low) || !std::isfinite(step) || !std::isfinite(high))
      in.FailAt(at, "key range of clip '" + clip.name + "' is not finite");
    if (step < 0.0f) in.FailAt(at, "key range of clip '" + clip.name + "' has a negative step");
    if (unitComponents && (low < -1.0f || high > 1.0f))
      in.FailAt(at, "rotation key range of clip '" + clip.name + "' is outside [-1, 1]");
  }
}

// Every smallest-three value of a quantised rotation track must name its largest component as
// the dropped one: the kept components' squares sum to at most 1, and none is larger than the
// rebuilt one by more than a quantum.
void CheckRotations(const ByteReader& in, const AnimationData& clip, const AnimationTrack& track,
                    const uint16_t* words, uint64_t wordsAt) {
  const glm::vec4* range = clip.Ranges(track);
  const size_t perKey = QuantisedWordsPerKey(track.target, track.interpolation);
  const size_t valueAt =
      track.interpolation == Interpolation::kCubicSpline ? TangentWords(track.target) : 0;
  const float slack = 1e-4f + std::max({range[1].x, range[1].y, range[1].z, range[1].w});
  for (uint32_t k = 0; k < track.keyCount; ++k) {
    const uint16_t* value = words + k * perKey + valueAt;
    const SmallestThree s = UnpackSmallestThree(value);
    float sum = 0.0f, largestKept = 0.0f;
    for (int i = 0; i < 3; ++i) {
      const int c = kKeptComponents[s.dropped][i];
      const float q = range[0][c] + float(s.kept[i]) * range[1][c];
      sum += q * q;
      largestKept = std::max(largestKept, std::fabs(q));
    }
    // largestKept > dropped + slack, with dropped = sqrt(1 - sum), compared in squares.
    const float rest = sum < 1.0f ? 1.0f - sum : 0.0f;
    const float over = largestKept - slack;
    if (sum > 1.0f + slack || (over > 0.0f && over * over > rest)) {
      in.FailAt(wordsAt + 2 * (k * perKey + valueAt),
                "rotation key " + std::to_string(k) + " of clip '" + clip.name +
                    "' drops component " + std::to_string(s.dropped) +
                    ", which is not its largest (a bad smallest-three index)");
    }
  }
}

}  // namespace

void AnimationReader::Read(ByteReader& in, RawAnimatedModel& skeleton) {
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
    // Sized once; bounded by the bytes left, so a hostile count cannot make them huge. Should the
    // count fall short, the pools grow as tracks are read, and are trimmed to what they use.
    const PoolSizes pools = CountPools(in, trackCount, runKeys);
    clip.keyValues.resize(pools.values);
    clip.keyWords.resize(pools.words);
    clip.keyRanges.resize(pools.ranges);
    size_t usedValues = 0, usedWords = 0, usedRanges = 0;
    for (AnimationTrack& track : clip.tracks) {
      const uint64_t trackAt = in.Offset();
      track.bone = in.U32("track bone");
      if (track.bone >= boneCount) {
        in.FailAt(trackAt, "track bone " + std::to_string(track.bone) + " is out of range");
      }
      uint8_t target = in.U8("track target");
      uint8_t interpolation = in.U8("track interpolation");
      uint8_t encoding = in.U8("track key encoding");
      if (in.U8("track reserved field") != 0)
        in.FailAt(trackAt + 7, "track reserved field is not 0");
      if (target > uint8_t(TrackTarget::kScale)) in.FailAt(trackAt + 4, "unknown track target");
      if (interpolation > uint8_t(Interpolation::kCubicSpline))
        in.FailAt(trackAt + 5, "unknown track interpolation");
      if (encoding > uint8_t(KeyEncoding::kQuantised))
        in.FailAt(trackAt + 6, "unknown track key encoding");
      track.target = TrackTarget(target);
      track.interpolation = Interpolation(interpolation);
      track.encoding = KeyEncoding(encoding);
      const uint64_t arrayAt = in.Offset();
      uint32_t run = in.U32("track key time array");
      if (run >= runCount) {
        in.FailAt(arrayAt, "track key time array " + std::to_string(run) + " is out of range");
      }
      track.firstTime = runFirst[run];
      track.keyCount = runKeys[run];
      if (track.Quantised()) {
        const size_t rangeCount = QuantisedRangeCount(track.interpolation);
        track.firstRange = uint32_t(usedRanges);
        usedRanges += rangeCount;
        if (usedRanges > clip.keyRanges.size()) clip.keyRanges.resize(usedRanges);
        const bool rotation = track.target == TrackTarget::kRotation;
        glm::vec4* ranges = clip.keyRanges.data() + track.firstRange;
        ReadRange(in, clip, RangeComponents(track.target),
                  rotation ? kRotationQuantumMax : kVectorQuantumMax, rotation, ranges);
        if (rangeCount == 4)
          ReadRange(in, clip, TangentWords(track.target), kVectorQuantumMax, false, ranges + 2);
        const size_t wordCount =
            size_t(track.keyCount) * QuantisedWordsPerKey(track.target, track.interpolation);
        const uint64_t wordsAt = in.Offset();
        const uint8_t* stored = in.Take(wordCount * 2, "track key words");
        track.firstValue = uint32_t(usedWords);
        usedWords += wordCount;
        if (usedWords > clip.keyWords.size()) clip.keyWords.resize(usedWords);
        uint16_t* words = clip.keyWords.data() + track.firstValue;
        for (size_t w = 0; w < wordCount; ++w) words[w] = LoadU16(stored + 2 * w);
        if (rotation) CheckRotations(in, clip, track, words, wordsAt);
        continue;
      }
      // Float values: rotations as 4 floats per value, translations and scales as 3.
      const size_t components = RangeComponents(track.target);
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
    clip.keyWords.resize(usedWords);
    clip.keyRanges.resize(usedRanges);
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
