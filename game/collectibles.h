#pragma once
// Collectibles: the gems placed around the world for the hero to pick up, and the round they
// make: the clock runs from the start (or the last restart) until the last gem is taken.
//
// A gem is a point floating over what it sits on (the ground, a crate's top, the landing); the
// hero takes it when the gem comes within kPickupReach of the capsule's axis, anywhere from its
// feet to the top of its head. Layout: the positions and one taken flag per gem, sized once in
// Reset(); Update() does not allocate.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "game/collision_world.h"

namespace walker {

class Collectibles {
 public:
  static constexpr float kPickupReach = 0.5f;  // metres from the capsule's axis to the gem

  void Reset(const std::vector<glm::vec3>& positions);
  // Every gem back in its place, and the clock at zero.
  void Restart();
  // After the hero's step: takes the gems the hero reaches; the clock runs until the last one.
  void Update(const glm::vec3& feet, const Capsule& capsule, float dt);

  int Count() const { return static_cast<int>(positions_.size()); }
  int Collected() const { return collected_; }
  bool Finished() const { return Count() > 0 && collected_ == Count(); }
  // Seconds since the round started, stopped when the last gem was taken.
  float Elapsed() const { return elapsed_; }
  const glm::vec3& Position(int i) const { return positions_[i]; }
  bool Taken(int i) const { return taken_[i] != 0; }

 private:
  std::vector<glm::vec3> positions_;
  std::vector<uint8_t> taken_;
  int collected_ = 0;
  float elapsed_ = 0.0f;
};

}  // namespace walker
