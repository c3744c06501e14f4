// The render cache's file format: what is written is read back exactly.
#include "image_cache.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace sg::cache {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("sg-image-cache-" + std::to_string(::getpid()) + "-" + name);
}

// Every 8-bit level, at odd sizes, so that the widening in place meets each
// byte at each offset of the buffer.
TEST(ImageCache, BytesComeBackAsTheLevelsTheyHold) {
  for (const auto& [w, h] : {std::pair{1, 1}, std::pair{7, 3}, std::pair{512, 512}}) {
    Image image(w, h);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
      image.pixels[i] = static_cast<float>((i * 37 + i / 7) % 256) / 255.0f;
    const fs::path file = scratch("bytes.img");
    ASSERT_TRUE(write_cached_image(image, file, CacheFormat::bytes));
    auto read = read_cached_image(file);
    ASSERT_TRUE(read.has_value());
    EXPECT_EQ(read->width, w);
    EXPECT_EQ(read->height, h);
    EXPECT_EQ(read->pixels, image.pixels) << w << "x" << h;
    fs::remove(file);
  }
}

TEST(ImageCache, FloatsComeBackExactlyAndATruncatedFileIsAMiss) {
  Image image(5, 4);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = 0.1f * static_cast<float>(i) - 0.7f;
  const fs::path file = scratch("floats.img");
  ASSERT_TRUE(write_cached_image(image, file, CacheFormat::floats));
  auto read = read_cached_image(file);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->pixels, image.pixels);

  Image bytes(64, 64, 0.5f);
  ASSERT_TRUE(write_cached_image(bytes, file, CacheFormat::bytes));
  fs::resize_file(file, fs::file_size(file) - 1);
  EXPECT_FALSE(read_cached_image(file).has_value());
  fs::remove(file);
}

}  // namespace
}  // namespace sg::cache
