#include "tools/pipeline/gltf_importer.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include <tiny_gltf.h>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/matrix_decompose.hpp>
#include <nlohmann/json.hpp>

#include "engine/content/content_error.h"
#include "engine/content/content_format.h"
#include "engine/content/texture_codec.h"
#include "tools/pipeline/nesting_guard.h"

namespace pipeline {
namespace {

using engine::ContentError;

constexpr size_t kMaxAccessorCount = size_t(1) << 24;
// Bounds the memory one accessor may claim (256 MiB of floats) even when it has no buffer view,
// whose elements glTF defines as zeros and which therefore cost nothing in the file.
constexpr size_t kMaxAccessorValues = size_t(1) << 26;
// Checker texture that stands in for an image that is missing or cannot be decoded.
constexpr uint32_t kCheckerSize = 64;
constexpr uint32_t kCheckerCell = 8;

// The PNG and JPEG files of the images, by image index, kept so that the compiled file can store
// them instead of their pixels.
using EncodedImages = std::map<int, std::vector<uint8_t>>;

bool DecodeImage(tinygltf::Image* image, const int index, std::string* err, std::string* warn, int,
                 int, const unsigned char* bytes, int size, void* encodedImages) {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;
  const std::string problem =
      engine::DecodeImageFile(bytes, size_t(std::max(size, 0)), width, height, rgba);
  if (!problem.empty()) {
    // Not fatal: the importer substitutes a checker texture and warns, so the asset still shows.
    if (warn) {
      *warn += "image " + std::to_string(index) + " ('" + image->name +
               "') cannot be decoded: " + problem + "\n";
    }
    return true;
  }
  image->width = int(width);
  image->height = int(height);
  image->component = 4;
  image->bits = 8;
  image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image->image = std::move(rgba);
  if (engine::ImageEncodingOf(bytes, size_t(size)) != 0)
    (*static_cast<EncodedImages*>(encodedImages))[index].assign(bytes, bytes + size);
  return true;
}

// Decodes accessors with every range checked against the document.
class AccessorDecoder {
 public:
  AccessorDecoder(const tinygltf::Model& model, const std::string& file)
      : model_(model), file_(file) {}

  // count * components floats; integer types are converted, normalised ones scaled to [0,1]/[-1,1].
  std::vector<float> Floats(int accessorIndex, int components, const std::string& what) const {
    std::vector<float> out;
    Decode(
        accessorIndex, components, what, false, [&](size_t n) { out.assign(n, 0.0f); },
        [&](size_t i, double v) { out[i] = float(v); });
    for (float v : out) {
      if (!std::isfinite(v)) Fail(what + " holds a value that is not finite");
    }
    return out;
  }

  // count * components unsigned integers; only unsigned integer component types are accepted.
  std::vector<uint32_t> UInts(int accessorIndex, int components, const std::string& what) const {
    std::vector<uint32_t> out;
    Decode(
        accessorIndex, components, what, true, [&](size_t n) { out.assign(n, 0u); },
        [&](size_t i, double v) { out[i] = uint32_t(v); });
    return out;
  }

  size_t Count(int accessorIndex, const std::string& what) const {
    return Accessor(accessorIndex, what).count;
  }

  [[noreturn]] void Fail(const std::string& problem) const { throw ContentError(file_, problem); }

 private:
  const tinygltf::Accessor& Accessor(int index, const std::string& what) const {
    if (index < 0 || size_t(index) >= model_.accessors.size()) {
      Fail(what + " refers to accessor " + std::to_string(index) + ", which does not exist");
    }
    return model_.accessors[size_t(index)];
  }

  static double Component(const uint8_t* p, int type, bool normalized) {
    switch (type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, p, 4);
        return f;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? p[0] / 255.0 : p[0];
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        int8_t v = int8_t(p[0]);
        return normalized ? std::max(v / 127.0, -1.0) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? v / 65535.0 : v;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? std::max(v / 32767.0, -1.0) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return normalized ? v / 4294967295.0 : v;
      }
      default:
        return 0.0;
    }
  }

