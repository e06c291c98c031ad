#include "swarm_coverage/core/map_server_format.h"

#include <cctype>
#include <cmath>
#include <map>
#include <sstream>

#include "map_io_text.h"
#include "swarm_coverage/core/flat_yaml.h"
#include "swarm_coverage/core/map_io.h"

namespace swarm_coverage {

using map_io_text::Line;
using map_io_text::quote;

namespace {

// ---------------------------------------------------------------------------------------------
// Typed access to the map_server keys.

const YamlValue& required(const std::map<std::string, YamlValue>& values, const std::string& key,
                          const std::string& file) {
  const auto it = values.find(key);
  if (it == values.end()) {
    throw MapFormatError(file, 0,
                         "missing required key '" + key +
                             "' (map_server YAML needs image, resolution, "
                             "origin, occupied_thresh, free_thresh)");
  }
  return it->second;
}

const std::string& scalarOf(const YamlValue& value, const std::string& key, const std::string& file) {
  if (value.is_list || value.items.size() != 1) {
    throw MapFormatError(file, value.line, "key '" + key + "' must be a single value, not a list");
  }
  return value.items[0];
}

double realOf(const std::string& text, const std::string& key, const std::string& file, int line) {
  double result = 0.0;
  if (!map_io_text::parseReal(text, &result)) {
    throw MapFormatError(file, line, "bad number " + quote(text) + " for key '" + key + "'");
  }
  return result;
}

double threshold(const std::map<std::string, YamlValue>& values, const std::string& key, const std::string& file) {
  const YamlValue& value = required(values, key, file);
  const double t = realOf(scalarOf(value, key, file), key, file, value.line);
  if (t < 0.0 || t > 1.0) {
    throw MapFormatError(file, value.line, key + " " + map_io_text::formatReal(t) + " is outside [0, 1]");
  }
  return t;
}

// ---------------------------------------------------------------------------------------------
// PGM

// Reads PGM header fields (whitespace, # comments) while counting lines.
class PgmHeaderReader {
 public:
  PgmHeaderReader(const std::string& bytes, const std::string& file) : bytes_(bytes), file_(file) {}

  // Reads the next unsigned decimal number; `what` names it in errors.
  long long number(const char* what) {
    skipSpaceAndComments();
    if (pos_ >= bytes_.size()) throw MapFormatError(file_, line_, std::string("truncated PGM header: missing ") + what);
    const int line = line_;
    long long value = 0;
    std::size_t digits = 0;
    while (pos_ < bytes_.size() && bytes_[pos_] >= '0' && bytes_[pos_] <= '9') {
      if (value < 1000000000LL) value = value * 10 + (bytes_[pos_] - '0');
      ++pos_;
      ++digits;
    }
    if (digits == 0 || (pos_ < bytes_.size() && !isSpace(bytes_[pos_]) && bytes_[pos_] != '#')) {
      std::size_t end = pos_;
      while (end < bytes_.size() && !isSpace(bytes_[end])) ++end;
      const std::size_t begin = pos_ - digits;
      throw MapFormatError(file_, line,
                           std::string("bad PGM ") + what + " " + quote(bytes_.substr(begin, end - begin)));
    }
    last_line_ = line;
    return value;
  }

  // Consumes the single whitespace byte that separates the header from P5 pixel data.
  void endHeader() {
    if (pos_ >= bytes_.size()) throw MapFormatError(file_, line_, "truncated PGM: no pixel data");
    if (bytes_[pos_] == '\n') ++line_;
    ++pos_;
  }

  std::size_t position() const { return pos_; }
  int line() const { return line_; }
  int lastLine() const { return last_line_; }

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }
  void skipSpaceAndComments() {
    while (pos_ < bytes_.size()) {
      const char c = bytes_[pos_];
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
      } else if (isSpace(c)) {
        if (c == '\n') ++line_;
        ++pos_;
      } else {
        return;
      }
    }
  }

  const std::string& bytes_;
  const std::string& file_;
  std::size_t pos_ = 2;
  int line_ = 1;
  int last_line_ = 1;
};

