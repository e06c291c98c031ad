/// @file adjacency_graph_format.h
/// The thesis's alternative map input (thesis ch. 2: "a map already represented as an adjacency graph
/// containing only the accessible vertices, with an auxiliary file specifying the position in space
/// for each vertex"); extension `.adj` plus the sibling `.pos` file of the same name.
///
/// `NAME.adj`: a square n x n matrix of whitespace-separated 0/1 values over the n free vertices
/// (vertex k = row k / column k), symmetric, with a zero diagonal. `NAME.pos`: an optional header line
/// `size H W` (the grid's height and width), then n lines `row col`: the grid cell of vertex k. Without
/// the header, H = max row + 1 and W = max col + 1. Cells that are no vertex's position are blocked.
///
/// Our navigation graph is the 4-connected grid graph over the free cells (thesis 1.4), so the matrix
/// must be exactly that graph: an edge between cells that are not 4-neighbours, or two vertices on
/// 4-neighbour cells without an edge, is an error (a general graph cannot be stored in a GridMap).
/// CRLF, trailing spaces and blank trailing lines are accepted. Saving writes vertices in increasing
/// cell id order and always writes the `size` header (so blocked border rows/columns survive); it
/// refuses maps with more than 10000 free cells, since the matrix is dense (n^2 values).
/// The format has no cell size or origin: loading gives 1 m and (0, 0).
#pragma once

#include <string>

#include "swarm_coverage/core/grid_map.h"

namespace swarm_coverage {

/// The largest number of free cells saveMap writes as an adjacency matrix.
constexpr int kMaxAdjacencyVertices = 10000;

/// Parses an adjacency matrix text and its position text; the file names only label errors.
/// @throw MapFormatError (in the file and line at fault) for an empty or non-square matrix, values
/// other than 0/1, asymmetry, a nonzero diagonal, a position count different from n, garbled, negative,
/// out-of-range or duplicate positions, a bad `size` header, and an edge set that is not the 4-connected
/// grid graph of the positions.
GridMap parseAdjacencyGraph(const std::string& adjacency_text, const std::string& position_text,
                            const std::string& adjacency_file, const std::string& position_file);

/// The adjacency matrix text of `map`'s navigation graph (vertices in increasing cell id order).
/// @throw MapFormatError (line 0) for a map without free cells or with more than kMaxAdjacencyVertices.
std::string formatAdjacencyMatrix(const GridMap& map, const std::string& file);

/// The position text of `map`'s free cells, with the `size H W` header.
/// @throw MapFormatError (line 0) for a map without free cells.
std::string formatPositions(const GridMap& map, const std::string& file);

}  // namespace swarm_coverage