  // Resolves a buffer view run of `count` elements of `elementSize` bytes at `offset` inside it.
  const uint8_t* ViewRun(int viewIndex, size_t offset, size_t count, size_t elementSize,
                         size_t* stride, const std::string& what) const {
    if (viewIndex < 0 || size_t(viewIndex) >= model_.bufferViews.size()) {
      Fail(what + " refers to buffer view " + std::to_string(viewIndex) + ", which does not exist");
    }
    const tinygltf::BufferView& view = model_.bufferViews[size_t(viewIndex)];
    if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size()) {
      Fail(what + ": buffer view " + std::to_string(viewIndex) + " refers to a missing buffer");
    }
    const std::vector<unsigned char>& data = model_.buffers[size_t(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
      Fail(what + ": buffer view " + std::to_string(viewIndex) + " runs past its buffer");
    }
    size_t step = view.byteStride ? view.byteStride : elementSize;
    if (step < elementSize) Fail(what + ": byte stride is smaller than one element");
    if (count > 0) {
      if (offset > view.byteLength || elementSize > view.byteLength - offset ||
          (count - 1) > (view.byteLength - offset - elementSize) / step) {
        Fail(what + " reads past the end of buffer view " + std::to_string(viewIndex));
      }
    }
    *stride = step;
    return data.data() + view.byteOffset + offset;
  }

  template <typename Resize, typename Store>
  void Decode(int accessorIndex, int components, const std::string& what, bool wantUnsigned,
              Resize resize, Store store) const {
    const tinygltf::Accessor& a = Accessor(accessorIndex, what);
    int actualComponents = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    if (actualComponents != components) {
      Fail(what + " has " + std::to_string(actualComponents) +
           " components per element, expected " + std::to_string(components));
    }
    int componentSize = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    if (componentSize <= 0 || a.componentType == TINYGLTF_COMPONENT_TYPE_DOUBLE) {
      Fail(what + " has an unsupported component type " + std::to_string(a.componentType));
    }
    bool isUnsigned = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                      a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                      a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    if (wantUnsigned && !isUnsigned) Fail(what + " must use an unsigned integer component type");
    if (a.count > kMaxAccessorCount || a.count * size_t(components) > kMaxAccessorValues) {
      Fail(what + " has " + std::to_string(a.count) + " elements, more than the limit of " +
           std::to_string(std::min(kMaxAccessorCount, kMaxAccessorValues / size_t(components))));
    }
    const size_t elementSize = size_t(componentSize) * size_t(components);
    // Check the byte range before allocating, so a hostile count cannot claim memory first.
    size_t stride = 0;
    const uint8_t* base = nullptr;
    if (a.bufferView >= 0)
      base = ViewRun(a.bufferView, a.byteOffset, a.count, elementSize, &stride, what);
    resize(a.count * size_t(components));
    const bool normalized = a.normalized && !wantUnsigned;
    if (base) {
      for (size_t i = 0; i < a.count; ++i) {
        for (int c = 0; c < components; ++c) {
          store(i * size_t(components) + size_t(c),
                Component(base + i * stride + size_t(c * componentSize), a.componentType,
                          normalized));
        }
      }
    }
    if (a.sparse.isSparse) {
      const size_t sparseCount = size_t(std::max(a.sparse.count, 0));
      if (sparseCount > a.count) Fail(what + ": sparse count is larger than the accessor");
      int indexType = a.sparse.indices.componentType;
      int indexSize = tinygltf::GetComponentSizeInBytes(uint32_t(indexType));
      if (indexSize <= 0 || indexType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
        Fail(what + ": sparse indices have a bad component type");
      }
      size_t indexStride = 0, valueStride = 0;
      const uint8_t* indices =
          ViewRun(a.sparse.indices.bufferView, size_t(std::max(a.sparse.indices.byteOffset, 0)),
                  sparseCount, size_t(indexSize), &indexStride, what + " sparse indices");
      const uint8_t* values =
          ViewRun(a.sparse.values.bufferView, size_t(std::max(a.sparse.values.byteOffset, 0)),
                  sparseCount, elementSize, &valueStride, what + " sparse values");
      // Sparse runs are tightly packed regardless of the view's stride.
      for (size_t s = 0; s < sparseCount; ++s) {
        size_t target = size_t(Component(indices + s * size_t(indexSize), indexType, false));
        if (target >= a.count) Fail(what + ": sparse index is out of range");
        for (int c = 0; c < components; ++c) {
          store(target * size_t(components) + size_t(c),
                Component(values + s * elementSize + size_t(c * componentSize), a.componentType,
                          normalized));
        }
      }
    }
  }

