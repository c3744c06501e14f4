#include "shadergrade/image.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <string>

namespace sg {
namespace {

namespace fs = std::filesystem;

class ImageFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sg_image_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Entries in the folder: a leftover temporary file would show up here.
  int entries() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++n;
    return n;
  }

  fs::path dir_;
};

// Every value a multiple of 1/levels, so an integer file can hold it exactly.
Image quantized_pattern(int w, int h, int levels) {
  Image im(w, h);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, levels);
  for (float& v : im.pixels) v = static_cast<float>(pick(rng)) / static_cast<float>(levels);
  return im;
}

TEST_F(ImageFiles, Png8RoundTripIsExact) {
  Image im = quantized_pattern(13, 7, 255);
  const fs::path file = dir_ / "a.png";
  Diagnostics d = write_image(im, file);
  ASSERT_TRUE(d.empty()) << d.to_string();
  auto back = read_image(file);
  ASSERT_TRUE(back.ok()) << back.diagnostics().to_string();
  EXPECT_EQ(back->width, 13);
  EXPECT_EQ(back->height, 7);
  EXPECT_EQ(back->pixels, im.pixels);
  EXPECT_EQ(entries(), 1);  // no temporary left behind
}

TEST_F(ImageFiles, Png16KeepsSixteenBits) {
  Image im = quantized_pattern(9, 5, 65535);
  const fs::path file = dir_ / "b.png";
  ASSERT_TRUE(write_image(im, file, 16).empty());
  auto back = read_image(file);
  ASSERT_TRUE(back.ok());
  ASSERT_EQ(back->pixels.size(), im.pixels.size());
  for (std::size_t i = 0; i < im.pixels.size(); ++i) {
    ASSERT_NEAR(back->pixels[i], im.pixels[i], 1e-6) << i;
  }
  // An 8-bit file could not have kept that: check the file really is 16-bit.
  auto in = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT16);
}

TEST_F(ImageFiles, ExrKeepsHalfFloatsUnclamped) {
  Image im(4, 2);
  const float values[] = {0.0f, 0.5f, 0.25f, 1.5f, -2.0f, 1024.0f, 0.125f, 3.0f};
  for (std::size_t i = 0; i < im.pixels.size(); ++i) im.pixels[i] = values[i % 8];
  im.pixels[5] = 0.1f;  // not representable in half: must come back close
  const fs::path file = dir_ / "c.exr";
  Diagnostics d = write_image(im, file);
  ASSERT_TRUE(d.empty()) << d.to_string();
  auto back = read_image(file);
  ASSERT_TRUE(back.ok()) << back.diagnostics().to_string();
  for (std::size_t i = 0; i < im.pixels.size(); ++i) {
    if (i == 5) {
      EXPECT_NEAR(back->pixels[i], 0.1f, 1e-4);
      EXPECT_NE(back->pixels[i], 0.1f);  // it went through half precision
    } else {
      EXPECT_EQ(back->pixels[i], im.pixels[i]) << i;
    }
  }
  auto in = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::HALF);
}

TEST_F(ImageFiles, IntegerFormatsClamp) {
  Image im(2, 1);
  im.pixels = {1.5f, -0.5f, 0.5f, 2.0f, std::nanf(""), 1.0f};
  const fs::path file = dir_ / "clamp.png";
  ASSERT_TRUE(write_image(im, file).empty());
  auto back = read_image(file);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->pixels[0], 1.0f);
  EXPECT_EQ(back->pixels[1], 0.0f);
  EXPECT_NEAR(back->pixels[2], 128.0f / 255.0f, 1e-6);
  EXPECT_EQ(back->pixels[3], 1.0f);
  EXPECT_EQ(back->pixels[4], 0.0f);  // NaN shows as black
}

TEST_F(ImageFiles, OverwritesAnExistingFile) {
  const fs::path file = dir_ / "same.png";
  ASSERT_TRUE(write_image(Image(3, 3, 0.0f), file).empty());
  ASSERT_TRUE(write_image(Image(2, 2, 1.0f), file).empty());
  auto back = read_image(file);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->width, 2);
  EXPECT_EQ(back->pixels[0], 1.0f);
  EXPECT_EQ(entries(), 1);
}

TEST_F(ImageFiles, MissingFileNamesThePath) {
  const fs::path file = dir_ / "does_not_exist.png";
  auto r = read_image(file);
  ASSERT_FALSE(r.ok());
  ASSERT_TRUE(r.diagnostics().has_errors());
  EXPECT_EQ(r.diagnostics().items()[0].file, file.string());
  EXPECT_NE(r.diagnostics().to_string().find("does_not_exist.png"), std::string::npos);
}

