#include "game/world_layout.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace walker {
namespace {

struct Lcg {
  uint32_t state;
  float Next() {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / 16777216.0f;
  }
};

PropPlacement Box(PropKind kind, glm::vec3 center, glm::vec3 size, float yaw, glm::vec3 color,
                  PropSurface surface, glm::vec2 uvTile = glm::vec2(1.0f)) {
  PropPlacement prop;
  prop.kind = kind;
  prop.center = center;
  prop.size = size;
  prop.yaw = yaw;
  prop.color = color;
  prop.surface = surface;
  prop.uvTile = uvTile;
  return prop;
}

PropPlacement Sphere(PropKind kind, glm::vec3 center, float radius, glm::vec3 color,
                     PropSurface surface, float specular) {
  PropPlacement prop;
  prop.kind = kind;
  prop.shape = PropShape::kSphere;
  prop.center = center;
  prop.size = glm::vec3(2.0f * radius);
  prop.color = color;
  prop.surface = surface;
  prop.specular = specular;
  return prop;
}

}  // namespace

glm::mat4 PropWorldMatrix(const PropPlacement& prop) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), prop.center);
  m = glm::rotate(m, prop.yaw, glm::vec3(0, 1, 0));
  if (prop.pitch != 0.0f) m = glm::rotate(m, prop.pitch, glm::vec3(1, 0, 0));
  return glm::scale(m, prop.shape == PropShape::kSphere ? prop.size * 0.5f : prop.size);
}

