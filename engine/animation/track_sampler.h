#pragma once
// TrackSampler: the default, interpolating sampler. It evaluates a clip's authored tracks at a time
// and writes each bone's local TRS.
//
// Interpolation follows the track, with the formulas of track_evaluator.h (shared with the keyframe
// list and the pipeline): Linear lerps translation and scale and follows slerp for rotation (a
// corrected normalised lerp on the shorter arc); Step holds the key it has passed; CubicSpline is
// the glTF Hermite curve (tangents scaled by the key interval; rotations normalised afterwards).
// Before the first key a track holds its first value, after the last key its last value.
// Quantised tracks (key_quantisation.h) are decoded here: a Step or Linear track's two current keys
// when its cursor moves, and the key after them ahead of time (so one decode per key playing
// forward, off the path of the samples that need it), kept per track until it moves again. The
// keys decoded ahead are rotations mostly, and those are decoded four at a time.
//
// Linear blends are queued as they are met and done four at a time with SSE2 (see SetSimd), one
// queue for rotations and one for translations and scales; everything else is evaluated as it is
// met.
//
// Layout: one cursor per track of the bound clip (the index of the key at or before the last
// sampled time). Playing forward moves a cursor a key or two at most, so a sample costs amortised
// O(1) per track; seeking, playing backwards or wrapping round a loop falls back to a binary
// search, O(log keys). Per quantised track, in the slot its ranges' index names, the decoded keys
// at its cursor. Bind() sizes both (it may allocate); Sample() never allocates.
// One TrackSampler belongs to one playing clip of one character.

#include <cstdint>
#include <vector>

#include "engine/content/animation_data.h"
#include "engine/content/bone_transform.h"
#include "engine/content/span.h"
#include "engine/content/track_evaluator.h"

namespace engine {

class TrackSampler {
 public:
  // Prepares cursors for `clip`. Call when the clip changes; cheap when the track count is
  // unchanged. Sample() then evaluates every track of the clip, or only `tracks` (indices into the
  // clip's tracks, in the order to evaluate them; the caller keeps them alive while bound), as
  // ClipRestPose::sampledTracks names the tracks that are not held at one value.
  void Bind(const AnimationData* clip);
  void Bind(const AnimationData* clip, Span<const uint32_t> tracks);
  const AnimationData* Clip() const { return clip_; }
  // Sizes the cursor storage for clips of up to `tracks` tracks and `decodedSlots` decoded-key
  // slots (DecodedSlots), so later Bind() calls do not allocate.
  void Reserve(size_t tracks, size_t decodedSlots) {
    cursors_.reserve(tracks);
    decoded_.reserve(decodedSlots);
  }
  // How many decoded-key slots a sampler bound to `clip` keeps: one per pair of the quantised
  // tracks' ranges (a Step or Linear track has one pair), so a clip of float tracks needs none.
  static size_t DecodedSlots(const AnimationData& clip) { return clip.keyRanges.size() / 2; }

  // Overwrites the channels that the clip animates in `pose` (indexed by bone; `boneCount` long)
  // with their values at `time` seconds. Channels the clip does not animate are left untouched, so
  // callers start from the bind pose. Tracks naming a bone >= boneCount are skipped.
  void Sample(float time, BoneTransform* pose, size_t boneCount);

  // Linear tracks are blended four at a time in SSE2 registers where the CPU has them (every
  // x86-64 CPU), with the same operations as BlendKeys, so the same bits. SetSimd(false) forces the
  // scalar path, for tests and benchmarks.
  static bool SimdAvailable();
  void SetSimd(bool enabled) { simd_ = enabled && SimdAvailable(); }
  bool Simd() const { return simd_; }

 private:
  static constexpr uint32_t kNoKey = UINT32_MAX;
  // A quantised track's keys `key`, key + 1 and key + 2 (the last key past the end), decoded.
  struct DecodedKeys {
    uint32_t key = kNoKey;
    glm::vec4 value[3];
  };
  // Rotation keys waiting to be decoded four at a time (DecodeRotations4): only keys a sample
  // does not read yet wait, and the queue is emptied before Sample() returns.
  struct RotationQueue {
    const uint16_t* words[4];
    const glm::vec4* ranges[4];
    glm::vec4* out[4];
    int count = 0;
    void Push(const uint16_t* w, const glm::vec4* r, glm::vec4* o);
    void Flush();
  };
  // Decodes keys `key` and key + 1 of the quantised `track` into d.value[0] and [1], after a seek
  // (Sample decodes key + 2, and shifts the keys along when playing forward).
  void DecodeCurrentKeys(const AnimationTrack& track, DecodedKeys& d, uint32_t key) const;

  const AnimationData* clip_ = nullptr;
  Span<const uint32_t> order_;  // the tracks to evaluate, unless everyTrack_
  bool everyTrack_ = true;
  bool simd_ = SimdAvailable();
  std::vector<uint32_t> cursors_;
  std::vector<DecodedKeys> decoded_;
};

// The key index k with times[k] <= time < times[k + 1], starting from `hint`; 0 before the first
// key and count - 1 from the last key on. Exposed for tests.
uint32_t FindKey(const float* times, uint32_t count, float time, uint32_t hint);

}  // namespace engine