  const tinygltf::Model& model_;
  const std::string& file_;
};

double NumberOr(const tinygltf::Value& object, const char* key, double fallback) {
  if (!object.IsObject() || !object.Has(key)) return fallback;
  const tinygltf::Value& v = object.Get(key);
  return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

bool FiniteTransform(const engine::BoneTransform& t) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(t.translation[i]) || !std::isfinite(t.scale[i])) return false;
  }
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(t.rotation[i])) return false;
  }
  return true;
}

void ImportNodes(const tinygltf::Model& model, const std::string& file, RawScene& scene) {
  const size_t nodeCount = model.nodes.size();
  scene.nodes.resize(nodeCount);
  for (size_t i = 0; i < nodeCount; ++i) {
    const tinygltf::Node& src = model.nodes[i];
    RawNode& node = scene.nodes[i];
    node.name = src.name.empty() ? "node" + std::to_string(i) : src.name;
    const std::string label = "node " + std::to_string(i) + " ('" + node.name + "')";
    if (src.matrix.size() == 16) {
      glm::dmat4 m;
      for (int k = 0; k < 16; ++k) m[k / 4][k % 4] = src.matrix[size_t(k)];
      glm::mat4 mf(m);
      glm::vec3 scale, translation, skew;
      glm::quat rotation;
      glm::vec4 perspective;
      if (!glm::decompose(mf, scale, rotation, translation, skew, perspective)) {
        throw ContentError(file, label + " has a matrix that cannot be split into TRS");
      }
      if (glm::length(skew) > 1e-4f) {
        scene.warnings.push_back(label + " has a sheared matrix; the shear is dropped");
      }
      node.local.translation = translation;
      node.local.rotation = glm::vec4(rotation.x, rotation.y, rotation.z, rotation.w);
      node.local.scale = scale;
    } else {
      if (src.translation.size() == 3) {
        node.local.translation =
            glm::vec3(src.translation[0], src.translation[1], src.translation[2]);
      }
      if (src.rotation.size() == 4) {
        node.local.rotation =
            glm::vec4(src.rotation[0], src.rotation[1], src.rotation[2], src.rotation[3]);
      }
      if (src.scale.size() == 3)
        node.local.scale = glm::vec3(src.scale[0], src.scale[1], src.scale[2]);
    }
    if (!FiniteTransform(node.local))
      throw ContentError(file, label + " has a transform that is not finite");
    if (src.mesh >= int(model.meshes.size()))
      throw ContentError(file, label + " refers to a missing mesh");
    if (src.skin >= int(model.skins.size()))
      throw ContentError(file, label + " refers to a missing skin");
    node.mesh = src.mesh;
    node.skin = src.skin;
    for (int child : src.children) {
      if (child < 0 || size_t(child) >= nodeCount || size_t(child) == i) {
        throw ContentError(file, label + " has a bad child index " + std::to_string(child));
      }
      node.children.push_back(child);
    }
  }
  for (size_t i = 0; i < nodeCount; ++i) {
    for (int child : scene.nodes[i].children) {
      if (scene.nodes[size_t(child)].parent != -1) {
        throw ContentError(file, "node " + std::to_string(child) + " has more than one parent");
      }
      scene.nodes[size_t(child)].parent = int(i);
    }
  }
  // Every node must reach a root within nodeCount steps, otherwise the hierarchy has a cycle.
  for (size_t i = 0; i < nodeCount; ++i) {
    int at = int(i);
    for (size_t steps = 0; at != -1; ++steps) {
      if (steps > nodeCount) throw ContentError(file, "the node hierarchy has a cycle");
      at = scene.nodes[size_t(at)].parent;
    }
  }
  if (!model.scenes.empty()) {
    int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (size_t(sceneIndex) >= model.scenes.size())
      throw ContentError(file, "the default scene does not exist");
    for (int root : model.scenes[size_t(sceneIndex)].nodes) {
      if (root < 0 || size_t(root) >= nodeCount || scene.nodes[size_t(root)].parent != -1) {
        throw ContentError(file, "the scene has a bad root node " + std::to_string(root));
      }
      scene.roots.push_back(root);
    }
  } else {
    for (size_t i = 0; i < nodeCount; ++i) {
      if (scene.nodes[i].parent == -1) scene.roots.push_back(int(i));
    }
  }
}

