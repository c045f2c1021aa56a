// Headless EGL: desktop OpenGL core profile with no surface at all (EGL_KHR_surfaceless_context);
// glskin draws into its own framebuffer object.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "context/backends.hpp"
#include "context/sanitizer_support.hpp"

namespace glskin::context {
namespace {

const char* egl_error_name(EGLint code) {
  switch (code) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
      return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
      return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
      return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
      return "EGL_CONTEXT_LOST";
    case EGL_BAD_DEVICE_EXT:
      return "EGL_BAD_DEVICE_EXT";
    default:
      return "unknown EGL error";
  }
}

std::string last_error() {
  return egl_error_name(eglGetError());
}

// Extension strings are space-separated tokens; a substring match would confuse EGL_EXT_foo with
// EGL_EXT_foo_bar.
bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const size_t len = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += len) {
    const bool starts = p == list || p[-1] == ' ';
    const bool ends = p[len] == '\0' || p[len] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

// One platform display per (platform, native display) exists per process, so two live contexts
// share it: eglTerminate may only run when the last one goes.
std::mutex g_display_mutex;
std::map<EGLDisplay, int> g_display_users;

bool acquire_display(EGLDisplay display, std::string* error) {
  std::lock_guard lock(g_display_mutex);
  int& users = g_display_users[display];
  if (users == 0) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
      g_display_users.erase(display);
      *error = "eglInitialize failed (" + last_error() + ")";
      return false;
    }
    pin_loaded_libraries_for_leak_reports();  // the driver eglInitialize loaded (ASan builds only)
  }
  ++users;
  return true;
}

void release_display(EGLDisplay display) {
  std::lock_guard lock(g_display_mutex);
  auto it = g_display_users.find(display);
  if (it == g_display_users.end()) return;
  if (--it->second > 0) return;
  g_display_users.erase(it);
  eglTerminate(display);
  if (g_display_users.empty() && eglGetCurrentContext() == EGL_NO_CONTEXT) eglReleaseThread();
}

ProcAddress egl_proc_address(const char* name) {
  return eglGetProcAddress(name);
}

class EglContext final : public Context {
 public:
  EglContext(EGLDisplay display, EGLContext context, std::string name)
      : display_(display), context_(context), name_(std::move(name)) {}
  ~EglContext() override {
    eglBindAPI(EGL_OPENGL_API);
    // Unbind first so that eglDestroyContext and eglTerminate free it now rather than deferred.
    if (eglGetCurrentContext() == context_) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(display_, context_);
    release_display(display_);
  }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  std::string backend_name() const override { return name_; }
  ProcLoader proc_loader() const override { return &egl_proc_address; }
  void make_current() override {
    // The current context is per client API; glskin's is desktop OpenGL.
    eglBindAPI(EGL_OPENGL_API);
    // eglMakeCurrent of the context EGL already holds is a no-op, even when an OSMesa context has
    // taken Mesa's GL dispatch since: unbinding first makes the rebind take effect.
    if (eglGetCurrentContext() == context_) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
  }

 private:
  EGLDisplay display_;
  EGLContext context_;
  std::string name_;
};

struct ClientFunctions {
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display = nullptr;
  PFNEGLQUERYDEVICESEXTPROC query_devices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC query_device_string = nullptr;
  const char* query_error = "EGL_SUCCESS";  // of eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS)
};

ClientFunctions load_client_functions() {
  ClientFunctions f;
  // EGL_NO_DISPLAY asks for the client extensions (EGL_EXT_client_extensions).
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  f.query_error = egl_error_name(eglGetError());
  if (has_extension(client, "EGL_EXT_platform_base")) {
    f.get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  }
  if (has_extension(client, "EGL_EXT_device_enumeration") || has_extension(client, "EGL_EXT_device_base")) {
    f.query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    f.query_device_string =
        reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  }
  if (!has_extension(client, "EGL_EXT_platform_device")) {
    f.query_devices = nullptr;
    f.query_device_string = nullptr;
  }
  return f;
}

// A device is a real GPU unless Mesa marks it as its software rasterizer (EGL_MESA_device_software).
EGLDeviceEXT find_hardware_device(const ClientFunctions& f, std::string* note) {
  if (!f.query_devices || !f.query_device_string) {
    *note = "no EGL_EXT_device_enumeration";
    return EGL_NO_DEVICE_EXT;
  }
  EGLint count = 0;
  if (!f.query_devices(0, nullptr, &count) || count <= 0) {
    *note = "no EGL devices";
    return EGL_NO_DEVICE_EXT;
  }
  std::vector<EGLDeviceEXT> devices(count);
  f.query_devices(count, devices.data(), &count);
  for (EGLint i = 0; i < count; ++i) {
    const char* ext = f.query_device_string(devices[i], EGL_EXTENSIONS);
    if (!has_extension(ext, "EGL_MESA_device_software")) return devices[i];
  }
  *note = std::to_string(count) + " EGL device(s), all software";
  return EGL_NO_DEVICE_EXT;
}

