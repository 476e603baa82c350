#pragma once
// AnimationTrack: one animated channel (translation, rotation or scale) of one bone, as authored.
//
// Layout: `times` holds the key times in seconds, non-decreasing. `values` holds one vec4 per key
// for Step and Linear (translation/scale in xyz, rotation as quaternion x, y, z, w), and three per
// key for CubicSpline, in glTF order: in-tangent, value, out-tangent. Tangents are stored as
// authored, i.e. already multiplied by the key interval as glTF defines them (per second).

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace engine {

enum class TrackTarget : uint8_t { kTranslation = 0, kRotation = 1, kScale = 2 };
enum class Interpolation : uint8_t { kStep = 0, kLinear = 1, kCubicSpline = 2 };

struct AnimationTrack {
  uint32_t bone = 0;
  TrackTarget target = TrackTarget::kTranslation;
  Interpolation interpolation = Interpolation::kLinear;
  std::vector<float> times;
  std::vector<glm::vec4> values;

  size_t KeyCount() const { return times.size(); }
  size_t ValuesPerKey() const { return interpolation == Interpolation::kCubicSpline ? 3 : 1; }
};

}  // namespace engine
