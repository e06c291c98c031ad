#include "swarm_coverage/core/moving_ai_format.h"

#include <sstream>
#include <vector>

#include "map_io_text.h"
#include "swarm_coverage/core/map_io.h"

namespace swarm_coverage {

using map_io_text::Line;
using map_io_text::Token;

namespace {

const char* const kHeaderHelp = "(a Moving AI map starts with 'type octile', 'height H', 'width W', 'map')";

// Reads header line `index` (0-based) of the 4 header lines, or throws at the line that is missing.
const Line& headerLine(const std::vector<Line>& lines, std::size_t index, const std::string& file,
                       const char* expected) {
  if (index >= lines.size()) {
    std::ostringstream why;
    why << "missing header line '" << expected << "' " << kHeaderHelp;
    throw MapFormatError(file, static_cast<int>(index) + 1, why.str());
  }
  return lines[index];
}

[[noreturn]] void garbled(const Line& line, const std::string& file, const char* expected) {
  std::ostringstream why;
  why << "garbled header: expected '" << expected << "', found " << map_io_text::quote(line.text) << " " << kHeaderHelp;
  throw MapFormatError(file, line.number, why.str());
}

bool isPassable(char c) { return c == '.' || c == 'G' || c == 'S'; }
bool isObstacle(char c) { return c == '@' || c == 'O' || c == 'T' || c == 'W'; }

std::string trimRight(const std::string& s) {
  std::size_t end = s.size();
  while (end > 0 && (s[end - 1] == ' ' || s[end - 1] == '\t' || s[end - 1] == '\r')) --end;
  return s.substr(0, end);
}

}  // namespace

GridMap parseMovingAi(const std::string& text, const std::string& file) {
  const std::vector<Line> lines = map_io_text::splitLines(text);
  if (lines.empty()) throw MapFormatError(file, 1, std::string("empty file ") + kHeaderHelp);

  const Line& type_line = headerLine(lines, 0, file, "type octile");
  const std::vector<Token> type = map_io_text::splitTokens(type_line.text);
  if (type.size() != 2 || type[0].text != "type") garbled(type_line, file, "type octile");
  if (type[1].text != "octile") {
    throw MapFormatError(file, type_line.number,
                         "unsupported map type " + map_io_text::quote(type[1].text) + " (expected octile)");
  }

  long long height = -1;
  long long width = -1;
  int size_line = 2;
  for (std::size_t i = 1; i <= 2; ++i) {
    const Line& line = headerLine(lines, i, file, i == 1 ? "height H" : "width W");
    const std::vector<Token> tokens = map_io_text::splitTokens(line.text);
    const bool is_height = !tokens.empty() && tokens[0].text == "height";
    const bool is_width = !tokens.empty() && tokens[0].text == "width";
    if (tokens.size() != 2 || !(is_height || is_width)) garbled(line, file, i == 1 ? "height H" : "width W");
    long long& target = is_height ? height : width;
    if (target != -1) garbled(line, file, is_height ? "width W" : "height H");
    long long value = 0;
    if (!map_io_text::parseInteger(tokens[1].text, &value)) {
      throw MapFormatError(file, line.number,
                           "bad " + tokens[0].text + " " + map_io_text::quote(tokens[1].text) + ": not an integer");
    }
    if (value <= 0) {
      throw MapFormatError(file, line.number, tokens[0].text + " must be positive, found " + tokens[1].text);
    }
    target = value;
    size_line = line.number;
  }
  map_io_text::checkMapSize(height, width, file, size_line);

  const Line& map_line = headerLine(lines, 3, file, "map");
  if (trimRight(map_line.text) != "map") garbled(map_line, file, "map");

  // Check the body's shape against the header before allocating anything of the header's size.
  const std::size_t rows = lines.size() - 4;
  if (rows < static_cast<std::size_t>(height)) {
    std::ostringstream why;
    why << "too few rows: header says height " << height << ", the body has " << rows;
    const int line = rows == 0 ? map_line.number + 1 : lines.back().number + 1;
    throw MapFormatError(file, line, why.str());
  }
  if (rows > static_cast<std::size_t>(height)) {
    std::ostringstream why;
    why << "too many rows: header says height " << height << ", the body has " << rows;
    throw MapFormatError(file, lines[4 + static_cast<std::size_t>(height)].number, why.str());
  }
  for (std::size_t r = 0; r < rows; ++r) {
    const Line& line = lines[4 + r];
    const std::string row = trimRight(line.text);
    if (row.size() != static_cast<std::size_t>(width)) {
      std::ostringstream why;
      why << "row " << r << " has " << row.size() << " characters, header says width " << width;
      throw MapFormatError(file, line.number, why.str());
    }
  }

  GridMap map(static_cast<int>(width), static_cast<int>(height));
  for (int r = 0; r < map.height(); ++r) {
    const Line& line = lines[4 + static_cast<std::size_t>(r)];
    for (int c = 0; c < map.width(); ++c) {
      const char ch = line.text[static_cast<std::size_t>(c)];
      if (isObstacle(ch)) {
        map.setBlocked(r, c, true);
      } else if (!isPassable(ch)) {
        std::ostringstream why;
        why << "unknown character " << map_io_text::quote(std::string(1, ch)) << " in column " << c + 1
            << " (passable: . G S; blocked: @ O T W)";
        throw MapFormatError(file, line.number, why.str());
      }
    }
  }
  return map;
}

std::string formatMovingAi(const GridMap& map, const std::string& file) {
  if (map.cellCount() == 0) throw MapFormatError(file, 0, "cannot write a map with no cells as a Moving AI map");
  std::ostringstream out;
  out << "type octile\nheight " << map.height() << "\nwidth " << map.width() << "\nmap\n";
  std::string row;
  for (int r = 0; r < map.height(); ++r) {
    row.assign(static_cast<std::size_t>(map.width()), '.');
    for (int c = 0; c < map.width(); ++c) {
      if (map.isBlocked(r, c)) row[static_cast<std::size_t>(c)] = '@';
    }
    out << row << '\n';
  }
  return out.str();
}

}  // namespace swarm_coverage
