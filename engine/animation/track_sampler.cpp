#include "engine/animation/track_sampler.h"

#include <algorithm>
#include <limits>

#include "engine/content/key_quantisation.h"
#include "engine/content/track_channel.h"

namespace engine {

namespace {

// How far a cursor walks forward before a binary search is cheaper.
constexpr uint32_t kMaxForwardSteps = 4;
constexpr float kInfinity = std::numeric_limits<float>::infinity();

bool InLanes(const AnimationTrack& track) {
  return track.keyCount > 0 && track.interpolation == Interpolation::kLinear;
}

// Visits the bound tracks: every track of `clip`, or the listed ones.
template <typename Visit>
void ForBoundTracks(const AnimationData& clip, Span<const uint32_t> tracks, bool everyTrack,
                    Visit visit) {
  const size_t count = everyTrack ? clip.tracks.size() : tracks.size();
  for (size_t n = 0; n < count; ++n) visit(everyTrack ? uint32_t(n) : tracks[n]);
}

// Key `key` of a Linear track into column `lane` of the four rows.
void LoadKey(const AnimationData& clip, const AnimationTrack& track, uint32_t key,
             float (*rows)[TrackLaneGroup::kLanes], int lane) {
  const glm::vec4 v = track.Quantised()
                          ? DecodeQuantisedValue(track, clip.Words(track), clip.Ranges(track), key)
                          : clip.Values(track)[key];
  rows[0][lane] = v.x;
  rows[1][lane] = v.y;
  rows[2][lane] = v.z;
  rows[3][lane] = v.w;
}

}  // namespace

TrackSampler::Path TrackSampler::BestPath() {
  if (PathAvailable(Path::kAvx2)) return Path::kAvx2;
  if (PathAvailable(Path::kSse2)) return Path::kSse2;
  return Path::kScalar;
}

bool TrackSampler::PathAvailable(Path path) {
  switch (path) {
    case Path::kScalar:
      return true;
    case Path::kSse2:
#ifdef WALKER_ROTATION_LANES_SSE2
      return true;
#else
      return false;
#endif
    case Path::kAvx2:
      return Avx2Available();
  }
  return false;
}

uint32_t FindKey(const float* times, uint32_t count, float time, uint32_t hint) {
  if (count == 0 || time <= times[0]) return 0;
  if (hint >= count) hint = count - 1;
  if (times[hint] <= time) {
    // Forward playback: a few steps cover every ordinary frame.
    for (uint32_t step = 0; step < kMaxForwardSteps; ++step) {
      if (hint + 1 >= count || time < times[hint + 1]) return hint;
      ++hint;
    }
  }
  // Seek, backwards or wrap: the last key whose time is <= time.
  const float* upper = std::upper_bound(times, times + count, time);
  return static_cast<uint32_t>(upper - times) - 1;
}

// The cursor's move, shared by the scalar path and the lanes so that both reach the same key:
// the common case is inline (still inside the interval, or one key forward).
static uint32_t MoveCursor(const float* times, uint32_t count, float time, uint32_t key) {
  if (key + 1 < count && time >= times[key + 1]) {
    return key + 2 >= count || time < times[key + 2] ? key + 1 : FindKey(times, count, time, key);
  }
  if (key >= count || time < times[key]) return FindKey(times, count, time, key);
  return key;
}

TrackSampler::Capacity TrackSampler::Capacity::For(const AnimationData& clip,
                                                   Span<const uint32_t> tracks, bool everyTrack) {
  size_t rotations = 0, vectors = 0;
  Capacity capacity;
  capacity.tracks = clip.tracks.size();
  capacity.decodedSlots = DecodedSlots(clip);
  ForBoundTracks(clip, tracks, everyTrack, [&](uint32_t i) {
    const AnimationTrack& track = clip.tracks[i];
    if (!InLanes(track)) {
      if (track.keyCount > 0) ++capacity.lanelessTracks;
      return;
    }
    ++(track.target == TrackTarget::kRotation ? rotations : vectors);
  });
  constexpr size_t kLanes = TrackLaneGroup::kLanes;
  capacity.laneGroups = (rotations + kLanes - 1) / kLanes + (vectors + kLanes - 1) / kLanes;
  return capacity;
}

TrackSampler::Capacity TrackSampler::Capacity::Max(const Capacity& other) const {
  Capacity both;
  both.tracks = std::max(tracks, other.tracks);
  both.decodedSlots = std::max(decodedSlots, other.decodedSlots);
  both.laneGroups = std::max(laneGroups, other.laneGroups);
  both.lanelessTracks = std::max(lanelessTracks, other.lanelessTracks);
  return both;
}

size_t TrackSampler::Capacity::Bytes() const {
  return tracks * sizeof(uint32_t) + decodedSlots * sizeof(DecodedKeys) +
         laneGroups * (sizeof(TrackLaneGroup) + sizeof(TrackLaneValues)) +
         lanelessTracks * sizeof(uint32_t);
}

void TrackSampler::Reserve(const Capacity& capacity) {
  cursors_.reserve(capacity.tracks);
  decoded_.reserve(capacity.decodedSlots);
  lanes_.reserve(capacity.laneGroups);
  blended_.reserve(capacity.laneGroups);
  laneless_.reserve(capacity.lanelessTracks);
}

void TrackSampler::Bind(const AnimationData* clip) {
  Bind(clip, Span<const uint32_t>(), true);
}

void TrackSampler::Bind(const AnimationData* clip, Span<const uint32_t> tracks) {
  Bind(clip, tracks, false);
}

void TrackSampler::Bind(const AnimationData* clip, Span<const uint32_t> tracks, bool everyTrack) {
  clip_ = clip;
  order_ = tracks;
  everyTrack_ = everyTrack;
  cursors_.assign(clip ? clip->tracks.size() : 0, 0u);
  decoded_.assign(clip ? DecodedSlots(*clip) : 0, DecodedKeys{});
  lanes_.clear();
  laneless_.clear();
  rotationGroups_ = 0;
  if (clip == nullptr) {
    blended_.clear();
    return;
  }
  // Rotation lanes first, then translations and scales; a group's unused lanes keep benign keys
  // (an identity held forever) and are never stored.
  TrackLaneGroup empty;
  for (int c = 0; c < 4; ++c) {
    for (int l = 0; l < TrackLaneGroup::kLanes; ++l)
      empty.a[c][l] = empty.b[c][l] = c == 3 ? 1.0f : 0.0f;
  }
  for (int l = 0; l < TrackLaneGroup::kLanes; ++l) {
    empty.keyTime[l] = 0.0f;
    empty.interval[l] = 0.0f;
    empty.validFrom[l] = -kInfinity;
    empty.validTo[l] = kInfinity;
    empty.track[l] = 0;
    empty.key[l] = 0;
    empty.bone[l] = 0;
  }
  for (bool rotations : {true, false}) {
    const size_t first = lanes_.size();
    ForBoundTracks(*clip, tracks, everyTrack, [&](uint32_t i) {
      const AnimationTrack& track = clip->tracks[i];
      if (!InLanes(track)) {
        if (rotations && track.keyCount > 0) laneless_.push_back(i);
        return;
      }
      if ((track.target == TrackTarget::kRotation) != rotations) return;
      if (lanes_.size() == first || lanes_.back().count == TrackLaneGroup::kLanes) {
        lanes_.push_back(empty);
      }
      TrackLaneGroup& group = lanes_.back();
      const uint32_t lane = group.count++;
      group.track[lane] = i;
      group.bone[lane] = track.bone;
      group.key[lane] = 0;                // where the scalar path's cursor starts
      group.validFrom[lane] = kInfinity;  // not loaded: every time is outside
      group.validTo[lane] = -kInfinity;
    });
    if (rotations) rotationGroups_ = lanes_.size();
  }
  blended_.resize(lanes_.size());
}

void TrackSampler::DecodeCurrentKeys(const AnimationTrack& track, DecodedKeys& d,
                                     uint32_t key) const {
  const uint32_t last = track.keyCount - 1;
  for (uint32_t k = 0; k < 2; ++k) {
    d.value[k] = DecodeQuantisedValue(track, clip_->Words(track), clip_->Ranges(track),
                                      std::min(key + k, last));
  }
}

void TrackSampler::LoadLane(TrackLaneGroup& group, int lane, float time) const {
  const AnimationTrack& track = clip_->tracks[group.track[lane]];
  const float* times = clip_->Times(track);
  const uint32_t count = track.keyCount;
  const uint32_t previous = group.key[lane];
  const uint32_t key = MoveCursor(times, count, time, previous);
  const uint32_t bit = 1u << lane;
  const uint32_t last = count - 1;
  if (key != previous || !(group.loaded & bit)) {
    if ((group.loaded & bit) && key == previous + 1) {
      // Playing forward: key a is the old key b.
      for (int c = 0; c < 4; ++c) group.a[c][lane] = group.b[c][lane];
    } else {
      LoadKey(*clip_, track, key, group.a, lane);
    }
    LoadKey(*clip_, track, std::min(key + 1, last), group.b, lane);
    group.loaded |= bit;
  }
  group.key[lane] = key;
  group.keyTime[lane] = times[key];
  // Before the first key the cursor stays at 0 too.
  group.validFrom[lane] = key == 0 ? -kInfinity : times[key];
  if (key + 1 < count) {
    group.validTo[lane] = times[key + 1];
    group.interval[lane] = times[key + 1] - times[key];
  } else {
    group.validTo[lane] = kInfinity;
    group.interval[lane] = 0.0f;
  }
}

void TrackSampler::SampleLanes(float time, BoneTransform* pose, size_t boneCount) {
#ifdef WALKER_ROTATION_LANES_SSE2
  // Lanes whose time left their interval move their cursors and load their keys; a group whose
  // lanes all stay costs one comparison.
  const __m128 now = _mm_set1_ps(time);
  for (TrackLaneGroup& group : lanes_) {
    const __m128 outside = _mm_or_ps(_mm_cmplt_ps(now, _mm_load_ps(group.validFrom)),
                                     _mm_cmpge_ps(now, _mm_load_ps(group.validTo)));
    uint32_t moved = uint32_t(_mm_movemask_ps(outside)) & ((1u << group.count) - 1u);
    while (moved != 0) {
      const int lane = __builtin_ctz(moved);
      LoadLane(group, lane, time);
      moved &= moved - 1;
    }
  }
  const int rotations = int(rotationGroups_);
  const int vectors = int(lanes_.size() - rotationGroups_);
  auto blend = path_ == Path::kAvx2 ? BlendGroups8 : BlendGroups4;
  blend(lanes_.data(), rotations, true, time, blended_.data());
  blend(lanes_.data() + rotations, vectors, false, time, blended_.data() + rotations);

  for (size_t g = 0; g < lanes_.size(); ++g) {
    const TrackLaneGroup& group = lanes_[g];
    const TrackLaneValues& values = blended_[g];
    __m128 x = _mm_load_ps(values.v[0]), y = _mm_load_ps(values.v[1]);
    __m128 z = _mm_load_ps(values.v[2]), w = _mm_load_ps(values.v[3]);
    _MM_TRANSPOSE4_PS(x, y, z, w);
    const __m128 lane[4] = {x, y, z, w};
    const bool rotation = g < rotationGroups_;
    for (uint32_t l = 0; l < group.count; ++l) {
      const uint32_t bone = group.bone[l];
      if (bone >= boneCount) continue;
      BoneTransform& target = pose[bone];
      if (rotation) {
        _mm_storeu_ps(&target.rotation.x, lane[l]);
      } else {
        const TrackTarget kind = clip_->tracks[group.track[l]].target;
        float* out = kind == TrackTarget::kTranslation ? &target.translation.x : &target.scale.x;
        _mm_storel_pi(reinterpret_cast<__m64*>(out), lane[l]);
        _mm_store_ss(out + 2, _mm_movehl_ps(lane[l], lane[l]));
      }
    }
  }
#else
  static_cast<void>(time);
  static_cast<void>(pose);
  static_cast<void>(boneCount);
#endif
}

void TrackSampler::SampleOne(size_t i, float time, BoneTransform* pose, size_t boneCount) {
  const AnimationTrack& track = clip_->tracks[i];
  const uint32_t count = track.keyCount;
  if (count == 0 || track.bone >= boneCount) return;
  const float* times = clip_->Times(track);
  const uint32_t key = MoveCursor(times, count, time, cursors_[i]);
  cursors_[i] = key;

  const bool cubic = track.interpolation == Interpolation::kCubicSpline;
  const uint32_t stride = cubic ? 3 : 1;
  const uint32_t valueOffset = cubic ? 1 : 0;  // skip the in-tangent
  // The values from key `key` on: a float track's own, or a quantised Step or Linear track's two
  // current keys, decoded when its cursor moved (then `at` is 0). A quantised cubic track (no
  // shared asset has one) decodes its segment from the clip each time.
  const glm::vec4* values;
  uint32_t at = key;
  if (!track.Quantised()) {
    values = clip_->Values(track);
  } else if (!cubic) {
    DecodedKeys& decoded = decoded_[track.firstRange / 2];
    if (decoded.key != key) {
      if (decoded.key != kNoKey && decoded.key + 1 == key) {
        // Playing forward: the two keys needed now were decoded a move ago.
        decoded.value[0] = decoded.value[1];
        decoded.value[1] = decoded.value[2];
      } else {
        DecodeCurrentKeys(track, decoded, key);
      }
      // The key after them, for the next move.
      decoded.value[2] = DecodeQuantisedValue(track, clip_->Words(track), clip_->Ranges(track),
                                              std::min(key + 2, count - 1));
      decoded.key = key;
    }
    values = decoded.value;
    at = 0;
  } else {
    SetChannel(pose[track.bone], track.target,
               key + 1 >= count || time <= times[key] ? HeldKey(*clip_, track, key)
                                                      : SampleSegment(*clip_, track, key, time));
    return;
  }
  glm::vec4 value;
  if (key + 1 >= count || time <= times[key] || track.interpolation == Interpolation::kStep) {
    value = values[at * stride + valueOffset];
  } else {
    const float interval = times[key + 1] - times[key];
    const float offset = time - times[key];
    const float t = interval > 0.0f ? offset / interval : 0.0f;
    value = EvaluateSegment(track, values, at, interval, t);
  }
  SetChannel(pose[track.bone], track.target, value);
}

void TrackSampler::Sample(float time, BoneTransform* pose, size_t boneCount) {
  if (clip_ == nullptr) return;
  if (path_ == Path::kScalar) {
    ForBoundTracks(*clip_, order_, everyTrack_,
                   [&](uint32_t i) { SampleOne(i, time, pose, boneCount); });
    return;
  }
  SampleLanes(time, pose, boneCount);
  for (uint32_t i : laneless_) SampleOne(i, time, pose, boneCount);
}

}  // namespace engine
