#include "gltf/accessor.hpp"

#include "gltf/error.hpp"
#include "gltf/layout.hpp"

#include <algorithm>
#include <cstring>

namespace glskin::gltf::detail {
namespace {

std::string type_string(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "?";
  }
}

// One component as a double; `normalized` applies glTF 2.0 3.11's decode (max(c / 127, -1) etc.).
double component(const uint8_t* p, int component_type, bool normalized) {
  switch (component_type) {
    case kByte: {
      int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case kUnsignedByte:
      return normalized ? p[0] / 255.0 : p[0];
    case kShort: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case kUnsignedShort: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case kUnsignedInt: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? v / 4294967295.0 : v;
    }
    case kFloat: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default:
      return 0.0;
  }
}

uint32_t index_component(const uint8_t* p, int component_type) {
  switch (component_type) {
    case kUnsignedByte:
      return p[0];
    case kUnsignedShort: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

const uint8_t* view_bytes(const Document& doc, int buffer_view) {
  const tinygltf::BufferView& view = doc.model.bufferViews[buffer_view];
  return doc.buffers[view.buffer].data() + view.byteOffset;
}

template <typename Out, typename Convert>
std::vector<Out> read(const Document& doc, int index, Convert convert) {
  const tinygltf::Accessor& a = doc.model.accessors[index];
  const std::string type = type_string(a.type);
  const int n = type_components(type);
  const uint64_t element = element_size(type, a.componentType);
  charge_decoded(doc, ptr("/accessors", size_t(index)), uint64_t(a.count) * uint64_t(n) * sizeof(Out));
  std::vector<Out> out(a.count * n, Out{});

  auto read_element = [&](const uint8_t* src, size_t dst) {
    for (int c = 0; c < n; ++c) out[dst * n + c] = convert(src + component_offset(type, a.componentType, c));
  };

  if (a.bufferView >= 0) {
    const tinygltf::BufferView& view = doc.model.bufferViews[a.bufferView];
    const uint64_t stride = view.byteStride ? view.byteStride : element;
    const uint8_t* base = view_bytes(doc, a.bufferView) + a.byteOffset;
    for (size_t i = 0; i < a.count; ++i) read_element(base + i * stride, i);
  }

  if (a.sparse.isSparse) {
    const std::string at = ptr(ptr("/accessors", size_t(index)), "sparse");
    const int index_type = a.sparse.indices.componentType;
    const uint8_t* indices = view_bytes(doc, a.sparse.indices.bufferView) + a.sparse.indices.byteOffset;
    const uint8_t* values = view_bytes(doc, a.sparse.values.bufferView) + a.sparse.values.byteOffset;
    const int index_size = component_size(index_type);
    int64_t previous = -1;
    for (int i = 0; i < a.sparse.count; ++i) {
      const uint32_t target = index_component(indices + size_t(i) * index_size, index_type);
      if (target >= a.count)
        fail(ptr(at, "indices"), "sparse index " + std::to_string(target) + " (entry " + std::to_string(i) +
                                     ") out of range (" + std::to_string(a.count) + " elements)");
      if (int64_t(target) <= previous)
        fail(ptr(at, "indices"), "sparse indices are not strictly increasing at entry " + std::to_string(i));
      previous = target;
      read_element(values + size_t(i) * element, target);
    }
  }
  return out;
}

}  // namespace

uint64_t decode_budget(uint64_t input_bytes) {
  constexpr uint64_t kFloor = uint64_t(64) << 20;
  constexpr uint64_t kPerInputByte = 32;
  return kFloor + kPerInputByte * input_bytes;
}

void charge_decoded(const Document& doc, const std::string& at, uint64_t bytes) {
  if (bytes > doc.max_decoded_bytes - std::min(doc.decoded_bytes, doc.max_decoded_bytes))
    fail(at, "decoding needs " + std::to_string(bytes) + " more bytes, past the limit of " +
                 std::to_string(doc.max_decoded_bytes) + " for this file (" +
                 std::to_string(doc.decoded_bytes) +
                 " already decoded); the file claims far more data than it holds");
  doc.decoded_bytes += bytes;
}

AccessorInfo accessor_info(const Document& doc, int accessor) {
  const tinygltf::Accessor& a = doc.model.accessors[accessor];
  AccessorInfo info;
  info.component_type = a.componentType;
  info.type = type_string(a.type);
  info.components = type_components(info.type);
  info.normalized = a.normalized;
  info.count = a.count;
  return info;
}

std::vector<float> read_floats(const Document& doc, int accessor) {
  const tinygltf::Accessor& a = doc.model.accessors[accessor];
  const int type = a.componentType;
  const bool normalized = a.normalized;
  return read<float>(doc, accessor, [&](const uint8_t* p) { return float(component(p, type, normalized)); });
}

std::vector<uint32_t> read_uints(const Document& doc, int accessor) {
  const int type = doc.model.accessors[accessor].componentType;
  return read<uint32_t>(doc, accessor, [&](const uint8_t* p) { return index_component(p, type); });
}

}  // namespace glskin::gltf::detail