// Long by design: the world is data, every prop once, grouped by kind and read top to bottom like
// a level file.
WorldLayout MakeWorldLayout() {
  WorldLayout layout;
  auto& props = layout.props;
  // Crates: a few near the start, stacked, to give the hero's 1.8 m a visible scale.
  const struct {
    glm::vec3 position;
    float size, yaw;
  } crates[] = {{{2.6f, 0.5f, 3.2f}, 1.0f, 0.2f},   {{3.5f, 0.4f, 2.4f}, 0.8f, -0.4f},
                {{2.9f, 1.4f, 3.0f}, 0.8f, 0.7f},   {{-3.8f, 0.45f, 6.5f}, 0.9f, 0.1f},
                {{-6.0f, 0.5f, -3.5f}, 1.0f, 0.9f}, {{7.5f, 0.35f, -2.0f}, 0.7f, 0.3f}};
  for (const auto& crate : crates) {
    props.push_back(Box(PropKind::kCrate, crate.position, glm::vec3(crate.size), crate.yaw,
                        glm::vec3(1.0f), PropSurface::kPlanks));
    if (crate.position.y < 1.0f) layout.shadows.push_back({crate.position, crate.size * 0.9f});
  }
  // Stone pillars in a loose avenue ahead of the start.
  for (int i = 0; i < 6; ++i) {
    const float z = 6.0f + i * 5.0f;
    for (float side : {-1.0f, 1.0f}) {
      const float height = 2.6f + 0.4f * std::sin(i * 1.7f + side);
      const glm::vec3 position(side * 4.5f, height * 0.5f, z);
      props.push_back(Box(PropKind::kPillar, position, glm::vec3(0.6f, height, 0.6f), 0.0f,
                          glm::vec3(1.0f), PropSurface::kStone, glm::vec2(1.0f, height / 2.0f)));
      props.push_back(Box(PropKind::kPillarCap, glm::vec3(position.x, height + 0.1f, z),
                          glm::vec3(0.85f, 0.2f, 0.85f), 0.0f, glm::vec3(0.95f),
                          PropSurface::kStone));
      layout.shadows.push_back({position, 0.7f});
    }
  }
  // Ground to climb, west of the start: five steps of 0.25 m up to a landing, and a ramp down
  // from its far side. Each step is a solid box from the ground, so no gap opens under a tread;
  // the ramp is a thick slab tilted so that its top runs from the landing's edge to the ground,
  // its ends sunk into the landing and the ground.
  const float stepsX = kClimbX, riser = 0.25f, tread = 0.4f, width = 2.0f;
  for (int k = 0; k < kClimbSteps; ++k) {
    const float height = riser * (k + 1);
    props.push_back(Box(PropKind::kStep,
                        glm::vec3(stepsX, height * 0.5f, kClimbStartZ + tread * (k + 0.5f)),
                        glm::vec3(width, height, tread), 0.0f, glm::vec3(0.92f, 0.9f, 0.85f),
                        PropSurface::kStone, glm::vec2(1.0f, 0.25f)));
  }
  const float landing = riser * kClimbSteps, landingStart = kClimbStartZ + tread * kClimbSteps;
  const float landingDepth = 2.0f;
  props.push_back(Box(PropKind::kStep,
                      glm::vec3(stepsX, landing * 0.5f, landingStart + landingDepth * 0.5f),
                      glm::vec3(width, landing, landingDepth), 0.0f, glm::vec3(0.92f, 0.9f, 0.85f),
                      PropSurface::kStone, glm::vec2(1.0f, 0.6f)));
  const float rampRun = 5.0f, rampThickness = 1.3f;
  const float rampTop = landingStart + landingDepth;  // where the slope leaves the landing
  const float slope = std::atan2(landing, rampRun);
  const float rampLength = std::sqrt(rampRun * rampRun + landing * landing);
  // The centre lies half the thickness below the middle of the top face, along the face's normal.
  const glm::vec3 topMiddle(stepsX, landing * 0.5f, rampTop + rampRun * 0.5f);
  const glm::vec3 normal(0.0f, std::cos(slope), std::sin(slope));
  PropPlacement ramp =
      Box(PropKind::kRamp, topMiddle - normal * (rampThickness * 0.5f),
          glm::vec3(width, rampThickness, rampLength), 0.0f, glm::vec3(0.95f, 0.85f, 0.7f),
          PropSurface::kPlanks, glm::vec2(1.0f, 2.5f));
  ramp.pitch = slope;
  props.push_back(ramp);
  // A wide, low crate beside the steps, to jump onto from a run.
  const glm::vec3 jumpCrate(kClimbX + 2.8f, 0.45f, kClimbStartZ + 3.0f);
  props.push_back(Box(PropKind::kCrate, jumpCrate, glm::vec3(1.4f, 0.9f, 1.4f), 0.0f,
                      glm::vec3(1.0f), PropSurface::kPlanks, glm::vec2(1.4f, 0.9f)));
  layout.shadows.push_back({jumpCrate, 1.2f});

  // Gems to collect, each kGemLift over what it sits on: on the landing at the top of the steps,
  // on three crates' tops (the one beside the steps, and two of those near the start), at the
  // ramp's foot, down the avenue and behind the start.
  constexpr float kGemLift = 0.6f;
  const glm::vec3 gems[] = {
      {stepsX, landing, landingStart + landingDepth * 0.5f},
      {jumpCrate.x, 0.9f, jumpCrate.z},
      {-3.6f, 0.9f, 6.5f},  // off the crate's middle, clear of the pillar cap above
      {7.5f, 0.7f, -2.0f},
      {stepsX, 0.0f, rampTop + rampRun + 1.0f},
      {0.0f, 0.0f, 15.0f},
      {0.0f, 0.0f, 28.0f},
      {0.0f, 0.0f, -10.0f},
  };
  for (const glm::vec3& gem : gems) layout.collectibles.push_back(gem + glm::vec3(0, kGemLift, 0));

  // Trees and rocks scattered around, away from the start. The draws from the generator keep
  // their order, so the layout is the same on every run; a tree (and its rock) that would stand
  // on the ground to climb is left out after its draws, so the others keep their places.
  const auto onTheClimb = [](const glm::vec3& p) {
    return std::fabs(p.x - kClimbX) < 3.5f && p.z > kClimbStartZ - 2.5f && p.z < 9.5f;
  };
  Lcg random{20240611u};
  for (int i = 0; i < 40; ++i) {
    const float angle = random.Next() * 6.2831853f;
    const float radius = 9.0f + random.Next() * 30.0f;
    const glm::vec3 base(std::cos(angle) * radius, 0.0f, std::sin(angle) * radius);
    if (std::fabs(base.x) < 6.0f && base.z > 3.0f && base.z < 36.0f) continue;  // keep the avenue
    const float height = 2.2f + random.Next() * 2.0f;
    const float crown = 1.1f + random.Next() * 0.8f;
    const float trunkYaw = random.Next() * 3.0f;
    const glm::vec3 leaves =
        glm::mix(glm::vec3(0.18f, 0.42f, 0.15f), glm::vec3(0.35f, 0.55f, 0.2f), random.Next());
    const bool rock = i % 3 == 0;
    const glm::vec3 rockBase = base + glm::vec3(2.0f, 0.0f, -1.5f);
    const float rockSize = rock ? 0.3f + random.Next() * 0.4f : 0.0f;
    if (onTheClimb(base) || (rock && onTheClimb(rockBase))) continue;
    props.push_back(Box(PropKind::kTrunk, base + glm::vec3(0.0f, height * 0.5f, 0.0f),
                        glm::vec3(0.3f, height, 0.3f), trunkYaw, glm::vec3(1.0f),
                        PropSurface::kBark, glm::vec2(1.0f, 2.0f)));
    props.push_back(Sphere(PropKind::kCrown, base + glm::vec3(0.0f, height + crown * 0.6f, 0.0f),
                           crown, leaves, PropSurface::kNone, 0.05f));
    props.push_back(Sphere(PropKind::kCrown,
                           base + glm::vec3(crown * 0.45f, height + crown * 0.2f, crown * 0.2f),
                           crown * 0.7f, leaves * 0.9f, PropSurface::kNone, 0.05f));
    layout.shadows.push_back({base, crown * 1.2f});
    if (rock) {
      props.push_back(Sphere(PropKind::kRock, rockBase + glm::vec3(0.0f, rockSize * 0.35f, 0.0f),
                             rockSize, glm::vec3(0.55f, 0.54f, 0.5f), PropSurface::kStone, 0.15f));
    }
  }
  return layout;
}

}  // namespace walker
