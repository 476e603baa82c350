#include "tools/pipeline/model_writer.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <system_error>

#include <unistd.h>
#include <zlib.h>

#include "engine/content/content_error.h"
#include "engine/content/content_format.h"
#include "engine/content/image.h"
#include "engine/content/texture_codec.h"
#include "tools/pipeline/byte_writer.h"

namespace pipeline {

namespace cf = engine::content_format;

namespace {

void WriteTransform(ByteWriter& out, const engine::BoneTransform& t) {
  out.Vec(t.translation);
  out.Vec(t.rotation);
  out.Vec(t.scale);
}

// The stored image: the texture's own PNG or JPEG when it has one, else its pixels as a PNG.
void WriteTextures(ByteWriter& out, const engine::ModelData& model) {
  out.U32(uint32_t(model.textures.size()));
  for (const engine::TextureData& texture : model.textures) {
    const std::vector<uint8_t>* image = &texture.encoded;
    std::vector<uint8_t> png;
    uint32_t encoding = engine::ImageEncodingOf(image->data(), image->size());
    if (encoding == 0) {
      if (texture.rgba.size() != size_t(texture.width) * texture.height * 4) {
        throw std::invalid_argument("WriteModel: texture '" + texture.name + "' has " +
                                    std::to_string(texture.rgba.size()) + " pixel bytes for " +
                                    std::to_string(texture.width) + "x" +
                                    std::to_string(texture.height));
      }
      png = engine::EncodePng(int(texture.width), int(texture.height), texture.rgba.data());
      if (png.empty())
        throw std::invalid_argument("WriteModel: texture '" + texture.name + "' cannot be encoded");
      image = &png;
      encoding = cf::kPngEncoding;
    }
    out.String(texture.name);
    out.U32(texture.width);
    out.U32(texture.height);
    out.U32(encoding);
    out.U32(uint32_t(image->size()));
    out.Bytes(image->data(), image->size());
  }
}

void WriteMaterials(ByteWriter& out, const engine::ModelData& model) {
  out.U32(uint32_t(model.materials.size()));
  for (const engine::MaterialData& material : model.materials) {
    out.String(material.name);
    out.Vec(material.diffuseColor);
    out.Vec(material.specularColor);
    out.F32(material.specularPower);
    out.I32(material.texture);
    out.Vec(material.uvTile);
  }
}

void WriteSkeleton(ByteWriter& out, const engine::AnimatedModelData& skeleton) {
  out.U32(uint32_t(skeleton.BoneCount()));
  for (size_t i = 0; i < skeleton.BoneCount(); ++i) {
    out.String(skeleton.boneNames[i]);
    out.I32(skeleton.bonesParent[i]);
    out.U8(i < skeleton.bonesIsJoint.size() ? skeleton.bonesIsJoint[i] : 0);
    WriteTransform(out, skeleton.bonesBindPose[i]);
    for (int c = 0; c < 4; ++c) out.Vec(skeleton.bonesInverseBindPose[i][c]);
  }
}

void WriteMeshes(ByteWriter& out, const engine::ModelData& model) {
  out.Vec(model.boundsMin);
  out.Vec(model.boundsMax);
  out.U32(uint32_t(model.vertices.size()));
  for (const engine::SkinnedVertex& v : model.vertices) {
    out.Vec(v.position);
    out.Vec(v.normal);
    out.Vec(v.uv);
    for (uint16_t joint : v.joints) out.U16(joint);
    out.Vec(v.weights);
  }
  out.U32(uint32_t(model.indices.size()));
  for (uint32_t index : model.indices) out.U32(index);
  out.U32(uint32_t(model.parts.size()));
  for (const engine::MeshPart& part : model.parts) {
    out.U32(part.firstIndex);
    out.U32(part.indexCount);
    out.U32(part.firstVertex);
    out.U32(part.vertexCount);
    out.U32(part.material);
  }
  out.U32(uint32_t(model.meshes.size()));
  for (const engine::MeshData& mesh : model.meshes) {
    out.String(mesh.name);
    out.U32(mesh.firstPart);
    out.U32(mesh.partCount);
  }
}

void WriteAnimations(ByteWriter& out, const engine::AnimatedModelData& skeleton) {
  out.U32(uint32_t(skeleton.animations.size()));
  for (const engine::AnimationData& clip : skeleton.animations) {
    out.String(clip.name);
    out.F32(clip.duration);
    // Tracks that share their key times (exporters usually sample every channel of a clip at the
    // same times) share one stored array.
    std::map<std::vector<float>, uint32_t> arrayOf;
    std::vector<uint32_t> arrayOfTrack;
    for (const engine::AnimationTrack& track : clip.tracks) {
      const float* times = clip.Times(track);
      auto added = arrayOf.emplace(std::vector<float>(times, times + track.KeyCount()),
                                   uint32_t(arrayOf.size()));
      arrayOfTrack.push_back(added.first->second);
    }
    std::vector<const std::vector<float>*> arrays(arrayOf.size());
    for (const auto& [times, index] : arrayOf) arrays[index] = &times;
    out.U32(uint32_t(arrays.size()));
    for (const std::vector<float>* times : arrays) {
      out.U32(uint32_t(times->size()));
      for (float t : *times) out.F32(t);
    }
    out.U32(uint32_t(clip.tracks.size()));
    for (size_t t = 0; t < clip.tracks.size(); ++t) {
      const engine::AnimationTrack& track = clip.tracks[t];
      out.U32(track.bone);
      out.U8(uint8_t(track.target));
      out.U8(uint8_t(track.interpolation));
      out.U16(0);
      out.U32(arrayOfTrack[t]);
      const bool rotation = track.target == engine::TrackTarget::kRotation;
      const glm::vec4* values = clip.Values(track);
      for (size_t v = 0; v < track.ValueCount(); ++v) {
        if (rotation) {
          out.Vec(values[v]);
        } else {
          out.Vec(glm::vec3(values[v]));
        }
      }
    }
  }
}

template <typename WriteBody>
void Section(ByteWriter& out, uint32_t tag, uint16_t version, WriteBody body) {
  out.U32(tag);
  out.U16(version);
  out.U16(0);
  const size_t lengthAt = out.Size();
  out.U32(0);
  out.U32(0);
  const size_t start = out.Size();
  body();
  const size_t length = out.Size() - start;
  out.PatchU32(lengthAt, uint32_t(length));
  out.PatchU32(lengthAt + 4, uint32_t(crc32(0L, out.Bytes().data() + start, uInt(length))));
}

}  // namespace

std::vector<uint8_t> WriteModel(const engine::ModelData& model) {
  ByteWriter out;
  out.U32(cf::kMagic);
  out.U16(cf::kFormatVersion);
  out.U16(cf::kByteOrderMark);
  out.U32(cf::kModelType);
  out.U16(cf::kModelTypeVersion);
  const bool hasSource = !model.importer.empty();
  out.U16(hasSource ? 6 : 5);
  Section(out, cf::kTextureSection, cf::kTextureVersion, [&] { WriteTextures(out, model); });
  Section(out, cf::kMaterialSection, cf::kMaterialVersion, [&] { WriteMaterials(out, model); });
  Section(out, cf::kSkeletonSection, cf::kSkeletonVersion,
          [&] { WriteSkeleton(out, model.skeleton); });
  Section(out, cf::kMeshSection, cf::kMeshVersion, [&] { WriteMeshes(out, model); });
  Section(out, cf::kAnimationSection, cf::kAnimationVersion,
          [&] { WriteAnimations(out, model.skeleton); });
  if (hasSource)
    Section(out, cf::kSourceSection, cf::kSourceVersion, [&] { out.String(model.importer); });
  return out.Take();
}

void WriteFileAtomically(const std::vector<uint8_t>& bytes, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  const std::string temp = path + ".tmp" + std::to_string(::getpid());
  FILE* f = std::fopen(temp.c_str(), "wb");
  if (!f) throw engine::ContentError(path, "cannot create the output file");
  bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  ok = std::fflush(f) == 0 && ok;
  ok = ::fsync(fileno(f)) == 0 && ok;
  ok = std::fclose(f) == 0 && ok;
  if (!ok || std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    throw engine::ContentError(path, "cannot write the output file");
  }
}

}  // namespace pipeline
