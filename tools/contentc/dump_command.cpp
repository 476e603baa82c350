// contentc dump FILE [--json]: what a compiled .model holds (bones, clips, meshes, materials).
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "engine/content/content_error.h"
#include "engine/content/model_reader.h"
#include "tools/contentc/commands.h"

namespace contentc {
namespace {

size_t TrackKeyCount(const engine::AnimationData& clip) {
  size_t keys = 0;
  for (const engine::AnimationTrack& track : clip.tracks) keys += track.KeyCount();
  return keys;
}

nlohmann::json ToJson(const engine::ModelData& model) {
  using nlohmann::json;
  const engine::AnimatedModelData& s = model.skeleton;
  json bones = json::array();
  for (size_t i = 0; i < s.BoneCount(); ++i) {
    bones.push_back({{"name", s.boneNames[i]},
                     {"parent", s.bonesParent[i]},
                     {"joint", s.bonesIsJoint[i] != 0}});
  }
  json clips = json::array();
  for (const engine::AnimationData& clip : s.animations) {
    clips.push_back({{"name", clip.name},
                     {"duration", clip.duration},
                     {"keyframes", clip.keyframes.size()},
                     {"tracks", clip.tracks.size()},
                     {"track_keys", TrackKeyCount(clip)}});
  }
  json meshes = json::array();
  for (const engine::MeshData& mesh : model.meshes) {
    size_t vertices = 0, indices = 0;
    json materials = json::array();
    for (uint32_t p = mesh.firstPart; p < mesh.firstPart + mesh.partCount; ++p) {
      vertices += model.parts[p].vertexCount;
      indices += model.parts[p].indexCount;
      materials.push_back(model.materials[model.parts[p].material].name);
    }
    meshes.push_back({{"name", mesh.name},
                      {"parts", mesh.partCount},
                      {"vertices", vertices},
                      {"indices", indices},
                      {"material", materials.empty() ? json() : materials[0]},
                      {"materials", materials}});
  }
  json materials = json::array();
  for (const engine::MaterialData& m : model.materials) {
    materials.push_back(
        {{"name", m.name},
         {"diffuse", {m.diffuseColor.r, m.diffuseColor.g, m.diffuseColor.b, m.diffuseColor.a}},
         {"specular", {m.specularColor.r, m.specularColor.g, m.specularColor.b}},
         {"specular_power", m.specularPower},
         {"texture", m.texture}});
  }
  json textures = json::array();
  for (const engine::TextureData& t : model.textures) {
    textures.push_back({{"name", t.name}, {"width", t.width}, {"height", t.height}});
  }
  size_t joints = 0;
  for (uint8_t j : s.bonesIsJoint) joints += j;
  return {{"importer", model.importer.empty() ? json() : json(model.importer)},
          {"bones", bones},
          {"joint_count", joints},
          {"clips", clips},
          {"meshes", meshes},
          {"materials", materials},
          {"textures", textures},
          {"vertices", model.vertices.size()},
          {"indices", model.indices.size()},
          {"bounds",
           {{"min", {model.boundsMin.x, model.boundsMin.y, model.boundsMin.z}},
            {"max", {model.boundsMax.x, model.boundsMax.y, model.boundsMax.z}}}}};
}

void PrintText(const engine::ModelData& model) {
  const engine::AnimatedModelData& s = model.skeleton;
  std::printf("importer: %s\n", model.importer.empty() ? "(not recorded)" : model.importer.c_str());
  std::printf("bones: %zu\n", s.BoneCount());
  for (size_t i = 0; i < s.BoneCount(); ++i) {
    std::printf("  %3zu %-32s parent %3d%s\n", i, s.boneNames[i].c_str(), s.bonesParent[i],
                s.bonesIsJoint[i] ? "  joint" : "");
  }
  std::printf("clips: %zu\n", s.animations.size());
  for (const engine::AnimationData& clip : s.animations) {
    std::printf("  %-32s %8.3f s  %6zu keyframes  %4zu tracks  %6zu track keys\n",
                clip.name.c_str(), clip.duration, clip.keyframes.size(), clip.tracks.size(),
                TrackKeyCount(clip));
  }
  std::printf("meshes: %zu\n", model.meshes.size());
  for (const engine::MeshData& mesh : model.meshes) {
    std::printf("  %s\n", mesh.name.c_str());
    for (uint32_t p = mesh.firstPart; p < mesh.firstPart + mesh.partCount; ++p) {
      const engine::MeshPart& part = model.parts[p];
      std::printf("    part %u: %u vertices, %u indices, material '%s'\n", p, part.vertexCount,
                  part.indexCount, model.materials[part.material].name.c_str());
    }
  }
  std::printf("materials: %zu\n", model.materials.size());
  for (const engine::MaterialData& m : model.materials) {
    std::printf(
        "  %-24s diffuse (%.3f %.3f %.3f %.3f) specular (%.3f %.3f %.3f) power %.1f texture %d\n",
        m.name.c_str(), m.diffuseColor.r, m.diffuseColor.g, m.diffuseColor.b, m.diffuseColor.a,
        m.specularColor.r, m.specularColor.g, m.specularColor.b, m.specularPower, m.texture);
  }
  std::printf("textures: %zu\n", model.textures.size());
  for (const engine::TextureData& t : model.textures)
    std::printf("  %s %ux%u\n", t.name.c_str(), t.width, t.height);
}

}  // namespace

int RunDump(const Args& args) {
  const Command& self = Commands()[1];
  std::string file;
  bool json = false;
  for (const std::string& arg : args) {
    if (arg == "--json") {
      json = true;
    } else if (file.empty() && !arg.empty() && arg[0] != '-') {
      file = arg;
    } else {
      return UsageError(self);
    }
  }
  if (file.empty()) return UsageError(self);
  try {
    engine::ModelData model = engine::ReadModelFile(file);
    if (json) {
      std::cout << ToJson(model).dump(2) << "\n";
    } else {
      PrintText(model);
    }
  } catch (const engine::ContentError& e) {
    return Error(e.what());
  }
  return 0;
}

}  // namespace contentc
