#include "swarm_coverage/core/adjacency_graph_format.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "map_io_text.h"
#include "swarm_coverage/core/map_io.h"

namespace swarm_coverage {

using map_io_text::Line;
using map_io_text::Token;

namespace {

const char* const kGridGraph = "the adjacency graph must be the 4-connected grid graph of the vertex positions";

struct Position {
  long long row;
  long long col;
};

std::string describe(int vertex, const Position& p) {
  std::ostringstream out;
  out << "vertex " << vertex << " (row " << p.row << ", col " << p.col << ")";
  return out.str();
}

long long coordinate(const Token& token, const char* what, const std::string& file, int line) {
  long long value = 0;
  if (!map_io_text::parseInteger(token.text, &value)) {
    throw MapFormatError(file, line,
                         std::string("bad ") + what + " " + map_io_text::quote(token.text) + ": not an integer");
  }
  return value;
}

}  // namespace

GridMap parseAdjacencyGraph(const std::string& adjacency_text, const std::string& position_text,
                            const std::string& adjacency_file, const std::string& position_file) {
  // --- The matrix: square, 0/1, zero diagonal, symmetric. Only the 1 entries are kept.
  const std::vector<Line> rows = map_io_text::splitLines(adjacency_text);
  if (rows.empty()) throw MapFormatError(adjacency_file, 1, "empty adjacency matrix");
  std::vector<std::pair<int, int>> edges;  // (i, j) for every 1 at row i, column j
  std::vector<int> row_line;               // file line of matrix row i
  std::size_t n = 0;
  for (const Line& line : rows) {
    const std::vector<Token> tokens = map_io_text::splitTokens(line.text);
    if (tokens.empty()) throw MapFormatError(adjacency_file, line.number, "blank line inside the adjacency matrix");
    if (row_line.empty()) {
      n = tokens.size();
      if (n > rows.size()) {
        std::ostringstream why;
        why << "non-square matrix: the first row has " << n << " values but there are only " << rows.size() << " rows";
        throw MapFormatError(adjacency_file, line.number, why.str());
      }
    } else if (tokens.size() != n) {
      std::ostringstream why;
      why << "non-square matrix: expected " << n << " values per row (as in the first row), found " << tokens.size();
      throw MapFormatError(adjacency_file, line.number, why.str());
    }
    const int i = static_cast<int>(row_line.size());
    if (row_line.size() >= n) {
      std::ostringstream why;
      why << "non-square matrix: more than " << n << " rows for " << n << " columns";
      throw MapFormatError(adjacency_file, line.number, why.str());
    }
    row_line.push_back(line.number);
    for (std::size_t j = 0; j < tokens.size(); ++j) {
      const std::string& t = tokens[j].text;
      if (t != "0" && t != "1") {
        std::ostringstream why;
        why << "bad matrix value " << map_io_text::quote(t) << " in column " << j << " (expected 0 or 1)";
        throw MapFormatError(adjacency_file, line.number, why.str());
      }
      if (t == "1") {
        if (static_cast<int>(j) == i) {
          std::ostringstream why;
          why << "nonzero diagonal: vertex " << i << " is joined to itself";
          throw MapFormatError(adjacency_file, line.number, why.str());
        }
        edges.emplace_back(i, static_cast<int>(j));
      }
    }
  }
  if (row_line.size() != n) {
    std::ostringstream why;
    why << "non-square matrix: " << row_line.size() << " rows but " << n << " columns";
    throw MapFormatError(adjacency_file, rows.back().number, why.str());
  }
  // edges is sorted by (i, j) already; symmetry: (j, i) must be present for every (i, j).
  for (const auto& e : edges) {
    if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(e.second, e.first))) {
      std::ostringstream why;
      why << "asymmetric matrix: entry (" << e.first << ", " << e.second << ") is 1 but (" << e.second << ", "
          << e.first << ") is 0";
      throw MapFormatError(adjacency_file, row_line[static_cast<std::size_t>(std::min(e.first, e.second))], why.str());
    }
  }

  // --- The positions.
  const std::vector<Line> lines = map_io_text::splitLines(position_text);
  std::size_t first = 0;
  long long height = -1;
  long long width = -1;
  int size_line = 0;
  if (!lines.empty()) {
    const std::vector<Token> tokens = map_io_text::splitTokens(lines[0].text);
    if (!tokens.empty() && tokens[0].text == "size") {
      if (tokens.size() != 3) {
        throw MapFormatError(position_file, lines[0].number, "garbled header: expected 'size H W'");
      }
      height = coordinate(tokens[1], "height", position_file, lines[0].number);
      width = coordinate(tokens[2], "width", position_file, lines[0].number);
      map_io_text::checkMapSize(height, width, position_file, lines[0].number);
      size_line = lines[0].number;
      first = 1;
    }
  }
  const std::size_t count = lines.size() - first;
  if (count != n) {
    std::ostringstream why;
    why << "position count " << count << " != " << n << " vertices of the adjacency matrix";
    const int line = count < n ? (lines.empty() ? 1 : lines.back().number + 1) : lines[first + n].number;
    throw MapFormatError(position_file, line, why.str());
  }
  std::vector<Position> positions;
  positions.reserve(n);
  std::map<std::pair<long long, long long>, int> vertex_at;
  long long max_row = 0;
  long long max_col = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Line& line = lines[first + k];
    const std::vector<Token> tokens = map_io_text::splitTokens(line.text);
    if (tokens.size() != 2) {
      std::ostringstream why;
      why << "expected 'row col' for vertex " << k << ", found " << tokens.size() << " values";
      throw MapFormatError(position_file, line.number, why.str());
    }
    const Position p{coordinate(tokens[0], "row", position_file, line.number),
                     coordinate(tokens[1], "col", position_file, line.number)};
    if (p.row < 0 || p.col < 0) {
      throw MapFormatError(position_file, line.number, "negative position for " + describe(static_cast<int>(k), p));
    }
    if (height >= 0 && (p.row >= height || p.col >= width)) {
      std::ostringstream why;
      why << describe(static_cast<int>(k), p) << " is outside the " << height << "x" << width
          << " grid of the size header (line " << size_line << ")";
      throw MapFormatError(position_file, line.number, why.str());
    }
    if (p.row >= map_io_text::kMaxSide || p.col >= map_io_text::kMaxSide) {
      std::ostringstream why;
      why << describe(static_cast<int>(k), p) << " is out of range (limit " << map_io_text::kMaxSide - 1 << ")";
      throw MapFormatError(position_file, line.number, why.str());
    }
    const auto inserted = vertex_at.emplace(std::make_pair(p.row, p.col), static_cast<int>(k));
    if (!inserted.second) {
      std::ostringstream why;
      why << "duplicate position: " << describe(static_cast<int>(k), p) << " is also the cell of vertex "
          << inserted.first->second;
      throw MapFormatError(position_file, line.number, why.str());
    }
    max_row = std::max(max_row, p.row);
    max_col = std::max(max_col, p.col);
    positions.push_back(p);
  }
  if (height < 0) {
    height = max_row + 1;
    width = max_col + 1;
    map_io_text::checkMapSize(height, width, position_file, lines.empty() ? 1 : lines.back().number);
  }

  // --- The edges must be exactly the 4-neighbour pairs.
  for (const auto& e : edges) {
    const Position& a = positions[static_cast<std::size_t>(e.first)];
    const Position& b = positions[static_cast<std::size_t>(e.second)];
    if (std::abs(a.row - b.row) + std::abs(a.col - b.col) != 1) {
      std::ostringstream why;
      why << "edge between " << describe(e.first, a) << " and " << describe(e.second, b)
          << ", which are not 4-neighbours: " << kGridGraph;
      throw MapFormatError(adjacency_file, row_line[static_cast<std::size_t>(e.first)], why.str());
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    const Position& a = positions[k];
    const Position right{a.row, a.col + 1};
    const Position down{a.row + 1, a.col};
    for (const Position& b : {right, down}) {
      const auto it = vertex_at.find(std::make_pair(b.row, b.col));
      if (it == vertex_at.end()) continue;
      const std::pair<int, int> edge(static_cast<int>(k), it->second);
      if (!std::binary_search(edges.begin(), edges.end(), edge)) {
        std::ostringstream why;
        why << describe(static_cast<int>(k), a) << " and " << describe(it->second, b)
            << " are 4-neighbours but not joined by an edge: " << kGridGraph;
        throw MapFormatError(adjacency_file, row_line[std::min(k, static_cast<std::size_t>(it->second))], why.str());
      }
    }
  }

  GridMap map(static_cast<int>(width), static_cast<int>(height), true);
  for (const Position& p : positions) map.setBlocked(static_cast<int>(p.row), static_cast<int>(p.col), false);
  return map;
}

