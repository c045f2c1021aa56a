// A folder of files that spare later processes some work of the driver's (program binaries, generated
// mipmaps: program_cache.hpp, mip_cache.hpp). One file per entry, named by a hash of its key; the file
// holds the whole key, a tag (what the payload is, e.g. the driver's binary format) and a checksum, so a
// hash collision, a truncated or corrupt file or another driver's entry reads as "not cached". Written
// under a temporary name and renamed, so concurrent processes never read half a file. Nothing here ever
// fails a run: an entry that cannot be read or written only means doing the work.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glskin::gpu {

// The cache folder for `kind` ("programs", "mipmaps"): $GLSKIN_CACHE_DIR/kind when set ("none" turns
// caching off), else $XDG_CACHE_HOME/glskin/kind, else $HOME/.cache/glskin/kind; "" (off) when none of
// them is set.
std::string cache_dir(const std::string& kind);

// 64-bit hashes (FNV-1a over bytes; a faster word-wise mix for large buffers): names and checksums, not a
// defence against anyone.
uint64_t hash_bytes(const void* data, size_t size, uint64_t seed = 0xcbf29ce484222325ull);
uint64_t hash_words(const void* data, size_t size, uint64_t seed);

// The file of `key` in `folder`.
std::string cache_file(const std::string& folder, const std::string& key);

// What reading an entry found.
enum class CacheRead { Hit, Missing, Invalid };
// Reads the entry of `key`: on Hit fills `tag` and `payload` (resized).
CacheRead read_cache_entry(const std::string& folder, const std::string& key, uint32_t& tag,
                           std::vector<char>& payload);
// Writes the entry of `key`. Returns whether the file was written.
bool write_cache_entry(const std::string& folder, const std::string& key, uint32_t tag, const void* payload,
                       size_t size);

}  // namespace glskin::gpu
