#include "swarm_coverage/sim/png_image.h"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <stdexcept>

#include "swarm_coverage/core/atomic_file.h"

namespace swarm_coverage {

namespace {

// libpng reports errors by longjmp. Everything between setjmp and a possible longjmp below is C-style:
// only PODs are in scope, so no C++ destructor is ever skipped. The encoded bytes go to a std::string
// owned by the caller of encodeRgbPng, outside the jump range.

struct PngSink {
  std::string* bytes;
};

struct PngErrorState {
  char message[256];
};

void appendToSink(png_structp png, png_bytep data, png_size_t length) {
  PngSink* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  bool appended = true;
  try {
    sink->bytes->append(reinterpret_cast<const char*>(data), length);
  } catch (...) {
    appended = false;
  }
  // Outside the catch block: png_error longjmps, which must not leave a handler.
  if (!appended) png_error(png, "out of memory while encoding");
}

void flushSink(png_structp /*png*/) {}

void onPngError(png_structp png, png_const_charp message) {
  PngErrorState* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::strncpy(state->message, message != nullptr ? message : "unknown libpng error", sizeof(state->message) - 1);
  state->message[sizeof(state->message) - 1] = '\0';
  png_longjmp(png, 1);
}

void onPngWarning(png_structp /*png*/, png_const_charp /*message*/) {}

/// Encodes width x height RGB rows (top first) into `sink`. Returns false with `error` filled on failure.
bool encodeRgbPng(const unsigned char* rgb, int width, int height, PngSink* sink, PngErrorState* error) {
  error->message[0] = '\0';
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, onPngError, onPngWarning);
  if (png == nullptr) {
    std::strncpy(error->message, "cannot create the libpng write structure", sizeof(error->message) - 1);
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    std::strncpy(error->message, "cannot create the libpng info structure", sizeof(error->message) - 1);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, sink, appendToSink, flushSink);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // Rendered pictures are mostly flat colour: fast compression loses little here.
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  const png_size_t row_bytes = static_cast<png_size_t>(width) * 3;
  for (int y = 0; y < height; ++y) {
    png_write_row(png, const_cast<png_bytep>(rgb + static_cast<png_size_t>(y) * row_bytes));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::string encodePng(const RgbImage& image) {
  if (image.empty()) {
    throw std::invalid_argument("encodePng: empty " + std::to_string(image.width()) + "x" +
                                std::to_string(image.height()) + " image");
  }
  std::string bytes;
  bytes.reserve(image.data().size() / 8 + 1024);
  PngSink sink{&bytes};
  PngErrorState error;
  if (!encodeRgbPng(image.data().data(), image.width(), image.height(), &sink, &error)) {
    throw std::runtime_error(std::string("PNG encoding failed: ") + error.message);
  }
  return bytes;
}

bool writePng(const std::string& path, const RgbImage& image, std::string* error) {
  std::string bytes;
  try {
    bytes = encodePng(image);
  } catch (const std::exception& e) {
    if (error != nullptr) *error = path + ": " + e.what();
    return false;
  }
  try {
    writeFileAtomically(path, bytes);  // its message names the file
  } catch (const std::exception& e) {
    if (error != nullptr) *error = e.what();
    return false;
  }
  return true;
}

}  // namespace swarm_coverage
