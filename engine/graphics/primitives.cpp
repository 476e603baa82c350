#include "engine/graphics/primitives.h"

#include <cmath>

#include <glm/gtc/constants.hpp>

namespace engine {
namespace {

SkinnedVertex MakeVertex(const glm::vec3& position, const glm::vec3& normal, const glm::vec2& uv) {
  SkinnedVertex v;
  v.position = position;
  v.normal = normal;
  v.uv = uv;
  return v;
}

}  // namespace

MeshGeometry MakeBox(const glm::vec3& center, const glm::vec3& size) {
  MeshGeometry mesh;
  const glm::vec3 half = size * 0.5f;
  // Each face: its normal and two in-plane axes chosen so (u, v, normal) is right-handed.
  const glm::vec3 normals[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  const glm::vec3 us[6] = {{0, 0, -1}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {-1, 0, 0}};
  for (int face = 0; face < 6; ++face) {
    const glm::vec3 n = normals[face];
    const glm::vec3 u = us[face];
    const glm::vec3 v = glm::cross(n, u);
    const uint32_t base = static_cast<uint32_t>(mesh.vertices.size());
    const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const glm::vec2& c : corners) {
      const glm::vec3 p = center + half * (n + u * c.x + v * c.y);
      mesh.vertices.push_back(MakeVertex(p, n, glm::vec2(0.5f + 0.5f * c.x, 0.5f - 0.5f * c.y)));
    }
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
  }
  return mesh;
}

MeshGeometry MakeGroundPlane(float size, int divisions) {
  MeshGeometry mesh;
  const int n = divisions > 0 ? divisions : 1;
  for (int z = 0; z <= n; ++z) {
    for (int x = 0; x <= n; ++x) {
      const float fx = -0.5f * size + size * x / n;
      const float fz = -0.5f * size + size * z / n;
      mesh.vertices.push_back(MakeVertex({fx, 0.0f, fz}, {0, 1, 0}, {fx, fz}));
    }
  }
  for (int z = 0; z < n; ++z) {
    for (int x = 0; x < n; ++x) {
      const uint32_t a = z * (n + 1) + x, b = a + 1, c = a + (n + 1), d = c + 1;
      for (uint32_t i : {a, c, b, b, c, d}) mesh.indices.push_back(i);
    }
  }
  return mesh;
}

MeshGeometry MakeSphere(const glm::vec3& center, float radius, int slices, int stacks) {
  // A closed surface (closed_surface.h): the seam's last column repeats the first one's positions
  // bit for bit (only its UVs differ), each pole is one position, and the pole rows leave out the
  // triangles that would collapse onto it.
  MeshGeometry mesh;
  for (int stack = 0; stack <= stacks; ++stack) {
    const float v = static_cast<float>(stack) / stacks;
    const float phi = v * glm::pi<float>();
    const bool pole = stack == 0 || stack == stacks;
    for (int slice = 0; slice <= slices; ++slice) {
      const float u = static_cast<float>(slice) / slices;
      const float theta = slice == slices ? 0.0f : u * glm::two_pi<float>();
      const glm::vec3 n = pole ? glm::vec3(0.0f, stack == 0 ? 1.0f : -1.0f, 0.0f)
                               : glm::vec3(std::sin(phi) * std::cos(theta), std::cos(phi),
                                           std::sin(phi) * std::sin(theta));
      mesh.vertices.push_back(MakeVertex(center + radius * n, n, {u, v}));
    }
  }
  for (int stack = 0; stack < stacks; ++stack) {
    for (int slice = 0; slice < slices; ++slice) {
      const uint32_t a = stack * (slices + 1) + slice, b = a + 1, c = a + (slices + 1), d = c + 1;
      if (stack > 0) {
        for (uint32_t i : {a, b, c}) mesh.indices.push_back(i);
      }
      if (stack < stacks - 1) {
        for (uint32_t i : {b, d, c}) mesh.indices.push_back(i);
      }
    }
  }
  return mesh;
}

}  // namespace engine
