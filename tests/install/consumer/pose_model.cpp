// Loads a compiled model through the installed walker::content and poses it with
// walker::animation: pose_model CONTENT_DIR NAME prints the bone count, the first clip, and how far
// the bones moved between the bind pose and a quarter into that clip. Exits non-zero when nothing
// moved or the model has no clip.
#include <cstdio>
#include <exception>
#include <vector>

#include <glm/glm.hpp>

#include "engine/animation/animated_model.h"
#include "engine/content/content_manager.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: pose_model CONTENT_DIR NAME\n");
    return 2;
  }
  try {
    engine::ContentManager content(argv[1]);
    engine::AnimatedModel model(nullptr);
    model.Load(content, argv[2]);
    if (model.ClipCount() == 0) {
      std::fprintf(stderr, "%s has no clip\n", argv[2]);
      return 1;
    }
    std::vector<glm::vec3> bind;
    model.UpdateAnimation();
    for (size_t b = 0; b < model.BoneCount(); ++b) bind.push_back(model.BoneAbsolute(int(b))[3]);
    model.Play(0);
    model.Seek(0.25f * model.ClipData(0)->duration);
    model.UpdateAnimation();
    float moved = 0.0f;
    for (size_t b = 0; b < model.BoneCount(); ++b)
      moved = glm::max(moved, glm::length(glm::vec3(model.BoneAbsolute(int(b))[3]) - bind[b]));
    std::printf("bones %zu clip %s moved %.4f\n", model.BoneCount(),
                model.ClipData(0)->name.c_str(), moved);
    return moved > 0.0f ? 0 : 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 1;
  }
}
