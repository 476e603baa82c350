#pragma once
// Span: a read-only view of `size` consecutive elements that someone else owns, C++17's stand-in
// for std::span. The runtime model hands out its arrays this way, so a reader gets the count with
// the pointer and cannot resize or reseat what it reads. Layout: a pointer and a count; copying
// one copies no elements.

#include <cstddef>
#include <type_traits>
#include <vector>

namespace engine {

template <typename T>
class Span {
 public:
  constexpr Span() = default;
  constexpr Span(T* data, size_t size) : data_(data), size_(size) {}

  constexpr T* data() const { return data_; }
  constexpr size_t size() const { return size_; }
  constexpr bool empty() const { return size_ == 0; }
  constexpr T* begin() const { return data_; }
  constexpr T* end() const { return data_ + size_; }
  // Unchecked, as a raw array is: callers index within size().
  constexpr T& operator[](size_t i) const { return data_[i]; }

 private:
  T* data_ = nullptr;
  size_t size_ = 0;
};

// A copy of the elements, for code that edits its own copy (a pose that starts as the bind pose).
template <typename T>
std::vector<std::remove_const_t<T>> ToVector(Span<T> span) {
  return std::vector<std::remove_const_t<T>>(span.begin(), span.end());
}

}  // namespace engine
