// libFuzzer target: the glTF import and processing path (tinygltf -> RawScene ->
// AnimatedModelProcessor -> ModelData) on arbitrary bytes, text or .glb.
//
// A result that compiles is also written through the type writers and read back, so the
// pipeline's output stays acceptable to the runtime reader. External files are refused by
// CompileModelFromMemory, so inputs never reach the filesystem. The only acceptable outcome is a
// model or a ContentError.
#include <cstddef>
#include <cstdint>

#include "engine/content/content_error.h"
#include "engine/content/model_reader.h"
#include "tools/pipeline/model_writer.h"
#include "tools/pipeline/pipeline.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    engine::ModelData model = pipeline::CompileModelFromMemory(data, size, "fuzz.gltf");
    const std::vector<uint8_t> bytes = pipeline::WriteModel(model);
    engine::ReadModel(bytes.data(), bytes.size(), "fuzz.model");
  } catch (const engine::ContentError&) {
  }
  return 0;
}
