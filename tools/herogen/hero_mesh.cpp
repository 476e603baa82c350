#include "hero_mesh.h"

#include <cmath>
#include <functional>

#include "hero_skeleton.h"
#include "uv_layout.h"

namespace herogen {
namespace {

constexpr float kPi = 3.14159265358979f;

struct Ring {
  float along_m;  // distance from the tube's start along its axis
  float half_width;
  float half_depth;
  glm::vec3 offset{0.0f};  // shifts the ring centre off the axis (e.g. a chest that sits forward)
};

// Weights for a vertex from its position and its distance along the tube.
using WeightFn = std::function<SkinWeights(const glm::vec3& position, float along_m)>;

struct Tube {
  glm::vec3 start;
  glm::vec3 axis;   // unit direction of the sweep
  glm::vec3 side;   // cross-section axis for half_width (around 0.25)
  glm::vec3 front;  // cross-section axis for half_depth (around 0.5)
  std::vector<Ring> rings;
  UvRect rect;
  int segments = 20;
  // Pole distance beyond the first and the last ring; 0 closes the end flat, as where it lies
  // inside another tube. Every end is closed, so the mesh is a closed surface and the crowd's far
  // levels may cull its back faces (engine/graphics/closed_surface.h).
  float start_cap = 0.0f;
  float end_cap = 0.0f;
  WeightFn weights;
};

class MeshBuilder {
 public:
  explicit MeshBuilder(HeroMesh* mesh) : mesh_(mesh) {}

  void AddTube(const Tube& tube) {
    const float length = tube.rings.back().along_m - tube.rings.front().along_m;
    const int first_ring_vertex = static_cast<int>(mesh_->positions.size());
    const int ring_size = tube.segments + 1;  // the seam vertex is doubled for the UV wrap
    for (const Ring& ring : tube.rings) {
      const float along = (ring.along_m - tube.rings.front().along_m) / length;
      const glm::vec3 centre = tube.start + tube.axis * ring.along_m + ring.offset;
      for (int k = 0; k <= tube.segments; ++k) {
        const float around = static_cast<float>(k) / tube.segments;
        const float a = around * 2.0f * kPi;
        const float c = -std::cos(a), s = std::sin(a);
        const glm::vec3 p =
            centre + tube.side * (s * ring.half_width) + tube.front * (c * ring.half_depth);
        const glm::vec3 n =
            glm::normalize(tube.side * (s / ring.half_width) + tube.front * (c / ring.half_depth));
        AddVertex(p, n, Uv(tube.rect, around, along), tube.weights(p, ring.along_m));
      }
    }
    const int ring_count = static_cast<int>(tube.rings.size());
    for (int r = 0; r + 1 < ring_count; ++r) {
      for (int k = 0; k < tube.segments; ++k) {
        const int a = first_ring_vertex + r * ring_size + k;
        const int b = a + 1, c = a + ring_size, d = c + 1;
        AddTriangle(a, c, b);
        AddTriangle(b, c, d);
      }
    }
    const Ring& first = tube.rings.front();
    const glm::vec3 startPole =
        tube.start + tube.axis * (first.along_m - tube.start_cap) + first.offset;
    AddCap(startPole, -tube.axis, Uv(tube.rect, 0.5f, 0.0f), tube.weights(startPole, first.along_m),
           first_ring_vertex, tube.segments);
    const Ring& last = tube.rings.back();
    const glm::vec3 endPole = tube.start + tube.axis * (last.along_m + tube.end_cap) + last.offset;
    AddCap(endPole, tube.axis, Uv(tube.rect, 0.5f, 1.0f), tube.weights(endPole, last.along_m),
           first_ring_vertex + (ring_count - 1) * ring_size, tube.segments);
  }

 private:
  static glm::vec2 Uv(const UvRect& rect, float around, float along) {
    // Keep samples half a texel inside the rectangle so neighbours never bleed in.
    const float inset = 1.0f / 1024.0f;
    return {rect.u0 + inset + around * (rect.width - 2.0f * inset),
            rect.v0 + inset + along * (rect.height - 2.0f * inset)};
  }

