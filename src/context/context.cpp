#include "context/context.hpp"

#include "context/backends.hpp"

namespace glskin::context {

bool parse_backend(const std::string& text, Backend& out) {
  if (text == "auto") {
    out = Backend::Auto;
  } else if (text == "egl") {
    out = Backend::Egl;
  } else if (text == "osmesa") {
    out = Backend::OsMesa;
  } else {
    return false;
  }
  return true;
}

std::unique_ptr<Context> create_headless(Backend backend, std::string* error) {
  std::string local_error;
  std::string& err = error ? *error : local_error;
  err.clear();
  switch (backend) {
    case Backend::Egl:
      return create_egl(&err);
    case Backend::OsMesa:
      return create_osmesa(&err);
    case Backend::Auto:
      break;
  }
  std::string egl_error;
  if (auto ctx = create_egl(&egl_error)) return ctx;
  std::string osmesa_error;
  if (auto ctx = create_osmesa(&osmesa_error)) return ctx;
  err = "auto: " + egl_error + "; then " + osmesa_error;
  return nullptr;
}

}  // namespace glskin::context
