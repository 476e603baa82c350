#pragma once
// AnimatedModelProcessor: turns a RawScene into runtime ModelData, after the chapter's processor.
//
// Process() runs the whole job: ExtractSkeletonAndAnimations() builds the depth-first bone list
// (skin joints plus every node above them, plus the node of each rigid mesh), with bind pose,
// inverse bind pose, parents, names and joint flags, then calls ExtractAnimations() for every clip
// (authored tracks plus the chapter's flat, time-sorted keyframes); ConvertMaterial() maps each
// material to the effect's LightMaterial values; the base model processing then emits vertices
// (position, normal, uv0, four bone indices and renormalised weights), indices and parts in the
// source's order, each part then in vertex-cache and vertex-fetch order (mesh_order.h), and the
// bounds; last, ReduceKeys() thins the clips within the key tolerance.
// Problems the pipeline can live with are collected as warnings; anything else throws ContentError
// naming the source file.

#include <string>
#include <vector>

#include "engine/content/model_data.h"
#include "tools/pipeline/key_reduction.h"
#include "tools/pipeline/mesh_order.h"
#include "tools/pipeline/raw_scene.h"

namespace pipeline {

class AnimatedModelProcessor {
 public:
  // keyTolerance: the key reduction's tolerance as a fraction of the model's size
  // (key_reduction.h); 0 keeps every key. vertexOrder: whether each part's vertices are renumbered
  // in fetch order or keep the source's (mesh_order.h).
  explicit AnimatedModelProcessor(const RawScene& scene, float keyTolerance = kDefaultKeyTolerance,
                                  VertexOrder vertexOrder = VertexOrder::kFetch)
      : scene_(scene), keyTolerance_(keyTolerance), vertexOrder_(vertexOrder) {}

  engine::ModelData Process();
  const std::vector<std::string>& Warnings() const { return warnings_; }

 private:
  void ExtractSkeletonAndAnimations(engine::RawAnimatedModel& skeleton);
  void ExtractAnimations(engine::RawAnimatedModel& skeleton);
  engine::MaterialData ConvertMaterial(const RawMaterial& material, engine::ModelData& model);
  void ProcessMeshes(engine::ModelData& model);
  void ComputeBounds(engine::ModelData& model) const;
  uint32_t DefaultMaterial(engine::ModelData& model);
  [[noreturn]] void Fail(const std::string& problem) const;

  const RawScene& scene_;
  float keyTolerance_;
  VertexOrder vertexOrder_;
  std::vector<int> sceneOrder_;  // nodes reachable from the scene roots, depth-first
  std::vector<int> boneOfNode_;  // bone index per node, or -1
  std::vector<int> textureOfImage_;
  int defaultMaterial_ = -1;
  std::vector<std::string> warnings_;
};

}  // namespace pipeline
