#include "anim/hot.hpp"

namespace glskin::hot {

namespace detail {
std::atomic<bool> avx{avx_available()};
}  // namespace detail

bool avx_available() {
#if defined(GLSKIN_HAVE_AVX_CLONES)
  __builtin_cpu_init();  // (this may run before libgcc's own constructor has filled in the CPU model)
  return __builtin_cpu_supports("avx");
#else
  return false;
#endif
}

void force_baseline(bool on) {
  detail::avx.store(!on && avx_available(), std::memory_order_relaxed);
}

}  // namespace glskin::hot
