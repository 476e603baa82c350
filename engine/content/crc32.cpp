#include "engine/content/crc32.h"

#include <zlib.h>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define WALKER_CRC_CLMUL 1
#include <immintrin.h>
#endif

namespace engine {
namespace {

uint32_t ZlibCrc(uint32_t crc, const uint8_t* data, size_t size) {
  while (size > 0) {
    // zlib takes a uInt length; feed it in chunks so huge runs are safe.
    const uInt chunk = uInt(size > (1u << 30) ? (1u << 30) : size);
    crc = uint32_t(crc32(crc, data, chunk));
    data += chunk;
    size -= chunk;
  }
  return crc;
}

#ifdef WALKER_CRC_CLMUL

// Folding constants for the bit-reflected CRC-32 polynomial 0x104C11DB7: each is x^e mod P,
// bit-reflected over 32 bits and shifted left by one (the reflected product comes out one bit
// short). Folding a 128-bit lane forward by D bits uses e = D + 32 for its low qword and D - 32
// for its high one: D = 1024 for the eight-lane main loop, D = 128 to merge lanes.
constexpr uint64_t kFold1024Low = 0x1e88ef372, kFold1024High = 0x14a7fe880;
constexpr uint64_t kFold128Low = 0x1751997d0, kFold128High = 0x0ccaa009e;
constexpr size_t kLanes = 8;
constexpr size_t kBlock = kLanes * 16;

__attribute__((target("pclmul,sse4.1"))) inline __m128i Fold(__m128i lane, __m128i constants,
                                                             __m128i next) {
  __m128i low = _mm_clmulepi64_si128(lane, constants, 0x00);
  __m128i high = _mm_clmulepi64_si128(lane, constants, 0x11);
  return _mm_xor_si128(_mm_xor_si128(low, high), next);
}

// The folded lane already carries the initial register, so its CRC is run from a zero register
// (zlib's crc32(0xFFFFFFFF, ...) is exactly that: it inverts on entry), then the unfolded tail.
__attribute__((target("sse4.1"))) uint32_t Finish(__m128i folded, const uint8_t* tail,
                                                  size_t size) {
  alignas(16) uint8_t bytes[16];
  _mm_store_si128(reinterpret_cast<__m128i*>(bytes), folded);
  uint32_t crc = uint32_t(crc32(0xFFFFFFFFu, bytes, 16));
  return ZlibCrc(crc, tail, size);
}

// Requires size >= kBlock. Eight independent lanes hide the multiply latency. The run is folded
// down to 16 bytes whose CRC (from a zero register, followed by the unfolded tail) equals the
// CRC of the whole run; zlib then finishes those few bytes.
__attribute__((target("pclmul,sse4.1"))) uint32_t ClmulCrc(const uint8_t* p, size_t size) {
  auto load = [](const uint8_t* at) {
    return _mm_loadu_si128(reinterpret_cast<const __m128i*>(at));
  };
  __m128i x[kLanes];
  for (size_t i = 0; i < kLanes; ++i) x[i] = load(p + 16 * i);
  // zlib's initial register is all ones; xoring it into the first bytes starts the fold there.
  x[0] = _mm_xor_si128(x[0], _mm_cvtsi32_si128(int(0xFFFFFFFFu)));
  p += kBlock;
  size -= kBlock;
  const __m128i by1024 = _mm_set_epi64x(int64_t(kFold1024High), int64_t(kFold1024Low));
  while (size >= kBlock) {
    for (size_t i = 0; i < kLanes; ++i) x[i] = Fold(x[i], by1024, load(p + 16 * i));
    p += kBlock;
    size -= kBlock;
  }
  const __m128i by128 = _mm_set_epi64x(int64_t(kFold128High), int64_t(kFold128Low));
  __m128i folded = x[0];
  for (size_t i = 1; i < kLanes; ++i) folded = Fold(folded, by128, x[i]);
  while (size >= 16) {
    folded = Fold(folded, by128, load(p));
    p += 16;
    size -= 16;
  }
  return Finish(folded, p, size);
}

// The same fold four 128-bit lanes per instruction: sixteen lanes (256 bytes) per round, each
// folded forward by D = 2048 bits, then merged lane by lane as above. Requires size >= 256.
constexpr uint64_t kFold2048Low = 0x11542778a, kFold2048High = 0x1322d1430;
constexpr size_t kWideBlock = 256;

__attribute__((target("vpclmulqdq,avx512f,pclmul,sse4.1"))) uint32_t WideClmulCrc(const uint8_t* p,
                                                                                  size_t size) {
  __m512i x[4];
  for (size_t i = 0; i < 4; ++i) x[i] = _mm512_loadu_si512(p + 64 * i);
  x[0] = _mm512_xor_si512(
      x[0], _mm512_inserti32x4(_mm512_setzero_si512(), _mm_cvtsi32_si128(int(0xFFFFFFFFu)), 0));
  p += kWideBlock;
  size -= kWideBlock;
  const __m512i by2048 =
      _mm512_broadcast_i32x4(_mm_set_epi64x(int64_t(kFold2048High), int64_t(kFold2048Low)));
  while (size >= kWideBlock) {
    for (size_t i = 0; i < 4; ++i) {
      const __m512i low = _mm512_clmulepi64_epi128(x[i], by2048, 0x00);
      const __m512i high = _mm512_clmulepi64_epi128(x[i], by2048, 0x11);
      // 0x96: three-way xor.
      x[i] = _mm512_ternarylogic_epi64(low, high, _mm512_loadu_si512(p + 64 * i), 0x96);
    }
    p += kWideBlock;
    size -= kWideBlock;
  }
  alignas(64) __m128i lanes[16];
  for (size_t i = 0; i < 4; ++i) _mm512_store_si512(&lanes[4 * i], x[i]);
  const __m128i by128 = _mm_set_epi64x(int64_t(kFold128High), int64_t(kFold128Low));
  __m128i folded = lanes[0];
  for (size_t i = 1; i < 16; ++i) folded = Fold(folded, by128, lanes[i]);
  while (size >= 16) {
    folded = Fold(folded, by128, _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
    p += 16;
    size -= 16;
  }
  return Finish(folded, p, size);
}

bool HaveWideClmul() {
  static const bool have = __builtin_cpu_supports("vpclmulqdq") &&
                           __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("pclmul");
  return have;
}

bool HaveClmul() {
  static const bool have = __builtin_cpu_supports("pclmul") && __builtin_cpu_supports("sse4.1");
  return have;
}

#endif

}  // namespace

uint32_t Crc32(const uint8_t* data, size_t size) {
#ifdef WALKER_CRC_CLMUL
  if (size >= 1024 && HaveWideClmul()) return WideClmulCrc(data, size);
  if (size >= 256 && HaveClmul()) return ClmulCrc(data, size);
#endif
  return ZlibCrc(0, data, size);
}

}  // namespace engine
