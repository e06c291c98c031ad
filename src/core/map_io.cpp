#include "swarm_coverage/core/map_io.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

#include "map_io_text.h"
#include "swarm_coverage/core/adjacency_graph_format.h"
#include "swarm_coverage/core/atomic_file.h"
#include "swarm_coverage/core/file_paths.h"
#include "swarm_coverage/core/map_server_format.h"
#include "swarm_coverage/core/moving_ai_format.h"
#include "swarm_coverage/core/thesis_grid_format.h"

namespace swarm_coverage {

namespace {

std::string readOrThrow(const std::string& path) {
  std::string content;
  std::string error;
  if (!map_io_text::readWholeFile(path, &content, &error)) throw MapFormatError(path, 0, "cannot read: " + error);
  return content;
}

// saveMap's writes: all files or none (atomic_file.h), failures reported as MapFormatError.
void writeFiles(const std::vector<std::pair<std::string, std::string>>& files) {
  try {
    writeFilesAtomically(files);
  } catch (const FileWriteError& e) {
    throw MapFormatError(e.path(), 0, e.reason());
  }
}

}  // namespace

MapFormat formatFromPath(const std::string& path) {
  const std::string ext = extensionOf(path);
  if (ext == ".txt" || ext == ".grid") return MapFormat::kThesisGrid;
  if (ext == ".map") return MapFormat::kMovingAi;
  if (ext == ".yaml" || ext == ".yml") return MapFormat::kMapServer;
  if (ext == ".adj") return MapFormat::kAdjacencyGraph;
  throw MapFormatError(path, 0,
                       "unknown map format " + (ext.empty() ? std::string("(no extension)") : "'" + ext + "'") +
                           " (supported: .txt .grid thesis grid, .map Moving AI, .yaml .yml map_server, .adj + .pos "
                           "adjacency graph)");
}

const char* formatName(MapFormat format) {
  switch (format) {
    case MapFormat::kThesisGrid:
      return "thesis grid";
    case MapFormat::kMovingAi:
      return "Moving AI";
    case MapFormat::kMapServer:
      return "ROS map_server";
    case MapFormat::kAdjacencyGraph:
      return "adjacency graph";
  }
  return "unknown";
}

std::string positionPathOf(const std::string& adjacency_path) { return withoutExtension(adjacency_path) + ".pos"; }

GridMap loadMap(const std::string& path) {
  switch (formatFromPath(path)) {
    case MapFormat::kThesisGrid:
      return parseThesisGrid(readOrThrow(path), path);
    case MapFormat::kMovingAi:
      return parseMovingAi(readOrThrow(path), path);
    case MapFormat::kMapServer: {
      const MapServerMetadata metadata = parseMapServerYaml(readOrThrow(path), path);
      const bool relative = metadata.image[0] != '/' && path.find('/') != std::string::npos;
      const std::string image = relative ? directoryOf(path) + "/" + metadata.image : metadata.image;
      std::string bytes;
      std::string error;
      if (!map_io_text::readWholeFile(image, &bytes, &error)) {
        throw MapFormatError(path, metadata.image_line, "cannot read image '" + image + "': " + error);
      }
      return mapFromImage(parseMapImage(bytes, image), metadata);
    }
    case MapFormat::kAdjacencyGraph: {
      const std::string positions = positionPathOf(path);
      const std::string adjacency_text = readOrThrow(path);
      std::string position_text;
      std::string error;
      if (!map_io_text::readWholeFile(positions, &position_text, &error)) {
        throw MapFormatError(positions, 0, "cannot read the position file of '" + path + "': " + error);
      }
      return parseAdjacencyGraph(adjacency_text, position_text, path, positions);
    }
  }
  throw MapFormatError(path, 0, "unknown map format");
}

void saveMap(const GridMap& map, const std::string& path) {
  switch (formatFromPath(path)) {
    case MapFormat::kThesisGrid:
      writeFiles({{path, formatThesisGrid(map, path)}});
      return;
    case MapFormat::kMovingAi:
      writeFiles({{path, formatMovingAi(map, path)}});
      return;
    case MapFormat::kMapServer: {
      if (map.cellCount() == 0) throw MapFormatError(path, 0, "cannot write a map with no cells as a map_server map");
      const std::string image = withoutExtension(path) + ".pgm";
      // Image first: the YAML, which names it, appears last.
      writeFiles({{image, formatPgm(map)}, {path, formatMapServerYaml(map, baseNameOf(image))}});
      return;
    }
    case MapFormat::kAdjacencyGraph: {
      const std::string positions = positionPathOf(path);
      writeFiles({{positions, formatPositions(map, positions)}, {path, formatAdjacencyMatrix(map, path)}});
      return;
    }
  }
}

}  // namespace swarm_coverage