  void AddVertex(const glm::vec3& p, const glm::vec3& n, const glm::vec2& uv,
                 const SkinWeights& w) {
    mesh_->positions.push_back(p);
    mesh_->normals.push_back(n);
    mesh_->uvs.push_back(uv);
    mesh_->skins.push_back(Finish(w));
  }

  void AddCap(const glm::vec3& pole, const glm::vec3& normal, const glm::vec2& uv,
              const SkinWeights& w, int ring_start, int segments) {
    const int pole_index = static_cast<int>(mesh_->positions.size());
    AddVertex(pole, normal, uv, w);
    for (int k = 0; k < segments; ++k) AddTriangle(pole_index, ring_start + k, ring_start + k + 1);
  }

  // Orders the corners counter-clockwise as seen from outside, judged by the vertex normals.
  void AddTriangle(int a, int b, int c) {
    const auto& p = mesh_->positions;
    const glm::vec3 face = glm::cross(p[b] - p[a], p[c] - p[a]);
    const glm::vec3 outward = mesh_->normals[a] + mesh_->normals[b] + mesh_->normals[c];
    if (glm::dot(face, outward) < 0.0f) std::swap(b, c);
    for (int i : {a, b, c}) mesh_->indices.push_back(static_cast<uint16_t>(i));
  }

