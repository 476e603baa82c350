#include "tools/pipeline/pipeline.h"

#include "engine/content/content_error.h"
#include "engine/content/model_reader.h"
#include "tools/pipeline/animated_model_processor.h"
#include "tools/pipeline/gltf_importer.h"
#include "tools/pipeline/importer.h"
#include "tools/pipeline/model_writer.h"

namespace pipeline {

namespace {

engine::ModelData ProcessScene(const RawScene& scene, const std::string& importerName,
                               std::vector<std::string>* warnings, const CompileOptions& options) {
  AnimatedModelProcessor processor(scene, options.keyTolerance, options.vertexOrder);
  engine::ModelData model = processor.Process();
  model.importer = importerName;
  if (warnings) {
    warnings->insert(warnings->end(), scene.warnings.begin(), scene.warnings.end());
    warnings->insert(warnings->end(), processor.Warnings().begin(), processor.Warnings().end());
  }
  return model;
}

}  // namespace

engine::ModelData CompileModel(const std::string& inputPath, std::vector<std::string>* warnings,
                               const CompileOptions& options) {
  const Importer& importer = ImporterFor(inputPath);
  return ProcessScene(importer.import(inputPath), importer.name, warnings, options);
}

engine::ModelData CompileModelFromMemory(const uint8_t* bytes, size_t size, const std::string& name,
                                         std::vector<std::string>* warnings,
                                         const CompileOptions& options) {
  return ProcessScene(ImportGltfFromMemory(bytes, size, name), kGltfImporterName, warnings,
                      options);
}

void BuildModelFile(const std::string& inputPath, const std::string& outputPath,
                    std::vector<std::string>* warnings, const CompileOptions& options) {
  engine::ModelData model = CompileModel(inputPath, warnings, options);
  std::vector<uint8_t> bytes = WriteModel(model, {options.meshCodecs});
  // The runtime reader's checks are stricter than the writer's inputs; refuse to ship a file that
  // the game would reject, and report it against the source.
  try {
    engine::ReadModel(bytes.data(), bytes.size(), outputPath);
  } catch (const engine::ContentError& e) {
    throw engine::ContentError(inputPath, "compiled data fails its own check: " + e.Problem());
  }
  WriteModelFile(bytes, outputPath);
}

}  // namespace pipeline
