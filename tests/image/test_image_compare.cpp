#include <gtest/gtest.h>

#include <cmath>

#include "image/compare.hpp"

namespace glskin::image {
namespace {

TEST(ImageCompare, IdenticalImages) {
  const Image a{2, 2, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16}};
  Metrics m;
  ASSERT_EQ(compare(a, a, 0, m), "");
  EXPECT_EQ(m.max_channel_diff, 0);
  EXPECT_EQ(m.mean_abs_diff, 0.0);
  EXPECT_TRUE(std::isinf(m.psnr_db) && m.psnr_db > 0);
  EXPECT_EQ(m.pixels_over, 0);
  EXPECT_EQ(m.fraction_over_threshold, 0.0);
  EXPECT_EQ(m.threshold, 0);
}

// Pixel 1 differs by (4, 0, 0, 10): Σ|d| = 14 over 8 samples → mean 1.75; Σd² = 116 → MSE 14.5,
// PSNR = 10·log10(65025 / 14.5) = 36.517123586329355 dB (computed separately).
TEST(ImageCompare, HandComputedMetrics) {
  const Image a{2, 1, {10, 20, 30, 255, 0, 0, 0, 255}};
  const Image b{2, 1, {10, 20, 30, 255, 4, 0, 0, 245}};
  Metrics m;
  ASSERT_EQ(compare(a, b, 5, m), "");
  EXPECT_EQ(m.max_channel_diff, 10);
  EXPECT_DOUBLE_EQ(m.mean_abs_diff, 1.75);
  EXPECT_NEAR(m.psnr_db, 36.517123586329355, 1e-12);
  EXPECT_EQ(m.threshold, 5);
  EXPECT_EQ(m.pixels_over, 1);
  EXPECT_DOUBLE_EQ(m.fraction_over_threshold, 0.5);
}

TEST(ImageCompare, ThresholdIsStrictlyGreater) {
  const Image a{2, 1, {10, 20, 30, 255, 0, 0, 0, 255}};
  const Image b{2, 1, {10, 20, 30, 255, 4, 0, 0, 245}};
  Metrics m;
  ASSERT_EQ(compare(a, b, 10, m), "");
  EXPECT_EQ(m.pixels_over, 0);
  EXPECT_EQ(m.fraction_over_threshold, 0.0);
  ASSERT_EQ(compare(a, b, 9, m), "");
  EXPECT_EQ(m.pixels_over, 1);
}

// Red fully off in every pixel: mean 255/4 = 63.75, MSE 255²/4 → PSNR = 10·log10(4) = 6.0206 dB.
TEST(ImageCompare, OneChannelFullyOff) {
  Image a{4, 4, std::vector<uint8_t>(64, 0)};
  Image b = a;
  for (size_t i = 0; i < b.rgba.size(); i += 4) b.rgba[i] = 255;
  Metrics m;
  ASSERT_EQ(compare(a, b, 254, m), "");
  EXPECT_EQ(m.max_channel_diff, 255);
  EXPECT_DOUBLE_EQ(m.mean_abs_diff, 63.75);
  EXPECT_NEAR(m.psnr_db, 6.020599913279624, 1e-12);
  EXPECT_EQ(m.pixels_over, 16);
  EXPECT_DOUBLE_EQ(m.fraction_over_threshold, 1.0);
}

TEST(ImageCompare, FractionCountsPixelsNotChannels) {
  // 4 pixels; pixel 0 differs in three channels, pixel 2 in one: 2 of 4 pixels over.
  Image a{4, 1, std::vector<uint8_t>(16, 100)};
  Image b = a;
  b.rgba[0] = 120;
  b.rgba[1] = 80;
  b.rgba[2] = 101;
  b.rgba[11] = 0;
  Metrics m;
  ASSERT_EQ(compare(a, b, 2, m), "");
  EXPECT_EQ(m.pixels_over, 2);
  EXPECT_DOUBLE_EQ(m.fraction_over_threshold, 0.5);
  EXPECT_EQ(m.max_channel_diff, 100);
  EXPECT_DOUBLE_EQ(m.mean_abs_diff, (20 + 20 + 1 + 100) / 16.0);
}

TEST(ImageCompare, SizeMismatchIsAnErrorAndLeavesOutAlone) {
  const Image a{2, 1, std::vector<uint8_t>(8, 0)};
  const Image b{1, 2, std::vector<uint8_t>(8, 0)};
  Metrics m;
  m.max_channel_diff = 77;
  const std::string error = compare(a, b, 0, m);
  EXPECT_NE(error.find("2x1"), std::string::npos) << error;
  EXPECT_NE(error.find("1x2"), std::string::npos) << error;
  EXPECT_EQ(m.max_channel_diff, 77);
}

TEST(ImageCompare, InconsistentPixelDataIsAnError) {
  const Image a{2, 2, std::vector<uint8_t>(16, 0)};
  const Image b{2, 2, std::vector<uint8_t>(12, 0)};
  Metrics m;
  EXPECT_NE(compare(a, b, 0, m), "");
  EXPECT_NE(compare(b, a, 0, m), "");
}

TEST(ImageDiff, AmplifiesClampsAndIsOpaque) {
  const Image a{2, 1, {10, 20, 30, 0, 200, 0, 50, 255}};
  const Image b{2, 1, {13, 20, 25, 255, 0, 40, 50, 0}};
  const Image d = diff_image(a, b, 8);
  ASSERT_EQ(d.width, 2);
  ASSERT_EQ(d.height, 1);
  // |Δ| × 8: 3→24, 0→0, 5→40; 200→255 (clamped), 40→255 (320 clamped), 0→0; alpha always 255.
  EXPECT_EQ(d.rgba, (std::vector<uint8_t>{24, 0, 40, 255, 255, 255, 0, 255}));
  const Image raw = diff_image(a, b, 1);
  EXPECT_EQ(raw.rgba, (std::vector<uint8_t>{3, 0, 5, 255, 200, 40, 0, 255}));
}

TEST(ImageDiff, SizeMismatchGivesAnEmptyImage) {
  const Image d = diff_image(Image{1, 1, {0, 0, 0, 0}}, Image{2, 1, std::vector<uint8_t>(8)});
  EXPECT_EQ(d.width, 0);
  EXPECT_EQ(d.height, 0);
  EXPECT_TRUE(d.rgba.empty());
}

}  // namespace
}  // namespace glskin::image
