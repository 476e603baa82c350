#pragma once
// StatsReport: the --stats FILE.json a run writes at exit.
//
// Layout: {"position": [x, y, z] (metres), "heading_deg", "heading_rad" (0 faces +Z, positive
// turns toward +X), "speed" (m/s), "walk_speed" and "run_speed" (the clips' ground speeds, m/s),
// "gait", "clips": [{"name", "weight"}...] (the clips shaping the pose, weights summing to 1 before
// the layer), "frame_ms" and "update_ms" ({"mean", "median", "max", "count"}), "updates",
// "game_time", "grounded", "max_penetration" (the deepest the hero's capsule was inside any
// collider after a step, metres), "collected" (gems taken) out of "collectibles", "capsule"
// ({"radius", "height"}: the hero's collision shape, metres), "renderer" ({"name": GL_RENDERER and
// GL_VERSION, "backend", "software": a CPU rasteriser, "msaa_samples": the frame's samples per
// pixel}), "culling" ({"enabled", and what the last frame drew: "props_main", "props_shadow" out of
// "props", "crowd_main", "crowd_shadow"}), "lod" ({"enabled", "crowd_main": members the main pass
// drew at each level, "triangles": the model's triangles at each level, "back_face_culled_parts":
// its parts whose back faces the crowd's main pass culls at each level}),
// "feet" ([{"sole": [x, y, z], "ground"}...]: each foot's sole point and the ground's height below
// it at the last step, in metres), "ik" ({"enabled", "weight", "legs": the bones it drives}), and
// with --crowd "crowd":
// {"count", "threads", "update_ms"} (the crowd's multithreaded pose update per step)}. Written
// atomically.

#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/frame_stats.h"

namespace walker {

struct StatsReport {
  glm::vec3 position{0.0f};
  float headingRadians = 0.0f;
  float speed = 0.0f;
  float walkSpeed = 0.0f, runSpeed = 0.0f;  // the clips' ground speeds the movement is matched to
  std::string gait;
  std::vector<std::pair<std::string, float>> clips;
  engine::TimingSummary frameMs, updateMs;
  long long updates = 0;
  double gameTime = 0.0;
  std::string model;
  int crowd = 0;  // 0: no crowd, and no "crowd" entry
  int crowdThreads = 0;
  engine::TimingSummary crowdUpdateMs;
  bool grounded = true;
  float maxPenetration = 0.0f;
  int collected = 0, collectibles = 0;
  float capsuleRadius = 0.0f, capsuleHeight = 0.0f;
  std::string renderer, backend;
  bool softwareRenderer = false;
  int msaaSamples = 0;
  bool culling = true;
  size_t crowdDrawnShadow = 0, crowdDrawnMain = 0, propsDrawnShadow = 0, propsDrawnMain = 0;
  size_t propCount = 0;
  bool levelsOfDetail = true;
  std::vector<size_t> crowdMainPerLod, trianglesPerLod, backFaceCulledPartsPerLod;
  struct Foot {
    glm::vec3 sole{0.0f};  // world space, metres
    float ground = 0.0f;   // the ground's height below it
  };
  std::vector<Foot> feet;  // empty when the model has no legs the IK found
  bool footIk = false;
  float footIkWeight = 0.0f;
  std::string legs;
};

std::string StatsJson(const StatsReport& report);
// Throws std::runtime_error naming the file when it cannot be written.
void WriteStats(const StatsReport& report, const std::string& path);

}  // namespace walker
