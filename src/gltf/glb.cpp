#include "gltf/glb.hpp"

#include "gltf/error.hpp"

#include <algorithm>
#include <cctype>
#include <string>

namespace glskin::gltf::detail {
namespace {

constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON" little-endian
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"

uint32_t read_u32(const std::vector<uint8_t>& bytes, size_t at) {
  return uint32_t(bytes[at]) | uint32_t(bytes[at + 1]) << 8 | uint32_t(bytes[at + 2]) << 16 |
         uint32_t(bytes[at + 3]) << 24;
}

}  // namespace

bool is_glb(const std::vector<uint8_t>& bytes, const std::string& display_name) {
  static constexpr char kMagic[] = "glTF";
  if (bytes.size() < 4) {
    std::string ext = display_name.size() >= 4 ? display_name.substr(display_name.size() - 4) : "";
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    const bool named_glb = ext == ".glb";
    return named_glb || (!bytes.empty() && std::equal(bytes.begin(), bytes.end(), kMagic));
  }
  return std::equal(bytes.begin(), bytes.begin() + 4, kMagic);
}

GlbParts split_glb(const std::vector<uint8_t>& bytes) {
  const uint64_t size = bytes.size();
  // The 12-byte header plus the first chunk's 8-byte header must be there before anything is read.
  if (size < 20) fail("", "truncated GLB header (" + std::to_string(size) + " of 20 bytes)");
  const uint32_t version = read_u32(bytes, 4);
  if (version != 2) fail("", "unsupported GLB version " + std::to_string(version) + " (expected 2)");
  const uint64_t length = read_u32(bytes, 8);
  if (length > size)
    fail("", "GLB header says " + std::to_string(length) + " bytes but the file has " + std::to_string(size));
  if (length < 20) fail("", "GLB header length " + std::to_string(length) + " is shorter than its headers");

  const uint64_t json_length = read_u32(bytes, 12);
  const uint32_t json_type = read_u32(bytes, 16);
  if (json_type != kChunkJson) fail("", "first GLB chunk is not JSON");
  if (json_length == 0) fail("", "empty GLB JSON chunk");
  if (20 + json_length > length)
    fail("", "GLB JSON chunk of " + std::to_string(json_length) + " bytes runs past the end of the file (" +
                 std::to_string(length - 20) + " bytes left)");

  GlbParts parts;
  parts.json = std::string_view(reinterpret_cast<const char*>(bytes.data()) + 20, json_length);

  // Chunks start on 4-byte boundaries (4.4.3.1); tolerate a writer that did not pad the JSON chunk.
  uint64_t at = 20 + json_length;
  if (at % 4 != 0 && at + (4 - at % 4) <= length) at += 4 - at % 4;
  if (at == length) return parts;
  if (at + 8 > length)
    fail("", "truncated GLB chunk header at byte " + std::to_string(at) + " (" + std::to_string(length - at) +
                 " of 8 bytes)");
  const uint64_t chunk_length = read_u32(bytes, at);
  const uint32_t chunk_type = read_u32(bytes, at + 4);
  if (at + 8 + chunk_length > length)
    fail("", "GLB chunk at byte " + std::to_string(at) + " claims " + std::to_string(chunk_length) +
                 " bytes but only " + std::to_string(length - at - 8) + " remain");
  // Unknown chunk types are skipped (4.4.3.1); only a BIN chunk right after JSON is the binary buffer.
  if (chunk_type == kChunkBin) {
    parts.bin = bytes.data() + at + 8;
    parts.bin_size = chunk_length;
  }
  return parts;
}

}  // namespace glskin::gltf::detail
