#include "gpu/mip_cache.hpp"

#include "gpu/disk_cache.hpp"
#include "gpu/program_cache.hpp"

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

namespace glskin::gpu {
namespace {

// Levels 1.. of a width x height texture, each max(1, size >> level), down to 1 x 1.
std::vector<std::pair<int, int>> level_sizes(int width, int height) {
  std::vector<std::pair<int, int>> sizes;
  for (int w = width, h = height; w > 1 || h > 1;) {
    w = std::max(1, w / 2);
    h = std::max(1, h / 2);
    sizes.emplace_back(w, h);
  }
  return sizes;
}

size_t level_bytes(const std::pair<int, int>& size) {
  return static_cast<size_t>(size.first) * static_cast<size_t>(size.second) * 4;
}

}  // namespace

MipCacheStats& mip_cache_stats() {
  static MipCacheStats stats;
  return stats;
}

void generate_mipmaps(const GlApi& gl, GLenum internal_format, int width, int height, const uint8_t* rgba) {
  const auto start = std::chrono::steady_clock::now();
  MipCacheStats& stats = mip_cache_stats();
  const std::string folder = cache_dir("mipmaps");
  const std::vector<std::pair<int, int>> sizes = level_sizes(width, height);
  size_t total = 0;
  for (const auto& s : sizes) total += level_bytes(s);
  std::string key;
  if (!folder.empty() && total > 0) {
    const size_t bytes = static_cast<size_t>(width) * static_cast<size_t>(height) * 4;
    key = "glskin mipmaps 1\n" + driver_key(gl) + "format " + std::to_string(internal_format) + "\nsize " +
          std::to_string(width) + "x" + std::to_string(height) + "\nlevel 0 " +
          std::to_string(hash_words(rgba, bytes, 0x243f6a8885a308d3ull)) + " " +
          std::to_string(hash_words(rgba, bytes, 0x13198a2e03707344ull)) + "\n";
    uint32_t tag = 0;
    std::vector<char> levels;
    const CacheRead read = read_cache_entry(folder, key, tag, levels);
    if (read == CacheRead::Hit && levels.size() == total && tag == sizes.size()) {
      gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
      size_t at = 0;
      for (size_t i = 0; i < sizes.size(); ++i) {
        gl.TexImage2D(GL_TEXTURE_2D, static_cast<GLint>(i + 1), static_cast<GLint>(internal_format),
                      sizes[i].first, sizes[i].second, 0, GL_RGBA, GL_UNSIGNED_BYTE, levels.data() + at);
        at += level_bytes(sizes[i]);
      }
      ++stats.loaded;
      stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return;
    }
    if (read != CacheRead::Missing) ++stats.rejected;
  }
  gl.GenerateMipmap(GL_TEXTURE_2D);
  ++stats.generated;
  if (!key.empty()) {
    std::vector<char> levels(total);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    size_t at = 0;
    for (size_t i = 0; i < sizes.size(); ++i) {
      gl.GetTexImage(GL_TEXTURE_2D, static_cast<GLint>(i + 1), GL_RGBA, GL_UNSIGNED_BYTE, levels.data() + at);
      at += level_bytes(sizes[i]);
    }
    const bool read_back = gl.GetError() == GL_NO_ERROR;
    while (gl.GetError() != GL_NO_ERROR) {
    }
    if (read_back &&
        write_cache_entry(folder, key, static_cast<uint32_t>(sizes.size()), levels.data(), total))
      ++stats.stored;
  }
  stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace glskin::gpu
