#include "engine/animation/crowd.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "engine/animation/pose.h"

namespace engine {
namespace {

// Instances per chunk: big enough that taking a chunk costs nothing next to posing it (about
// 64 * 1.5 us), small enough that two threads finish within a chunk of each other.
constexpr size_t kInstancesPerChunk = 64;

}  // namespace

Crowd::Crowd(std::shared_ptr<const ModelData> model, size_t capacity) {
  if (!model) throw std::invalid_argument("Crowd: no model");
  rig_ = PoseRig::Build(model->skeleton);
  model_ = std::move(model);
  boneCount_ = rig_.BoneCount();
  instances_.reserve(capacity);
  palettes_.reserve(capacity * boneCount_);
  worlds_.reserve(capacity);
  scratch_.resize(1);
  scratch_[0].pose.resize(boneCount_);
  scratch_[0].absolute.resize(boneCount_);
}

size_t Crowd::Add(int clip, float time, float speed, const glm::mat4& world, bool loop) {
  const size_t index = instances_.size();
  instances_.emplace_back();
  rig_.Reserve(instances_.back().sampler);
  palettes_.resize(palettes_.size() + boneCount_, AffineIdentity());
  worlds_.push_back(world);
  Play(index, clip, time, loop);
  instances_.back().clip.speed = speed;
  PoseInstance(index, scratch_[0]);
  return index;
}

bool Crowd::Play(size_t instance, int clip, float time, bool loop) {
  if (instance >= instances_.size()) return false;
  CrowdInstance& target = instances_[instance];
  if (clip < 0 || clip >= ClipCount()) {
    target.clip.clip = -1;
    target.sampler.Bind(nullptr);
    return false;
  }
  const AnimationData& data = model_->skeleton.Animations()[clip];
  target.clip.clip = clip;
  target.clip.duration = data.duration;
  target.clip.loop = loop;
  target.clip.Seek(time);
  rig_.BindSampler(target.sampler, clip);
  return true;
}

void Crowd::PoseInstance(size_t instance, Scratch& scratch) {
  CrowdInstance& target = instances_[instance];
  SampleClipPose(rig_, target.clip, target.sampler, scratch.pose.data());
  PoseToPalette(scratch.pose.data(), nullptr, rig_.Parents(), AffineIdentity(), rig_.InverseBind(),
                boneCount_, scratch.absolute.data(), palettes_.data() + instance * boneCount_,
                target.clip.Active() ? &rig_.Rest(target.clip.clip) : nullptr);
}

void Crowd::UpdateChunk(void* self, size_t begin, size_t end, int thread) {
  Crowd& crowd = *static_cast<Crowd*>(self);
  Scratch& scratch = crowd.scratch_[thread];
  for (size_t i = begin; i < end; ++i) {
    crowd.instances_[i].clip.Advance(crowd.elapsed_);
    crowd.PoseInstance(i, scratch);
  }
}

void Crowd::Update(float elapsedSeconds, CrowdWorkers* workers) {
  elapsed_ = elapsedSeconds;
  const int threads = workers ? workers->ThreadCount() : 1;
  if (scratch_.size() < static_cast<size_t>(threads)) {
    scratch_.resize(threads);
    for (Scratch& scratch : scratch_) {
      scratch.pose.resize(boneCount_);
      scratch.absolute.resize(boneCount_);
    }
  }
  if (threads <= 1) {
    UpdateChunk(this, 0, instances_.size(), 0);
    return;
  }
  workers->Run(&Crowd::UpdateChunk, this, instances_.size(), kInstancesPerChunk);
}

size_t Crowd::BytesPerInstance() const {
  return sizeof(CrowdInstance) + rig_.SamplerCapacity().Bytes() +
         boneCount_ * sizeof(AffineTransform) + sizeof(glm::mat4);
}

}  // namespace engine
