// The per-frame passes (the evaluator's, CPU skinning's) are built twice: an AVX build, whose three-operand
// VEX forms of the same SSE operations save the register copies of SSE2 code (and broadcast from memory in
// one instruction), and the baseline x86-64 one. Both do the same IEEE operations in the same order (AVX
// without FMA contracts nothing), so they give the same results; tests check that by forcing the baseline
// (force_baseline below). A pass's body is written once, GLSKIN_INLINE, and inlined into two functions, one
// GLSKIN_AVX and one plain; the caller picks one by use_avx(): one load and a branch, a few instructions a
// call more than the ifunc of GCC's target_clones (used before), which no test could make pick the baseline.
#pragma once

#include <atomic>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define GLSKIN_HAVE_AVX_CLONES 1
#define GLSKIN_AVX [[gnu::target("avx")]]
#else
#define GLSKIN_AVX
#endif
#define GLSKIN_INLINE [[gnu::always_inline]] inline

namespace glskin::hot {

namespace detail {
// Whether the passes take their AVX builds; set from the CPU during static initialization (until then, zero:
// the baseline builds, which give the same results) and by force_baseline.
extern std::atomic<bool> avx;
}  // namespace detail

// Whether the passes take their AVX builds: the CPU has AVX, the AVX builds exist, no force_baseline.
inline bool use_avx() {
  return detail::avx.load(std::memory_order_relaxed);
}

// Whether this build has AVX builds of the passes and this CPU can run them (what force_baseline(false)
// restores).
bool avx_available();

// For tests: `on` makes every pass take its baseline build, whatever the CPU, until force_baseline(false).
// Not for use while other threads evaluate or skin.
void force_baseline(bool on);

}  // namespace glskin::hot
