#include "gpu/program_cache.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace glskin::gpu {
namespace {

// "GLSKINPB", format version, the driver's binary format, key and binary sizes, FNV-1a of key + binary.
constexpr char kMagic[8] = {'G', 'L', 'S', 'K', 'I', 'N', 'P', 'B'};
constexpr uint32_t kVersion = 1;
struct Header {
  char magic[8];
  uint32_t version;
  uint32_t binary_format;
  uint64_t key_size;
  uint64_t binary_size;
  uint64_t checksum;
};
constexpr uint64_t kMaxFile = 64u << 20;  // far above any real program; a bigger file is not ours

// FNV-1a, 64 bit: a file name and a checksum, not a defence against anyone.
uint64_t fnv1a(const void* data, size_t size, uint64_t hash = 0xcbf29ce484222325ull) {
  const auto* p = static_cast<const uint8_t*>(data);
  for (size_t i = 0; i < size; ++i) hash = (hash ^ p[i]) * 0x100000001b3ull;
  return hash;
}

std::string gl_string(const GlApi& gl, GLenum name) {
  const GLubyte* s = gl.GetString(name);
  return s != nullptr ? reinterpret_cast<const char*>(s) : "";
}

void append_part(std::string& key, const char* label, const char* text) {
  const std::string value = text != nullptr ? text : "";
  key += label;
  key += ' ';
  key += std::to_string(value.size());
  key += '\n';
  key += value;
  key += '\n';
}

}  // namespace

ProgramCacheStats& program_cache_stats() {
  static ProgramCacheStats stats;
  return stats;
}

std::string program_cache_dir() {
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
  return (base / "programs").string();
}

std::string program_cache_key(const GlApi& gl, const char* vertex, const char* fragment,
                              const std::vector<const char*>& feedback_varyings) {
  std::string key = "glskin program cache 1\n";
  append_part(key, "vendor", gl_string(gl, GL_VENDOR).c_str());
  append_part(key, "renderer", gl_string(gl, GL_RENDERER).c_str());
  append_part(key, "version", gl_string(gl, GL_VERSION).c_str());
  append_part(key, "vertex", vertex);
  append_part(key, "fragment", fragment);
  for (const char* v : feedback_varyings) append_part(key, "feedback", v);
  return key;
}

bool program_cache_usable(const GlApi& gl, const std::string& folder) {
  if (folder.empty()) return false;
  if (gl.major_version < 4 || (gl.major_version == 4 && gl.minor_version < 1)) return false;
  GLint formats = 0;
  gl.GetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &formats);
  while (gl.GetError() != GL_NO_ERROR) {
  }
  program_cache_stats().binary_formats = formats;
  return formats > 0;
}

std::string program_cache_file(const std::string& folder, const std::string& key) {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.bin",
                static_cast<unsigned long long>(fnv1a(key.data(), key.size())));
  return (std::filesystem::path(folder) / name).string();
}

GLuint load_cached_program(const GlApi& gl, const std::string& folder, const std::string& key) {
  std::ifstream in(program_cache_file(folder, key), std::ios::binary);
  if (!in) return 0;  // not cached yet: not an error
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0);
  Header h{};
  const auto reject = [] {
    ++program_cache_stats().rejected;
    return GLuint{0};
  };
  if (size < static_cast<std::streamoff>(sizeof h) || static_cast<uint64_t>(size) > kMaxFile) return reject();
  in.read(reinterpret_cast<char*>(&h), sizeof h);
  if (!in || std::memcmp(h.magic, kMagic, sizeof kMagic) != 0 || h.version != kVersion ||
      h.key_size != key.size() || h.binary_size == 0 ||
      sizeof h + h.key_size + h.binary_size != static_cast<uint64_t>(size))
    return reject();
  std::vector<char> body(static_cast<size_t>(h.key_size + h.binary_size));
  in.read(body.data(), static_cast<std::streamsize>(body.size()));
  if (!in || fnv1a(body.data(), body.size()) != h.checksum ||
      std::memcmp(body.data(), key.data(), key.size()) != 0)
    return reject();
  while (gl.GetError() != GL_NO_ERROR) {
  }
  const GLuint program = gl.CreateProgram();
  gl.ProgramBinary(program, static_cast<GLenum>(h.binary_format), body.data() + h.key_size,
                   static_cast<GLsizei>(h.binary_size));
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  // A refused binary (another Mesa build, a changed driver) sets GL_INVALID_ENUM or leaves it unlinked.
  const bool errors = gl.GetError() != GL_NO_ERROR;
  while (gl.GetError() != GL_NO_ERROR) {
  }
  if (ok != GL_TRUE || errors) {
    gl.DeleteProgram(program);
    return reject();
  }
  ++program_cache_stats().loaded;
  return program;
}

bool store_cached_program(const GlApi& gl, const std::string& folder, const std::string& key,
                          GLuint program) {
  GLint length = 0;
  gl.GetProgramiv(program, GL_PROGRAM_BINARY_LENGTH, &length);
  if (length <= 0) return false;
  std::vector<char> binary(static_cast<size_t>(length));
  GLsizei written = 0;
  GLenum format = 0;
  gl.GetProgramBinary(program, length, &written, &format, binary.data());
  while (gl.GetError() != GL_NO_ERROR) {
  }
  if (written <= 0) return false;
  binary.resize(static_cast<size_t>(written));

  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return false;
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.version = kVersion;
  h.binary_format = format;
  h.key_size = key.size();
  h.binary_size = binary.size();
  h.checksum = fnv1a(binary.data(), binary.size(), fnv1a(key.data(), key.size()));
  // A temporary of this process (and of this call) renamed onto the name: readers see whole files only.
  static std::atomic<int> serial{0};
  const std::string path = program_cache_file(folder, key);
  const std::string temporary = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(serial++);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    out.write(key.data(), static_cast<std::streamsize>(key.size()));
    out.write(binary.data(), static_cast<std::streamsize>(binary.size()));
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
  ++program_cache_stats().stored;
  return true;
}

}  // namespace glskin::gpu
