// Linked GLSL programs cached on disk with GL_ARB_get_program_binary (core since GL 4.1), so a later
// process skips compiling and linking them.
//
// Only where the driver offers a binary format (GL_NUM_PROGRAM_BINARY_FORMATS > 0): Mesa's llvmpipe does
// through EGL and OSMesa while its own shader cache is on (MESA_SHADER_CACHE_DISABLE makes it 0). One entry
// per program in program_cache_dir() (disk_cache.hpp), keyed by the driver (GL_VENDOR, GL_RENDERER,
// GL_VERSION) and the program's sources. An invalid entry or a binary the driver refuses is ignored: the
// program is compiled as without a cache, and the entry replaced. The cache never fails a run.
#pragma once

#include "gpu/gl_api.hpp"

#include <string>
#include <vector>

namespace glskin::gpu {

// cache_dir("programs") (disk_cache.hpp): $GLSKIN_CACHE_DIR/programs, ~/.cache/glskin/programs, ...
std::string program_cache_dir();

// The driver's part of every cache key: GL_VENDOR, GL_RENDERER and GL_VERSION of the current context.
std::string driver_key(const GlApi& gl);

// What build_program did in this process (for --timings): programs taken from the cache, compiled (and
// how many of those were then stored), cache files ignored as invalid, and the seconds spent in
// build_program altogether (reading the cache, or compiling and linking).
struct ProgramCacheStats {
  int loaded = 0, compiled = 0, stored = 0, rejected = 0;
  double build_s = 0.0;
  int binary_formats = -1;  // GL_NUM_PROGRAM_BINARY_FORMATS of the last context asked; -1: not asked
};
ProgramCacheStats& program_cache_stats();

// The key of a program on the current context: driver strings, then each source with its length.
std::string program_cache_key(const GlApi& gl, const char* vertex, const char* fragment,
                              const std::vector<const char*>& feedback_varyings);

// Whether programs can be cached on the current context (a binary format, GL 4.1, a folder).
bool program_cache_usable(const GlApi& gl, const std::string& folder);

// A linked program made from the cache file for `key` in `folder`, or 0 (no file, invalid, refused).
GLuint load_cached_program(const GlApi& gl, const std::string& folder, const std::string& key);

// Writes linked `program`'s binary as the cache file for `key`. Returns whether a file was written.
bool store_cached_program(const GlApi& gl, const std::string& folder, const std::string& key, GLuint program);

// The cache file for `key` in `folder` (for tests that damage it).
std::string program_cache_file(const std::string& folder, const std::string& key);

}  // namespace glskin::gpu
