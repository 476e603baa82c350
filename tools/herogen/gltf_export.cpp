#include "gltf_export.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include <unistd.h>

#include "hero_skeleton.h"

namespace herogen {
namespace {

constexpr int kArrayBuffer = TINYGLTF_TARGET_ARRAY_BUFFER;
constexpr int kElementArrayBuffer = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;

class ModelBuilder {
 public:
  explicit ModelBuilder(tinygltf::Model* model) : model_(model) { model_->buffers.resize(1); }

  // Appends raw bytes as a new buffer view, padded to 4 bytes; returns the view's index.
  int AddView(const void* data, size_t size, int target) {
    std::vector<unsigned char>& bytes = model_->buffers[0].data;
    while (bytes.size() % 4 != 0) bytes.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = bytes.size();
    view.byteLength = size;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    bytes.insert(bytes.end(), p, p + size);
    model_->bufferViews.push_back(view);
    return static_cast<int>(model_->bufferViews.size()) - 1;
  }

  // A float accessor over `count` elements of `components` floats each.
  int AddFloats(const float* data, size_t count, int type, int components, int target,
                bool bounds) {
    tinygltf::Accessor accessor;
    accessor.bufferView = AddView(data, count * components * sizeof(float), target);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.count = count;
    accessor.type = type;
    if (bounds) {
      accessor.minValues.assign(components, std::numeric_limits<double>::max());
      accessor.maxValues.assign(components, std::numeric_limits<double>::lowest());
      for (size_t i = 0; i < count; ++i) {
        for (int c = 0; c < components; ++c) {
          const double v = data[i * components + c];
          accessor.minValues[c] = std::min(accessor.minValues[c], v);
          accessor.maxValues[c] = std::max(accessor.maxValues[c], v);
        }
      }
    }
    model_->accessors.push_back(accessor);
    return static_cast<int>(model_->accessors.size()) - 1;
  }

  int AddUnsignedShorts(const uint16_t* data, size_t count, int type, int components, int target) {
    tinygltf::Accessor accessor;
    accessor.bufferView = AddView(data, count * components * sizeof(uint16_t), target);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    accessor.count = count;
    accessor.type = type;
    model_->accessors.push_back(accessor);
    return static_cast<int>(model_->accessors.size()) - 1;
  }

 private:
  tinygltf::Model* model_;
};

void AddSkeletonNodes(tinygltf::Model& model) {
  for (int j = 0; j < kJointCount; ++j) {
    tinygltf::Node node;
    node.name = Joints()[j].name;
    const glm::vec3 t = Joints()[j].rest_offset;
    node.translation = {t.x, t.y, t.z};
    model.nodes.push_back(node);
  }
  for (int j = 0; j < kJointCount; ++j) {
    if (Joints()[j].parent != kNoParent) model.nodes[Joints()[j].parent].children.push_back(j);
  }
}

void AddMesh(tinygltf::Model& model, ModelBuilder& b, const HeroMesh& mesh) {
  const size_t n = mesh.positions.size();
  std::vector<uint16_t> joints;
  std::vector<float> weights;
  joints.reserve(n * 4);
  weights.reserve(n * 4);
  for (const VertexSkin& s : mesh.skins) {
    for (int i = 0; i < 4; ++i) {
      joints.push_back(s.joints[i]);
      weights.push_back(s.weights[i]);
    }
  }
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.material = 0;
  primitive.attributes["POSITION"] =
      b.AddFloats(&mesh.positions[0].x, n, TINYGLTF_TYPE_VEC3, 3, kArrayBuffer, true);
  primitive.attributes["NORMAL"] =
      b.AddFloats(&mesh.normals[0].x, n, TINYGLTF_TYPE_VEC3, 3, kArrayBuffer, false);
  primitive.attributes["TEXCOORD_0"] =
      b.AddFloats(&mesh.uvs[0].x, n, TINYGLTF_TYPE_VEC2, 2, kArrayBuffer, false);
  primitive.attributes["JOINTS_0"] =
      b.AddUnsignedShorts(joints.data(), n, TINYGLTF_TYPE_VEC4, 4, kArrayBuffer);
  primitive.attributes["WEIGHTS_0"] =
      b.AddFloats(weights.data(), n, TINYGLTF_TYPE_VEC4, 4, kArrayBuffer, false);
  primitive.indices = b.AddUnsignedShorts(mesh.indices.data(), mesh.indices.size(),
                                          TINYGLTF_TYPE_SCALAR, 1, kElementArrayBuffer);
  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = "hero";
  gltf_mesh.primitives.push_back(primitive);
  model.meshes.push_back(gltf_mesh);

  // The bind pose has no joint rotations, so each inverse bind matrix is a pure translation.
  std::vector<float> inverse_bind;
  for (int j = 0; j < kJointCount; ++j) {
    const glm::vec3 p = BindPosition(j);
    const float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -p.x, -p.y, -p.z, 1};
    inverse_bind.insert(inverse_bind.end(), m, m + 16);
  }
  tinygltf::Skin skin;
  skin.name = "hero_skeleton";
  skin.skeleton = kHips;
  for (int j = 0; j < kJointCount; ++j) skin.joints.push_back(j);
  skin.inverseBindMatrices =
      b.AddFloats(inverse_bind.data(), kJointCount, TINYGLTF_TYPE_MAT4, 16, 0, false);
  model.skins.push_back(skin);