void ImportMeshes(const tinygltf::Model& model, const AccessorDecoder& decoder, RawScene& scene) {
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    const tinygltf::Mesh& src = model.meshes[m];
    RawMesh mesh;
    mesh.name = src.name.empty() ? "mesh" + std::to_string(m) : src.name;
    for (size_t p = 0; p < src.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = src.primitives[p];
      const std::string label = "mesh '" + mesh.name + "' primitive " + std::to_string(p);
      int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        scene.warnings.push_back(label + " is not made of triangles and is skipped");
        continue;
      }
      auto attribute = [&](const char* name) {
        auto it = prim.attributes.find(name);
        return it == prim.attributes.end() ? -1 : it->second;
      };
      RawPrimitive out;
      int positions = attribute("POSITION");
      if (positions < 0) decoder.Fail(label + " has no POSITION attribute");
      std::vector<float> f = decoder.Floats(positions, 3, label + " POSITION");
      const size_t vertexCount = f.size() / 3;
      out.positions.resize(vertexCount);
      if (!f.empty()) std::memcpy(out.positions.data(), f.data(), f.size() * sizeof(float));
      auto checkCount = [&](size_t count, const char* what) {
        if (count != vertexCount) {
          decoder.Fail(label + " " + what + " has " + std::to_string(count) +
                       " elements but POSITION has " + std::to_string(vertexCount));
        }
      };
      if (int normals = attribute("NORMAL"); normals >= 0) {
        f = decoder.Floats(normals, 3, label + " NORMAL");
        checkCount(f.size() / 3, "NORMAL");
        out.normals.resize(vertexCount);
        if (!f.empty()) std::memcpy(out.normals.data(), f.data(), f.size() * sizeof(float));
      }
      if (int uv = attribute("TEXCOORD_0"); uv >= 0) {
        f = decoder.Floats(uv, 2, label + " TEXCOORD_0");
        checkCount(f.size() / 2, "TEXCOORD_0");
        out.uv0.resize(vertexCount);
        if (!f.empty()) std::memcpy(out.uv0.data(), f.data(), f.size() * sizeof(float));
      }
      for (int set = 0;; ++set) {
        std::string jointsName = "JOINTS_" + std::to_string(set);
        std::string weightsName = "WEIGHTS_" + std::to_string(set);
        int joints = attribute(jointsName.c_str());
        int weights = attribute(weightsName.c_str());
        if (joints < 0 && weights < 0) break;
        if (joints < 0 || weights < 0)
          decoder.Fail(label + " has " + jointsName + " and " + weightsName + " unpaired");
        std::vector<uint32_t> j = decoder.UInts(joints, 4, label + " " + jointsName);
        std::vector<float> w = decoder.Floats(weights, 4, label + " " + weightsName);
        checkCount(j.size() / 4, jointsName.c_str());
        checkCount(w.size() / 4, weightsName.c_str());
        std::vector<glm::uvec4> jointSet(vertexCount);
        std::vector<glm::vec4> weightSet(vertexCount);
        for (size_t v = 0; v < vertexCount; ++v) {
          jointSet[v] = glm::uvec4(j[4 * v], j[4 * v + 1], j[4 * v + 2], j[4 * v + 3]);
          weightSet[v] = glm::vec4(w[4 * v], w[4 * v + 1], w[4 * v + 2], w[4 * v + 3]);
        }
        out.jointSets.push_back(std::move(jointSet));
        out.weightSets.push_back(std::move(weightSet));
      }
      std::vector<uint32_t> indices;
      if (prim.indices >= 0) {
        indices = decoder.UInts(prim.indices, 1, label + " indices");
      } else {
        indices.resize(vertexCount);
        for (size_t v = 0; v < vertexCount; ++v) indices[v] = uint32_t(v);
      }
      for (uint32_t index : indices) {
        if (index >= vertexCount) {
          decoder.Fail(label + " index " + std::to_string(index) + " is past its " +
                       std::to_string(vertexCount) + " vertices");
        }
      }
      if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (indices.size() % 3 != 0) decoder.Fail(label + " index count is not a multiple of 3");
        out.indices = std::move(indices);
      } else {
        for (size_t k = 2; k < indices.size(); ++k) {
          uint32_t a = mode == TINYGLTF_MODE_TRIANGLE_FAN ? indices[0] : indices[k - 2];
          uint32_t b = indices[k - 1], c = indices[k];
          if (mode == TINYGLTF_MODE_TRIANGLE_STRIP && (k % 2) == 1) std::swap(a, b);
          out.indices.insert(out.indices.end(), {a, b, c});
        }
      }
      if (prim.material >= int(model.materials.size()))
        decoder.Fail(label + " refers to a missing material");
      out.material = prim.material;
      out.hasMorphTargets = !prim.targets.empty();
      mesh.primitives.push_back(std::move(out));
    }
    scene.meshes.push_back(std::move(mesh));
  }
}