std::string formatAdjacencyMatrix(const GridMap& map, const std::string& file) {
  std::vector<VertexId> vertices;
  std::vector<int> index(static_cast<std::size_t>(map.cellCount()), -1);
  for (VertexId id = 0; id < map.cellCount(); ++id) {
    if (map.isFree(id)) {
      if (static_cast<int>(vertices.size()) >= kMaxAdjacencyVertices) {
        std::ostringstream why;
        why << "the map has " << map.freeCount() << " free cells; the adjacency matrix format is dense (n^2 values) "
            << "and is written for at most " << kMaxAdjacencyVertices << " free cells";
        throw MapFormatError(file, 0, why.str());
      }
      index[static_cast<std::size_t>(id)] = static_cast<int>(vertices.size());
      vertices.push_back(id);
    }
  }
  if (vertices.empty()) throw MapFormatError(file, 0, "cannot write a map without free cells as an adjacency graph");
  const std::size_t n = vertices.size();
  std::string row(2 * n, ' ');
  row[2 * n - 1] = '\n';
  std::string out;
  out.reserve(n * 2 * n);
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t j = 0; j < n; ++j) row[2 * j] = '0';
    const int r = map.rowOf(vertices[k]);
    const int c = map.colOf(vertices[k]);
    const int dr[4] = {-1, 0, 0, 1};
    const int dc[4] = {0, -1, 1, 0};
    for (int d = 0; d < 4; ++d) {
      if (map.contains(r + dr[d], c + dc[d]) && !map.isBlocked(r + dr[d], c + dc[d])) {
        row[2 * static_cast<std::size_t>(index[static_cast<std::size_t>(map.idOf(r + dr[d], c + dc[d]))])] = '1';
      }
    }
    out += row;
  }
  return out;
}

std::string formatPositions(const GridMap& map, const std::string& file) {
  if (map.freeCount() == 0)
    throw MapFormatError(file, 0, "cannot write a map without free cells as an adjacency graph");
  std::ostringstream out;
  out << "size " << map.height() << " " << map.width() << "\n";
  for (VertexId id = 0; id < map.cellCount(); ++id) {
    if (map.isFree(id)) out << map.rowOf(id) << " " << map.colOf(id) << "\n";
  }
  return out.str();
}

}  // namespace swarm_coverage
