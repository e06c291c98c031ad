#include "swarm_coverage/core/thesis_grid_format.h"

#include <sstream>
#include <vector>

#include "map_io_text.h"
#include "swarm_coverage/core/map_io.h"

namespace swarm_coverage {

using map_io_text::Line;
using map_io_text::Token;

GridMap parseThesisGrid(const std::string& text, const std::string& file) {
  const std::vector<Line> lines = map_io_text::splitLines(text);
  if (lines.empty()) throw MapFormatError(file, 1, "empty file: expected rows of 0 (free) / 1 (blocked)");
  std::vector<std::vector<bool>> rows;
  std::size_t width = 0;
  for (const Line& line : lines) {
    const std::vector<Token> tokens = map_io_text::splitTokens(line.text);
    if (tokens.empty()) throw MapFormatError(file, line.number, "blank line between map rows");
    if (rows.empty()) {
      width = tokens.size();
    } else if (tokens.size() != width) {
      std::ostringstream why;
      why << "ragged rows: expected " << width << " cells (as in line " << lines.front().number << "), found "
          << tokens.size();
      throw MapFormatError(file, line.number, why.str());
    }
    std::vector<bool> row;
    row.reserve(tokens.size());
    for (const Token& token : tokens) {
      if (token.text != "0" && token.text != "1") {
        std::ostringstream why;
        why << "unknown cell value " << map_io_text::quote(token.text) << " in column " << token.column
            << " (expected 0 free or 1 blocked)";
        throw MapFormatError(file, line.number, why.str());
      }
      row.push_back(token.text == "1");
    }
    rows.push_back(std::move(row));
  }
  map_io_text::checkMapSize(static_cast<long long>(rows.size()), static_cast<long long>(width), file,
                            lines.front().number);
  GridMap map(static_cast<int>(width), static_cast<int>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < width; ++c) {
      if (rows[r][c]) map.setBlocked(static_cast<int>(r), static_cast<int>(c), true);
    }
  }
  return map;
}

std::string formatThesisGrid(const GridMap& map, const std::string& file) {
  if (map.cellCount() == 0) throw MapFormatError(file, 0, "cannot write a map with no cells as a thesis grid");
  std::string out;
  out.reserve(static_cast<std::size_t>(map.cellCount()) * 2);
  for (int r = 0; r < map.height(); ++r) {
    for (int c = 0; c < map.width(); ++c) {
      if (c > 0) out += ' ';
      out += map.isBlocked(r, c) ? '1' : '0';
    }
    out += '\n';
  }
  return out;
}

}  // namespace swarm_coverage
