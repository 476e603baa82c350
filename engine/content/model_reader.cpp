#include "engine/content/model_reader.h"

#include "engine/content/content_file.h"
#include "engine/content/content_format.h"
#include "engine/content/type_readers.h"

namespace engine {

namespace cf = content_format;

ModelData ReadModel(const uint8_t* data, size_t size, const std::string& file) {
  ContentFile content = OpenContentFile(data, size, file, cf::kModelType, cf::kModelTypeVersion);
  ModelData model;
  ByteReader textures = content.Section(cf::kTextureSection, cf::kTextureVersion);
  ReadTextures(textures, model);
  ByteReader materials = content.Section(cf::kMaterialSection, cf::kMaterialVersion);
  ReadMaterials(materials, model);
  ByteReader skeleton = content.Section(cf::kSkeletonSection, cf::kSkeletonVersion);
  ReadSkeleton(skeleton, model.skeleton);
  ByteReader meshes = content.Section(cf::kMeshSection, cf::kMeshVersion);
  ReadMeshes(meshes, model);
  ByteReader animations = content.Section(cf::kAnimationSection, cf::kAnimationVersion);
  ReadAnimations(animations, model.skeleton);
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
