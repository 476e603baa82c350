#pragma once
// PathTrace: the --trace FILE.csv of a run: the hero's position, heading and grounded state after
// every update step, so checks can replay the path against the world's colliders on their own.
//
// Columns: step, time (s of game time), x, y, z (m), heading_deg (0 faces +Z, 90 faces +X),
// grounded (0 or 1). Rows go through a StagedFile, so a run cut short never leaves a half-written
// trace. Record() does not allocate.

#include <string>

#include <glm/glm.hpp>

#include "engine/core/staged_file.h"

namespace walker {

class PathTrace {
 public:
  // Throws std::runtime_error naming the file when it cannot be created.
  void Open(const std::string& path);
  bool IsOpen() const { return file_.IsOpen(); }
  void Record(long long step, double time, const glm::vec3& position, float headingRadians,
              bool grounded);
  // Finishes the file and moves it into place; throws naming the file on a write error.
  void Close() { file_.Close(); }

 private:
  engine::StagedFile file_;
};

}  // namespace walker
