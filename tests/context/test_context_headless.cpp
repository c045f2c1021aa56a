// Real contexts on every headless backend. GL is reached only through proc_loader(): the test
// binary links EGL and OSMesa together, where direct gl* calls would be the link-order trap.
#include <GL/glcorearb.h>  // types and enums only: GL_GLEXT_PROTOTYPES is not defined
#include <gtest/gtest.h>

#include <dirent.h>
#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "context/backends.hpp"
#include "context/context.hpp"

namespace glskin::context {
namespace {

struct Gl {
  PFNGLGETSTRINGPROC GetString = nullptr;
  PFNGLGETINTEGERVPROC GetIntegerv = nullptr;
  PFNGLGETFLOATVPROC GetFloatv = nullptr;
  PFNGLGETERRORPROC GetError = nullptr;
  PFNGLCLEARCOLORPROC ClearColor = nullptr;
  PFNGLCLEARPROC Clear = nullptr;
  PFNGLVIEWPORTPROC Viewport = nullptr;
  PFNGLREADPIXELSPROC ReadPixels = nullptr;
  PFNGLPIXELSTOREIPROC PixelStorei = nullptr;
  PFNGLGENFRAMEBUFFERSPROC GenFramebuffers = nullptr;
  PFNGLBINDFRAMEBUFFERPROC BindFramebuffer = nullptr;
  PFNGLDELETEFRAMEBUFFERSPROC DeleteFramebuffers = nullptr;
  PFNGLGENRENDERBUFFERSPROC GenRenderbuffers = nullptr;
  PFNGLBINDRENDERBUFFERPROC BindRenderbuffer = nullptr;
  PFNGLRENDERBUFFERSTORAGEPROC RenderbufferStorage = nullptr;
  PFNGLDELETERENDERBUFFERSPROC DeleteRenderbuffers = nullptr;
  PFNGLFRAMEBUFFERRENDERBUFFERPROC FramebufferRenderbuffer = nullptr;
  PFNGLCHECKFRAMEBUFFERSTATUSPROC CheckFramebufferStatus = nullptr;
};

template <typename F>
void load(ProcLoader loader, F& fn, const char* name) {
  fn = reinterpret_cast<F>(loader(name));
}

Gl load_gl(const Context& ctx) {
  Gl gl;
  const ProcLoader l = ctx.proc_loader();
  load(l, gl.GetString, "glGetString");
  load(l, gl.GetIntegerv, "glGetIntegerv");
  load(l, gl.GetFloatv, "glGetFloatv");
  load(l, gl.GetError, "glGetError");
  load(l, gl.ClearColor, "glClearColor");
  load(l, gl.Clear, "glClear");
  load(l, gl.Viewport, "glViewport");
  load(l, gl.ReadPixels, "glReadPixels");
  load(l, gl.PixelStorei, "glPixelStorei");
  load(l, gl.GenFramebuffers, "glGenFramebuffers");
  load(l, gl.BindFramebuffer, "glBindFramebuffer");
  load(l, gl.DeleteFramebuffers, "glDeleteFramebuffers");
  load(l, gl.GenRenderbuffers, "glGenRenderbuffers");
  load(l, gl.BindRenderbuffer, "glBindRenderbuffer");
  load(l, gl.RenderbufferStorage, "glRenderbufferStorage");
  load(l, gl.DeleteRenderbuffers, "glDeleteRenderbuffers");
  load(l, gl.FramebufferRenderbuffer, "glFramebufferRenderbuffer");
  load(l, gl.CheckFramebufferStatus, "glCheckFramebufferStatus");
  return gl;
}

std::string gl_string(const Gl& gl, GLenum name) {
  const GLubyte* s = gl.GetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

// True when EGL sees a real GPU: its contexts then need not be llvmpipe (OSMesa always is).
bool egl_has_hardware_device() {
  return describe_egl_devices().find(": hardware") != std::string::npos;
}

// Asserts a 3.3+ core context is current, on llvmpipe unless it may be a real GPU.
void expect_core_llvmpipe(const Gl& gl, bool may_be_gpu = false) {
  ASSERT_NE(gl.GetString, nullptr);
  const std::string version = gl_string(gl, GL_VERSION);
  const std::string renderer = gl_string(gl, GL_RENDERER);
  ASSERT_FALSE(version.empty()) << "glGetString(GL_VERSION) is NULL: the context is not current";
  GLint major = 0, minor = 0, profile = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  gl.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_GE(major * 10 + minor, 33) << version;
  EXPECT_NE(profile & GL_CONTEXT_CORE_PROFILE_BIT, 0) << "profile mask " << profile;
  EXPECT_NE(version.find("Core Profile"), std::string::npos) << version;
  if (!may_be_gpu) {
    EXPECT_NE(renderer.find("llvmpipe"), std::string::npos) << renderer;
  }
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Clears a w×h RGBA8 framebuffer object to `rgba` and returns every pixel read back.
std::vector<uint8_t> clear_fbo_and_read(const Gl& gl, int w, int h, std::array<float, 4> rgba) {
  GLuint fbo = 0, rbo = 0;
  gl.GenFramebuffers(1, &fbo);
  gl.GenRenderbuffers(1, &rbo);
  gl.BindRenderbuffer(GL_RENDERBUFFER, rbo);
  gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rbo);
  EXPECT_EQ(gl.CheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
  gl.Viewport(0, 0, w, h);
  gl.ClearColor(rgba[0], rgba[1], rgba[2], rgba[3]);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  std::vector<uint8_t> pixels(static_cast<size_t>(w) * h * 4, 0xEE);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.DeleteFramebuffers(1, &fbo);
  gl.DeleteRenderbuffers(1, &rbo);
  EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  return pixels;
}

// 0.2, 0.4, 0.6 are exactly 51/255, 102/255, 153/255: unorm conversion round(c × 255) is exact.
constexpr std::array<float, 4> kClear = {0.2f, 0.4f, 0.6f, 1.0f};
constexpr std::array<uint8_t, 4> kClearBytes = {51, 102, 153, 255};

void expect_all_pixels(const std::vector<uint8_t>& pixels, std::array<uint8_t, 4> want) {
  ASSERT_FALSE(pixels.empty());
  int wrong = 0;
  for (size_t i = 0; i < pixels.size(); i += 4) {
    for (int c = 0; c < 4; ++c) wrong += pixels[i + c] != want[c];
  }
  EXPECT_EQ(wrong, 0) << "first pixel " << int(pixels[0]) << "," << int(pixels[1]) << "," << int(pixels[2])
                      << "," << int(pixels[3]);
}

// Creates `backend`, checks it is a 3.3+ core llvmpipe context and clears an FBO to `colour`.
void check_backend(Backend backend, const std::string& expected_name_prefix,
                   std::array<float, 4> colour = kClear, std::array<uint8_t, 4> bytes = kClearBytes) {
  std::string error = "unset";
  auto ctx = create_headless(backend, &error);
  ASSERT_NE(ctx, nullptr) << error;
  EXPECT_EQ(error, "");
  EXPECT_EQ(ctx->backend_name().rfind(expected_name_prefix, 0), 0u) << ctx->backend_name();
  const Gl gl = load_gl(*ctx);
  expect_core_llvmpipe(gl, ctx->backend_name() != "osmesa" && egl_has_hardware_device());
  std::printf("%s: %s | %s\n", ctx->backend_name().c_str(), gl_string(gl, GL_VERSION).c_str(),
              gl_string(gl, GL_RENDERER).c_str());
  expect_all_pixels(clear_fbo_and_read(gl, 7, 5, colour), bytes);
}

TEST(ContextHeadless, ReportsEglDevices) {
  // What the device platform sees here; the decision between device and surfaceless follows it.
  const std::string devices = describe_egl_devices();
  std::printf("EGL devices: %s\n", devices.c_str());
  EXPECT_FALSE(devices.empty());
  std::string error;
  auto ctx = create_headless(Backend::Egl, &error);
  ASSERT_NE(ctx, nullptr) << error;
  EXPECT_EQ(ctx->backend_name(), egl_has_hardware_device() ? "egl (device)" : "egl (surfaceless)");
}

TEST(ContextHeadless, EglClearsAnFboToTheExactColour) {
  check_backend(Backend::Egl, "egl (");
}

TEST(ContextHeadless, OsMesaClearsAnFboToTheExactColour) {
  check_backend(Backend::OsMesa, "osmesa");
}

TEST(ContextHeadless, AutoPicksEgl) {
  check_backend(Backend::Auto, "egl (");
}

TEST(ContextHeadless, EglThenOsMesaThenEglInOneProcess) {
  check_backend(Backend::Egl, "egl (", {1.0f, 0.0f, 0.0f, 1.0f}, {255, 0, 0, 255});
  check_backend(Backend::OsMesa, "osmesa", {0.0f, 1.0f, 0.0f, 1.0f}, {0, 255, 0, 255});
  check_backend(Backend::Egl, "egl (", {0.0f, 0.0f, 1.0f, 0.0f}, {0, 0, 255, 0});
  check_backend(Backend::OsMesa, "osmesa", {0.2f, 0.4f, 0.6f, 0.2f}, {51, 102, 153, 51});
}

TEST(ContextHeadless, RepeatedCreateAndDestroyKeepsWorking) {
  for (int i = 0; i < 12; ++i) {
    const uint8_t v = static_cast<uint8_t>(i * 17);  // i × 17 / 255 is exact in unorm8
    const float f = v / 255.0f;
    check_backend(i % 2 ? Backend::OsMesa : Backend::Egl, i % 2 ? "osmesa" : "egl (", {f, f, f, 1.0f},
                  {v, v, v, 255});
  }
}

// Linux's view of the process: threads (llvmpipe starts rasterizer threads per screen) and open files.
int thread_count() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("Threads:", 0) == 0) return std::stoi(line.substr(8));
  }
  return -1;
}

int open_file_count() {
  int n = 0;
  DIR* dir = opendir("/proc/self/fd");
  if (!dir) return -1;
  while (readdir(dir)) ++n;
  closedir(dir);
  return n;
}

TEST(ContextHeadless, DestroyingEglReleasesItsThreadsAndFiles) {
  // Mesa's OSMesa keeps one screen (and its threads) for the whole process by design, so only
  // EGL, whose display glskin terminates, can be checked this way.
  const int threads_before = thread_count(), files_before = open_file_count();
  ASSERT_GT(threads_before, 0);
  for (int i = 0; i < 5; ++i) {
    std::string error;
    auto ctx = create_headless(Backend::Egl, &error);
    ASSERT_NE(ctx, nullptr) << error;
    expect_all_pixels(clear_fbo_and_read(load_gl(*ctx), 2, 2, kClear), kClearBytes);
  }
  EXPECT_EQ(thread_count(), threads_before);
  EXPECT_EQ(open_file_count(), files_before);
}

TEST(ContextHeadless, TwoLiveEglContextsShareTheDisplaySafely) {
  std::string error;
  auto first = create_headless(Backend::Egl, &error);
  ASSERT_NE(first, nullptr) << error;
  auto second = create_headless(Backend::Egl, &error);
  ASSERT_NE(second, nullptr) << error;
  // Destroying the second must not terminate the display under the first.
  second.reset();
  first->make_current();
  const Gl gl = load_gl(*first);
  expect_core_llvmpipe(gl, egl_has_hardware_device());
  expect_all_pixels(clear_fbo_and_read(gl, 3, 3, kClear), kClearBytes);
}

TEST(ContextHeadless, MakeCurrentSwitchesBetweenBackends) {
  std::string error;
  auto egl = create_headless(Backend::Egl, &error);
  ASSERT_NE(egl, nullptr) << error;
  auto osmesa = create_headless(Backend::OsMesa, &error);
  ASSERT_NE(osmesa, nullptr) << error;
  osmesa->make_current();
  expect_all_pixels(clear_fbo_and_read(load_gl(*osmesa), 2, 2, {0.0f, 1.0f, 1.0f, 1.0f}), {0, 255, 255, 255});
  egl->make_current();
  expect_all_pixels(clear_fbo_and_read(load_gl(*egl), 2, 2, {1.0f, 0.0f, 1.0f, 1.0f}), {255, 0, 255, 255});
}

float clear_red(const Gl& gl) {
  float rgba[4] = {-1, -1, -1, -1};
  gl.GetFloatv(GL_COLOR_CLEAR_VALUE, rgba);
  return rgba[0];
}

// Each context keeps its own state: after make_current, calls reach that context and no other,
// even across EGL (libglvnd's dispatch) and OSMesa (Mesa's own dispatch).
TEST(ContextHeadless, MakeCurrentReachesTheRightContextsState) {
  std::string error;
  auto egl = create_headless(Backend::Egl, &error);
  ASSERT_NE(egl, nullptr) << error;
  const Gl gl_egl = load_gl(*egl);
  gl_egl.ClearColor(0.25f, 0, 0, 0);
  auto osmesa = create_headless(Backend::OsMesa, &error);
  ASSERT_NE(osmesa, nullptr) << error;
  const Gl gl_osmesa = load_gl(*osmesa);
  gl_osmesa.ClearColor(0.5f, 0, 0, 0);
  EXPECT_EQ(clear_red(gl_osmesa), 0.5f);
  egl->make_current();
  EXPECT_EQ(clear_red(gl_egl), 0.25f);
  osmesa->make_current();
  EXPECT_EQ(clear_red(gl_osmesa), 0.5f);
  egl->make_current();
  EXPECT_EQ(clear_red(gl_egl), 0.25f);
  auto egl2 = create_headless(Backend::Egl, &error);
  ASSERT_NE(egl2, nullptr) << error;
  const Gl gl_egl2 = load_gl(*egl2);
  EXPECT_EQ(clear_red(gl_egl2), 0.0f);  // a fresh context's default clear colour
  egl->make_current();
  EXPECT_EQ(clear_red(gl_egl), 0.25f);
}

// Destroying a context that its own API still thinks is current must not take the GL dispatch
// away from the context that really is current.
TEST(ContextHeadless, DestroyingTheOtherBackendKeepsTheCurrentOneWorking) {
  std::string error;
  {
    auto egl = create_headless(Backend::Egl, &error);
    ASSERT_NE(egl, nullptr) << error;
    auto osmesa = create_headless(Backend::OsMesa, &error);
    ASSERT_NE(osmesa, nullptr) << error;
    egl->make_current();
    const Gl gl = load_gl(*egl);
    gl.ClearColor(0.25f, 0, 0, 0);
    osmesa.reset();
    EXPECT_EQ(clear_red(gl), 0.25f);
    expect_all_pixels(clear_fbo_and_read(gl, 2, 2, kClear), kClearBytes);
  }
  {
    auto osmesa = create_headless(Backend::OsMesa, &error);
    ASSERT_NE(osmesa, nullptr) << error;
    auto egl = create_headless(Backend::Egl, &error);
    ASSERT_NE(egl, nullptr) << error;
    osmesa->make_current();
    const Gl gl = load_gl(*osmesa);
    gl.ClearColor(0.5f, 0, 0, 0);
    egl.reset();
    EXPECT_EQ(clear_red(gl), 0.5f);
    expect_all_pixels(clear_fbo_and_read(gl, 2, 2, kClear), kClearBytes);
  }
}

}  // namespace
}  // namespace glskin::context
