/// @file map_io.h
/// The one map loader: the four map formats, chosen by file extension (thesis ch. 2, interfaces.md).
#pragma once

#include <stdexcept>
#include <string>

#include "swarm_coverage/core/grid_map.h"

namespace swarm_coverage {

/// A map file that cannot be read: names the file and the 1-based line (0 when no line applies).
/// what() is "FILE:LINE: reason" (the CLI prints "error: " + what()).
class MapFormatError : public std::runtime_error {
 public:
  MapFormatError(const std::string& file, int line, const std::string& reason);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string reason_;
};

/// Supported formats and the extensions that select them.
enum class MapFormat {
  kThesisGrid,      ///< `.txt`, `.grid`: occupancy text grid, 0 free / 1 blocked, whitespace separated
  kMovingAi,        ///< `.map`: Moving AI benchmark map
  kMapServer,       ///< `.yaml`, `.yml`: ROS map_server YAML with a PGM or PNG image
  kAdjacencyGraph,  ///< `.adj` + sibling `.pos`: thesis adjacency matrix over free vertices + positions
};

/// @throw MapFormatError (line 0) for an unknown extension.
MapFormat formatFromPath(const std::string& path);

/// Loads a map of any supported format. @throw MapFormatError on any problem with the file(s).
GridMap loadMap(const std::string& path);

/// Writes `map` in the format chosen by `path`'s extension. All files are written to temporaries
/// and renamed into place only when complete, so a failure leaves nothing half-written.
/// @throw MapFormatError when the format cannot hold the map or a file cannot be written.
void saveMap(const GridMap& map, const std::string& path);

}  // namespace swarm_coverage
