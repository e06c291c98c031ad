// Internal helpers shared by the map format parsers (not installed, not public API).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace swarm_coverage {
namespace map_io_text {

/// Hard limits on map sizes, checked before anything is allocated.
constexpr int kMaxSide = 10000;
constexpr long long kMaxCells = 1LL << 26;

/// One line of a text file: its text without the terminator ("\n", "\r\n" or a lone "\r"),
/// and its 1-based line number.
struct Line {
  std::string text;
  int number;
};

/// Splits `text` into lines (a missing final newline is accepted; a UTF-8 byte order mark at the
/// start is dropped). Trailing blank lines (only whitespace) are removed.
std::vector<Line> splitLines(const std::string& text);

/// True when `line` holds only spaces, tabs, '\r', '\v' or '\f'.
bool isBlank(const std::string& line);

/// A whitespace-separated token and its 1-based column.
struct Token {
  std::string text;
  int column;
};
/// Splits a line at spaces, tabs, '\r', '\v' and '\f'.
std::vector<Token> splitTokens(const std::string& line);

/// `token` quoted for an error message: printable ASCII as is, other bytes as \xNN, long tokens cut.
std::string quote(const std::string& token);

/// Parses a decimal integer (optional sign, digits only) into `*out`; false on junk or overflow of long long.
bool parseInteger(const std::string& text, long long* out);
/// Parses a finite floating-point number (strtod syntax, whole string); false otherwise.
bool parseReal(const std::string& text, double* out);

/// Shortest decimal text (%.*g with 6..17 digits) that reads back as exactly `value`.
std::string formatReal(double value);

/// Input files larger than this are refused before reading (a 10000 x 10000 thesis grid is 200 MB).
constexpr long long kMaxFileBytes = 512LL << 20;

/// Reads a whole file into `*content`; false (with the reason in `*error`) when it cannot be read, is a
/// directory or is larger than kMaxFileBytes.
bool readWholeFile(const std::string& path, std::string* content, std::string* error);

/// Throws MapFormatError unless 0 < height, width <= kMaxSide and height * width <= kMaxCells.
void checkMapSize(long long height, long long width, const std::string& file, int line);

}  // namespace map_io_text
}  // namespace swarm_coverage
