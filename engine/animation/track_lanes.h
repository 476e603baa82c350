#pragma once
// Track lanes (TrackLaneGroup): a clip's linear tracks in structure-of-arrays form, four tracks of
// one kind (rotations, or translations and scales) per lane group, for the sampler's SIMD path.
//
// A group holds, per lane, the two keys the track blends between now and their times, each key
// component in its own four-float row (x of lanes 0-3, then y, ...), so that a sample loads whole
// registers: the blend fraction, the slerp-matched rotation blend (rotation_lanes.h) or the lerp,
// and the choice of the held key run on all four lanes at once, and only the results are
// transposed back into the pose. The keys are loaded (and a quantised track's decoded) when the
// sampled time leaves a lane's interval, so playing forward each key is loaded once; a group
// whose lanes are all still inside their intervals costs no scalar work at all.
//
// Layout of one group: key rows a[4][4] and b[4][4] (a translation or scale uses rows 0-2),
// keyTime[4] (the time of key a), interval[4] (to key b; 0 once the last key holds), the times a
// lane's cursor stays for, [validFrom, validTo), then per lane its track, its cursor (the index of
// key a, as the scalar path's cursor moves) and its bone, and a bit per lane whose keys are loaded.
// BlendGroups4 (SSE2) and BlendGroups8 (AVX2, two groups at a time, compiled for AVX2 alone and
// chosen at run time) give the same bits as the scalar blends.

#include <cstdint>

namespace engine {

struct alignas(32) TrackLaneGroup {
  static constexpr int kLanes = 4;
  float a[4][kLanes];
  float b[4][kLanes];
  float keyTime[kLanes];
  float interval[kLanes];
  float validFrom[kLanes];
  float validTo[kLanes];
  uint32_t track[kLanes];
  uint32_t key[kLanes];
  uint32_t bone[kLanes];
  uint32_t count = 0;   // lanes in use; the others hold benign keys and are never stored
  uint32_t loaded = 0;  // bit l: lane l's keys are those of its cursor
};

// A group's blended values: component rows of four lanes, as the key rows.
struct alignas(16) TrackLaneValues {
  float v[4][TrackLaneGroup::kLanes];
};

// The blended values of `count` consecutive groups of one kind at `time`, component rows as in
// the groups: out[g].v[c][lane]. Rotations when `rotation`, else lerps of rows 0-2. The lanes'
// keys must be current for `time`.
void BlendGroups4(const TrackLaneGroup* groups, int count, bool rotation, float time,
                  TrackLaneValues* out);
void BlendGroups8(const TrackLaneGroup* groups, int count, bool rotation, float time,
                  TrackLaneValues* out);
// Whether this CPU runs BlendGroups8 (AVX2, checked once at run time).
bool Avx2Available();

}  // namespace engine
