#include <gtest/gtest.h>

#include "context/context.hpp"

namespace glskin::context {
namespace {

TEST(ParseBackend, AcceptsTheThreeNames) {
  Backend b = Backend::OsMesa;
  ASSERT_TRUE(parse_backend("auto", b));
  EXPECT_EQ(b, Backend::Auto);
  ASSERT_TRUE(parse_backend("egl", b));
  EXPECT_EQ(b, Backend::Egl);
  ASSERT_TRUE(parse_backend("osmesa", b));
  EXPECT_EQ(b, Backend::OsMesa);
}

TEST(ParseBackend, RejectsOtherTextAndLeavesOutAlone) {
  for (const char* text : {"", "EGL", "OSMesa", "glfw", "egl ", " auto", "osmesa2", "e"}) {
    Backend b = Backend::Egl;
    EXPECT_FALSE(parse_backend(text, b)) << "'" << text << "'";
    EXPECT_EQ(b, Backend::Egl) << "'" << text << "'";
  }
}

}  // namespace
}  // namespace glskin::context