TEST_F(ImageFiles, GarbageFileIsADiagnosticNotACrash) {
  const fs::path file = dir_ / "garbage.png";
  {
    FILE* f = std::fopen(file.string().c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs("this is not a png", f);
    std::fclose(f);
  }
  auto r = read_image(file);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics().items()[0].file, file.string());
}

TEST_F(ImageFiles, WritingIntoAMissingFolderIsADiagnostic) {
  const fs::path file = dir_ / "no" / "such" / "folder" / "x.png";
  Diagnostics d = write_image(Image(2, 2, 0.5f), file);
  ASSERT_TRUE(d.has_errors());
  EXPECT_EQ(d.items()[0].file, file.string());
  EXPECT_FALSE(fs::exists(file));
}

TEST_F(ImageFiles, EmptyImageIsNotWritten) {
  const fs::path file = dir_ / "empty.png";
  EXPECT_TRUE(write_image(Image(), file).has_errors());
  EXPECT_EQ(entries(), 0);
}

// Writes a file with OpenImageIO directly, in a channel layout write_image never makes.
void write_raw(const fs::path& file, int w, int h, int channels, const std::vector<float>& data) {
  auto out = OIIO::ImageOutput::create(file.string());
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(w, h, channels, OIIO::TypeDesc::UINT8);
  if (channels == 4 || channels == 2) spec.alpha_channel = channels - 1;
  spec.attribute("oiio:UnassociatedAlpha", 1);  // store the colour as given
  ASSERT_TRUE(out->open(file.string(), spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, data.data()));
  ASSERT_TRUE(out->close());
}

TEST_F(ImageFiles, GreyIsExpandedToRgb) {
  const fs::path file = dir_ / "grey.png";
  write_raw(file, 3, 1, 1, {0.0f, 51.0f / 255.0f, 1.0f});
  auto r = read_image(file);
  ASSERT_TRUE(r.ok()) << r.diagnostics().to_string();
  ASSERT_EQ(r->width, 3);
  for (int x = 0; x < 3; ++x) {
    const float* p = r->pixel(x, 0);
    EXPECT_EQ(p[0], p[1]);
    EXPECT_EQ(p[1], p[2]);
  }
  EXPECT_NEAR(r->pixel(1, 0)[0], 0.2f, 1e-6);
  EXPECT_EQ(r->pixel(2, 0)[2], 1.0f);
}

TEST_F(ImageFiles, GreyAlphaIsGrey) {
  const fs::path file = dir_ / "grey_alpha.png";
  write_raw(file, 1, 1, 2, {102.0f / 255.0f, 0.0f});
  auto r = read_image(file);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->pixel(0, 0)[0], 0.4f, 1e-6);
  EXPECT_NEAR(r->pixel(0, 0)[2], 0.4f, 1e-6);
}

TEST_F(ImageFiles, AlphaIsDroppedAndColourIsAsStored) {
  const fs::path file = dir_ / "rgba.png";
  // Half-transparent: a reader that premultiplied would return half the colour.
  write_raw(file, 1, 1, 4, {204.0f / 255.0f, 102.0f / 255.0f, 1.0f, 128.0f / 255.0f});
  auto r = read_image(file);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->pixels.size(), 3u);
  EXPECT_NEAR(r->pixels[0], 0.8f, 1e-6);
  EXPECT_NEAR(r->pixels[1], 0.4f, 1e-6);
  EXPECT_NEAR(r->pixels[2], 1.0f, 1e-6);
}