void ImportSkins(const tinygltf::Model& model, const AccessorDecoder& decoder, RawScene& scene) {
  for (size_t s = 0; s < model.skins.size(); ++s) {
    const tinygltf::Skin& src = model.skins[s];
    RawSkin skin;
    skin.name = src.name.empty() ? "skin" + std::to_string(s) : src.name;
    const std::string label = "skin '" + skin.name + "'";
    if (src.joints.empty()) decoder.Fail(label + " has no joints");
    for (int joint : src.joints) {
      if (joint < 0 || size_t(joint) >= scene.nodes.size()) {
        decoder.Fail(label + " has a bad joint node " + std::to_string(joint));
      }
      skin.joints.push_back(joint);
    }
    skin.inverseBind.assign(skin.joints.size(), glm::mat4(1.0f));
    if (src.inverseBindMatrices >= 0) {
      std::vector<float> m =
          decoder.Floats(src.inverseBindMatrices, 16, label + " inverseBindMatrices");
      if (m.size() / 16 < skin.joints.size())
        decoder.Fail(label + " has fewer inverse bind matrices than joints");
      for (size_t j = 0; j < skin.joints.size(); ++j)
        skin.inverseBind[j] = glm::make_mat4(&m[16 * j]);
    }
    scene.skins.push_back(std::move(skin));
  }
}