std::uint8_t scaleTo255(long long value, long long maxval) {
  return static_cast<std::uint8_t>((value * 255 + maxval / 2) / maxval);
}

}  // namespace

MapServerMetadata parseMapServerYaml(const std::string& text, const std::string& file) {
  std::map<std::string, YamlValue> values;
  try {
    values = parseYamlMapping(text, file);
  } catch (const FileFormatError& e) {
    throw MapFormatError(e.file(), e.line(), e.reason());
  }
  MapServerMetadata m;

  const YamlValue& image = required(values, "image", file);
  m.image = scalarOf(image, "image", file);
  m.image_line = image.line;
  if (m.image.empty()) throw MapFormatError(file, image.line, "empty image path");

  const YamlValue& resolution = required(values, "resolution", file);
  m.resolution = realOf(scalarOf(resolution, "resolution", file), "resolution", file, resolution.line);
  if (!(m.resolution > 0.0)) {
    throw MapFormatError(file, resolution.line, "resolution must be > 0 [m per cell]");
  }

  const YamlValue& origin = required(values, "origin", file);
  if (!origin.is_list || origin.items.size() != 3) {
    throw MapFormatError(file, origin.line, "origin must be a list [x, y, yaw]");
  }
  m.origin_x = realOf(origin.items[0], "origin", file, origin.line);
  m.origin_y = realOf(origin.items[1], "origin", file, origin.line);
  const double yaw = realOf(origin.items[2], "origin", file, origin.line);
  if (yaw != 0.0) throw MapFormatError(file, origin.line, "origin yaw != 0 not supported (rotated maps)");

  m.occupied_thresh = threshold(values, "occupied_thresh", file);
  m.free_thresh = threshold(values, "free_thresh", file);
  if (m.free_thresh >= m.occupied_thresh) {
    throw MapFormatError(file, values.at("free_thresh").line, "free_thresh must be smaller than occupied_thresh");
  }

  const auto negate = values.find("negate");
  if (negate != values.end()) {
    const std::string& v = scalarOf(negate->second, "negate", file);
    if (v == "0" || v == "false" || v == "False") {
      m.negate = false;
    } else if (v == "1" || v == "true" || v == "True") {
      m.negate = true;
    } else {
      throw MapFormatError(file, negate->second.line, "bad negate " + quote(v) + " (expected 0 or 1)");
    }
  }

  const auto mode = values.find("mode");
  if (mode != values.end()) {
    const std::string& v = scalarOf(mode->second, "mode", file);
    if (v == "trinary") {
      m.mode = MapServerMode::kTrinary;
    } else if (v == "scale") {
      m.mode = MapServerMode::kScale;
    } else if (v == "raw") {
      m.mode = MapServerMode::kRaw;
    } else {
      throw MapFormatError(file, mode->second.line, "bad mode " + quote(v) + " (expected trinary, scale or raw)");
    }
  }
  return m;
}

