#include "engine/content/model_reader.h"

#include <utility>

#include "engine/content/animation_reader.h"
#include "engine/content/content_file.h"
#include "engine/content/content_format.h"
#include "engine/content/material_reader.h"
#include "engine/content/mesh_reader.h"
#include "engine/content/skeleton_reader.h"
#include "engine/content/texture_reader.h"

namespace engine {

namespace cf = content_format;

namespace {

// Runs one type reader over its section; the section's tag and version come from the reader.
template <typename Reader, typename Target>
void ReadSection(const ContentFile& content, Target& into) {
  ByteReader in = content.Section(Reader::kSection, Reader::kVersion);
  Reader::Read(in, into);
}

}  // namespace

ModelData ReadModel(const uint8_t* data, size_t size, const std::string& file) {
  ContentFile content = OpenContentFile(data, size, file, cf::kModelType, cf::kModelTypeVersion);
  ModelData model;
  ReadSection<TextureReader>(content, model);
  ReadSection<MaterialReader>(content, model);
  // The skeleton and its clips are read in editable form and checked once, here, as they become
  // the read-only runtime model; the mesh reader then checks its joints against the bones.
  RawAnimatedModel skeleton;
  ReadSection<SkeletonReader>(content, skeleton);
  ReadSection<AnimationReader>(content, skeleton);
  model.skeleton = AnimatedModelData::Build(std::move(skeleton), file);
  ReadSection<MeshReader>(content, model);
  // The source section is optional: files written before it existed have none.
  for (const ContentSection& section : content.sections) {
    if (section.tag != cf::kSourceSection) continue;
    ByteReader source = content.Section(cf::kSourceSection, cf::kSourceVersion);
    model.importer = source.String("importer name");
    source.ExpectEnd("the source section");
  }
  return model;
}

ModelData ReadModelFile(const std::string& path) {
  FileView file(path);
  return ReadModel(file.Data(), file.Size(), path);
}

}  // namespace engine