void ImportClips(const tinygltf::Model& model, const AccessorDecoder& decoder, RawScene& scene) {
  for (size_t a = 0; a < model.animations.size(); ++a) {
    const tinygltf::Animation& src = model.animations[a];
    RawClip clip;
    clip.name = src.name;
    const std::string label =
        "clip " + std::to_string(a) + (src.name.empty() ? "" : " ('" + src.name + "')");
    bool warnedWeights = false;
    for (size_t c = 0; c < src.channels.size(); ++c) {
      const tinygltf::AnimationChannel& ch = src.channels[c];
      const std::string channelLabel = label + " channel " + std::to_string(c);
      RawChannel channel;
      if (ch.target_path == "translation") {
        channel.target = engine::TrackTarget::kTranslation;
      } else if (ch.target_path == "rotation") {
        channel.target = engine::TrackTarget::kRotation;
      } else if (ch.target_path == "scale") {
        channel.target = engine::TrackTarget::kScale;
      } else {
        if (ch.target_path == "weights" && !warnedWeights) {
          scene.warnings.push_back(label + " animates morph target weights; they are ignored");
          warnedWeights = true;
        } else if (ch.target_path != "weights") {
          scene.warnings.push_back(channelLabel + " has an unknown target path '" + ch.target_path +
                                   "'");
        }
        continue;
      }
      if (ch.target_node < 0) continue;  // targets something outside the node tree (an extension)
      if (size_t(ch.target_node) >= scene.nodes.size())
        decoder.Fail(channelLabel + " targets a missing node");
      if (ch.sampler < 0 || size_t(ch.sampler) >= src.samplers.size()) {
        decoder.Fail(channelLabel + " refers to a missing sampler");
      }
      const tinygltf::AnimationSampler& sampler = src.samplers[size_t(ch.sampler)];
      if (sampler.interpolation.empty() || sampler.interpolation == "LINEAR") {
        channel.interpolation = engine::Interpolation::kLinear;
      } else if (sampler.interpolation == "STEP") {
        channel.interpolation = engine::Interpolation::kStep;
      } else if (sampler.interpolation == "CUBICSPLINE") {
        channel.interpolation = engine::Interpolation::kCubicSpline;
      } else {
        decoder.Fail(channelLabel + " has an unknown interpolation '" + sampler.interpolation +
                     "'");
      }
      channel.node = ch.target_node;
      const size_t keyCount = decoder.Count(sampler.input, channelLabel + " key times");
      if (keyCount > engine::content_format::kMaxKeysPerTrack) {
        decoder.Fail(channelLabel + " has " + std::to_string(keyCount) +
                     " keys, more than the limit of " +
                     std::to_string(engine::content_format::kMaxKeysPerTrack));
      }
      channel.times = decoder.Floats(sampler.input, 1, channelLabel + " key times");
      if (channel.times.empty()) decoder.Fail(channelLabel + " has no keys");
      for (size_t k = 0; k < channel.times.size(); ++k) {
        if (channel.times[k] < 0.0f || (k > 0 && channel.times[k] < channel.times[k - 1])) {
          decoder.Fail(channelLabel + " key times are negative or not in increasing order");
        }
      }
      const int components = channel.target == engine::TrackTarget::kRotation ? 4 : 3;
      std::vector<float> values =
          decoder.Floats(sampler.output, components, channelLabel + " key values");
      const size_t perKey = channel.interpolation == engine::Interpolation::kCubicSpline ? 3 : 1;
      if (values.size() / size_t(components) != channel.times.size() * perKey) {
        decoder.Fail(channelLabel + " has " + std::to_string(values.size() / size_t(components)) +
                     " values for " + std::to_string(channel.times.size()) + " keys");
      }
      channel.values.resize(values.size() / size_t(components));
      for (size_t v = 0; v < channel.values.size(); ++v) {
        const float* p = &values[v * size_t(components)];
        channel.values[v] =
            components == 4 ? glm::vec4(p[0], p[1], p[2], p[3]) : glm::vec4(p[0], p[1], p[2], 0.0f);
      }
      clip.channels.push_back(std::move(channel));
    }
    scene.clips.push_back(std::move(clip));
  }
}

// Magenta and black squares: impossible to mistake for an intended texture.
void FillChecker(RawImage& image) {
  image.width = image.height = kCheckerSize;
  image.rgba.resize(size_t(kCheckerSize) * kCheckerSize * 4);
  for (uint32_t y = 0; y < kCheckerSize; ++y) {
    for (uint32_t x = 0; x < kCheckerSize; ++x) {
      const bool lit = ((x / kCheckerCell) + (y / kCheckerCell)) % 2 == 0;
      uint8_t* p = &image.rgba[(size_t(y) * kCheckerSize + x) * 4];
      p[0] = lit ? 255 : 0;
      p[1] = 0;
      p[2] = lit ? 255 : 0;
      p[3] = 255;
    }
  }
}

