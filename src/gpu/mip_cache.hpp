// Mipmaps that glGenerateMipmap made once, kept on disk for later processes.
//
// On llvmpipe glGenerateMipmap is most of a model's upload: 0.1-0.2 s for CesiumMan's 1024 x 1024 sRGB
// texture (measured here, on a loaded 2-core machine), against 6 ms for level 0 itself. The levels the
// driver made are read back (glGetTexImage returns the stored bytes, sRGB or not) and kept in
// cache_dir("mipmaps") (disk_cache.hpp), keyed by the driver, the internal format, the size and two
// independent 64-bit hashes of level 0; a later process uploads them with glTexImage2D, so it samples
// exactly the bytes the driver would have made. An invalid entry is ignored and the mipmaps generated.
#pragma once

#include "gpu/gl_api.hpp"

#include <cstdint>

namespace glskin::gpu {

// What generate_mipmaps did in this process (for --timings).
struct MipCacheStats {
  int loaded = 0, generated = 0, stored = 0, rejected = 0;
  double seconds = 0.0;  // in generate_mipmaps altogether
};
MipCacheStats& mip_cache_stats();

// Gives the texture bound to GL_TEXTURE_2D, whose level 0 is `rgba` (width x height RGBA8, rows as
// uploaded) in `internal_format`, its levels 1.., from the cache or else with glGenerateMipmap (then stored).
void generate_mipmaps(const GlApi& gl, GLenum internal_format, int width, int height, const uint8_t* rgba);

}  // namespace glskin::gpu
