#include "gltf/resources.hpp"

#include <filesystem>
#include <fstream>

namespace glskin::gltf::detail {
namespace {

int base64_value(unsigned char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+' || c == '-') return 62;  // '-' and '_': the URL-safe alphabet
  if (c == '/' || c == '_') return 63;
  return -1;
}

// The base64 payload of a data URI: what follows ";base64,", or nullopt.
std::optional<std::string_view> base64_payload(const std::string& uri) {
  if (!is_data_uri(uri)) return std::nullopt;
  const size_t comma = uri.find(',');
  if (comma == std::string::npos) return std::nullopt;
  const std::string_view header(uri.data(), comma);
  if (header.size() < 7 || header.substr(header.size() - 7) != ";base64") return std::nullopt;
  std::string_view payload(uri.data() + comma + 1, uri.size() - comma - 1);
  while (!payload.empty() && payload.back() == '=') payload.remove_suffix(1);
  return payload;
}

std::string percent_decode(const std::string& in) {
  std::string out;
  for (size_t i = 0; i < in.size(); ++i) {
    if (in[i] == '%' && i + 2 < in.size()) {
      auto hex = [](char c) {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
      };
      const int hi = hex(in[i + 1]), lo = hex(in[i + 2]);
      if (hi >= 0 && lo >= 0) {
        out += char(hi * 16 + lo);
        i += 2;
        continue;
      }
    }
    out += in[i];
  }
  return out;
}

}  // namespace

bool is_data_uri(const std::string& uri) {
  return uri.rfind("data:", 0) == 0;
}

std::optional<uint64_t> data_uri_size(const std::string& uri) {
  const auto payload = base64_payload(uri);
  if (!payload) return std::nullopt;
  for (unsigned char c : *payload)
    if (base64_value(c) < 0) return std::nullopt;
  if (payload->size() % 4 == 1) return std::nullopt;
  return uint64_t(payload->size()) * 3 / 4;
}

std::optional<std::vector<uint8_t>> decode_data_uri(const std::string& uri) {
  const auto size = data_uri_size(uri);
  if (!size) return std::nullopt;
  const std::string_view payload = *base64_payload(uri);
  std::vector<uint8_t> out;
  out.reserve(*size);
  uint32_t acc = 0;
  int bits = 0;
  for (unsigned char c : payload) {
    acc = (acc << 6) | uint32_t(base64_value(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(uint8_t(acc >> bits));
    }
  }
  return out;
}

std::optional<std::vector<uint8_t>> read_file(const std::string& path, uint64_t max_bytes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  const uint64_t size = std::filesystem::file_size(path, ec);
  if (ec || size > max_bytes) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::vector<uint8_t> bytes(size);
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size))) return std::nullopt;
  return bytes;
}

std::optional<std::vector<uint8_t>> read_uri_file(const std::string& base_dir, const std::string& uri,
                                                  uint64_t max_bytes) {
  // Only relative references are files (glTF 2.0, 2.8 "URIs"); anything with a scheme is not fetched.
  if (uri.find("://") != std::string::npos) return std::nullopt;
  const std::filesystem::path relative(percent_decode(uri));
  const std::filesystem::path full = base_dir.empty() ? relative : std::filesystem::path(base_dir) / relative;
  return read_file(full.string(), max_bytes);
}

}  // namespace glskin::gltf::detail
