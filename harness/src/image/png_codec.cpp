// libpng reports errors through a callback that must not return; it jumps
// back to the setjmp in the function that called libpng. Everything with a
// destructor in these functions is made before the setjmp, so the jump
// skips no destructor (it only leaves libpng's own C frames).
#include "png_codec.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace sg::png {

namespace fs = std::filesystem;

namespace {

constexpr png_uint_32 kMaxSide = 16384;  // larger than any texture a course uses
// Both sides at kMaxSide would be 3 GiB of floats, claimed by a header of a
// few bytes before any pixel is decoded. As many pixels as the largest scene
// a sheet may render (8192 x 8192) is the limit instead.
constexpr std::uint64_t kMaxPixels = std::uint64_t{8192} * 8192;

struct ErrorSink {
  char message[256] = "unknown error";
};

void on_error(png_structp png, png_const_charp text) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", text ? text : "unknown error");
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

class File {
 public:
  File(const fs::path& path, const char* mode) : f_(std::fopen(path.c_str(), mode)) {}
  ~File() {
    if (f_) std::fclose(f_);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  std::FILE* get() const { return f_; }
  // Closes now, to learn whether the data reached the file.
  bool close() {
    const bool ok = f_ && std::fclose(f_) == 0;
    f_ = nullptr;
    return ok;
  }

 private:
  std::FILE* f_;
};

}  // namespace

bool is_png_file(const fs::path& path) {
  File f(path, "rb");
  png_byte signature[8];
  return f.get() && std::fread(signature, 1, sizeof signature, f.get()) == sizeof signature &&
         png_sig_cmp(signature, 0, sizeof signature) == 0;
}

Result<Image> read(const fs::path& path) {
  const std::string name = path.string();
  File file(path, "rb");
  if (!file.get())
    return single_error(name, 0, "cannot open image: " + std::string(strerror(errno)));
  png_byte signature[8];
  if (std::fread(signature, 1, sizeof signature, file.get()) != sizeof signature ||
      png_sig_cmp(signature, 0, sizeof signature) != 0) {
    return single_error(name, 0, "not a PNG file");
  }
  ErrorSink sink;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return single_error(name, 0, "cannot read image: out of memory");
  }
  Image image;
  std::vector<png_byte> rows;
  std::vector<png_bytep> row_pointers;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return single_error(name, 0, std::string("cannot decode image: ") + sink.message);
  }
  png_init_io(png, file.get());
  png_set_sig_bytes(png, sizeof signature);
  png_set_user_limits(png, kMaxSide, kMaxSide);
#if defined(PNG_IGNORE_ADLER32)
  // zlib's Adler-32 of the image data is not computed: every chunk's CRC,
  // which libpng still checks, covers the same bytes, and the sum took a
  // tenth of a 16-bit reference's decoding.
  png_set_option(png, PNG_IGNORE_ADLER32, PNG_OPTION_ON);
#endif
  png_read_info(png, info);

  const int depth = png_get_bit_depth(png, info);
  const int type = png_get_color_type(png, info);
  // Every file becomes 8- or 16-bit RGB without alpha.
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (type & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png);
  if (!(type & PNG_COLOR_MASK_COLOR)) png_set_gray_to_rgb(png);
  const bool interlaced = png_set_interlace_handling(png) > 1;
  png_read_update_info(png, info);

  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  const int out_depth = png_get_bit_depth(png, info);
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  if (png_get_channels(png, info) != 3 || row_bytes != width * 3u * (out_depth / 8u)) {
    png_destroy_read_struct(&png, &info, nullptr);
    return single_error(name, 0, "cannot decode image: unexpected pixel layout");
  }
  if (std::uint64_t{width} * height > kMaxPixels) {
    png_destroy_read_struct(&png, &info, nullptr);
    return single_error(name, 0,
                        "image too large to load: " + std::to_string(width) + " x " +
                            std::to_string(height) + " pixels, more than " +
                            std::to_string(kMaxPixels) + " in all");
  }
  // The floats are written row by row as the file decodes, and left
  // unwritten until then: a header that promises more pixels than the file
  // holds costs only the rows it does hold. An interlaced file's passes
  // each cover the whole image, so it is decoded whole first.
  const std::size_t buffered_rows = interlaced ? height : 1;
  try {
    image = Image(static_cast<int>(width), static_cast<int>(height), Image::Unfilled{});
    rows.resize(row_bytes * buffered_rows);
    row_pointers.resize(buffered_rows);
  } catch (const std::bad_alloc&) {
    png_destroy_read_struct(&png, &info, nullptr);
    return single_error(name, 0, "image too large to load");
  }
  const std::size_t row_samples = std::size_t{width} * 3;
  auto widen_row = [&](const png_byte* src, png_uint_32 y) {
    float* dst = image.pixel(0, static_cast<int>(y));
    if (out_depth == 16) {
      for (std::size_t i = 0; i < row_samples; ++i) {  // PNG stores 16-bit samples big-endian
        dst[i] = static_cast<float>((src[2 * i] << 8) | src[2 * i + 1]) / 65535.0f;
      }
    } else {
      for (std::size_t i = 0; i < row_samples; ++i) dst[i] = src[i] / 255.0f;
    }
  };
  if (interlaced) {
    for (png_uint_32 y = 0; y < height; ++y) row_pointers[y] = rows.data() + y * row_bytes;
    png_read_image(png, row_pointers.data());
    for (png_uint_32 y = 0; y < height; ++y) widen_row(row_pointers[y], y);
  } else {
    for (png_uint_32 y = 0; y < height; ++y) {
      png_read_row(png, rows.data(), nullptr);
      widen_row(rows.data(), y);
    }
  }
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

std::string write(const Image& image, const fs::path& path, int bits) {
  const int bytes_per_sample = bits == 16 ? 2 : 1;
  File file(path, "wb");
  if (!file.get()) {
    return "cannot create image file: " + std::string(strerror(errno));
  }
  ErrorSink sink;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return "cannot write image: out of memory";
  }
  const std::size_t row_samples = static_cast<std::size_t>(image.width) * 3;
  std::vector<png_byte> row(row_samples * bytes_per_sample);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return std::string("cannot write image: ") + sink.message;
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), bits == 16 ? 16 : 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // zlib's fastest level: diff images are written for every failing scene of
  // every run, and the default level takes several times longer for files
  // only about a fifth smaller. One row filter, "up", rather than libpng's
  // choice among all five for every row: that choice took more time than
  // the compression, for files 3% smaller on renders and heat maps.
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    const float* src = image.pixel(0, y);
    if (bytes_per_sample == 2) {
      for (std::size_t i = 0; i < row_samples; ++i) {
        const auto v = static_cast<unsigned>(display_value(src[i]) * 65535.0f + 0.5f);
        row[2 * i] = static_cast<png_byte>(v >> 8);
        row[2 * i + 1] = static_cast<png_byte>(v & 0xff);
      }
    } else {
      for (std::size_t i = 0; i < row_samples; ++i) {
        row[i] = static_cast<png_byte>(display_value(src[i]) * 255.0f + 0.5f);
      }
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (!file.close()) return "cannot write image: the disk refused the data";
  return {};  // no reason: written
}

}  // namespace sg::png
