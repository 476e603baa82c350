// herogen: generates the project's default character, a skinned and animated glTF 2.0 binary.
//
//   herogen -o OUT.glb                          write the hero
//   herogen --preview OUT.png [--clip NAME --time T]   draw it (front and side) on the CPU
//
// The output is the same bytes on every run, so the build can depend on it.

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "gltf_export.h"
#include "hero_clips.h"
#include "hero_mesh.h"
#include "preview.h"
#include "texture_painter.h"

namespace {

constexpr int kTextureSize = 512;

void PrintUsage(FILE* out) {
  std::fprintf(out,
               "usage: herogen -o OUT.glb\n"
               "       herogen --preview OUT.png [--clip NAME] [--time SECONDS]\n"
               "Generates the default hero: a 1.8 m skinned humanoid with a painted texture and\n"
               "the clips idle, walk (1.4 m/s), run (3.5 m/s), jump and wave.\n"
               "  -o OUT.glb         write the glTF binary (atomically: temp file, then rename)\n"
               "  --preview OUT.png  draw the hero from the front and the side instead\n"
               "  --clip NAME        pose the preview with a clip (default: the bind pose)\n"
               "  --time SECONDS     time in the clip for the preview (default 0)\n"
               "  --help             show this text\n");
}

int Fail(const std::string& message) {
  std::fprintf(stderr, "herogen: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string output, preview, clip_name;
  float time = 0.0f;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--help" || arg == "-h") {
      PrintUsage(stdout);
      return 0;
    } else if (arg == "-o" && has_value) {
      output = argv[++i];
    } else if (arg == "--preview" && has_value) {
      preview = argv[++i];
    } else if (arg == "--clip" && has_value) {
      clip_name = argv[++i];
    } else if (arg == "--time" && has_value) {
      char* end = nullptr;
      time = std::strtof(argv[++i], &end);
      if (end == argv[i] || *end != '\0')
        return Fail(std::string("--time needs a number, got '") + argv[i] + "'");
    } else {
      PrintUsage(stderr);
      return Fail("unexpected argument '" + arg + "'" + (has_value ? "" : " (or a missing value)"));
    }
  }
  if (output.empty() && preview.empty()) {
    PrintUsage(stderr);
    return Fail("nothing to do: give -o OUT.glb or --preview OUT.png");
  }

  const herogen::HeroMesh mesh = herogen::BuildHeroMesh();
  if (mesh.positions.size() > 65535) return Fail("mesh too large for 16-bit indices");
  const herogen::RgbImage texture = herogen::PaintHeroTexture(kTextureSize);
  const std::vector<herogen::Clip> clips = herogen::AuthorClips();
  std::string error;

  if (!preview.empty()) {
    herogen::Pose pose = herogen::BindPose();
    if (!clip_name.empty()) {
      const herogen::Clip* clip = nullptr;
      for (const herogen::Clip& c : clips) {
        if (c.name == clip_name) clip = &c;
      }
      if (clip == nullptr) return Fail("no clip named '" + clip_name + "'");
      // The key at or just before the requested time (clamped to the clip).
      size_t key = 0;
      while (key + 1 < clip->times.size() && clip->times[key + 1] <= time) ++key;
      for (int joint : clip->joints) pose.rotation[joint] = clip->poses[key].rotation[joint];
      if (clip->moves_hips) pose.hips_translation = clip->poses[key].hips_translation;
    }
    if (!herogen::WritePreview(mesh, texture, pose, preview, 512, &error)) return Fail(error);
  }
  if (!output.empty()) {
    const std::vector<uint8_t> png = herogen::EncodePng(texture);
    if (png.empty()) return Fail("cannot encode the texture as PNG");
    const tinygltf::Model model = herogen::BuildGltfModel(mesh, png, clips);
    if (!herogen::WriteGlbAtomically(model, output, &error)) return Fail(error);
  }
  return 0;
}
