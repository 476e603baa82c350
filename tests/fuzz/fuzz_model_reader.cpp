// libFuzzer target: engine::ReadModel on arbitrary bytes, the path every compiled .model takes.
//
// Each input is read twice: as given (so the container checks are fuzzed, CRCs included), then
// with every section checksum recomputed, so that mutated payloads get past the CRC and reach the
// type readers. The only acceptable outcome is a model or a ContentError.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "engine/content/content_error.h"
#include "engine/content/content_format.h"
#include "engine/content/crc32.h"
#include "engine/content/model_reader.h"

namespace {

namespace cf = engine::content_format;

uint32_t LoadU32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

// Walks the section headers as far as they stay inside the buffer and rewrites each checksum.
void RepairChecksums(std::vector<uint8_t>& bytes) {
  if (bytes.size() < cf::kHeaderSize) return;
  uint16_t sections;
  std::memcpy(&sections, &bytes[14], 2);
  size_t at = cf::kHeaderSize;
  for (uint16_t i = 0; i < sections && i < cf::kMaxSections; ++i) {
    if (bytes.size() - at < cf::kSectionHeaderSize) return;
    const uint32_t length = LoadU32(&bytes[at + 8]);
    const size_t payload = at + cf::kSectionHeaderSize;
    if (length > bytes.size() - payload) return;
    const uint32_t crc = engine::Crc32(bytes.data() + payload, length);
    std::memcpy(&bytes[at + 12], &crc, 4);
    at = payload + length;
  }
}

// Touches what a loaded model exposes, so a reader that returned inconsistent sizes shows up
// under ASan here rather than later in the game.
size_t Touch(const engine::ModelData& model) {
  size_t sum = model.vertices.size() + model.indices.size();
  for (const engine::MeshPart& part : model.parts) {
    if (part.indexCount > 0) sum += model.indices[part.firstIndex + part.indexCount - 1];
  }
  for (const engine::TextureData& texture : model.textures) {
    const size_t pixels = size_t(texture.width) * texture.height * 4;
    if (pixels > 0) sum += texture.rgba[pixels - 1];  // decoded exactly to the stated size
  }
  return sum;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    Touch(engine::ReadModel(data, size, "fuzz.model"));
  } catch (const engine::ContentError&) {
  }
  std::vector<uint8_t> repaired(data, data + size);
  RepairChecksums(repaired);
  try {
    Touch(engine::ReadModel(repaired.data(), repaired.size(), "fuzz.model"));
  } catch (const engine::ContentError&) {
  }
  return 0;
}
