#pragma once
// Isolated import: runs a piece of import work in a forked child process under a time limit and
// a memory limit, so that a parser that crashes, hangs or allocates without bound on a hostile
// file costs an error message, never the process that asked (contentc, walker).
//
// The child runs `work`, which returns bytes (an encoded RawScene, raw_scene_codec.h), and writes
// one answer to a pipe: a tag byte, then either the bytes or a ContentError's file and problem, or
// another exception's text. The parent reads the pipe until the child closes it or the deadline
// passes, then reaps the child. A signal, a timeout (the child is killed), an exit without an
// answer or a bad_alloc under the memory limit each become a ContentError naming `file`.
//
// The memory limit is RLIMIT_AS, which AddressSanitizer's shadow memory cannot live under, so in
// sanitizer builds it is checked after the work instead: a child whose peak resident memory grew
// past the limit answers as one that ran out of it. The time limit always applies. The child ends
// with _exit, so it runs no destructors or exit handlers of the parent's state.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace pipeline {

struct ChildLimits {
  double seconds = 60.0;                     // wall clock, from fork to answer
  uint64_t memoryBytes = uint64_t(4) << 30;  // address space of the child; 0 for none
};

// True when this build can apply ChildLimits::memoryBytes as RLIMIT_AS (not under
// AddressSanitizer, which checks it after the work instead).
bool ChildMemoryLimitApplies();

std::vector<uint8_t> RunInChildProcess(const std::string& file, const ChildLimits& limits,
                                       const std::function<std::vector<uint8_t>()>& work);

}  // namespace pipeline
