#include "skin_weights.h"

#include <algorithm>

namespace herogen {

void SkinWeights::Add(int joint_index, float w) {
  if (w <= 0.0f) return;
  for (int i = 0; i < count; ++i) {
    if (joint[i] == joint_index) {
      weight[i] += w;
      return;
    }
  }
  if (count < kMaxGathered) {
    joint[count] = joint_index;
    weight[count] = w;
    ++count;
  }
}

void SkinWeights::Scale(float factor) {
  for (int i = 0; i < count; ++i) weight[i] *= factor;
}

VertexSkin Finish(const SkinWeights& gathered) {
  std::array<int, SkinWeights::kMaxGathered> order{};
  for (int i = 0; i < gathered.count; ++i) order[i] = i;
  // Insertion sort: strongest first, lower joint index first on ties.
  auto before = [&](int a, int b) {
    if (gathered.weight[a] != gathered.weight[b]) return gathered.weight[a] > gathered.weight[b];
    return gathered.joint[a] < gathered.joint[b];
  };
  for (int i = 1; i < gathered.count; ++i) {
    for (int k = i; k > 0 && before(order[k], order[k - 1]); --k) std::swap(order[k], order[k - 1]);
  }
  const int kept = std::min(gathered.count, 4);
  float total = 0.0f;
  for (int i = 0; i < kept; ++i) total += gathered.weight[order[i]];

  VertexSkin skin;
  if (kept == 0 || total <= 0.0f) {
    skin.weights = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);  // joint 0 (the root) takes the vertex
    return skin;
  }
  for (int i = 0; i < kept; ++i) {
    skin.joints[i] = static_cast<uint16_t>(gathered.joint[order[i]]);
    skin.weights[i] = gathered.weight[order[i]] / total;
  }
  // Put the rounding remainder on the strongest influence so the sum is one to float precision.
  skin.weights[0] = 1.0f - (skin.weights[1] + skin.weights[2] + skin.weights[3]);
  return skin;
}

float SmoothStep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

SkinWeights ChainWeights(float along, const int* joints, const float* boundaries,
                         const float* half_widths, int joint_count) {
  // Telescoping product: joint k gets (past every earlier boundary) * (not past its own), which
  // sums to one for any band widths.
  SkinWeights w;
  float reached = 1.0f;
  for (int k = 0; k < joint_count; ++k) {
    const float past_next = k + 1 < joint_count ? SmoothStep(boundaries[k] - half_widths[k],
                                                             boundaries[k] + half_widths[k], along)
                                                : 1.0f;
    const float share = k + 1 < joint_count ? reached * (1.0f - past_next) : reached;
    w.Add(joints[k], share);
    reached *= past_next;
  }
  return w;
}

}  // namespace herogen
