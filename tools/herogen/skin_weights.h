#pragma once
// SkinWeights: how strongly each joint moves a vertex, and the helpers that blend them smoothly.
//
// A vertex gathers (joint, weight) pairs from the body part it belongs to; Finish() keeps the four
// strongest (ties broken by joint index, so the result is deterministic) and rescales them to sum
// to one. ChainWeights() spreads a vertex over a chain of joints: past each boundary the weight
// hands over from one joint to the next across a smooth band, so elbows and knees bend as a
// continuous sleeve instead of two rigid pieces.

#include <array>
#include <cstdint>
#include <glm/glm.hpp>

namespace herogen {

struct SkinWeights {
  static constexpr int kMaxGathered = 8;
  std::array<int, kMaxGathered> joint{};
  std::array<float, kMaxGathered> weight{};
  int count = 0;

  // Adds weight to a joint, merging with an earlier entry for the same joint.
  void Add(int joint_index, float w);
  // Multiplies every weight gathered so far (to make room for another influence).
  void Scale(float factor);
};

// The final per-vertex form written to glTF: JOINTS_0 and WEIGHTS_0.
struct VertexSkin {
  std::array<uint16_t, 4> joints{};
  glm::vec4 weights{0.0f};
};

VertexSkin Finish(const SkinWeights& gathered);

float SmoothStep(float edge0, float edge1, float x);

// Weights along a chain of joints[0..n-1]; boundaries[i] (ascending) is where joint i hands over
// to joint i+1 and half_widths[i] the half width of that blend band, all in the units of `along`.
SkinWeights ChainWeights(float along, const int* joints, const float* boundaries,
                         const float* half_widths, int joint_count);

}  // namespace herogen
