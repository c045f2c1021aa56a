// With no EGL vendor at all, Backend::Egl fails with a one-line reason and Backend::Auto falls
// back to OSMesa. libglvnd reads __EGL_VENDOR_LIBRARY_FILENAMES when it first loads vendors, so
// main() sets it before any EGL call; this is a binary of its own for that reason.
#include <GL/glcorearb.h>  // types and enums only
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "context/context.hpp"

namespace glskin::context {
namespace {

TEST(ContextFallback, EglWithoutVendorFailsWithOneLineReason) {
  std::string error;
  auto ctx = create_headless(Backend::Egl, &error);
  EXPECT_EQ(ctx, nullptr);
  EXPECT_EQ(error.rfind("egl: ", 0), 0u) << error;
  EXPECT_NE(error.find("EGL_EXT_platform_base"), std::string::npos) << error;
  EXPECT_NE(error.find("EGL_"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

TEST(ContextFallback, NullErrorPointerIsAllowed) {
  EXPECT_EQ(create_headless(Backend::Egl, nullptr), nullptr);
}

TEST(ContextFallback, AutoFallsBackToOsMesa) {
  std::string error = "unset";
  auto ctx = create_headless(Backend::Auto, &error);
  ASSERT_NE(ctx, nullptr) << error;
  EXPECT_EQ(error, "");
  EXPECT_EQ(ctx->backend_name(), "osmesa");
  auto get_string = reinterpret_cast<PFNGLGETSTRINGPROC>(ctx->proc_loader()("glGetString"));
  const GLubyte* renderer = get_string(GL_RENDERER);
  ASSERT_NE(renderer, nullptr);
  EXPECT_NE(std::string(reinterpret_cast<const char*>(renderer)).find("llvmpipe"), std::string::npos);
}

}  // namespace
}  // namespace glskin::context

int main(int argc, char** argv) {
  setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/glskin-no-vendor.json", 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
