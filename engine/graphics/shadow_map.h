#pragma once
// ShadowMap: a depth texture rendered from a light, for shadows cast onto receiving surfaces.
//
// Begin() binds a depth-only framebuffer of `size` x `size` texels, clears it and turns colour
// writes off, so any effect can draw casters into it with the light's view and projection; End()
// restores colour writes (the caller rebinds its own framebuffer). The texture compares depths in
// hardware (sampler2DShadow, linear filtering gives 2x2 percentage-closer filtering).

#include <glm/glm.hpp>

namespace engine {

class ShadowMap {
 public:
  explicit ShadowMap(int size);
  ~ShadowMap();
  ShadowMap(const ShadowMap&) = delete;
  ShadowMap& operator=(const ShadowMap&) = delete;

  void Begin();
  void End();
  void Bind(int unit) const;
  int Size() const { return size_; }

 private:
  int size_;
  unsigned framebuffer_ = 0, depth_ = 0;
};

}  // namespace engine
