#pragma once
// AllocationCounter: counts the C++ heap allocations (every plain form of operator new) made while
// one is alive, for the tests that hold Update and Draw paths to allocating nothing.
//
// allocation_counter.cpp replaces the global operator new and delete for the whole test executable
// it is linked into; they count only while a counter is alive, so other tests are unaffected.
// Allocations made by C code (malloc inside a GL driver) are not seen.

namespace testing_support {

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  long Count() const;
};

}  // namespace testing_support