  HeroMesh* mesh_;
};

// Ring profiles are tables of (distance, half width, half depth) measured from real proportions
// of a 1.8 m adult and smoothed by eye.
std::vector<Ring> Profile(std::initializer_list<Ring> rings) {
  return std::vector<Ring>(rings);
}

SkinWeights Only(int joint) {
  SkinWeights w;
  w.Add(joint, 1.0f);
  return w;
}

void AddTorso(MeshBuilder& b) {
  Tube t;
  t.start = {0.0f, kTorsoTopY, 0.0f};
  t.axis = {0.0f, -1.0f, 0.0f};
  t.side = {1.0f, 0.0f, 0.0f};
  t.front = {0.0f, 0.0f, 1.0f};
  t.rect = kTorsoRect;
  t.segments = 28;
  // Top (neck base) to bottom (crotch); distances are metres below y = 1.50.
  t.rings = Profile({{0.00f, 0.060f, 0.055f},
                     {0.015f, 0.130f, 0.080f},
                     {0.035f, 0.172f, 0.092f},
                     {0.065f, 0.190f, 0.100f, {0.0f, 0.0f, 0.005f}},
                     {0.13f, 0.185f, 0.110f, {0.0f, 0.0f, 0.012f}},
                     {0.20f, 0.170f, 0.118f, {0.0f, 0.0f, 0.018f}},
                     {0.28f, 0.155f, 0.112f, {0.0f, 0.0f, 0.014f}},
                     {0.36f, 0.140f, 0.100f, {0.0f, 0.0f, 0.006f}},
                     {0.42f, 0.138f, 0.098f},
                     {0.48f, 0.155f, 0.102f},
                     {0.55f, 0.170f, 0.108f, {0.0f, 0.0f, -0.005f}},
                     {0.61f, 0.160f, 0.100f, {0.0f, 0.0f, -0.005f}},
                     {0.66f, 0.100f, 0.075f}});
  t.start_cap = 0.0f;  // the neck covers the top
  t.end_cap = 0.015f;
  t.weights = [](const glm::vec3& p, float) {
    const int chain[] = {kHips, kSpine, kChest, kNeck};
    const float heights[] = {1.04f, 1.20f, 1.47f};
    const float bands[] = {0.06f, 0.07f, 0.03f};
    SkinWeights w = ChainWeights(p.y, chain, heights, bands, 4);
    // The tops of the shoulders follow the collar bones.
    const float shoulder =
        0.8f * SmoothStep(1.30f, 1.44f, p.y) * SmoothStep(0.08f, 0.17f, std::abs(p.x));
    if (shoulder > 0.0f) {
      w.Scale(1.0f - shoulder);
      w.Add(p.x > 0.0f ? kShoulderL : kShoulderR, shoulder);
    }
    // The seat and crotch follow the thighs a little so a raised knee does not tear the pelvis.
    const float thigh =
        0.5f * (1.0f - SmoothStep(0.84f, 0.96f, p.y)) * SmoothStep(0.0f, 0.07f, std::abs(p.x));
    if (thigh > 0.0f) {
      w.Scale(1.0f - thigh);
      w.Add(p.x > 0.0f ? kUpperLegL : kUpperLegR, thigh);
    }
    return w;
  };
  b.AddTube(t);
}

void AddNeckAndHead(MeshBuilder& b) {
  Tube neck;
  neck.start = {0.0f, 1.45f, -0.005f};
  neck.axis = {0.0f, 1.0f, 0.0f};
  neck.side = {1.0f, 0.0f, 0.0f};
  neck.front = {0.0f, 0.0f, 1.0f};
  neck.rect = kNeckRect;
  neck.segments = 16;
  neck.rings = Profile({{0.00f, 0.064f, 0.058f},
                        {0.06f, 0.056f, 0.053f},
                        {0.13f, 0.053f, 0.050f},
                        {0.17f, 0.054f, 0.052f}});
  neck.weights = [](const glm::vec3& p, float) {
    const int chain[] = {kChest, kNeck, kHead};
    const float heights[] = {1.49f, 1.60f};
    const float bands[] = {0.03f, 0.03f};
    return ChainWeights(p.y, chain, heights, bands, 3);
  };
  b.AddTube(neck);

  // The skull: rings from crown to chin following an ellipsoid, narrower at the jaw.
  Tube head;
  head.axis = {0.0f, -1.0f, 0.0f};
  head.side = {1.0f, 0.0f, 0.0f};
  head.front = {0.0f, 0.0f, 1.0f};
  head.rect = kHeadRect;
  head.segments = 28;
  // Ring latitudes run from just below the crown to just above the chin; the poles close the
  // gaps, so the crown sits at kHeadTopY and the chin at kHeadChinY.
  const float crown_gap = kHeadTopY - kHeadRingTopY, chin_gap = kHeadRingBottomY - kHeadChinY;
  head.start = {0.0f, kHeadRingTopY, 0.0f};
  const float span = kHeadRingTopY - kHeadRingBottomY;
  const float theta0 = 0.12f, theta1 = kPi - 0.18f;
  const int ring_count = 14;
  for (int i = 0; i <= ring_count; ++i) {
    const float t = static_cast<float>(i) / ring_count;  // 0 crown, 1 chin
    const float theta = theta0 + t * (theta1 - theta0);
    const float round = std::sin(theta);
    const float jaw = 1.0f - 0.35f * SmoothStep(0.55f, 1.0f, t);  // the jaw narrows the chin
    const float chin_forward = -0.012f + 0.02f * SmoothStep(0.5f, 1.0f, t);
    const float along =
        span * (std::cos(theta0) - std::cos(theta)) / (std::cos(theta0) - std::cos(theta1));
    head.rings.push_back({along,
                          0.088f * round * jaw,
                          0.104f * round * (0.85f + 0.15f * jaw),
                          {0.0f, 0.0f, chin_forward}});
  }
  head.start_cap = crown_gap;
  head.end_cap = chin_gap;
  head.weights = [](const glm::vec3&, float) { return Only(kHead); };
  b.AddTube(head);

  // Nose: a short tapered tube pointing forward out of the face.
  Tube nose;
  nose.start = {0.0f, 1.675f, 0.085f};
  nose.axis = glm::normalize(glm::vec3(0.0f, -0.35f, 1.0f));
  nose.side = {1.0f, 0.0f, 0.0f};
  nose.front = glm::normalize(glm::cross(nose.axis, nose.side));
  nose.rect = kSkinRect;
  nose.segments = 10;
  nose.rings = Profile({{0.0f, 0.014f, 0.016f}, {0.018f, 0.013f, 0.012f}, {0.03f, 0.009f, 0.007f}});
  nose.end_cap = 0.006f;
  nose.weights = [](const glm::vec3&, float) { return Only(kHead); };
  b.AddTube(nose);

  // Ears: flat discs on the sides of the head.
  for (float side : {1.0f, -1.0f}) {
    Tube ear;
    ear.start = {side * 0.080f, 1.69f, -0.005f};
    ear.axis = {side, 0.0f, 0.0f};
    ear.side = {0.0f, 0.0f, 1.0f};
    ear.front = {0.0f, 1.0f, 0.0f};
    ear.rect = kSkinRect;
    ear.segments = 10;
    ear.rings = Profile({{0.0f, 0.014f, 0.026f}, {0.012f, 0.016f, 0.030f}});
    ear.end_cap = 0.004f;
    ear.weights = [](const glm::vec3&, float) { return Only(kHead); };
    b.AddTube(ear);
  }
}

void AddArm(MeshBuilder& b, float side) {
  const int shoulder = side > 0 ? kShoulderL : kShoulderR;
  const int upper = side > 0 ? kUpperArmL : kUpperArmR;
  const int lower = side > 0 ? kLowerArmL : kLowerArmR;
  const int hand = side > 0 ? kHandL : kHandR;
  const int fingers = side > 0 ? kFingersL : kFingersR;
  const glm::vec3 top = BindPosition(upper);
  const glm::vec3 wrist = BindPosition(hand);
  const glm::vec3 axis = glm::normalize(wrist - top);
  const glm::vec3 front(0.0f, 0.0f, 1.0f);
  const glm::vec3 across = glm::normalize(glm::cross(front, axis)) * side;

  Tube arm;
  arm.start = top - axis * 0.02f;
  arm.axis = axis;
  arm.side = across;
  arm.front = front;
  arm.rect = kArmRect;
  arm.segments = 18;
  const float elbow = glm::length(BindPosition(lower) - top) + 0.02f;
  const float end = glm::length(wrist - top) + 0.02f;
  arm.rings = Profile({{0.00f, 0.048f, 0.050f},
                       {0.04f, 0.056f, 0.054f},
                       {0.10f, 0.050f, 0.048f},
                       {0.18f, 0.046f, 0.044f},
                       {elbow - 0.05f, 0.039f, 0.038f},
                       {elbow, 0.036f, 0.036f},
                       {elbow + 0.06f, 0.040f, 0.038f},
                       {elbow + 0.14f, 0.034f, 0.030f},
                       {end - 0.03f, 0.028f, 0.022f},
                       {end, 0.027f, 0.021f}});
  arm.start_cap = 0.03f;
  arm.weights = [=](const glm::vec3&, float along) {
    const int chain[] = {shoulder, upper, lower, hand};
    const float at[] = {0.035f, elbow, end - 0.005f};
    const float bands[] = {0.04f, 0.06f, 0.025f};
    return ChainWeights(along, chain, at, bands, 4);
  };
  b.AddTube(arm);

  // Hand: a flattened paddle (palm and fingers together) with a thumb on the front edge.
  Tube palm;
  palm.start = wrist - axis * 0.015f;
  palm.axis = axis;
  palm.side = front;  // the palm is wide front-to-back and thin side-to-side
  palm.front = across;
  palm.rect = kHandRect;
  palm.segments = 14;
  palm.rings = Profile({{0.00f, 0.028f, 0.020f},
                        {0.04f, 0.040f, 0.020f},
                        {0.10f, 0.046f, 0.017f},
                        {0.15f, 0.040f, 0.013f},
                        {0.18f, 0.030f, 0.011f}});
  palm.end_cap = 0.015f;
  palm.weights = [=](const glm::vec3&, float along) {
    const int chain[] = {lower, hand, fingers};
    const float at[] = {0.015f, 0.11f};
    const float bands[] = {0.02f, 0.02f};
    return ChainWeights(along, chain, at, bands, 3);
  };
  b.AddTube(palm);

  Tube thumb;
  thumb.start = wrist + axis * 0.03f + front * 0.03f;
  thumb.axis = glm::normalize(axis + front * 0.6f);
  thumb.side = front;
  thumb.front = across;
  thumb.rect = kHandRect;
  thumb.segments = 10;
  thumb.rings = Profile({{0.0f, 0.014f, 0.013f}, {0.04f, 0.012f, 0.011f}, {0.06f, 0.010f, 0.009f}});
  thumb.end_cap = 0.008f;
  thumb.weights = [=](const glm::vec3&, float) { return Only(hand); };
  b.AddTube(thumb);
}

void AddLeg(MeshBuilder& b, float side) {
  const int upper = side > 0 ? kUpperLegL : kUpperLegR;
  const int lower = side > 0 ? kLowerLegL : kLowerLegR;
  const int foot = side > 0 ? kFootL : kFootR;
  const int toes = side > 0 ? kToesL : kToesR;
  const glm::vec3 hip = BindPosition(upper);
  const glm::vec3 ankle = BindPosition(foot);
  const float top = 0.05f;  // the thigh starts inside the pelvis
  const float knee = hip.y - BindPosition(lower).y + top;
  const float heel = hip.y - ankle.y + top;

  Tube leg;
  leg.start = hip + glm::vec3(0.0f, top, 0.0f);
  leg.axis = {0.0f, -1.0f, 0.0f};
  leg.side = {side, 0.0f, 0.0f};
  leg.front = {0.0f, 0.0f, 1.0f};
  leg.rect = kLegRect;
  leg.segments = 20;
  leg.rings = Profile({{0.00f, 0.080f, 0.085f, {-side * 0.01f, 0.0f, 0.0f}},
                       {0.10f, 0.085f, 0.088f},
                       {0.22f, 0.076f, 0.078f},
                       {0.36f, 0.062f, 0.064f},
                       {knee - 0.06f, 0.053f, 0.055f},
                       {knee, 0.050f, 0.054f},
                       {knee + 0.07f, 0.052f, 0.056f, {0.0f, 0.0f, -0.006f}},
                       {knee + 0.15f, 0.055f, 0.060f, {0.0f, 0.0f, -0.010f}},
                       {knee + 0.27f, 0.040f, 0.042f, {0.0f, 0.0f, -0.004f}},
                       {heel - 0.03f, 0.036f, 0.038f},
                       {heel, 0.036f, 0.040f}});
  leg.weights = [=](const glm::vec3&, float along) {
    const int chain[] = {kHips, upper, lower, foot};
    const float at[] = {0.03f, knee, heel - 0.02f};
    const float bands[] = {0.06f, 0.07f, 0.03f};
    return ChainWeights(along, chain, at, bands, 4);
  };
  b.AddTube(leg);

  // Shoe: swept from heel to toe, sole flat at y = 0; the toes joint bends it at the ball.
  Tube shoe;
  shoe.start = {ankle.x, 0.0f, -0.075f};
  shoe.axis = {0.0f, 0.0f, 1.0f};
  shoe.side = {side, 0.0f, 0.0f};
  shoe.front = {0.0f, 1.0f, 0.0f};
  shoe.rect = kFootRect;
  shoe.segments = 18;
  // Centre heights equal the half heights so every ring touches the ground.
  shoe.rings = Profile({{0.00f, 0.032f, 0.040f, {0.0f, 0.040f, 0.0f}},
                        {0.02f, 0.042f, 0.055f, {0.0f, 0.055f, 0.0f}},
                        {0.08f, 0.046f, 0.060f, {0.0f, 0.060f, 0.0f}},
                        {0.15f, 0.050f, 0.042f, {0.0f, 0.042f, 0.0f}},
                        {0.21f, 0.050f, 0.030f, {0.0f, 0.030f, 0.0f}},
                        {0.25f, 0.044f, 0.024f, {0.0f, 0.024f, 0.0f}},
                        {0.27f, 0.034f, 0.020f, {0.0f, 0.020f, 0.0f}}});
  shoe.start_cap = 0.008f;
  shoe.end_cap = 0.01f;
  const float ball = BindPosition(toes).z + 0.075f;
  shoe.weights = [=](const glm::vec3&, float along) {
    const int chain[] = {foot, toes};
    const float at[] = {ball};
    const float bands[] = {0.03f};
    return ChainWeights(along, chain, at, bands, 2);
  };
  b.AddTube(shoe);
}

}  // namespace

HeroMesh BuildHeroMesh() {
  HeroMesh mesh;
  MeshBuilder builder(&mesh);
  AddTorso(builder);
  AddNeckAndHead(builder);
  for (float side : {1.0f, -1.0f}) {
    AddArm(builder, side);
    AddLeg(builder, side);
  }
  return mesh;
}

}  // namespace herogen
