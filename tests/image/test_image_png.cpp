#include <gtest/gtest.h>
#include <stb_image_write.h>

#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <string>

#include "image/png_io.hpp"

namespace glskin::image {
namespace {

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "glskin_image_" + std::to_string(getpid()) + "_" + name;
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// Every byte value in every channel, alpha included: a lossy or premultiplying path would show.
Image pattern(int w, int h) {
  Image img{w, h, std::vector<uint8_t>(size_t(w) * h * 4)};
  for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = uint8_t((i * 37 + i / 7) % 256);
  return img;
}

TEST(ImagePng, RoundTripIsByteExact) {
  const Image img = pattern(37, 23);
  const std::string path = temp_path("roundtrip.png");
  ASSERT_EQ(write_png(path, img), "");
  Image back;
  ASSERT_EQ(read_png(path, back), "");
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.rgba, img.rgba);
  std::remove(path.c_str());
}

TEST(ImagePng, FileStartsWithThePngSignature) {
  const std::string path = temp_path("signature.png");
  ASSERT_EQ(write_png(path, pattern(2, 2)), "");
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  in.read(head, 8);
  EXPECT_EQ(std::string(head, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::remove(path.c_str());
}

TEST(ImagePng, GreyPngIsExpandedToRgba) {
  const std::string path = temp_path("grey.png");
  const uint8_t grey[6] = {0, 50, 100, 150, 200, 255};
  ASSERT_NE(stbi_write_png(path.c_str(), 3, 2, 1, grey, 3), 0);
  Image img;
  ASSERT_EQ(read_png(path, img), "");
  ASSERT_EQ(img.width, 3);
  ASSERT_EQ(img.height, 2);
  ASSERT_EQ(img.rgba.size(), 24u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(img.rgba[i * 4 + 0], grey[i]);
    EXPECT_EQ(img.rgba[i * 4 + 1], grey[i]);
    EXPECT_EQ(img.rgba[i * 4 + 2], grey[i]);
    EXPECT_EQ(img.rgba[i * 4 + 3], 255);
  }
  std::remove(path.c_str());
}

TEST(ImagePng, ReadsOtherStbFormats) {
  const std::string path = temp_path("rgb.bmp");
  const uint8_t rgb[6] = {255, 0, 0, 0, 0, 255};  // red, blue
  ASSERT_NE(stbi_write_bmp(path.c_str(), 2, 1, 3, rgb), 0);
  Image img;
  ASSERT_EQ(read_png(path, img), "");
  EXPECT_EQ(img.rgba, (std::vector<uint8_t>{255, 0, 0, 255, 0, 0, 255, 255}));
  std::remove(path.c_str());
}

TEST(ImagePng, MissingFileIsAnErrorNamingThePath) {
  const std::string path = temp_path("does_not_exist.png");
  Image img{1, 1, {1, 2, 3, 4}};
  const std::string error = read_png(path, img);
  EXPECT_NE(error, "");
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_EQ(img.width, 1);  // untouched
  EXPECT_EQ(img.rgba, (std::vector<uint8_t>{1, 2, 3, 4}));
}

TEST(ImagePng, NonImageFileIsAnError) {
  const std::string path = temp_path("not_an_image.png");
  write_bytes(path, "this is plain text, not a PNG\n");
  Image img;
  const std::string error = read_png(path, img);
  EXPECT_NE(error, "");
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_EQ(img.width, 0);
  std::remove(path.c_str());
}

TEST(ImagePng, TruncatedPngIsAnError) {
  const std::string path = temp_path("truncated.png");
  ASSERT_EQ(write_png(path, pattern(16, 16)), "");
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GT(bytes.size(), 40u);
  write_bytes(path, bytes.substr(0, 40));  // signature, IHDR and a few bytes: no image data
  Image img;
  EXPECT_NE(read_png(path, img), "");
  std::remove(path.c_str());
}

TEST(ImagePng, EmptyFileIsAnError) {
  const std::string path = temp_path("empty.png");
  write_bytes(path, "");
  Image img;
  EXPECT_NE(read_png(path, img), "");
  std::remove(path.c_str());
}

TEST(ImagePng, WriteErrors) {
  const std::string no_dir = write_png("/nonexistent-dir/glskin/out.png", pattern(2, 2));
  EXPECT_NE(no_dir.find("/nonexistent-dir/glskin/out.png"), std::string::npos) << no_dir;
  EXPECT_NE(no_dir.find("No such file or directory"), std::string::npos) << no_dir;
  Image short_data{2, 2, std::vector<uint8_t>(15)};
  const std::string path = temp_path("never.png");
  const std::string error = write_png(path, short_data);
  EXPECT_NE(error, "");
  EXPECT_NE(error.find("15 bytes"), std::string::npos) << error;
  EXPECT_NE(write_png(path, Image{}), "");
  EXPECT_NE(write_png(path, Image{-1, 2, {}}), "");
  EXPECT_FALSE(std::ifstream(path).good());
}

}  // namespace
}  // namespace glskin::image
