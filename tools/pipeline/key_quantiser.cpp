#include "tools/pipeline/key_quantiser.h"

#include <algorithm>
#include <cmath>

namespace pipeline {

using engine::AnimationTrack;
using engine::Interpolation;
using engine::kKeptComponents;
using engine::kRotationQuantumMax;
using engine::kValueWords;
using engine::kVectorQuantumMax;
using engine::TrackTarget;
namespace {

// min and step of each component over `values` (only the components `use` says), so that the
// largest quantum, `quanta`, lands on the maximum.
struct RangeBuilder {
  glm::vec4 low{0.0f}, high{0.0f};
  bool seen[4] = {false, false, false, false};

  void Add(int component, float v) {
    if (!seen[component]) {
      low[component] = high[component] = v;
      seen[component] = true;
    }
    low[component] = std::min(low[component], v);
    high[component] = std::max(high[component], v);
  }
  void Write(std::vector<glm::vec4>& out, uint32_t quanta) const {
    out.push_back(low);
    out.push_back((high - low) / float(quanta));
  }
};

uint32_t Quantum(float v, float low, float step, uint32_t quanta) {
  if (!(step > 0.0f)) return 0;
  const float q = std::round((v - low) / step);
  return uint32_t(std::clamp(q, 0.0f, float(quanta)));
}

glm::vec4 Unit(const glm::vec4& q) {
  const float length = glm::length(q);
  return length > 0.0f ? q / length : glm::vec4(0, 0, 0, 1);
}

// The largest component (the first of equals) of a rotation.
int Largest(const glm::vec4& q) {
  int largest = 0;
  for (int c = 1; c < 4; ++c)
    if (std::fabs(q[c]) > std::fabs(q[largest])) largest = c;
  return largest;
}

float MaxError(const glm::vec4& a, const glm::vec4& b) {
  const glm::vec4 d = glm::abs(a - b);
  return std::max({d.x, d.y, d.z, d.w});
}

}  // namespace

QuantisedTrack QuantiseTrack(TrackTarget target, Interpolation interpolation,
                             const glm::vec4* values, size_t keyCount) {
  QuantisedTrack out;
  const bool rotation = target == TrackTarget::kRotation;
  const bool cubic = interpolation == Interpolation::kCubicSpline;
  const size_t perKey = cubic ? 3 : 1;
  const size_t valueSlot = cubic ? 1 : 0;
  const int tangentComponents = int(engine::TangentWords(target));
  // Step and Linear rotations are blended and normalised at run time, so their unit form is what
  // is kept; cubic ones are kept as authored (the curve runs through them before it is normalised).
  auto value = [&](size_t k) {
    const glm::vec4 v = values[k * perKey + valueSlot];
    return rotation && !cubic ? Unit(v) : v;
  };

  RangeBuilder valueRange, tangentRange;
  for (size_t k = 0; k < keyCount; ++k) {
    const glm::vec4 v = value(k);
    if (rotation) {
      const int largest = Largest(Unit(v));
      for (int c = 0; c < 4; ++c)
        if (c != largest) valueRange.Add(c, Unit(v)[c]);
    } else {
      for (int c = 0; c < 3; ++c) valueRange.Add(c, v[c]);
    }
    if (cubic) {
      for (size_t slot : {size_t(0), size_t(2)})
        for (int c = 0; c < tangentComponents; ++c) tangentRange.Add(c, values[k * 3 + slot][c]);
    }
  }
  valueRange.Write(out.ranges, rotation ? kRotationQuantumMax : kVectorQuantumMax);
  if (cubic) tangentRange.Write(out.ranges, kVectorQuantumMax);

  const size_t wordsPerKey = engine::QuantisedWordsPerKey(target, interpolation);
  out.words.resize(keyCount * wordsPerKey);
  const glm::vec4* ranges = out.ranges.data();
  auto writePlain = [&](uint16_t* words, const glm::vec4& v, const glm::vec4* range,
                        int components) {
    for (int c = 0; c < components; ++c)
      words[c] = uint16_t(Quantum(v[c], range[0][c], range[1][c], kVectorQuantumMax));
  };
  for (size_t k = 0; k < keyCount; ++k) {
    uint16_t* key = out.words.data() + k * wordsPerKey;
    uint16_t* valueWords = key + (cubic ? tangentComponents : 0);
    const glm::vec4 v = value(k);
    if (rotation) {
      const glm::vec4 q = Unit(v);
      const int largest = Largest(q);
      uint64_t bits = uint64_t(q[largest] < 0.0f) << 47 | uint64_t(largest) << 45;
      for (int i = 0; i < 3; ++i) {
        const int c = kKeptComponents[largest][i];
        bits |= uint64_t(Quantum(q[c], ranges[0][c], ranges[1][c], kRotationQuantumMax))
                << (30 - 15 * i);
      }
      for (int w = 0; w < 3; ++w) valueWords[w] = uint16_t(bits >> (16 * w));
    } else {
      writePlain(valueWords, v, ranges, 3);
    }
    if (cubic) {
      writePlain(key, values[k * 3], ranges + 2, tangentComponents);
      writePlain(key + tangentComponents + kValueWords, values[k * 3 + 2], ranges + 2,
                 tangentComponents);
    }
  }

  // A value that is not finite has no range: the error says so, and the caller keeps the floats.
  for (size_t v = 0; v < keyCount * perKey; ++v) {
    if (!std::isfinite(values[v].x + values[v].y + values[v].z + values[v].w)) {
      out.valueError = out.tangentError = INFINITY;
      return out;
    }
  }
  AnimationTrack track;
  track.target = target;
  track.interpolation = interpolation;
  for (size_t k = 0; k < keyCount; ++k) {
    const glm::vec4 decoded =
        engine::DecodeQuantisedValue(track, out.words.data(), ranges, k * perKey + valueSlot);
    out.valueError = std::max(out.valueError, MaxError(decoded, value(k)));
    if (cubic) {
      for (size_t slot : {size_t(0), size_t(2)}) {
        const glm::vec4 t =
            engine::DecodeQuantisedValue(track, out.words.data(), ranges, k * 3 + slot);
        out.tangentError = std::max(out.tangentError, MaxError(t, values[k * 3 + slot]));
      }
    }
  }
  return out;
}

}  // namespace pipeline
