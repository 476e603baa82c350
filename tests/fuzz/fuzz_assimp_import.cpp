// libFuzzer target: the Assimp import path (.x, .dae, .fbx) and the project's conversion of its
// scene (SceneBuilder -> RawScene -> AnimatedModelProcessor -> type writers -> reader).
//
// The first byte picks the format, the rest is the file. It is written to a private temporary
// folder. Assimp first reads it in a child process (pipeline::AssimpSurvives): a crash or hang
// inside Assimp, which contentc's child contains, ends the input there. A file Assimp survives is
// imported through pipeline::ImportWithAssimp with the same nesting guard as contentc, but in
// this process, since a child's coverage would be lost to the fuzzer. Assimp is not instrumented,
// so coverage lives in the project's code. External textures resolve inside the empty private
// folder. The only acceptable outcome is a model or a ContentError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "engine/content/content_error.h"
#include "engine/content/model_reader.h"
#include "tools/pipeline/animated_model_processor.h"
#include "tools/pipeline/assimp_importer.h"
#include "tools/pipeline/model_writer.h"

namespace {

const std::string& Folder() {
  static const std::string folder = [] {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("walker-fuzz-assimp-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir.string();
  }();
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* const kExtensions[] = {".x", ".dae", ".fbx"};
  const std::string path = Folder() + "/input" + kExtensions[data[0] % 3];
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
  } else {
    return 0;
  }
  pipeline::AssimpImportOptions options;
  options.limits.seconds = 5.0;
  // The import below runs again in this process, beside the fuzzer's corpus, under its 2 GiB: a
  // file whose import takes more than this in the child is skipped.
  options.limits.memoryBytes = uint64_t(384) << 20;
  // Debian's Assimp has crashes of its own on hostile files (see docs/reliability.md), which
  // contentc's child process contains. Only files Assimp survives in a child are imported here.
  if (!pipeline::AssimpSurvives(path, options)) return 0;
  options.isolate = false;
  try {
    const pipeline::RawScene scene = pipeline::ImportWithAssimp(path, options);
    pipeline::AnimatedModelProcessor processor(scene);
    const engine::ModelData model = processor.Process();
    const std::vector<uint8_t> bytes = pipeline::WriteModel(model);
    engine::ReadModel(bytes.data(), bytes.size(), "fuzz.model");
  } catch (const engine::ContentError&) {
  }
  return 0;
}
