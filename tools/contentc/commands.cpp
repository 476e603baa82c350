#include "tools/contentc/commands.h"

#include <cstdio>

namespace contentc {

const std::vector<Command>& Commands() {
  static const std::vector<Command> commands = {
      {"build", "IN -o OUT [--key-tolerance F] [--mesh-codecs] [--source-vertex-order]",
       "compile a .gltf/.glb into a .model file; --key-tolerance: keys dropped within F of the "
       "model's size (default 2e-5, 0 keeps every key); --mesh-codecs: meshoptimizer's vertex and "
       "index codecs compress the mesh section; --source-vertex-order: vertices in the source's "
       "order, not fetch order",
       &RunBuild},
      {"dump", "FILE [--json]", "list what a compiled .model file holds", &RunDump},
      {"pose", "FILE --clip NAME --time T [--time T ...] [--explain-vertex V]",
       "JSON: joint matrices and skinned vertices of a clip at each time (.glb/.gltf or .model); "
       "--explain-vertex: the skinning of vertex V at the first time, worked through as text",
       &RunPose},
      {"contact-sheet",
       "FILE [--clip NAME] [--frames N | --time T ...] [--bind] [--skeleton] [--heatmap BONE] "
       "[--lod] [--view three-quarter|side|front] [--zoom F] [--focus-height H] [--columns N] "
       "[--size WxH] [--no-labels] "
       "[--backend egl|osmesa] -o OUT.png",
       "render poses of a model headless into one PNG, each frame labelled with clip and time; "
       "--lod: each pose at every level of detail, textured, then as bone regions with edges",
       &RunContactSheet},
      {"plot",
       "FILE --clip NAME --bone NAME [--teach-keys N] [--axis x|y|z] [--size WxH] -o OUT.png",
       "PNG: one bone's rotation over a clip, interpolated against snapped, keys marked", &RunPlot},
  };
  return commands;
}

int Error(const std::string& message) {
  std::fprintf(stderr, "contentc: error: %s\n", message.c_str());
  return 1;
}

int UsageError(const Command& command) {
  std::fprintf(stderr, "usage: contentc %s %s\n", command.name, command.usage);
  return 2;
}

}  // namespace contentc
