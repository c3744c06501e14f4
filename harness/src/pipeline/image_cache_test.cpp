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

// The levels of a bytes file are the image read_cached_image makes of it,
// level by level; a file of floats, a short one or none has no levels.
TEST(ImageCache, CachedLevelsAreTheImagesValuesAndOnlyBytesFilesHaveThem) {
  Image image(9, 5);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = static_cast<float>((i * 53) % 256) / 255.0f;
  const fs::path file = scratch("levels.img");
  ASSERT_TRUE(write_cached_image(image, file, CacheFormat::bytes));
  CachedLevels levels;
  levels.bytes = "left over from the last read";
  ASSERT_TRUE(read_cached_levels(file, levels));
  EXPECT_EQ(levels.width, 9);
  EXPECT_EQ(levels.height, 5);
  auto read = read_cached_image(file);
  ASSERT_TRUE(read.has_value());
  ASSERT_EQ(levels.bytes.size(), read->pixels.size());
  for (std::size_t i = 0; i < levels.bytes.size(); ++i)
    ASSERT_EQ(level_values()[static_cast<unsigned char>(levels.bytes[i])], read->pixels[i]) << i;

  fs::resize_file(file, fs::file_size(file) - 1);
  EXPECT_FALSE(read_cached_levels(file, levels));
  ASSERT_TRUE(write_cached_image(image, file, CacheFormat::floats));
  EXPECT_FALSE(read_cached_levels(file, levels));
  fs::remove(file);
  EXPECT_FALSE(read_cached_levels(file, levels));
}

}  // namespace
}  // namespace sg::cache
