#pragma once
// InstancedModelEffect: draws every character of a crowd that shares one model with one
// instanced draw call per mesh part, skinned on the GPU.
//
// Per frame, SetInstances() uploads the crowd's palettes (instance i's bonesPerInstance matrices
// follow instance i - 1's) into one texture buffer and the world matrices into a second, each
// once, by orphaning the buffer and writing it whole, so the GPU never waits on last frame's data.
// Both go up as affine rows (affine_rows.h, three RGBA32F texels per matrix): the palettes come
// in that layout already and are uploaded as they are; the worlds are converted into a staging
// array that only grows when a batch is larger than any before, so a steady crowd allocates
// nothing per frame.
// The vertex stage (shaders/animated_model_instanced.vert) finds its character's palette and world
// matrix through gl_InstanceID; the pixel stage is the single-character effect's
// animated_model.frag, so both paths light alike. The vertex stage is compiled once per skin
// variant (1, 2 and 4 bones blended, skin_influences.h) and each part is drawn with the narrowest
// one that gives its full result, so a rigid part skips the weights it does not have; parts are
// drawn grouped by variant, each group with its own program. When a crowd's palettes exceed the
// GPU's texture buffer size, the instances are drawn in as many batches as needed, each Draw()
// then uploading batch by batch. The single-character AnimatedModelEffect is unchanged; this is a
// second path. DrawDepth() serves shadow-map passes with the same vertex stages linked to
// depth_only.frag: the depth is the same, and a software rasterizer then shades no pixels (and the
// linker may drop the vertex outputs only lighting reads).

#include <cstddef>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "engine/graphics/lighting_uniforms.h"
#include "engine/graphics/shader_program.h"

namespace engine {

class GpuModel;

// kSkinned: each part with its own skin variant. kFourBones: every part with the four-bone blend
// (the general shader, for comparison). kPassThrough: no palette blend at all.
enum class InstancedSkinning { kSkinned, kFourBones, kPassThrough };

class InstancedModelEffect {
 public:
  // kPassThrough compiles the same shader without the palette blend (the bind pose), as the
  // baseline of the skinning-cost benchmark.
  explicit InstancedModelEffect(InstancedSkinning skinning = InstancedSkinning::kSkinned);
  ~InstancedModelEffect();
  InstancedModelEffect(const InstancedModelEffect&) = delete;
  InstancedModelEffect& operator=(const InstancedModelEffect&) = delete;

  void SetView(const glm::mat4& view);
  void SetProjection(const glm::mat4& projection);

  // Uploads the camera, when it changed, to every variant's program.
  void Apply();
  // Sets the lights and the eye on every variant's program.
  void SetLights(const SceneLights& lights, const glm::vec3& eyePosition);

  // Takes this frame's instances: paletteRows holds count * bonesPerInstance matrices as affine
  // rows (kAffineRowsPerMatrix rows each, as Crowd::Palettes() writes them), worlds count affine
  // matrices (their last rows are not uploaded); both must stay valid until the frame's last
  // Draw(). Uploads them once, now, when they
  // fit one batch (otherwise each Draw() uploads batch by batch). Throws std::length_error when
  // bonesPerInstance exceeds kMaxPaletteBones.
  void SetInstances(const glm::vec4* paletteRows, size_t bonesPerInstance, const glm::mat4* worlds,
                    size_t count);
  // Draws every instance of `model`, one instanced draw per part (per batch). Several passes of a
  // frame (a shadow pass, the main pass) reuse one upload.
  void Draw(const GpuModel& model);
  // Draws instances first .. first + count - 1 (clamped to the frame's instances) at level of
  // detail `lod`: a pass that culls draws the ranges its visible instances were ordered into,
  // from the same upload. `cullClosedBackFaces`: see GpuModel::DrawInstanced.
  void Draw(const GpuModel& model, size_t first, size_t count, int lod = 0,
            bool cullClosedBackFaces = false);
  // Draw() for a depth-only pass (a shadow map): nothing shaded, the same depth.
  void DrawDepth(const GpuModel& model, size_t first, size_t count, int lod = 0,
                 bool cullClosedBackFaces = false);
  // SetInstances() then Draw().
  void DrawInstances(const GpuModel& model, const glm::vec4* paletteRows, size_t bonesPerInstance,
                     const glm::mat4* worlds, size_t count);

  size_t DrawCalls() const { return drawCalls_; }  // instanced draws issued so far, for tests
  size_t Uploads() const { return uploads_; }      // palette uploads so far, for tests
  size_t MaxInstancesPerBatch(size_t bonesPerInstance) const;

 private:
  void Upload(unsigned buffer, size_t* capacity, const void* data, size_t bytes);
  void UploadBatch(size_t first, size_t batch);
  void BindBuffers();

  // One compiled vertex stage and its uniform locations. skinVariant is the blend width of the
  // parts it draws, 0 for every part.
  struct Variant {
    Variant(InstancedSkinning skinning, int skinVariant, bool depthOnly);
    int skinVariant;
    ShaderProgram program;
    LightingUniforms lighting;
    int viewProjection, viewInverse, bonesPerInstance, firstInstance;
  };
  using Variants = std::vector<std::unique_ptr<Variant>>;
  void DrawRange(const Variants& variants, const GpuModel& model, size_t first, size_t count,
                 int lod, bool cullClosedBackFaces);
  void DrawParts(const Variants& variants, const GpuModel& model, size_t first, size_t instances,
                 int lod, bool cullClosedBackFaces);

  Variants variants_;       // lit, animated_model.frag
  Variants depthVariants_;  // the same vertex stages, depth_only.frag
  unsigned paletteBuffer_ = 0, paletteTexture_ = 0;
  unsigned worldBuffer_ = 0, worldTexture_ = 0;
  size_t paletteCapacity_ = 0, worldCapacity_ = 0;  // bytes
  size_t maxTexels_ = 0;
  std::vector<glm::vec4> worldRows_;  // staging for the worlds' affine-row upload
  glm::mat4 viewMatrix_{1.0f}, projectionMatrix_{1.0f};
  bool cameraDirty_ = true;
  const glm::vec4* paletteRows_ = nullptr;
  const glm::mat4* worlds_ = nullptr;
  size_t bonesPerInstanceValue_ = 0, count_ = 0;
  bool uploaded_ = false;  // the whole frame is in the buffers
  size_t drawCalls_ = 0;
  size_t uploads_ = 0;
};

}  // namespace engine
