#pragma once
// Fused copy-and-check for the readers' bulk float runs: one pass that moves little-endian 4-byte
// words from the file into their in-memory array and reports whether any of them is NaN or
// infinite (all exponent bits set), instead of a copy followed by a second scan.
//
// Layout: CopyFiniteWords copies `count` words as they are; CopyFiniteVec3s reads `count` packed
// 3-float records (12 bytes each) and writes them as vec4s with w = 0. Integer words copied along
// with floats (a keyframe's bone) are checked too; callers treat a hit as "look closer".

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

namespace engine {

// True when no copied word has all exponent bits set.
bool CopyFiniteWords(void* dst, const uint8_t* src, size_t count);
bool CopyFiniteVec3s(glm::vec4* dst, const uint8_t* src, size_t count);

}  // namespace engine
