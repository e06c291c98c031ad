// PNG decoding for map_server maps (declared in map_server_format.h), with libpng's classic API.
//
// libpng reports errors by longjmp. The functions that call setjmp below (pngReadInfo, pngReadRows)
// and the callbacks libpng calls hold only trivially destructible locals, so a longjmp never skips a
// C++ destructor; everything with a destructor (the pixel buffers, the png_struct guard) lives in
// parsePng, which calls them and turns a failure into a MapFormatError.
#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstring>
#include <sstream>
#include <vector>

#include "map_io_text.h"
#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/map_server_format.h"

namespace swarm_coverage {

namespace {

// Everything the C side shares with libpng through png_get_error_ptr / png_get_io_ptr. Plain data only.
struct PngContext {
  const unsigned char* data;
  std::size_t size;
  std::size_t pos;
  char message[256];
};

extern "C" void pngError(png_structp png, png_const_charp message) {
  PngContext* context = static_cast<PngContext*>(png_get_error_ptr(png));
  std::strncpy(context->message, message != nullptr ? message : "unknown libpng error", sizeof context->message - 1);
  context->message[sizeof context->message - 1] = '\0';
  png_longjmp(png, 1);
}

extern "C" void pngWarning(png_structp, png_const_charp) {}

extern "C" void pngRead(png_structp png, png_bytep out, png_size_t length) {
  PngContext* context = static_cast<PngContext*>(png_get_io_ptr(png));
  if (length > context->size - context->pos) png_error(png, "truncated PNG data");
  std::memcpy(out, context->data + context->pos, length);
  context->pos += length;
}

// Header and transformations; returns false after a libpng error (message in the context).
// Output: the size and number of 8-bit channels per pixel after the transformations, and the bits per
// pixel as stored in the file.
bool pngReadInfo(png_structp png, png_infop info, png_uint_32* width, png_uint_32* height, int* channels,
                 std::size_t* row_bytes, int* file_bits_per_pixel) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  const png_uint_32 w = png_get_image_width(png, info);
  const png_uint_32 h = png_get_image_height(png, info);
  const int color_type = png_get_color_type(png, info);
  const int bit_depth = png_get_bit_depth(png, info);
  *file_bits_per_pixel = bit_depth * png_get_channels(png, info);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (bit_depth == 16) png_set_strip_16(png);
  if (bit_depth < 8) png_set_packing(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  *width = w;
  *height = h;
  *channels = png_get_channels(png, info);
  *row_bytes = png_get_rowbytes(png, info);
  return true;
}

// Decodes all rows into the caller's buffers; returns false after a libpng error.
bool pngReadRows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

// Walks the chunk list (without libpng) and returns the total length of the IDAT chunks, the
// compressed pixel data. A chunk that claims more bytes than the file holds is refused here, because
// libpng allocates a chunk's claimed length before reading it.
std::size_t checkChunks(const std::string& bytes, const std::string& file) {
  std::size_t total = 0;
  std::size_t pos = 8;
  while (pos + 8 <= bytes.size()) {
    std::size_t length = 0;
    for (int k = 0; k < 4; ++k) length = (length << 8) | static_cast<unsigned char>(bytes[pos + k]);
    const bool idat = bytes.compare(pos + 4, 4, "IDAT") == 0;
    const bool iend = bytes.compare(pos + 4, 4, "IEND") == 0;
    if (length > bytes.size() - pos - 8) {
      std::ostringstream why;
      why << "truncated PNG: a chunk at byte " << pos << " claims " << length << " bytes, the file has "
          << bytes.size() - pos - 8 << " more";
      throw MapFormatError(file, 0, why.str());
    }
    if (idat) total += length;
    if (iend) break;
    pos += 12 + length;
  }
  return total;
}

// Frees the libpng structures however parsePng leaves.
class PngReadGuard {
 public:
  PngReadGuard(png_structp png, png_infop info) : png_(png), info_(info) {}
  ~PngReadGuard() { png_destroy_read_struct(&png_, info_ != nullptr ? &info_ : nullptr, nullptr); }
  PngReadGuard(const PngReadGuard&) = delete;
  PngReadGuard& operator=(const PngReadGuard&) = delete;

 private:
  png_structp png_;
  png_infop info_;
};

}  // namespace

GrayImage parsePng(const std::string& bytes, const std::string& file) {
  PngContext context{reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), 0, {0}};
  if (bytes.size() < 8 || png_sig_cmp(context.data, 0, 8) != 0) {
    throw MapFormatError(file, 0, "not a PNG image (bad signature)");
  }
  const std::size_t compressed = checkChunks(bytes, file);
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &context, pngError, pngWarning);
  if (png == nullptr) throw MapFormatError(file, 0, "cannot initialise libpng");
  png_infop info = png_create_info_struct(png);
  PngReadGuard guard(png, info);
  if (info == nullptr) throw MapFormatError(file, 0, "cannot initialise libpng");
  png_set_read_fn(png, &context, pngRead);
  // Bound what a hostile file can make libpng allocate: image sides and ancillary chunk sizes.
  png_set_user_limits(png, map_io_text::kMaxSide, map_io_text::kMaxSide);
  png_set_chunk_malloc_max(png, 8u << 20);

  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int channels = 0;
  std::size_t row_bytes = 0;
  int file_bits_per_pixel = 8;
  if (!pngReadInfo(png, info, &width, &height, &channels, &row_bytes, &file_bits_per_pixel)) {
    throw MapFormatError(file, 0, std::string("bad PNG: ") + context.message);
  }
  map_io_text::checkMapSize(height, width, file, 0);
  // Deflate expands at most ~1032:1, so a file whose IDAT chunks cannot hold the raw pixel data is
  // truncated; refusing it here keeps a tiny hostile file from making us allocate a huge image.
  const double raw_bytes = static_cast<double>(width) * height * file_bits_per_pixel / 8.0;
  if (raw_bytes > 1100.0 * static_cast<double>(compressed) + 4096.0) {
    throw MapFormatError(file, 0, "truncated PNG: too little compressed pixel data for the image size");
  }
  if (channels < 1 || channels > 4 || row_bytes != static_cast<std::size_t>(width) * channels) {
    throw MapFormatError(file, 0, "unsupported PNG pixel layout");
  }
  std::vector<png_byte> pixels(row_bytes * height);
  std::vector<png_bytep> rows(height);
  for (png_uint_32 r = 0; r < height; ++r) rows[r] = pixels.data() + r * row_bytes;
  if (!pngReadRows(png, info, rows.data())) {
    throw MapFormatError(file, 0, std::string("bad PNG: ") + context.message);
  }

  // Average of the colour channels; alpha (the 2nd of gray+alpha, the 4th of RGBA) is excluded.
  const int colour = channels == 2 || channels == 4 ? channels - 1 : channels;
  GrayImage image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.pixels.resize(static_cast<std::size_t>(width) * height);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    int sum = 0;
    for (int k = 0; k < colour; ++k) sum += pixels[i * channels + k];
    image.pixels[i] = static_cast<std::uint8_t>(sum / colour);
  }
  return image;
}

}  // namespace swarm_coverage
