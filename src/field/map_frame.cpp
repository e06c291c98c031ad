#include "swarm_coverage/field/map_frame.h"

#include <stdexcept>
#include <vector>

#include "swarm_coverage/core/json_writer.h"
#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/core/vertex_list.h"

namespace swarm_coverage {

std::string mapFrameJson(const std::string& map_file, int robots, const std::string& starts_text) {
  if (robots < 1) throw std::invalid_argument("robots must be at least 1, not " + std::to_string(robots));
  GridMap map;
  try {
    map = loadMap(map_file);
  } catch (const MapFormatError& e) {
    throw std::invalid_argument(std::string("map: ") + e.what());
  }
  const NavigationGraph graph(map);
  std::vector<VertexId> starts;
  if (starts_text.find_first_not_of(" \t") == std::string::npos) {
    if (graph.vertices().empty()) throw std::invalid_argument("map " + map_file + " has no free cell to start on");
    starts.assign(static_cast<std::size_t>(robots), graph.vertices().front());
  } else {
    std::vector<VertexId> listed;
    std::string error;
    if (!parseVertexList(starts_text, &listed, &error) || !expandStarts(listed, robots, &starts, &error))
      throw std::invalid_argument("starts: " + error);
  }
  int unreachable = 0;
  const std::string defect = validateStarts(graph, starts, &unreachable);
  if (!defect.empty()) throw std::invalid_argument("starts: " + defect);

  const double s = map.cellSize();
  JsonWriter json;
  json.beginObject();
  json.key("map");
  json.value(map_file);
  json.key("width");
  json.value(map.width());
  json.key("height");
  json.value(map.height());
  json.key("free_cells");
  json.value(graph.vertexCount());
  json.key("cell_size");
  json.value(s);
  json.key("origin_x");
  json.value(map.originX());
  json.key("origin_y");
  json.value(map.originY());
  json.key("bounds");
  json.beginObject();
  json.key("x_min");
  json.value(map.originX());
  json.key("x_max");
  json.value(map.originX() + map.width() * s);
  json.key("y_min");
  json.value(map.originY());
  json.key("y_max");
  json.value(map.originY() + map.height() * s);
  json.endObject();
  json.key("starts");
  json.beginArray();
  for (VertexId v : starts) json.value(static_cast<long long>(v));
  json.endArray();
  json.key("start_positions");
  json.beginArray();
  for (VertexId v : starts) {
    json.beginArray();
    json.value(map.cellCenterX(v));
    json.value(map.cellCenterY(v));
    json.endArray();
  }
  json.endArray();
  json.endObject();
  return json.str();
}

}  // namespace swarm_coverage