void ImportMaterials(const tinygltf::Model& model, const std::string& file, EncodedImages& encoded,
                     RawScene& scene) {
  for (size_t i = 0; i < model.images.size(); ++i) {
    const tinygltf::Image& src = model.images[i];
    RawImage image;
    image.name =
        src.name.empty() ? (src.uri.empty() ? "image" + std::to_string(i) : src.uri) : src.name;
    if (src.component == 4 && src.bits == 8 && src.width > 0 && src.height > 0 &&
        src.image.size() == size_t(src.width) * size_t(src.height) * 4) {
      image.width = uint32_t(src.width);
      image.height = uint32_t(src.height);
      image.rgba = src.image;
      auto kept = encoded.find(int(i));
      if (kept != encoded.end()) image.encoded = std::move(kept->second);
    } else {
      const std::string where = src.uri.empty() || src.uri.compare(0, 5, "data:") == 0
                                    ? std::string("embedded data")
                                    : "file '" + src.uri + "'";
      scene.warnings.push_back("image " + std::to_string(i) + " ('" + image.name + "', " + where +
                               ") is missing or cannot be decoded; a checker texture stands in");
      FillChecker(image);
      image.isPlaceholder = true;
    }
    scene.images.push_back(std::move(image));
  }
  for (size_t i = 0; i < model.materials.size(); ++i) {
    const tinygltf::Material& src = model.materials[i];
    RawMaterial material;
    material.name = src.name.empty() ? "material" + std::to_string(i) : src.name;
    const auto& pbr = src.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4) {
      material.baseColor = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                     pbr.baseColorFactor[2], pbr.baseColorFactor[3]);
    }
    material.metallic = float(pbr.metallicFactor);
    material.roughness = float(pbr.roughnessFactor);
    int texture = pbr.baseColorTexture.index;
    if (texture >= 0) {
      if (size_t(texture) >= model.textures.size()) {
        throw ContentError(file, "material '" + material.name + "' refers to a missing texture");
      }
      int source = model.textures[size_t(texture)].source;
      if (source >= int(model.images.size())) {
        throw ContentError(file,
                           "texture " + std::to_string(texture) + " refers to a missing image");
      }
      if (source >= 0 && !scene.images[size_t(source)].rgba.empty())
        material.baseColorImage = source;
      auto transform = pbr.baseColorTexture.extensions.find("KHR_texture_transform");
      if (transform != pbr.baseColorTexture.extensions.end() && transform->second.Has("scale")) {
        const tinygltf::Value& scale = transform->second.Get("scale");
        if (scale.IsArray() && scale.ArrayLen() == 2 && scale.Get(0).IsNumber() &&
            scale.Get(1).IsNumber()) {
          material.uvScale =
              glm::vec2(scale.Get(0).GetNumberAsDouble(), scale.Get(1).GetNumberAsDouble());
        }
      }
    }
    auto specular = src.extensions.find("KHR_materials_specular");
    if (specular != src.extensions.end()) {
      material.hasSpecular = true;
      material.specularFactor = float(NumberOr(specular->second, "specularFactor", 1.0));
      if (specular->second.Has("specularColorFactor")) {
        const tinygltf::Value& color = specular->second.Get("specularColorFactor");
        if (color.IsArray() && color.ArrayLen() == 3) {
          for (int c = 0; c < 3; ++c) {
            if (color.Get(c).IsNumber())
              material.specularColor[c] = float(color.Get(c).GetNumberAsDouble());
          }
        }
      }
    }
    scene.materials.push_back(material);
  }
}

// Filesystem callbacks that refuse every external reference, for bytes of unknown origin.
bool NoFileExists(const std::string&, void*) {
  return false;
}
std::string NoExpand(const std::string& path, void*) {
  return path;
}
bool NoRead(std::vector<unsigned char>*, std::string* err, const std::string& path, void*) {
  if (err) *err += "external file '" + path + "' is not allowed here\n";
  return false;
}
bool NoWrite(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
  return false;
}

// The non-empty lines of tinygltf's message text, trimmed.
std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    size_t first = 0;
    while (first < line.size() && std::isspace(static_cast<unsigned char>(line[first]))) ++first;
    if (first < line.size()) lines.push_back(line.substr(first));
    start = end + 1;
  }
  return lines;
}