// Writes a PNG with libpng directly, in layouts write_image never makes
// (palette, fewer than 8 bits, interlaced).
void write_png_raw(const fs::path& file, int w, int h, int depth, int type, int interlace,
                   const std::vector<png_byte>& rows, const std::vector<png_color>& palette = {}) {
  FILE* f = std::fopen(file.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, w, h, depth, type, interlace, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (!palette.empty()) png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  png_write_info(png, info);
  const std::size_t row_bytes = rows.size() / h;
  std::vector<png_bytep> pointers;
  for (int y = 0; y < h; ++y) pointers.push_back(const_cast<png_bytep>(&rows[y * row_bytes]));
  png_write_image(png, pointers.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

TEST_F(ImageFiles, PalettePngIsExpandedToItsColours) {
  const fs::path file = dir_ / "palette.png";
  write_png_raw(file, 2, 1, 8, PNG_COLOR_TYPE_PALETTE, PNG_INTERLACE_NONE, {1, 0},
                {{10, 20, 30}, {255, 128, 0}});
  auto r = read_image(file);
  ASSERT_TRUE(r.ok()) << r.diagnostics().to_string();
  EXPECT_EQ(r->pixel(0, 0)[0], 1.0f);
  EXPECT_EQ(r->pixel(0, 0)[1], 128.0f / 255.0f);
  EXPECT_EQ(r->pixel(1, 0)[2], 30.0f / 255.0f);
}

TEST_F(ImageFiles, OneBitGreyIsBlackAndWhite) {
  const fs::path file = dir_ / "bits.png";
  write_png_raw(file, 8, 1, 1, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, {0b10100000});
  auto r = read_image(file);
  ASSERT_TRUE(r.ok()) << r.diagnostics().to_string();
  EXPECT_EQ(r->pixel(0, 0)[1], 1.0f);
  EXPECT_EQ(r->pixel(1, 0)[1], 0.0f);
  EXPECT_EQ(r->pixel(2, 0)[1], 1.0f);
  EXPECT_EQ(r->pixel(7, 0)[1], 0.0f);
}

TEST_F(ImageFiles, InterlacedPngReadsAsStored) {
  const fs::path file = dir_ / "adam7.png";
  const int w = 9, h = 9;
  std::vector<png_byte> rows(w * h * 3);
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = static_cast<png_byte>(i * 7 % 256);
  write_png_raw(file, w, h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_ADAM7, rows);
  auto r = read_image(file);
  ASSERT_TRUE(r.ok()) << r.diagnostics().to_string();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(r->pixels[i], rows[i] / 255.0f) << i;
  }
}

TEST_F(ImageFiles, WrittenPngReadsTheSameInOpenImageIO) {
  Image im = quantized_pattern(6, 4, 65535);
  const fs::path file = dir_ / "shared.png";
  ASSERT_TRUE(write_image(im, file, 16).empty());
  auto in = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in);
  std::vector<std::uint16_t> ints(im.pixels.size());
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT16, ints.data()));
  for (std::size_t i = 0; i < ints.size(); ++i) {
    ASSERT_EQ(ints[i], static_cast<std::uint16_t>(std::lround(im.pixels[i] * 65535.0f))) << i;
  }
}

TEST_F(ImageFiles, TruncatedPngIsADiagnosticNotACrash) {
  const fs::path file = dir_ / "cut.png";
  ASSERT_TRUE(write_image(quantized_pattern(64, 64, 255), file).empty());
  fs::resize_file(file, fs::file_size(file) / 2);
  auto r = read_image(file);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics().items()[0].file, file.string());
  EXPECT_NE(r.diagnostics().to_string().find("cannot decode"), std::string::npos)
      << r.diagnostics().to_string();
}

// 68 bytes whose header promises 16384 x 16384 16-bit pixels (the
// fuzzer's regression case): refused before 4.5 GiB are claimed for them.
TEST(Png, AHugeHeaderIsRefusedBeforeAnyAllocation) {
  const fs::path file =
      fs::path(SHADERGRADE_SOURCE_DIR) / "tests/fuzz/regressions/image/huge-header-16384x16384.png";
  ASSERT_TRUE(fs::exists(file));
  auto r = read_image(file);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.diagnostics().to_string().find("image too large to load: 16384 x 16384 pixels"),
            std::string::npos)
      << r.diagnostics().to_string();
}

TEST_F(ImageFiles, OtherFormatsStillRead) {
  const fs::path file = dir_ / "other.tga";
  ASSERT_TRUE(write_image(quantized_pattern(5, 3, 255), file).empty());
  auto r = read_image(file);
  ASSERT_TRUE(r.ok()) << r.diagnostics().to_string();
  EXPECT_EQ(r->width, 5);
}

TEST(ImageHelpers, ClampToUnit) {
  Image im(2, 1);
  im.pixels = {-1.0f, 0.25f, 1.0f, 7.0f, std::nanf(""), 0.0f};
  clamp_to_unit(im);
  EXPECT_EQ(im.pixels, (FloatBuffer{0.0f, 0.25f, 1.0f, 1.0f, 0.0f, 0.0f}));
}

TEST(ImageHelpers, QuantizeTo8Bit) {
  Image im(2, 1);
  im.pixels = {0.5f, 0.1f, 1.0f, 0.0f, 1.2f, 0.0019f};
  quantize_to_8bit(im);
  EXPECT_EQ(im.pixels[0], 128.0f / 255.0f);  // 127.5 rounds up
  EXPECT_EQ(im.pixels[1], 26.0f / 255.0f);   // 25.5 rounds up
  EXPECT_EQ(im.pixels[2], 1.0f);
  EXPECT_EQ(im.pixels[3], 0.0f);
  EXPECT_EQ(im.pixels[4], 1.0f);
  EXPECT_EQ(im.pixels[5], 0.0f);  // 0.48 rounds down
  // Idempotent: quantised values are already multiples of 1/255.
  Image again = im;
  quantize_to_8bit(again);
  EXPECT_EQ(again.pixels, im.pixels);
}

