/// @file thesis_grid_format.h
/// The thesis occupancy text grid (thesis ch. 2, Fig. 2.2; extensions `.txt`, `.grid`).
///
/// Format: one map row per line, row 0 first; cells are whitespace-separated tokens `0` (free,
/// an accessible cell) or `1` (blocked, an occupied cell), e.g. the thesis README map
///
///     0 0 0 0
///     0 0 1 1
///     0 0 1 1
///     0 0 0 0
///
/// Spaces and tabs may be mixed and may trail a row; CRLF (and old-Mac CR) line ends, a UTF-8 byte
/// order mark, a missing final newline and blank lines after the last row are accepted (blank lines
/// between rows are not). Every row must have as many cells as the first. The format carries no cell
/// size or origin: loading gives cell size 1 m and origin (0, 0), and saving drops them.
#pragma once

#include <string>

#include "swarm_coverage/core/grid_map.h"

namespace swarm_coverage {

/// Parses the text of a thesis grid; `file` only names the source in errors.
/// @throw MapFormatError for an empty file (line 1), a blank line between rows, a row whose cell
/// count differs from the first row's, or a token other than 0 / 1 (with its line).
GridMap parseThesisGrid(const std::string& text, const std::string& file);

/// The thesis grid text of `map` ("0"/"1" separated by single spaces, one line per row).
/// @throw MapFormatError (line 0) for a map with no cells, which the format cannot express.
std::string formatThesisGrid(const GridMap& map, const std::string& file);

}  // namespace swarm_coverage
