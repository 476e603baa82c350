// contentc build IN -o OUT [--key-tolerance F] [--mesh-codecs] [--source-vertex-order]: compile a
// glTF source into a .model file, atomically. --key-tolerance is the key reduction's tolerance as
// a fraction of the model's size (key_reduction.h; default 2e-5, 0 keeps every key).
// --mesh-codecs lets meshoptimizer's vertex and index codecs compress the mesh section
// (mesh_writer.h; off by default). --source-vertex-order keeps each part's vertices in the
// source's order instead of fetch order (mesh_order.h), for checks that match them by index.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "engine/content/content_error.h"
#include "tools/contentc/commands.h"
#include "tools/pipeline/pipeline.h"

namespace contentc {

int RunBuild(const Args& args) {
  const Command& self = Commands()[0];
  std::string input, output;
  pipeline::CompileOptions options;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "-o" && i + 1 < args.size()) {
      output = args[++i];
    } else if (args[i] == "--key-tolerance" && i + 1 < args.size()) {
      const std::string& text = args[++i];
      errno = 0;
      char* end = nullptr;
      const float value = std::strtof(text.c_str(), &end);
      if (errno != 0 || end == text.c_str() || *end != '\0' || !std::isfinite(value) ||
          value < 0.0f || value > 0.1f) {
        return Error("--key-tolerance: '" + text +
                     "' is not a fraction of the model's size from 0 to 0.1");
      }
      options.keyTolerance = value;
    } else if (args[i] == "--mesh-codecs") {
      options.meshCodecs.vertex = options.meshCodecs.index = true;
    } else if (args[i] == "--source-vertex-order") {
      options.vertexOrder = pipeline::VertexOrder::kSource;
    } else if (input.empty() && !args[i].empty() && args[i][0] != '-') {
      input = args[i];
    } else {
      return UsageError(self);
    }
  }
  if (input.empty() || output.empty()) return UsageError(self);
  std::vector<std::string> warnings;
  try {
    pipeline::BuildModelFile(input, output, &warnings, options);
  } catch (const engine::ContentError& e) {
    for (const std::string& w : warnings)
      std::fprintf(stderr, "%s: warning: %s\n", input.c_str(), w.c_str());
    return Error(e.what());
  } catch (const std::exception& e) {
    return Error(input + ": " + e.what());
  }
  for (const std::string& w : warnings)
    std::fprintf(stderr, "%s: warning: %s\n", input.c_str(), w.c_str());
  return 0;
}

}  // namespace contentc
