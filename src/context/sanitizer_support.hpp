// What the headless contexts do differently in AddressSanitizer builds (GLSKIN_SANITIZE), so that
// LeakSanitizer reports glskin's leaks and not the GL drivers'.
#pragma once

namespace glskin::context {

// Keeps every shared library loaded now (the GL driver an eglInitialize has just loaded) mapped until
// the process ends. Mesa unloads its DRI driver on eglTerminate, while blocks it allocated (112 bytes
// per process on Mesa 22.3) are still pointed to by the driver's globals. LeakSanitizer runs at exit:
// with the driver unmapped it cannot scan those globals, so it reported the blocks as leaks, with
// frames in code no longer mapped (read as "libubsan.so+0x248dd3", so no suppression could match).
// Pinned, the globals stay mapped and the blocks are reachable: nothing to report or suppress.
// Does nothing outside ASan builds.
void pin_loaded_libraries_for_leak_reports();

}  // namespace glskin::context
