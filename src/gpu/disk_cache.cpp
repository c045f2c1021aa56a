#include "gpu/disk_cache.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace glskin::gpu {
namespace {

// "GLSKINDC", format version, tag, key and payload sizes, hash of key + payload.
constexpr char kMagic[8] = {'G', 'L', 'S', 'K', 'I', 'N', 'D', 'C'};
constexpr uint32_t kVersion = 1;
struct Header {
  char magic[8];
  uint32_t version;
  uint32_t tag;
  uint64_t key_size;
  uint64_t payload_size;
  uint64_t checksum;
};
constexpr uint64_t kMaxFile = 256ull << 20;  // far above any real entry; a bigger file is not ours

uint64_t checksum(const char* key, size_t key_size, const char* payload, size_t payload_size) {
  return hash_words(payload, payload_size, hash_bytes(key, key_size));
}

}  // namespace

std::string cache_dir(const std::string& kind) {
  const auto env = [](const char* name) {
    const char* v = std::getenv(name);
    return std::string(v != nullptr ? v : "");
  };
  std::filesystem::path base;
  if (const std::string own = env("GLSKIN_CACHE_DIR"); !own.empty()) {
    if (own == "none") return "";
    base = own;
  } else if (const std::string xdg = env("XDG_CACHE_HOME"); !xdg.empty()) {
    base = std::filesystem::path(xdg) / "glskin";
  } else if (const std::string home = env("HOME"); !home.empty()) {
    base = std::filesystem::path(home) / ".cache" / "glskin";
  } else {
    return "";
  }
  return (base / kind).string();
}

uint64_t hash_bytes(const void* data, size_t size, uint64_t hash) {
  const auto* p = static_cast<const uint8_t*>(data);
  for (size_t i = 0; i < size; ++i) hash = (hash ^ p[i]) * 0x100000001b3ull;
  return hash;
}

uint64_t hash_words(const void* data, size_t size, uint64_t seed) {
  // Eight bytes a step, each mixed by a multiply and a rotate (as in xxHash64's round), the tail by bytes.
  const auto* p = static_cast<const uint8_t*>(data);
  uint64_t h = seed ^ (size * 0x9e3779b97f4a7c15ull);
  size_t i = 0;
  for (; i + 8 <= size; i += 8) {
    uint64_t w;
    std::memcpy(&w, p + i, 8);
    h ^= w * 0xc2b2ae3d27d4eb4full;
    h = ((h << 31) | (h >> 33)) * 0x9e3779b97f4a7c15ull;
  }
  return hash_bytes(p + i, size - i, h);
}

std::string cache_file(const std::string& folder, const std::string& key) {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.bin",
                static_cast<unsigned long long>(hash_bytes(key.data(), key.size())));
  return (std::filesystem::path(folder) / name).string();
}

CacheRead read_cache_entry(const std::string& folder, const std::string& key, uint32_t& tag,
                           std::vector<char>& payload) {
  std::ifstream in(cache_file(folder, key), std::ios::binary);
  if (!in) return CacheRead::Missing;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0);
  Header h{};
  if (size < static_cast<std::streamoff>(sizeof h) || static_cast<uint64_t>(size) > kMaxFile)
    return CacheRead::Invalid;
  in.read(reinterpret_cast<char*>(&h), sizeof h);
  if (!in || std::memcmp(h.magic, kMagic, sizeof kMagic) != 0 || h.version != kVersion ||
      h.key_size != key.size() || sizeof h + h.key_size + h.payload_size != static_cast<uint64_t>(size))
    return CacheRead::Invalid;
  std::string stored_key(key.size(), '\0');
  in.read(stored_key.data(), static_cast<std::streamsize>(stored_key.size()));
  payload.resize(static_cast<size_t>(h.payload_size));
  in.read(payload.data(), static_cast<std::streamsize>(payload.size()));
  if (!in || stored_key != key ||
      checksum(stored_key.data(), stored_key.size(), payload.data(), payload.size()) != h.checksum)
    return CacheRead::Invalid;
  tag = h.tag;
  return CacheRead::Hit;
}

bool write_cache_entry(const std::string& folder, const std::string& key, uint32_t tag, const void* payload,
                       size_t size) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return false;
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.version = kVersion;
  h.tag = tag;
  h.key_size = key.size();
  h.payload_size = size;
  h.checksum = checksum(key.data(), key.size(), static_cast<const char*>(payload), size);
  // A temporary of this process (and of this call), renamed onto the name: readers see whole files only.
  static std::atomic<int> serial{0};
  const std::string path = cache_file(folder, key);
  const std::string temporary = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(serial++);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    out.write(key.data(), static_cast<std::streamsize>(key.size()));
    out.write(static_cast<const char*>(payload), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
      std::remove(temporary.c_str());
      return false;
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    return false;
  }
  return true;
}

}  // namespace glskin::gpu
