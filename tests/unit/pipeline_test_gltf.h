#pragma once
// GltfBuilder: writes small glTF files for pipeline tests, with the binary buffer embedded as a
// base64 data URI. Each Add* call appends one buffer view and one accessor and returns the
// accessor index; the JSON document is open for tests to fill in nodes, meshes, skins and clips.

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pipeline_test {

inline std::string Base64(const std::vector<uint8_t>& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t chunk = uint32_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) chunk |= uint32_t(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) chunk |= bytes[i + 2];
    out += kDigits[(chunk >> 18) & 63];
    out += kDigits[(chunk >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(chunk >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[chunk & 63] : '=';
  }
  return out;
}

class GltfBuilder {
 public:
  static constexpr int kFloat = 5126, kU8 = 5121, kU16 = 5123, kU32 = 5125;

  GltfBuilder() {
    doc["asset"] = {{"version", "2.0"}};
    doc["accessors"] = nlohmann::json::array();
    doc["bufferViews"] = nlohmann::json::array();
  }

  template <typename T>
  int Add(const std::vector<T>& values, int componentType, const char* type,
          bool normalized = false) {
    while (blob_.size() % 4) blob_.push_back(0);
    size_t offset = blob_.size();
    const uint8_t* p = reinterpret_cast<const uint8_t*>(values.data());
    blob_.insert(blob_.end(), p, p + values.size() * sizeof(T));
    doc["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(T)}});
    size_t components = std::string(type) == "SCALAR" ? 1
                        : std::string(type) == "MAT4" ? 16
                                                      : size_t(type[3] - '0');
    nlohmann::json accessor = {{"bufferView", doc["bufferViews"].size() - 1},
                               {"componentType", componentType},
                               {"count", values.size() / components},
                               {"type", type}};
    if (normalized) accessor["normalized"] = true;
    doc["accessors"].push_back(accessor);
    return int(doc["accessors"].size()) - 1;
  }
  int Floats(const std::vector<float>& v, const char* type) { return Add(v, kFloat, type); }

  void Write(const std::string& path) {
    doc["buffers"] = {{{"byteLength", blob_.size()},
                       {"uri", "data:application/octet-stream;base64," + Base64(blob_)}}};
    std::ofstream(path) << doc.dump(1);
  }

  nlohmann::json doc;

 private:
  std::vector<uint8_t> blob_;
};

// A skinned triangle strip of `vertices` vertices along +Y, on a chain of `joints` joints, with
// the given JOINTS_0/WEIGHTS_0 accessors (to be filled in by the caller).
inline void AddSkinnedScene(GltfBuilder& b, int joints, int positions, int indices,
                            const nlohmann::json& attributes, bool withInverseBind = true) {
  nlohmann::json nodes = nlohmann::json::array();
  for (int j = 0; j < joints; ++j) {
    nlohmann::json node = {{"name", "J" + std::to_string(j)},
                           {"translation", {0, j == 0 ? 0 : 1, 0}}};
    if (j + 1 < joints) node["children"] = {j + 1};
    nodes.push_back(node);
  }
  nodes.push_back({{"name", "Skinned"}, {"mesh", 0}, {"skin", 0}});
  b.doc["nodes"] = nodes;
  b.doc["scenes"] = {{{"nodes", {0, joints}}}};
  b.doc["scene"] = 0;
  nlohmann::json attrs = attributes;
  attrs["POSITION"] = positions;
  b.doc["meshes"] = {
      {{"name", "M"}, {"primitives", {{{"attributes", attrs}, {"indices", indices}}}}}};
  nlohmann::json skin = {{"joints", nlohmann::json::array()}};
  std::vector<float> inverse;
  for (int j = 0; j < joints; ++j) {
    skin["joints"].push_back(j);
    float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -float(j), 0, 1};
    inverse.insert(inverse.end(), m, m + 16);
  }
  if (withInverseBind) skin["inverseBindMatrices"] = b.Floats(inverse, "MAT4");
  b.doc["skins"] = {skin};
}

}  // namespace pipeline_test
