#pragma once
// Crc32(): the zlib crc32 of a byte run (same polynomial, same result as crc32(0, data, size)).
//
// Section checksums are verified on every load, so this is on the load path's critical line. On
// x86-64 CPUs with carry-less multiply it folds 128 bytes per step with PCLMULQDQ (several times
// zlib's table speed), or 256 bytes per step with the 512-bit VPCLMULQDQ where the CPU has it;
// elsewhere, and for short runs, it calls zlib.

#include <cstddef>
#include <cstdint>

namespace engine {

uint32_t Crc32(const uint8_t* data, size_t size);

}  // namespace engine
