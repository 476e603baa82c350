#include "engine/graphics/mesh_buffer.h"

#include <cstddef>

#include "engine/graphics/gl.h"

namespace engine {

MeshBuffer::MeshBuffer(const std::vector<SkinnedVertex>& vertices,
                       const std::vector<uint32_t>& indices)
    : indexCount_(static_cast<uint32_t>(indices.size())) {
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &vertexBuffer_);
  glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
  glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(SkinnedVertex), vertices.data(),
               GL_STATIC_DRAW);
  glGenBuffers(1, &indexBuffer_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(uint32_t), indices.data(),
               GL_STATIC_DRAW);
  const GLsizei stride = sizeof(SkinnedVertex);
  auto offset = [](size_t bytes) { return reinterpret_cast<const void*>(bytes); };
  glEnableVertexAttribArray(vertex_attribute::kPosition);
  glVertexAttribPointer(vertex_attribute::kPosition, 3, GL_FLOAT, GL_FALSE, stride,
                        offset(offsetof(SkinnedVertex, position)));
  glEnableVertexAttribArray(vertex_attribute::kNormal);
  glVertexAttribPointer(vertex_attribute::kNormal, 3, GL_FLOAT, GL_FALSE, stride,
                        offset(offsetof(SkinnedVertex, normal)));
  glEnableVertexAttribArray(vertex_attribute::kUv0);
  glVertexAttribPointer(vertex_attribute::kUv0, 2, GL_FLOAT, GL_FALSE, stride,
                        offset(offsetof(SkinnedVertex, uv)));
  glEnableVertexAttribArray(vertex_attribute::kBoneIndices);
  glVertexAttribIPointer(vertex_attribute::kBoneIndices, 4, GL_UNSIGNED_SHORT, stride,
                         offset(offsetof(SkinnedVertex, joints)));
  glEnableVertexAttribArray(vertex_attribute::kBoneWeights);
  glVertexAttribPointer(vertex_attribute::kBoneWeights, 4, GL_FLOAT, GL_FALSE, stride,
                        offset(offsetof(SkinnedVertex, weights)));
  glBindVertexArray(0);
}

MeshBuffer::~MeshBuffer() {
  if (indexBuffer_) glDeleteBuffers(1, &indexBuffer_);
  if (vertexBuffer_) glDeleteBuffers(1, &vertexBuffer_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

void MeshBuffer::Bind() const {
  glBindVertexArray(vao_);
}

void MeshBuffer::DrawRange(uint32_t firstIndex, uint32_t indexCount, uint32_t baseVertex) const {
  glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(indexCount), GL_UNSIGNED_INT,
                           reinterpret_cast<const void*>(static_cast<size_t>(firstIndex) * 4),
                           static_cast<GLint>(baseVertex));
}

}  // namespace engine
