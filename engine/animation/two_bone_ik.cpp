#include "engine/animation/two_bone_ik.h"

#include <algorithm>
#include <cmath>

namespace engine {
namespace {

constexpr float kTiny = 1e-7f;

bool Finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A unit vector perpendicular to unit `v`.
glm::vec3 AnyPerpendicular(const glm::vec3& v) {
  const glm::vec3 axis = std::abs(v.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(v, axis));
}

// `v` without its part along unit `along`, normalised; zero when nothing is left.
glm::vec3 Perpendicular(const glm::vec3& v, const glm::vec3& along) {
  const glm::vec3 rest = v - glm::dot(v, along) * along;
  const float length = glm::length(rest);
  return length > 1e-6f * (glm::length(v) + kTiny) && length > kTiny ? rest / length
                                                                     : glm::vec3(0.0f);
}

}  // namespace

glm::quat RotationBetween(const glm::vec3& from, const glm::vec3& to) {
  const float fromLength = glm::length(from), toLength = glm::length(to);
  if (!(fromLength > kTiny) || !(toLength > kTiny)) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  const glm::vec3 a = from / fromLength, b = to / toLength;
  const float cosine = glm::dot(a, b);
  if (cosine < -0.999999f) return glm::angleAxis(3.14159265358979f, AnyPerpendicular(a));
  // Half-angle form: (1 + cos, a x b) normalised is the rotation by the angle between a and b.
  const glm::vec3 axis = glm::cross(a, b);
  return glm::normalize(glm::quat(1.0f + cosine, axis.x, axis.y, axis.z));
}

TwoBoneIkResult SolveTwoBoneIk(const glm::vec3& root, const glm::vec3& middle, const glm::vec3& end,
                               const glm::vec3& target, const glm::vec3& poleHint) {
  TwoBoneIkResult result;
  result.middle = middle;
  result.end = end;
  if (!Finite(root) || !Finite(middle) || !Finite(end) || !Finite(target)) return result;
  const float upperLength = glm::length(middle - root);
  const float lowerLength = glm::length(end - middle);
  const glm::vec3 toTarget = target - root;
  const float distance = glm::length(toTarget);

  // The direction to the target; with the target on the root, the chain's own direction.
  glm::vec3 direction(0.0f);
  if (distance > kTiny) {
    direction = toTarget / distance;
  } else if (glm::length(end - root) > kTiny) {
    direction = glm::normalize(end - root);
  } else if (upperLength > kTiny) {
    direction = (middle - root) / upperLength;
  } else {
    result.reached = glm::length(end - target) <= 1e-6f;
    return result;
  }

  // The bending side: toward the current knee, else the pole hint, else any perpendicular.
  glm::vec3 side = Perpendicular(middle - root, direction);
  if (side == glm::vec3(0.0f)) side = Perpendicular(end - root, direction);
  if (side == glm::vec3(0.0f) && Finite(poleHint)) side = Perpendicular(poleHint, direction);
  if (side == glm::vec3(0.0f)) side = AnyPerpendicular(direction);

  const float reach =
      std::clamp(distance, std::abs(upperLength - lowerLength), upperLength + lowerLength);
  glm::vec3 newMiddle = root;
  if (upperLength > kTiny) {
    float cosine = 0.0f;
    if (reach > kTiny) {
      cosine = (upperLength * upperLength + reach * reach - lowerLength * lowerLength) /
               (2.0f * upperLength * reach);
    }
    cosine = std::clamp(cosine, -1.0f, 1.0f);
    const float sine = std::sqrt(std::max(0.0f, 1.0f - cosine * cosine));
    newMiddle = root + upperLength * (cosine * direction + sine * side);
    result.upper = RotationBetween(middle - root, newMiddle - root);
  }
  const glm::vec3 endAfterUpper = root + result.upper * (end - root);
  if (lowerLength > kTiny) {
    // Aim the lower bone at the target (at the reachable point when out of reach).
    const glm::vec3 aim = root + reach * direction;
    result.lower = RotationBetween(endAfterUpper - newMiddle, aim - newMiddle);
  }
  result.middle = newMiddle;
  result.end = newMiddle + result.lower * (endAfterUpper - newMiddle);
  result.reached = glm::length(result.end - target) <= 1e-4f * (upperLength + lowerLength + 1.0f);
  return result;
}

}  // namespace engine
