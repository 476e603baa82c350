#include "tools/pipeline/model_writer.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <zlib.h>

#include "engine/content/content_error.h"
#include "engine/content/content_format.h"
#include "engine/core/staged_file.h"
#include "tools/pipeline/animation_writer.h"
#include "tools/pipeline/byte_writer.h"
#include "tools/pipeline/material_writer.h"
#include "tools/pipeline/mesh_writer.h"
#include "tools/pipeline/skeleton_writer.h"
#include "tools/pipeline/texture_writer.h"

namespace pipeline {

namespace cf = engine::content_format;

namespace {

// One section: its header under the writer's reader's tag and version, then the writer's payload,
// whose length and crc32 are patched in afterwards.
template <typename Writer, typename Value, typename... Options>
void WriteSection(ByteWriter& out, const Value& value, const Options&... options) {
  out.U32(Writer::RuntimeReader::kSection);
  out.U16(Writer::RuntimeReader::kVersion);
  out.U16(0);
  const size_t lengthAt = out.Size();
  out.U32(0);
  out.U32(0);
  const size_t start = out.Size();
  Writer::Write(out, value, options...);
  const size_t length = out.Size() - start;
  out.PatchU32(lengthAt, uint32_t(length));
  out.PatchU32(lengthAt + 4, uint32_t(crc32(0L, out.Bytes().data() + start, uInt(length))));
}

// The optional source section, the importer's name; ReadModel reads it back itself.
struct SourceWriter {
  struct RuntimeReader {
    static constexpr uint32_t kSection = cf::kSourceSection;
    static constexpr uint16_t kVersion = cf::kSourceVersion;
  };
  static void Write(ByteWriter& out, const std::string& importer) { out.String(importer); }
};

}  // namespace

std::vector<uint8_t> WriteModel(const engine::ModelData& model, const WriteOptions& options) {
  ByteWriter out;
  out.U32(cf::kMagic);
  out.U16(cf::kFormatVersion);
  out.U16(cf::kByteOrderMark);
  out.U32(cf::kModelType);
  out.U16(cf::kModelTypeVersion);
  const bool hasSource = !model.importer.empty();
  out.U16(hasSource ? 6 : 5);
  WriteSection<TextureWriter>(out, model);
  WriteSection<MaterialWriter>(out, model);
  WriteSection<SkeletonWriter>(out, model.skeleton);
  WriteSection<MeshWriter>(out, model, options.meshCodecs);
  WriteSection<AnimationWriter>(out, model);
  if (hasSource) WriteSection<SourceWriter>(out, model.importer);
  return out.Take();
}

void WriteModelFile(const std::vector<uint8_t>& bytes, const std::string& path) {
  const std::filesystem::path target(path);
  std::error_code ignored;  // a folder that cannot be made fails the write below, naming the file
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path(), ignored);
  try {
    engine::WriteFileAtomically(path, bytes.data(), bytes.size());
  } catch (const std::runtime_error& e) {
    throw engine::ContentError(path,
                               std::string("cannot write the output file (") + e.what() + ")");
  }
}

}  // namespace pipeline
