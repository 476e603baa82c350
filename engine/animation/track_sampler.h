#pragma once
// TrackSampler: the default, interpolating sampler. It evaluates a clip's authored tracks at a time
// and writes each bone's local TRS.
//
// Interpolation follows the track, with the formulas of track_evaluator.h (shared with the keyframe
// list and the pipeline): Linear lerps translation and scale and follows slerp for rotation (a
// corrected normalised lerp on the shorter arc); Step holds the key it has passed; CubicSpline is
// the glTF Hermite curve (tangents scaled by the key interval; rotations normalised afterwards).
// Before the first key a track holds its first value, after the last key its last value.
// Quantised tracks (key_quantisation.h) are decoded here, when a track's cursor moves, so playing
// forward each key is decoded once.
//
// With SIMD (see SetPath) the Linear tracks are sampled in lane groups (track_lanes.h): four
// tracks of one kind per group, their current keys kept in structure-of-arrays form and loaded (or
// decoded) into their lane when the cursor moves, blended four lanes at a time with SSE2 or eight
// with AVX2; Step and CubicSpline tracks are evaluated one by one. On the scalar path every track
// is evaluated one by one, a quantised Step or Linear track's two current keys and the one after
// them decoded into a slot of its own. Every path gives the bits of the scalar one.
//
// Layout: one cursor per track of the bound clip (the index of the key at or before the last
// sampled time). Playing forward moves a cursor a key or two at most, so a sample costs amortised
// O(1) per track; seeking, playing backwards or wrapping round a loop falls back to a binary
// search, O(log keys). Per quantised track, in the slot its ranges' index names, the decoded keys
// at its cursor (the scalar path's). The lane groups of the bound tracks, rotations first, and
// their blended values. Bind() sizes all of them (it may allocate); Sample() never allocates.
// One TrackSampler belongs to one playing clip of one character.

#include <cstdint>
#include <vector>

#include "engine/animation/track_lanes.h"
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
  // What a sampler keeps for the tracks it is bound to: a cursor per track of the clip, a
  // decoded-key slot per quantised track (DecodedSlots), its lane groups, and the list of the
  // tracks no lane holds.
  struct Capacity {
    size_t tracks = 0;
    size_t decodedSlots = 0;
    size_t laneGroups = 0;
    size_t lanelessTracks = 0;
    // For `tracks` of `clip`, or every track when `everyTrack`.
    static Capacity For(const AnimationData& clip, Span<const uint32_t> tracks, bool everyTrack);
    // Enough for both.
    Capacity Max(const Capacity& other) const;
    // The bytes it takes, beyond the sampler itself.
    size_t Bytes() const;
  };
  // Sizes the storage so that binding to tracks within `capacity` does not allocate.
  void Reserve(const Capacity& capacity);
  // How many decoded-key slots a sampler bound to `clip` keeps: one per pair of the quantised
  // tracks' ranges (a Step or Linear track has one pair), so a clip of float tracks needs none.
  static size_t DecodedSlots(const AnimationData& clip) { return clip.keyRanges.size() / 2; }

  // Overwrites the channels that the clip animates in `pose` (indexed by bone; `boneCount` long)
  // with their values at `time` seconds. Channels the clip does not animate are left untouched, so
  // callers start from the bind pose. Tracks naming a bone >= boneCount are skipped.
  void Sample(float time, BoneTransform* pose, size_t boneCount);

  // The paths, fastest first where the CPU has it: AVX2 (eight lanes, chosen at run time), SSE2
  // (four lanes, every x86-64 CPU), and the scalar one, for tests and benchmarks. All give the
  // same bits. SetPath falls back to the best path the CPU has when it lacks the one asked for.
  enum class Path : uint8_t { kScalar, kSse2, kAvx2 };
  static Path BestPath();
  static bool PathAvailable(Path path);
  void SetPath(Path path) { path_ = PathAvailable(path) ? path : BestPath(); }
  Path CurrentPath() const { return path_; }
  // SetSimd(false) is SetPath(kScalar); SetSimd(true) the best path.
  void SetSimd(bool enabled) { SetPath(enabled ? BestPath() : Path::kScalar); }
  bool Simd() const { return path_ != Path::kScalar; }

 private:
  static constexpr uint32_t kNoKey = UINT32_MAX;
  // A quantised track's keys `key`, key + 1 and key + 2 (the last key past the end), decoded.
  struct DecodedKeys {
    uint32_t key = kNoKey;
    glm::vec4 value[3];
  };
  // Decodes keys `key` and key + 1 of the quantised `track` into d.value[0] and [1], after a seek
  // (SampleOne decodes key + 2, and shifts the keys along when playing forward).
  void DecodeCurrentKeys(const AnimationTrack& track, DecodedKeys& d, uint32_t key) const;

  // The scalar path for track `i`: cursor, decode, blend or hold, written into the pose.
  void SampleOne(size_t i, float time, BoneTransform* pose, size_t boneCount);
  void Bind(const AnimationData* clip, Span<const uint32_t> tracks, bool everyTrack);
  // Moves lane `lane` of `group` to the key at `time` and loads its keys.
  void LoadLane(TrackLaneGroup& group, int lane, float time) const;
  void SampleLanes(float time, BoneTransform* pose, size_t boneCount);

  const AnimationData* clip_ = nullptr;
  Span<const uint32_t> order_;  // the tracks to evaluate, unless everyTrack_
  bool everyTrack_ = true;
  Path path_ = BestPath();
  std::vector<uint32_t> cursors_;
  std::vector<DecodedKeys> decoded_;
  std::vector<TrackLaneGroup> lanes_;  // rotation groups, then translation and scale groups
  size_t rotationGroups_ = 0;
  std::vector<uint32_t> laneless_;        // the bound tracks no lane holds (Step, CubicSpline)
  std::vector<TrackLaneValues> blended_;  // per group, what the last blend gave
};

// The key index k with times[k] <= time < times[k + 1], starting from `hint`; 0 before the first
// key and count - 1 from the last key on. Exposed for tests.
uint32_t FindKey(const float* times, uint32_t count, float time, uint32_t hint);

}  // namespace engine