// glTF lets an accessor without a buffer view stand for zeros; tinygltf 2.7 loads that for vertex
// attributes but refuses it for indices ("invalid bufferView"). Called after tinygltf failed, to
// say so plainly; an empty result when the document has no such index accessor.
std::string UnsupportedIndexAccessor(const uint8_t* bytes, size_t size, bool binary) {
  const uint8_t* text = bytes;
  size_t length = size;
  if (binary) {
    if (size < 20 || std::memcmp(bytes + 16, "JSON", 4) != 0) return "";
    uint32_t chunk = 0;
    std::memcpy(&chunk, bytes + 12, 4);
    text = bytes + 20;
    length = std::min<size_t>(chunk, size - 20);
  }
  // The nesting guard has bounded the depth, so this parse stays shallow.
  const nlohmann::json doc = nlohmann::json::parse(text, text + length, nullptr, false);
  if (!doc.is_object() || !doc.contains("meshes") || !doc.contains("accessors")) return "";
  const nlohmann::json& meshes = doc["meshes"];
  const nlohmann::json& accessors = doc["accessors"];
  if (!meshes.is_array() || !accessors.is_array()) return "";
  for (size_t m = 0; m < meshes.size(); ++m) {
    if (!meshes[m].is_object() || !meshes[m].contains("primitives")) continue;
    const nlohmann::json& primitives = meshes[m]["primitives"];
    if (!primitives.is_array()) continue;
    for (size_t p = 0; p < primitives.size(); ++p) {
      if (!primitives[p].is_object() || !primitives[p].contains("indices")) continue;
      const nlohmann::json& index = primitives[p]["indices"];
      if (!index.is_number_unsigned() || index.get<size_t>() >= accessors.size()) continue;
      const nlohmann::json& accessor = accessors[index.get<size_t>()];
      if (accessor.is_object() && !accessor.contains("bufferView")) {
        return "mesh " + std::to_string(m) + " primitive " + std::to_string(p) +
               " has an index accessor (" + std::to_string(index.get<size_t>()) +
               ") without a buffer view, meaning all indices are 0; that is valid glTF, but the "
               "glTF reader used here cannot load it, so this file is unsupported";
      }
    }
  }
  return "";
}

}  // namespace

RawScene ImportGltfFromMemory(const uint8_t* bytes, size_t size, const std::string& name,
                              const std::string* baseDir) {
  if (size > size_t(UINT_MAX)) throw ContentError(name, "the file is too large for glTF");
  tinygltf::TinyGLTF loader;
  EncodedImages encoded;
  loader.SetImageLoader(&DecodeImage, &encoded);
  if (!baseDir) loader.SetFsCallbacks({&NoFileExists, &NoExpand, &NoRead, &NoWrite, nullptr});
  tinygltf::Model model;
  std::string err, warn;
  const std::string base = baseDir ? *baseDir : std::string();
  const bool binary = size >= 4 && std::memcmp(bytes, "glTF", 4) == 0;
  // tinygltf converts JSON to its values recursively, one stack frame per level.
  CheckSourceNesting(bytes, size, name, kMaxNestingDepth, binary ? ".glb" : ".gltf");
  bool ok =
      binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes, unsigned(size), base)
             : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes),
                                          unsigned(size), base);
  if (!ok) {
    const std::string unsupported = UnsupportedIndexAccessor(bytes, size, binary);
    if (!unsupported.empty()) throw ContentError(name, unsupported);
    const std::vector<std::string> lines = Lines(err);
    std::string reason = lines.empty() ? std::string("unknown error") : lines[0];
    for (size_t i = 1; i < lines.size(); ++i) reason += "; " + lines[i];
    throw ContentError(name, "not a readable glTF file: " + reason);
  }
  RawScene scene;
  scene.sourcePath = name;
  // One warning per line of tinygltf's text, so each is printed as "FILE: warning: ...".
  for (const std::string& line : Lines(warn)) scene.warnings.push_back("glTF reader: " + line);
  AccessorDecoder decoder(model, name);
  ImportNodes(model, name, scene);
  ImportMeshes(model, decoder, scene);
  ImportSkins(model, decoder, scene);
  ImportClips(model, decoder, scene);
  ImportMaterials(model, name, encoded, scene);
  return scene;
}

RawScene ImportGltf(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ContentError(path, "is a directory, not a glTF file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ContentError(path, "cannot open the file");
  in.seekg(0, std::ios::end);
  const std::streamoff length = in.tellg();
  if (length < 0) throw ContentError(path, "cannot read the file");
  if (uint64_t(length) > uint64_t(UINT_MAX))
    throw ContentError(path, "the file is too large for glTF");
  std::vector<uint8_t> bytes(static_cast<size_t>(length));
  in.seekg(0);
  if (!bytes.empty() && !in.read(reinterpret_cast<char*>(bytes.data()), length))
    throw ContentError(path, "cannot read the file");
  // External buffers and images resolve next to the file, as tinygltf's own file loaders do.
  std::string baseDir = std::filesystem::path(path).parent_path().string();
  if (baseDir.empty()) baseDir = ".";
  return ImportGltfFromMemory(bytes.data(), bytes.size(), path, &baseDir);
}

}  // namespace pipeline
