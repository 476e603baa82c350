#pragma once
// Crowd: many independently animated characters that share one read-only model.
//
// Shared and read-only: the ModelData (mesh, skeleton, clips), held once through a shared_ptr, and
// validated once when the crowd is made. Per instance, small state only:
//   CrowdInstance  the playing clip's ClipState (clip, time, duration, speed, loop, pause) and a
//                  TrackSampler whose key cursors (4 bytes per track) are sized for the model's
//                  largest clip when the instance is added, so changing clips never allocates;
//   palette        BoneCount() 3x4 matrices (affine_transform.h, the rows the shaders read) in one
//                  contiguous array for the whole crowd: instance i's palette starts at
//                  Palettes() + i * BoneCount();
//   world          one matrix per instance, in a second contiguous array.
// Both arrays are laid out as the instanced effect uploads them. BytesPerInstance() adds it up
// (robot.glb: see docs/crowds.md). The TRS pose and the absolute matrices an update needs are
// scratch that belongs to each updating thread, not to each instance.
//
// Update() advances every clip by elapsed * speed and re-poses every instance with the runtime's
// own jobs (TrackSampler, then PoseToPalette's one pass), spread over a
// CrowdWorkers pool in chunks of instances. An instance's result depends only on its own state,
// so any thread count gives the same bits. Palettes exclude the world matrix (the effect applies
// it). Add() and the first Update() with a larger pool allocate; later updates never do.

#include <cstddef>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "engine/animation/affine_transform.h"
#include "engine/animation/clip_state.h"
#include "engine/animation/crowd_workers.h"
#include "engine/animation/pose_rig.h"
#include "engine/animation/track_sampler.h"
#include "engine/content/model_data.h"

namespace engine {

struct CrowdInstance {
  ClipState clip;
  TrackSampler sampler;
};

class Crowd {
 public:
  // Throws std::invalid_argument naming the problem when the model is missing or its skeleton or
  // clips are inconsistent. `capacity` reserves room for that many instances.
  explicit Crowd(std::shared_ptr<const ModelData> model, size_t capacity = 0);

  const ModelData& Model() const { return *model_; }
  size_t BoneCount() const { return boneCount_; }
  size_t Count() const { return instances_.size(); }
  int ClipCount() const { return static_cast<int>(model_->skeleton.Animations().size()); }

  // Adds an instance playing `clip` (-1: the bind pose) from `time` at `speed`, placed at `world`;
  // returns its index. Set-up time only: it may allocate. An unknown clip plays nothing.
  size_t Add(int clip, float time, float speed, const glm::mat4& world, bool loop = true);
  // Switches an instance to `clip` at `time` (wrapped into the clip); false for an unknown clip or
  // instance. Does not allocate.
  bool Play(size_t instance, int clip, float time, bool loop = true);
  void SetSpeed(size_t instance, float speed) { instances_[instance].clip.speed = speed; }
  void SetWorld(size_t instance, const glm::mat4& world) { worlds_[instance] = world; }
  const CrowdInstance& Instance(size_t instance) const { return instances_[instance]; }

  // Advances every instance by `elapsedSeconds` and rebuilds every palette. A null pool (or one of
  // one thread) runs on the calling thread.
  void Update(float elapsedSeconds, CrowdWorkers* workers = nullptr);

  const AffineTransform* Palettes() const { return palettes_.data(); }
  const AffineTransform* Palette(size_t instance) const {
    return palettes_.data() + instance * boneCount_;
  }
  const glm::mat4* Worlds() const { return worlds_.data(); }
  const glm::mat4& World(size_t instance) const { return worlds_[instance]; }

  // The bytes one instance adds: its CrowdInstance, its cursors, its palette and world matrix.
  size_t BytesPerInstance() const;

 private:
  struct Scratch {
    std::vector<BoneTransform> pose;
    std::vector<AffineTransform> absolute;
  };
  static void UpdateChunk(void* self, size_t begin, size_t end, int thread);
  void PoseInstance(size_t instance, Scratch& scratch);

  std::shared_ptr<const ModelData> model_;
  size_t boneCount_ = 0;
  std::vector<CrowdInstance> instances_;
  PoseRig rig_;
  std::vector<AffineTransform> palettes_;
  std::vector<glm::mat4> worlds_;
  std::vector<Scratch> scratch_;  // one per thread of the largest pool seen
  float elapsed_ = 0.0f;          // the current Update's step, read by the chunk jobs
};

}  // namespace engine
