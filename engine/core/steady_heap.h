#pragma once
// Steady heap: keeps memory freed during a frame inside the process, so the next frame reuses it
// instead of asking the system for fresh pages.
//
// The engine allocates nothing per frame, but GL drivers may: Mesa's llvmpipe allocates and frees
// vertex storage on every draw. Under glibc's default dynamic thresholds, whether that memory is
// returned to the system (and faulted in again, page by page, next frame) depends on the largest
// block freed so far, so frame times depend on history (docs/crowds.md has the figures). A fixed
// trim threshold keeps the freed heap in the process, and setting it also freezes the mmap
// threshold at its current value (glibc's default, 128 KiB, when called at program start), so the
// state no longer drifts. Call once, at program start. Elsewhere than glibc it does nothing.

namespace engine {

void KeepFreedMemoryInProcess();

}  // namespace engine
