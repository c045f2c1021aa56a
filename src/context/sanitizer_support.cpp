#include "context/sanitizer_support.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GLSKIN_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define GLSKIN_ASAN 1
#endif

#if defined(GLSKIN_ASAN)
#include <dlfcn.h>
#include <link.h>
#endif

namespace glskin::context {

#if defined(GLSKIN_ASAN)
void pin_loaded_libraries_for_leak_reports() {
  // RTLD_NOLOAD opens only what is already loaded; RTLD_NODELETE then keeps it past its last dlclose
  // (glibc promotes the flag on a loaded object). The handle is never closed on purpose.
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void*) {
        if (info->dlpi_name != nullptr && info->dlpi_name[0] != '\0')
          dlopen(info->dlpi_name, RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
        return 0;
      },
      nullptr);
}
#else
void pin_loaded_libraries_for_leak_reports() {}
#endif

}  // namespace glskin::context

#if defined(GLSKIN_ASAN)
// OSMesa (Mesa 22.3) keeps about 200 bytes per context (its framebuffer wrapper, allocated by
// OSMesaMakeCurrent) after OSMesaDestroyContext: 1, 10, 40 contexts leak 480, 2256, 8352 bytes, all
// from libOSMesa, which glskin cannot free (scripts/lsan.supp repeats this for the test script).
// EGL needs no entry: its 112 bytes per process are held by the DRI driver's globals, which
// LeakSanitizer scans as long as the driver stays mapped (pin_loaded_libraries_for_leak_reports).
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}
#endif