GrayImage parsePgm(const std::string& bytes, const std::string& file) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    throw MapFormatError(file, 1, "not a PGM image (expected magic P5 or P2)");
  }
  if (bytes.size() > 2 && !std::isspace(static_cast<unsigned char>(bytes[2])) && bytes[2] != '#') {
    throw MapFormatError(file, 1, "not a PGM image (expected magic P5 or P2 followed by whitespace)");
  }
  const bool binary = bytes[1] == '5';
  PgmHeaderReader header(bytes, file);
  const long long width = header.number("width");
  const long long height = header.number("height");
  map_io_text::checkMapSize(height, width, file, header.lastLine());
  const long long maxval = header.number("maxval");
  if (maxval < 1 || maxval > 65535) {
    throw MapFormatError(file, header.lastLine(), "PGM maxval must be in 1..65535, found " + std::to_string(maxval));
  }
  const std::size_t count = static_cast<std::size_t>(width * height);
  GrayImage image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);

  if (binary) {
    header.endHeader();
    const std::size_t sample = maxval > 255 ? 2 : 1;
    const std::size_t start = header.position();
    const std::size_t available = bytes.size() - start;
    if (available < count * sample) {
      std::ostringstream why;
      why << "truncated PGM pixel data: expected " << count * sample << " bytes, found " << available;
      throw MapFormatError(file, 0, why.str());
    }
    image.pixels.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      long long value = static_cast<unsigned char>(bytes[start + i * sample]);
      if (sample == 2) value = value * 256 + static_cast<unsigned char>(bytes[start + i * sample + 1]);
      if (value > maxval) {
        std::ostringstream why;
        why << "PGM pixel " << i << " has value " << value << " > maxval " << maxval;
        throw MapFormatError(file, 0, why.str());
      }
      image.pixels[i] = maxval == 255 ? static_cast<std::uint8_t>(value) : scaleTo255(value, maxval);
    }
    return image;
  }

  // P2: every value needs at least two bytes (digit + separator), so `count` is bounded by the input.
  if (count > bytes.size()) {
    std::ostringstream why;
    why << "truncated PGM pixel data: expected " << count << " values, the file has only " << bytes.size() << " bytes";
    throw MapFormatError(file, header.line(), why.str());
  }
  image.pixels.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    long long value = 0;
    try {
      value = header.number("pixel value");
    } catch (const MapFormatError& e) {
      if (e.reason().compare(0, 9, "truncated") == 0) {
        std::ostringstream why;
        why << "truncated PGM pixel data: expected " << count << " values, found " << i;
        throw MapFormatError(file, e.line(), why.str());
      }
      throw;
    }
    if (value > maxval) {
      std::ostringstream why;
      why << "PGM pixel " << i << " has value " << value << " > maxval " << maxval;
      throw MapFormatError(file, header.lastLine(), why.str());
    }
    image.pixels[i] = maxval == 255 ? static_cast<std::uint8_t>(value) : scaleTo255(value, maxval);
  }
  return image;
}

GrayImage parseMapImage(const std::string& bytes, const std::string& file) {
  if (bytes.size() >= 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return parsePng(bytes, file);
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '2')) return parsePgm(bytes, file);
  throw MapFormatError(file, 0, "unsupported image format (expected PGM P5/P2 or PNG)");
}

GridMap mapFromImage(const GrayImage& image, const MapServerMetadata& metadata) {
  GridMap map(image.width, image.height);
  for (int r = 0; r < image.height; ++r) {
    for (int c = 0; c < image.width; ++c) {
      int v = image.pixels[static_cast<std::size_t>(r) * image.width + c];
      if (metadata.negate) v = 255 - v;
      const double occ = (255 - v) / 255.0;
      // occ > occupied_thresh: occupied; occ < free_thresh: free; otherwise unknown, loaded as blocked.
      const bool free = !(occ > metadata.occupied_thresh) && occ < metadata.free_thresh;
      if (!free) map.setBlocked(r, c, true);
    }
  }
  map.setCellSize(metadata.resolution);
  map.setOrigin(metadata.origin_x, metadata.origin_y);
  return map;
}

std::string formatPgm(const GridMap& map) {
  std::string out = "P5\n" + std::to_string(map.width()) + " " + std::to_string(map.height()) + "\n255\n";
  const std::size_t header = out.size();
  out.resize(header + static_cast<std::size_t>(map.cellCount()));
  for (int id = 0; id < map.cellCount(); ++id) {
    out[header + static_cast<std::size_t>(id)] = map.isBlocked(id) ? '\0' : static_cast<char>(254);
  }
  return out;
}

std::string formatMapServerYaml(const GridMap& map, const std::string& image) {
  bool plain = !image.empty();
  for (char c : image) {
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' || c == '/');
  }
  std::string quoted = "\"";
  for (char c : image) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  quoted += '"';
  std::ostringstream out;
  out << "image: " << (plain ? image : quoted) << "\n"
      << "resolution: " << map_io_text::formatReal(map.cellSize()) << "\n"
      << "origin: [" << map_io_text::formatReal(map.originX()) << ", " << map_io_text::formatReal(map.originY())
      << ", 0.0]\n"
      << "negate: 0\n"
      << "occupied_thresh: 0.65\n"
      << "free_thresh: 0.196\n"
      << "mode: trinary\n";
  return out.str();
}

}  // namespace swarm_coverage
