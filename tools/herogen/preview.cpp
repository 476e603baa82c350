#include "preview.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <stb/stb_image_write.h>

namespace herogen {
namespace {

struct Panel {
  glm::vec3 right;    // model-space direction drawn to the right
  glm::vec3 towards;  // model-space direction towards the viewer
};

}  // namespace

bool WritePreview(const HeroMesh& mesh, const RgbImage& texture, const Pose& pose,
                  const std::string& path, int panel_size, std::string* error) {
  // Skin every vertex with the palette: model transform times inverse bind (a translation here).
  const std::array<glm::mat4, kJointCount> model = ModelTransforms(pose);
  std::array<glm::mat4, kJointCount> palette{};
  for (int j = 0; j < kJointCount; ++j) {
    glm::mat4 inverse_bind(1.0f);
    inverse_bind[3] = glm::vec4(-BindPosition(j), 1.0f);
    palette[j] = model[j] * inverse_bind;
  }
  const size_t n = mesh.positions.size();
  std::vector<glm::vec3> positions(n), normals(n);
  for (size_t i = 0; i < n; ++i) {
    glm::mat4 m(0.0f);
    for (int k = 0; k < 4; ++k) m += palette[mesh.skins[i].joints[k]] * mesh.skins[i].weights[k];
    positions[i] = glm::vec3(m * glm::vec4(mesh.positions[i], 1.0f));
    normals[i] = glm::normalize(glm::vec3(m * glm::vec4(mesh.normals[i], 0.0f)));
  }

  const Panel panels[] = {{{1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}},    // front
                          {{0.0f, 0.0f, -1.0f}, {1.0f, 0.0f, 0.0f}}};  // the hero's left side
  const int width = panel_size * 2, height = panel_size;
  std::vector<uint8_t> image(static_cast<size_t>(width) * height * 3, 235);
  std::vector<float> depth(static_cast<size_t>(width) * height,
                           std::numeric_limits<float>::lowest());
  const float scale = panel_size / 2.5f;  // pixels per metre
  const glm::vec3 light = glm::normalize(glm::vec3(0.4f, 0.8f, 0.6f));

  for (int p = 0; p < 2; ++p) {
    const Panel& panel = panels[p];
    const float x0 = p * panel_size + panel_size * 0.5f;
    auto project = [&](const glm::vec3& v) {
      return glm::vec3(x0 + glm::dot(v, panel.right) * scale, height - (v.y + 0.1f) * scale,
                       glm::dot(v, panel.towards));
    };
    // Ground line.
    const int ground = static_cast<int>(height - 0.1f * scale);
    for (int x = p * panel_size; x < (p + 1) * panel_size; ++x) {
      uint8_t* px = &image[(static_cast<size_t>(ground) * width + x) * 3];
      px[0] = px[1] = px[2] = 120;
    }
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      const int ia = mesh.indices[t], ib = mesh.indices[t + 1], ic = mesh.indices[t + 2];
      const glm::vec3 a = project(positions[ia]), b = project(positions[ib]),
                      c = project(positions[ic]);
      const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
      if (std::abs(area) < 1e-8f) continue;
      const int min_x =
          std::max(p * panel_size, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}))));
      const int max_x = std::min((p + 1) * panel_size - 1,
                                 static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}))));
      const int min_y = std::max(0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}))));
      const int max_y =
          std::min(height - 1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}))));
      for (int y = min_y; y <= max_y; ++y) {
        for (int x = min_x; x <= max_x; ++x) {
          const float px = x + 0.5f, py = y + 0.5f;
          const float wa = ((b.x - px) * (c.y - py) - (b.y - py) * (c.x - px)) / area;
          const float wb = ((c.x - px) * (a.y - py) - (c.y - py) * (a.x - px)) / area;
          const float wc = 1.0f - wa - wb;
          if (wa < 0.0f || wb < 0.0f || wc < 0.0f) continue;
          const float z = wa * a.z + wb * b.z + wc * c.z;
          float& stored = depth[static_cast<size_t>(y) * width + x];
          if (z <= stored) continue;
          stored = z;
          const glm::vec2 uv = wa * mesh.uvs[ia] + wb * mesh.uvs[ib] + wc * mesh.uvs[ic];
          const int tx = std::clamp(static_cast<int>(uv.x * texture.width), 0, texture.width - 1);
          const int ty = std::clamp(static_cast<int>(uv.y * texture.height), 0, texture.height - 1);
          const uint8_t* texel =
              &texture.pixels[(static_cast<size_t>(ty) * texture.width + tx) * 3];
          const glm::vec3 normal =
              glm::normalize(wa * normals[ia] + wb * normals[ib] + wc * normals[ic]);
          const float shade = 0.35f + 0.65f * std::max(0.0f, glm::dot(normal, light));
          uint8_t* out = &image[(static_cast<size_t>(y) * width + x) * 3];
          for (int ch = 0; ch < 3; ++ch)
            out[ch] = static_cast<uint8_t>(std::min(255.0f, texel[ch] * shade));
        }
      }
    }
  }
  if (!stbi_write_png(path.c_str(), width, height, 3, image.data(), width * 3)) {
    *error = path + ": cannot write the preview PNG";
    return false;
  }
  return true;
}

}  // namespace herogen
