// Headless OSMesa. This is the only file that includes GL/osmesa.h: it pulls in GL/gl.h, whose
// prototypes must not be called anywhere (DESIGN.md, "the link-order trap"); OSMesa's GL types and
// enums are all this file uses.
#include <GL/osmesa.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "context/backends.hpp"

namespace glskin::context {
namespace {

// glskin renders into its own framebuffer object, so the default buffer only has to exist.
constexpr int kBufferSize = 4;

ProcAddress osmesa_proc_address(const char* name) {
  return OSMesaGetProcAddress(name);
}

class OsMesaContext final : public Context {
 public:
  explicit OsMesaContext(OSMesaContext context)
      : context_(context), buffer_(kBufferSize * kBufferSize * 4, 0) {}
  ~OsMesaContext() override {
    if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
  }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  bool bind() {
    return OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize);
  }

  std::string backend_name() const override { return "osmesa"; }
  ProcLoader proc_loader() const override { return &osmesa_proc_address; }
  void make_current() override { bind(); }

 private:
  OSMesaContext context_;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<Context> create_osmesa(std::string* error) {
  std::string tried;
  for (const auto& [major, minor] : {std::pair{4, 5}, std::pair{3, 3}}) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_STENCIL_BITS,
                           8,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           major,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           minor,
                           0};
    OSMesaContext raw = OSMesaCreateContextAttribs(attribs, nullptr);
    const std::string version = std::to_string(major) + "." + std::to_string(minor) + " core";
    if (!raw) {
      tried += (tried.empty() ? "" : ", ") + version + " failed";
      continue;
    }
    auto ctx = std::make_unique<OsMesaContext>(raw);
    if (!ctx->bind()) {
      *error = "osmesa: OSMesaMakeCurrent failed on a " + std::to_string(kBufferSize) + "x" +
               std::to_string(kBufferSize) + " RGBA buffer (" + version + ")";
      return nullptr;
    }
    return ctx;
  }
  *error = "osmesa: OSMesaCreateContextAttribs failed (" + tried + ")";
  return nullptr;
}

}  // namespace glskin::context