// Initializes `display` and creates a current core-profile context on it: 4.5, else 3.3.
std::unique_ptr<Context> create_on_display(EGLDisplay display, const std::string& name, std::string* error) {
  if (display == EGL_NO_DISPLAY) {
    *error = name + ": eglGetPlatformDisplayEXT failed (" + last_error() + ")";
    return nullptr;
  }
  std::string init_error;
  if (!acquire_display(display, &init_error)) {
    *error = name + ": " + init_error;
    return nullptr;
  }
  auto fail = [&](const std::string& why) {
    *error = name + ": " + why;
    release_display(display);
    return nullptr;
  };
  const char* ext = eglQueryString(display, EGL_EXTENSIONS);
  if (!has_extension(ext, "EGL_KHR_surfaceless_context")) return fail("no EGL_KHR_surfaceless_context");
  if (!has_extension(ext, "EGL_KHR_create_context")) return fail("no EGL_KHR_create_context");
  if (!eglBindAPI(EGL_OPENGL_API)) return fail("eglBindAPI(EGL_OPENGL_API) failed (" + last_error() + ")");

  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has_extension(ext, "EGL_KHR_no_config_context")) {
    // Surface type 0: any config will do, since no surface is ever made from it.
    const EGLint attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLint found = 0;
    if (!eglChooseConfig(display, attribs, &config, 1, &found) || found < 1) {
      return fail("eglChooseConfig found no desktop-GL config (" + last_error() + ")");
    }
  }

  std::string tried;
  for (const auto& [major, minor] : {std::pair{4, 5}, std::pair{3, 3}}) {
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION_KHR,
                              major,
                              EGL_CONTEXT_MINOR_VERSION_KHR,
                              minor,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR,
                              EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs);
    if (context == EGL_NO_CONTEXT) {
      tried += (tried.empty() ? "" : ", ") + std::to_string(major) + "." + std::to_string(minor) + " core " +
               last_error();
      continue;
    }
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
      const std::string why = "eglMakeCurrent without a surface failed (" + last_error() + ")";
      eglDestroyContext(display, context);
      return fail(why);
    }
    return std::make_unique<EglContext>(display, context, name);
  }
  return fail("eglCreateContext failed (" + tried + ")");
}

}  // namespace

std::unique_ptr<Context> create_egl(std::string* error) {
  const ClientFunctions f = load_client_functions();
  if (!f.get_platform_display) {
    *error = std::string("egl: no EGL_EXT_platform_base in the client extensions, so no ") +
             "eglGetPlatformDisplayEXT (eglQueryString " + f.query_error + ")";
    return nullptr;
  }
  std::string device_note;
  EGLDeviceEXT device = find_hardware_device(f, &device_note);
  if (device != EGL_NO_DEVICE_EXT) {
    EGLDisplay display = f.get_platform_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
    std::string device_error;
    if (auto ctx = create_on_display(display, "egl (device)", &device_error)) return ctx;
    device_note = device_error;
  }
  EGLDisplay display = f.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  std::string surfaceless_error;
  if (auto ctx = create_on_display(display, "egl (surfaceless)", &surfaceless_error)) return ctx;
  *error = "egl: device platform skipped (" + device_note + "); " + surfaceless_error;
  return nullptr;
}

std::string describe_egl_devices() {
  const ClientFunctions f = load_client_functions();
  if (!f.query_devices || !f.query_device_string) return "no EGL_EXT_device_enumeration";
  EGLint count = 0;
  if (!f.query_devices(0, nullptr, &count) || count <= 0) return "no EGL devices";
  std::vector<EGLDeviceEXT> devices(count);
  f.query_devices(count, devices.data(), &count);
  std::string out;
  for (EGLint i = 0; i < count; ++i) {
    const char* ext = f.query_device_string(devices[i], EGL_EXTENSIONS);
    const char* drm = has_extension(ext, "EGL_EXT_device_drm")
                          ? f.query_device_string(devices[i], EGL_DRM_DEVICE_FILE_EXT)
                          : nullptr;
    eglGetError();
    out += (i ? "; " : "") + std::string("device ") + std::to_string(i) + ": " +
           (has_extension(ext, "EGL_MESA_device_software") ? "software" : "hardware") +
           (drm ? std::string(" ") + drm : std::string()) + " [" + (ext ? ext : "") + "]";
  }
  return out;
}

}  // namespace glskin::context
