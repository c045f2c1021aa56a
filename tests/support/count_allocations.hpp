// Counts every heap allocation of the test binary that includes it, by replacing all the global
// operator new / delete functions (plain, array, aligned, nothrow). Include it in exactly one source
// file of a test binary; read glskin_test::g_allocations before and after the code under test.
//
// Every form is replaced, not just operator new(size_t): a library that allocates with a form left
// alone (LLVM, inside Mesa's llvmpipe, uses the nothrow one) would get the runtime's allocator while its
// delete came here and called free(), which AddressSanitizer reports as an alloc-dealloc mismatch.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace glskin_test {

inline std::atomic<std::size_t> g_allocations{0};

inline void* counted_malloc(std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}

inline void* counted_aligned(std::size_t size, std::align_val_t align) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a =
      static_cast<std::size_t>(align) < sizeof(void*) ? sizeof(void*) : static_cast<std::size_t>(align);
  return std::aligned_alloc(a, (size + a - 1) / a * a);  // aligned_alloc needs a multiple of the alignment
}

inline void* or_throw(void* p) {
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

}  // namespace glskin_test

// GCC 12 flags malloc/free inside replaced operator new/delete as mismatched; they match here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  return glskin_test::or_throw(glskin_test::counted_malloc(size));
}
void* operator new[](std::size_t size) {
  return glskin_test::or_throw(glskin_test::counted_malloc(size));
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return glskin_test::counted_malloc(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return glskin_test::counted_malloc(size);
}
void* operator new(std::size_t size, std::align_val_t align) {
  return glskin_test::or_throw(glskin_test::counted_aligned(size, align));
}
void* operator new[](std::size_t size, std::align_val_t align) {
  return glskin_test::or_throw(glskin_test::counted_aligned(size, align));
}
void* operator new(std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  return glskin_test::counted_aligned(size, align);
}
void* operator new[](std::size_t size, std::align_val_t align, const std::nothrow_t&) noexcept {
  return glskin_test::counted_aligned(size, align);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
#pragma GCC diagnostic pop
