/// @file moving_ai_format.h
/// Moving AI benchmark maps (N. Sturtevant, "Benchmarks for Grid-Based Pathfinding", IEEE TCIAIG
/// 4(2):144-148, 2012; extension `.map`).
///
/// Format: four header lines
///
///     type octile
///     height H
///     width W
///     map
///
/// (the `height` and `width` lines may come in either order), then H rows of exactly W characters,
/// row 0 first. Passable: `.` `G` `S`; blocked: `@` `O` `T` (trees) and `W` (water). W is blocked
/// by our choice (the benchmark lets only water cells reach water; the search covers ground, so water
/// stays out of the navigation graph). CRLF (and CR) line ends, a missing final newline, trailing
/// spaces/tabs on a row and blank lines after the last row are accepted. Sizes are limited to 10000
/// per side and H * W <= 2^26 cells. The format has no cell size or origin: loading gives 1 m and
/// (0, 0); saving writes `type octile`, `.` and `@` only.
#pragma once

#include <string>

#include "swarm_coverage/core/grid_map.h"

namespace swarm_coverage {

/// Parses the text of a Moving AI map; `file` only names the source in errors.
/// @throw MapFormatError for a missing or garbled header line, sizes that are not positive or exceed
/// the limits, a body with fewer or more than H rows, a row whose length is not W, or an unknown
/// character (each with its line).
GridMap parseMovingAi(const std::string& text, const std::string& file);

/// The Moving AI text of `map`. @throw MapFormatError (line 0) for a map with no cells.
std::string formatMovingAi(const GridMap& map, const std::string& file);

}  // namespace swarm_coverage