TEST(ImageHelpers, QuantizeTo8BitRoundsLikeStdRound) {
  // Every level's midpoint and its float neighbours, the largest float below
  // 0.5 / 255 among them, and random values.
  std::vector<float> values;
  for (int k = 0; k < 256; ++k) {
    const float mid = (static_cast<float>(k) + 0.5f) / 255.0f;
    values.push_back(mid);
    values.push_back(std::nextafter(mid, 0.0f));
    values.push_back(std::nextafter(mid, 1.0f));
  }
  values.push_back(std::nextafter(0.5f, 0.0f) / 255.0f);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> any(-0.1f, 1.1f);
  for (int i = 0; i < 30000; ++i) values.push_back(any(rng));
  while (values.size() % 3 != 0) values.push_back(0.0f);
  Image im(static_cast<int>(values.size() / 3), 1);
  std::copy(values.begin(), values.end(), im.pixels.begin());
  quantize_to_8bit(im);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float clamped = std::min(std::max(values[i], 0.0f), 1.0f);
    ASSERT_EQ(im.pixels[i], std::round(clamped * 255.0f) / 255.0f) << values[i];
    // The level itself, as the render cache stores it.
    ASSERT_EQ(nearest_8bit_level(values[i]), std::lround(clamped * 255.0f)) << values[i];
  }
  EXPECT_EQ(nearest_8bit_level(std::nanf("")), 0);
}

TEST(ImageHelpers, QuantizeTo8BitTakesNaNAndInfinitiesToTheDisplayLevels) {
  // In every lane of the four-wide path and in the tail after it.
  const float nan = std::nanf(""), inf = std::numeric_limits<float>::infinity();
  const std::vector<float> specials = {nan, inf, -inf, -0.0f, 3e38f, -3e38f, 1e-45f};
  const std::vector<float> expected = {0.0f, 1.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f};
  for (std::size_t offset = 0; offset < 4; ++offset) {
    std::vector<float> values(offset, 0.5f);
    values.insert(values.end(), specials.begin(), specials.end());
    while (values.size() % 3 != 0) values.push_back(0.25f);
    Image im(static_cast<int>(values.size() / 3), 1);
    std::copy(values.begin(), values.end(), im.pixels.begin());
    quantize_to_8bit(im);
    for (std::size_t k = 0; k < specials.size(); ++k) {
      EXPECT_EQ(im.pixels[offset + k], expected[k]) << "value " << specials[k] << " at " << offset;
      EXPECT_FALSE(std::signbit(im.pixels[offset + k]));
    }
  }
}

TEST(ImageHelpers, SideBySidePlacesImagesWithGaps) {
  Image a(2, 3, 0.25f), b(1, 1, 0.75f);
  Image s = side_by_side({&a, &b}, 2, 1.0f);
  ASSERT_EQ(s.width, 2 + 2 + 1);
  ASSERT_EQ(s.height, 3);
  EXPECT_EQ(s.pixel(0, 0)[0], 0.25f);
  EXPECT_EQ(s.pixel(1, 2)[2], 0.25f);
  EXPECT_EQ(s.pixel(2, 0)[0], 1.0f);   // gap
  EXPECT_EQ(s.pixel(3, 1)[1], 1.0f);   // gap
  EXPECT_EQ(s.pixel(4, 0)[0], 0.75f);  // b, top-aligned
  EXPECT_EQ(s.pixel(4, 1)[0], 1.0f);   // below b: background
  EXPECT_EQ(s.pixel(4, 2)[0], 1.0f);
}

TEST(ImageHelpers, SideBySideOfNothingIsEmpty) {
  EXPECT_TRUE(side_by_side({}).empty());
  Image one(3, 2, 0.5f);
  Image s = side_by_side({&one});
  EXPECT_EQ(s.width, 3);
  EXPECT_EQ(s.pixels, one.pixels);
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

TEST(LargeBuffers, SmallAndLargeAllocationsRoundTrip) {
  FloatBuffer small(16, 1.0f);
  FloatBuffer large(512 * 512 * 3, 2.0f);  // 3 MiB: the huge-page path
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(large.data()) % (2u << 20), 0u);
  large.resize(large.size() * 2, 3.0f);  // reallocates across the same path
  EXPECT_EQ(large.front(), 2.0f);
  EXPECT_EQ(large.back(), 3.0f);
  EXPECT_EQ(small.back(), 1.0f);
}

}  // namespace
}  // namespace sg
