// contentc dump FILE [--json]: what a compiled .model holds (bones, clips, meshes, materials),
// with the bone hierarchy drawn as an indented tree (and nested in the JSON).
#include <cstdio>
#include <iostream>
#include <vector>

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

// Depth of each bone below its root. Bones are stored parents first, so one forward pass does;
// a parent that does not precede its child (never written by the pipeline) counts as a root
// rather than being followed.
std::vector<int> BoneDepths(const engine::AnimatedModelData& s) {
  std::vector<int> depth(s.BoneCount(), 0);
  for (size_t i = 0; i < s.BoneCount(); ++i) {
    const int32_t parent = s.BonesParent()[i];
    if (parent >= 0 && static_cast<size_t>(parent) < i) depth[i] = depth[parent] + 1;
  }
  return depth;
}

bool IsRoot(const engine::AnimatedModelData& s, size_t bone) {
  const int32_t parent = s.BonesParent()[bone];
  return parent < 0 || static_cast<size_t>(parent) >= bone;
}

// The hierarchy as nested objects {name, index, joint, children}. Children always follow their
// parent, so walking backwards builds every child before the parent that takes it.
nlohmann::json HierarchyJson(const engine::AnimatedModelData& s) {
  using nlohmann::json;
  std::vector<json> nodes(s.BoneCount());
  std::vector<std::vector<size_t>> children(s.BoneCount());
  for (size_t i = 0; i < s.BoneCount(); ++i)
    if (!IsRoot(s, i)) children[s.BonesParent()[i]].push_back(i);
  for (size_t i = s.BoneCount(); i-- > 0;) {
    json kids = json::array();
    for (size_t child : children[i]) kids.push_back(std::move(nodes[child]));
    nodes[i] = {{"name", s.BoneNames()[i]},
                {"index", i},
                {"joint", s.BonesIsJoint()[i] != 0},
                {"children", std::move(kids)}};
  }
  json roots = json::array();
  for (size_t i = 0; i < s.BoneCount(); ++i)
    if (IsRoot(s, i)) roots.push_back(std::move(nodes[i]));
  return roots;
}

nlohmann::json ToJson(const engine::ModelData& model) {
  using nlohmann::json;
  const engine::AnimatedModelData& s = model.skeleton;
  json bones = json::array();
  for (size_t i = 0; i < s.BoneCount(); ++i) {
    bones.push_back({{"name", s.BoneNames()[i]},
                     {"parent", s.BonesParent()[i]},
                     {"joint", s.BonesIsJoint()[i] != 0}});
  }
  json clips = json::array();
  for (const engine::AnimationData& clip : s.Animations()) {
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
  for (uint8_t j : s.BonesIsJoint()) joints += j;
  return {{"importer", model.importer.empty() ? json() : json(model.importer)},
          {"bones", bones},
          {"hierarchy", HierarchyJson(s)},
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
    std::printf("  %3zu %-32s parent %3d%s\n", i, s.BoneNames()[i].c_str(), s.BonesParent()[i],
                s.BonesIsJoint()[i] ? "  joint" : "");
  }
  // The same bones as a tree: each child indented under its parent, joints marked with '*'.
  std::printf("hierarchy:\n");
  const std::vector<int> depth = BoneDepths(s);
  for (size_t i = 0; i < s.BoneCount(); ++i) {
    std::printf("  %*s%s %s\n", 2 * depth[i], "", s.BonesIsJoint()[i] ? "*" : "-",
                s.BoneNames()[i].c_str());
  }
  std::printf("clips: %zu\n", s.Animations().size());
  for (const engine::AnimationData& clip : s.Animations()) {
    std::printf("  %-32s %8.3f s  %6zu keyframes  %4zu tracks  %6zu track keys\n",
                clip.name.c_str(), clip.duration, clip.keyframes.size(), clip.tracks.size(),
                TrackKeyCount(clip));
  }
  if (!s.Animations().empty()) {
    std::printf(
        "  (keyframes: the chapter's list, one per animated bone per key time of that bone;\n"
        "   track keys: the keys of all translation, rotation and scale tracks added up)\n");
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
