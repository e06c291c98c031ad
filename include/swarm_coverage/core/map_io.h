/// @file map_io.h
/// The one map loader: the four map formats, chosen by file extension (thesis ch. 2, interfaces.md).
#pragma once

#include <stdexcept>
#include <string>

#include "swarm_coverage/core/file_format_error.h"
#include "swarm_coverage/core/grid_map.h"

namespace swarm_coverage {

/// A map file that cannot be read: names the file and the 1-based line (0 when no line applies).
/// what() is "FILE:LINE: reason" (the CLI prints "error: " + what()).
class MapFormatError : public FileFormatError {
 public:
  using FileFormatError::FileFormatError;
};

/// Supported formats and the extensions that select them.
enum class MapFormat {
  kThesisGrid,      ///< `.txt`, `.grid`: occupancy text grid, 0 free / 1 blocked, whitespace separated
  kMovingAi,        ///< `.map`: Moving AI benchmark map
  kMapServer,       ///< `.yaml`, `.yml`: ROS map_server YAML with a PGM or PNG image
  kAdjacencyGraph,  ///< `.adj` + sibling `.pos`: thesis adjacency matrix over free vertices + positions
};

/// The format selected by `path`'s extension (case-insensitive).
/// @throw MapFormatError (line 0) for an unknown extension.
MapFormat formatFromPath(const std::string& path);

/// Human-readable name of a format ("thesis grid", "Moving AI", "ROS map_server", "adjacency graph").
const char* formatName(MapFormat format);

/// The `.pos` file that belongs to an adjacency matrix file (`maps/a.adj` -> `maps/a.pos`).
std::string positionPathOf(const std::string& adjacency_path);

/// Loads a map of any supported format (the formats are documented in thesis_grid_format.h,
/// moving_ai_format.h, map_server_format.h and adjacency_graph_format.h; row 0 is the first text line
/// or the TOP image row; nav_msgs/OccupancyGrid's row 0 is the bottom one, so a ROS converter flips).
/// Files over 512 MB are refused; map sizes are limited to 10000 per side and 2^26 cells.
/// @throw MapFormatError on any problem with the file(s): the file at fault (the YAML or its image,
/// the .adj or its .pos) and the 1-based line of the offending token (0 when no line applies).
GridMap loadMap(const std::string& path);

/// Writes `map` in the format chosen by `path`'s extension. All files are written to temporaries
/// and renamed into place only when complete, so a failure leaves nothing half-written.
/// `.yaml` writes NAME.yaml + NAME.pgm, `.adj` writes NAME.adj + NAME.pos. The text formats and the
/// adjacency graph carry no cell size or origin (they are lost); the adjacency graph refuses maps with
/// more than 10000 free cells.
/// @throw MapFormatError when the format cannot hold the map or a file cannot be written.
void saveMap(const GridMap& map, const std::string& path);

}  // namespace swarm_coverage
