#pragma once
// AnimationTrack: one animated channel (translation, rotation or scale) of one bone, as authored.
//
// A track is a small view record; its keys live in pools owned by the clip (see animation_data.h),
// so loading a clip costs a few allocations instead of two per track. `keyCount` key times start
// at `firstTime` in the clip's keyTimes, non-decreasing, in seconds; several tracks may share one
// run of times. Values start at `firstValue` in the clip's keyValues: one vec4 per key for Step
// and Linear (translation/scale in xyz, w = 0; rotation as quaternion x, y, z, w), and three per
// key for CubicSpline, in glTF order: in-tangent, value, out-tangent. Tangents are stored as
// authored, i.e. already multiplied by the key interval as glTF defines them (per second).
//
// A compiled file's tracks are mostly quantised (key_quantisation.h): their values are then
// 16-bit words in the clip's keyWords from `firstValue`, with their ranges in the clip's keyRanges
// from `firstRange`, and the sampler decodes them as it reads them. Float tracks (the pipeline's,
// and Step and short tracks in files) keep vec4 values in keyValues from `firstValue`.

#include <cstddef>
#include <cstdint>

namespace engine {

enum class TrackTarget : uint8_t { kTranslation = 0, kRotation = 1, kScale = 2 };
enum class Interpolation : uint8_t { kStep = 0, kLinear = 1, kCubicSpline = 2 };
enum class KeyEncoding : uint8_t { kFloat = 0, kQuantised = 1 };

struct AnimationTrack {
  uint32_t bone = 0;
  TrackTarget target = TrackTarget::kTranslation;
  Interpolation interpolation = Interpolation::kLinear;
  KeyEncoding encoding = KeyEncoding::kFloat;
  uint32_t firstTime = 0;  // index into AnimationData::keyTimes
  uint32_t keyCount = 0;
  uint32_t firstValue = 0;  // index into AnimationData::keyValues, or keyWords when quantised
  uint32_t firstRange = 0;  // index into AnimationData::keyRanges when quantised

  size_t KeyCount() const { return keyCount; }
  size_t ValuesPerKey() const { return interpolation == Interpolation::kCubicSpline ? 3 : 1; }
  size_t ValueCount() const { return size_t(keyCount) * ValuesPerKey(); }
  bool Quantised() const { return encoding == KeyEncoding::kQuantised; }
};

}  // namespace engine
