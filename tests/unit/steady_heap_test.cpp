// KeepFreedMemoryInProcess: after it, a heap that grew by 100 MiB and was freed again keeps that
// memory. glibc's own dynamic trim threshold never exceeds 64 MiB, so without the call the free
// would hand the memory back and the arena would shrink; the test fails for a no-op.

#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/steady_heap.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace {

TEST(SteadyHeap, FreedMemoryStaysInTheProcess) {
#if !defined(__GLIBC__)
  GTEST_SKIP() << "glibc only";
#elif defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the sanitizer replaces malloc";
#else
  engine::KeepFreedMemoryInProcess();
  // 64 KiB blocks stay below the mmap threshold, so they come from the heap itself.
  constexpr size_t kBlock = 64 << 10, kBlocks = 1600;  // 100 MiB
  std::vector<void*> blocks(kBlocks);
  for (void*& block : blocks) {
    block = std::malloc(kBlock);
    ASSERT_NE(block, nullptr);
    static_cast<char*>(block)[0] = 1;
  }
  const size_t grown = mallinfo2().arena;
  for (auto it = blocks.rbegin(); it != blocks.rend(); ++it) std::free(*it);
  const size_t after = mallinfo2().arena;
  EXPECT_GE(grown, kBlock * kBlocks);
  EXPECT_GE(after, kBlock * kBlocks) << "the freed heap went back to the system";
#endif
}

}  // namespace
