#include "engine/core/steady_heap.h"

#include <cstdlib>  // defines __GLIBC__ on glibc systems

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace engine {

void KeepFreedMemoryInProcess() {
#if defined(__GLIBC__)
  // 256 MiB: far above any one frame's transient driver allocations.
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

}  // namespace engine
