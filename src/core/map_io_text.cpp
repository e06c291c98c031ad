#include "map_io_text.h"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "swarm_coverage/core/map_io.h"

namespace swarm_coverage {
namespace map_io_text {

namespace {
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
}  // namespace

std::vector<Line> splitLines(const std::string& text) {
  std::vector<Line> lines;
  std::size_t begin = 0;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) begin = 3;
  int number = 1;
  while (begin < text.size()) {
    std::size_t end = text.find_first_of("\r\n", begin);
    if (end == std::string::npos) end = text.size();
    lines.push_back(Line{text.substr(begin, end - begin), number});
    ++number;
    // "\r\n" is one line end; a lone "\r" (old Mac files) is one too.
    begin = end + (end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n' ? 2 : 1);
  }
  while (!lines.empty() && isBlank(lines.back().text)) lines.pop_back();
  return lines;
}

bool isBlank(const std::string& line) {
  for (char c : line) {
    if (!isSpace(c)) return false;
  }
  return true;
}

std::vector<Token> splitTokens(const std::string& line) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !isSpace(line[i])) ++i;
    tokens.push_back(Token{line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return tokens;
}

std::string quote(const std::string& token) {
  constexpr std::size_t kMaxShown = 24;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\x%02X", c);
      out += buffer;
    }
  }
  if (token.size() > kMaxShown) out += "...";
  out += "'";
  return out;
}

// Reads a whole file; false (with errno's text in *error) when it cannot be read.
bool readWholeFile(const std::string& path, std::string* content, std::string* error) {
  struct stat info;
  if (::stat(path.c_str(), &info) != 0) {
    *error = std::strerror(errno);
    return false;
  }
  if (S_ISDIR(info.st_mode)) {
    *error = "is a directory";
    return false;
  }
  if (S_ISREG(info.st_mode) && info.st_size > kMaxFileBytes) {
    *error = "file too large (limit " + std::to_string(kMaxFileBytes >> 20) + " MB)";
    return false;
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    *error = std::strerror(errno);
    return false;
  }
  content->clear();
  char buffer[1 << 16];
  std::size_t got = 0;
  bool ok = true;
  while ((got = std::fread(buffer, 1, sizeof buffer, f)) > 0) {
    content->append(buffer, got);
    if (static_cast<long long>(content->size()) > kMaxFileBytes) {
      *error = "file too large";
      ok = false;
      break;
    }
  }
  if (ok && std::ferror(f)) {
    *error = std::strerror(errno);
    ok = false;
  }
  std::fclose(f);
  return ok;
}

bool parseInteger(const std::string& text, long long* out) {
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) {
    negative = text[i] == '-';
    ++i;
  }
  if (i >= text.size()) return false;
  long long value = 0;
  for (; i < text.size(); ++i) {
    if (text[i] < '0' || text[i] > '9') return false;
    const int digit = text[i] - '0';
    if (value > (9223372036854775807LL - digit) / 10) return false;
    value = value * 10 + digit;
  }
  *out = negative ? -value : value;
  return true;
}

bool parseReal(const std::string& text, double* out) {
  if (text.empty() || isSpace(text[0])) return false;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(value)) return false;
  *out = value;
  return true;
}

std::string formatReal(double value) {
  char buffer[64];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

void checkMapSize(long long height, long long width, const std::string& file, int line) {
  std::ostringstream why;
  if (height <= 0 || width <= 0) {
    why << "map size " << height << "x" << width << " (HxW) must be positive";
  } else if (height > kMaxSide || width > kMaxSide || height * width > kMaxCells) {
    why << "map size " << height << "x" << width << " (HxW) is too large (limits: " << kMaxSide << " per side and "
        << kMaxCells << " = 2^26 cells)";
  } else {
    return;
  }
  throw MapFormatError(file, line, why.str());
}

}  // namespace map_io_text
}  // namespace swarm_coverage