  tinygltf::Node node;
  node.name = "hero";
  node.mesh = 0;
  node.skin = 0;
  model.nodes.push_back(node);
}

void AddMaterial(tinygltf::Model& model, ModelBuilder& b, const std::vector<uint8_t>& png) {
  tinygltf::Image image;
  image.name = "hero_albedo";
  image.mimeType = "image/png";
  image.bufferView = b.AddView(png.data(), png.size(), 0);
  model.images.push_back(image);

  tinygltf::Sampler sampler;
  sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
  sampler.wrapS = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  sampler.wrapT = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  model.samplers.push_back(sampler);

  tinygltf::Texture texture;
  texture.sampler = 0;
  texture.source = 0;
  model.textures.push_back(texture);

  tinygltf::Material material;
  material.name = "hero_clothes_and_skin";
  material.pbrMetallicRoughness.baseColorTexture.index = 0;
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.8;
  model.materials.push_back(material);
}

void AddAnimation(tinygltf::Model& model, ModelBuilder& b, const Clip& clip) {
  tinygltf::Animation animation;
  animation.name = clip.name;
  tinygltf::Value::Object extras;
  // Rounded to millimetres per second so the JSON shows 1.4, not the float 1.39999997.
  extras["groundSpeed"] = tinygltf::Value(std::round(clip.ground_speed * 1000.0) / 1000.0);
  animation.extras = tinygltf::Value(extras);

  const size_t keys = clip.times.size();
  const int input = b.AddFloats(clip.times.data(), keys, TINYGLTF_TYPE_SCALAR, 1, 0, true);
  auto add_channel = [&](int node, const char* path, int output) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = output;
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
    channel.target_node = node;
    channel.target_path = path;
    animation.channels.push_back(channel);
  };

  if (clip.moves_hips) {
    std::vector<float> translations;
    for (const Pose& pose : clip.poses) {
      translations.insert(translations.end(), {pose.hips_translation.x, pose.hips_translation.y,
                                               pose.hips_translation.z});
    }
    add_channel(kHips, "translation",
                b.AddFloats(translations.data(), keys, TINYGLTF_TYPE_VEC3, 3, 0, false));
  }
  for (int joint : clip.joints) {
    std::vector<float> rotations;
    glm::quat previous(1.0f, 0.0f, 0.0f, 0.0f);
    for (size_t k = 0; k < keys; ++k) {
      glm::quat q = glm::normalize(clip.poses[k].rotation[joint]);
      // Keep neighbouring keys in one hemisphere so interpolation takes the short way round.
      if (glm::dot(q, previous) < 0.0f) q = -q;
      if (clip.looping && k + 1 == keys)
        q = glm::quat(rotations[3], rotations[0], rotations[1], rotations[2]);
      rotations.insert(rotations.end(), {q.x, q.y, q.z, q.w});
      previous = q;
    }
    add_channel(joint, "rotation",
                b.AddFloats(rotations.data(), keys, TINYGLTF_TYPE_VEC4, 4, 0, false));
  }
  model.animations.push_back(animation);
}

// True when the file exists and is as long as its GLB header says.
bool HasDeclaredLength(const std::string& path) {
  FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return false;
  unsigned char header[12] = {};
  const bool read = std::fread(header, 1, sizeof(header), file) == sizeof(header);
  std::fseek(file, 0, SEEK_END);
  const long size = std::ftell(file);
  std::fclose(file);
  const unsigned long declared = header[8] | (header[9] << 8) | (header[10] << 16) |
                                 (static_cast<unsigned long>(header[11]) << 24);
  return read && std::memcmp(header, "glTF", 4) == 0 && size >= 0 &&
         declared == static_cast<unsigned long>(size);
}

}  // namespace

tinygltf::Model BuildGltfModel(const HeroMesh& mesh, const std::vector<uint8_t>& png,
                               const std::vector<Clip>& clips) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "herogen";
  ModelBuilder builder(&model);
  AddSkeletonNodes(model);
  AddMesh(model, builder, mesh);
  AddMaterial(model, builder, png);
  for (const Clip& clip : clips) AddAnimation(model, builder, clip);
  while (model.buffers[0].data.size() % 4 != 0) model.buffers[0].data.push_back(0);

  tinygltf::Scene scene;
  scene.name = "hero";
  scene.nodes = {kHips, kJointCount};  // the skeleton root and the skinned mesh node
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return model;
}

bool WriteGlbAtomically(const tinygltf::Model& model, const std::string& path, std::string* error) {
  const std::string temporary = path + ".tmp." + std::to_string(static_cast<long>(getpid()));
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&model, temporary, /*embedImages=*/true, /*embedBuffers=*/true,
                                   /*prettyPrint=*/false, /*writeBinary=*/true)) {
    std::remove(temporary.c_str());
    *error = path + ": cannot write the glTF binary (is the folder writable?)";
    return false;
  }
  // The writer does not report a short write (a full disk), so compare the length the GLB header
  // declares with what reached the disk before putting the file in place.
  if (!HasDeclaredLength(temporary)) {
    std::remove(temporary.c_str());
    *error = path + ": the written file is incomplete (disk full?)";
    return false;
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    *error = path + ": cannot move the finished file into place: " + reason;
    return false;
  }
  return true;
}

}  // namespace herogen
