#include "swarm_coverage/ros/conversions.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm_coverage {

CountUpdateStamped toMessage(const CountUpdate& update, const ros::Time& stamp) {
  CountUpdateStamped m;
  m.header.stamp = stamp;
  m.robot = update.robot;
  m.seq = update.seq;
  m.from = update.from;
  m.to = update.to;
  m.visit_increment = update.visit_increment;
  m.edge_increment = update.edge_increment;
  m.departure_increment = update.departure_increment;
  m.lrta_value = update.lrta_value;
  return m;
}

CountUpdate fromMessage(const CountUpdateStamped& message) {
  CountUpdate u;
  u.robot = message.robot;
  u.seq = message.seq;
  u.from = message.from;
  u.to = message.to;
  u.visit_increment = message.visit_increment;
  u.edge_increment = message.edge_increment;
  u.departure_increment = message.departure_increment;
  u.lrta_value = message.lrta_value;
  return u;
}

namespace {

// The grid header shared by the map and count-map converters.
nav_msgs::OccupancyGrid gridHeader(const GridMap& map, const std::string& frame_id, const ros::Time& stamp) {
  nav_msgs::OccupancyGrid grid;
  grid.header.frame_id = frame_id;
  grid.header.stamp = stamp;
  grid.info.map_load_time = stamp;
  grid.info.resolution = static_cast<float>(map.cellSize());
  grid.info.width = static_cast<std::uint32_t>(map.width());
  grid.info.height = static_cast<std::uint32_t>(map.height());
  grid.info.origin.position.x = map.originX();
  grid.info.origin.position.y = map.originY();
  grid.info.origin.position.z = 0.0;
  grid.info.origin.orientation.w = 1.0;
  grid.data.assign(static_cast<std::size_t>(map.cellCount()), 0);
  return grid;
}

// Index into OccupancyGrid::data of our cell id (the row flip).
std::size_t gridIndex(const GridMap& map, VertexId id) {
  return static_cast<std::size_t>(map.height() - 1 - map.rowOf(id)) * static_cast<std::size_t>(map.width()) +
         static_cast<std::size_t>(map.colOf(id));
}

}  // namespace

nav_msgs::OccupancyGrid toOccupancyGrid(const GridMap& map, const std::string& frame_id, const ros::Time& stamp) {
  nav_msgs::OccupancyGrid grid = gridHeader(map, frame_id, stamp);
  for (VertexId id = 0; id < map.cellCount(); ++id)
    grid.data[gridIndex(map, id)] = map.isBlocked(id) ? kOccupiedValue : 0;
  return grid;
}

GridMap fromOccupancyGrid(const nav_msgs::OccupancyGrid& grid) {
  const auto width = static_cast<std::size_t>(grid.info.width);
  const auto height = static_cast<std::size_t>(grid.info.height);
  if (grid.data.size() != width * height)
    throw std::invalid_argument("fromOccupancyGrid: data has " + std::to_string(grid.data.size()) +
                                " cells, width * height is " + std::to_string(width * height));
  if (!(grid.info.resolution > 0.0f) || !std::isfinite(grid.info.resolution))
    throw std::invalid_argument("fromOccupancyGrid: resolution must be positive");
  const auto& q = grid.info.origin.orientation;
  if (std::abs(q.x) > 1e-9 || std::abs(q.y) > 1e-9 || std::abs(q.z) > 1e-9)
    throw std::invalid_argument("fromOccupancyGrid: rotated map origins are not supported");
  GridMap map(static_cast<int>(width), static_cast<int>(height));
  map.setCellSize(grid.info.resolution);
  map.setOrigin(grid.info.origin.position.x, grid.info.origin.position.y);
  for (VertexId id = 0; id < map.cellCount(); ++id) {
    const std::int8_t value = grid.data[gridIndex(map, id)];
    map.setBlocked(id, value < 0 || value >= kOccupiedThreshold);
  }
  return map;
}

nav_msgs::OccupancyGrid countsToOccupancyGrid(const GridMap& map, const std::vector<int>& counts, int full_scale,
                                              const std::string& frame_id, const ros::Time& stamp) {
  if (counts.size() != static_cast<std::size_t>(map.cellCount()))
    throw std::invalid_argument("countsToOccupancyGrid: " + std::to_string(counts.size()) + " counts for " +
                                std::to_string(map.cellCount()) + " cells");
  int scale = full_scale;
  if (scale <= 0) {
    scale = 1;
    for (VertexId id = 0; id < map.cellCount(); ++id)
      if (map.isFree(id)) scale = std::max(scale, counts[id]);
  }
  nav_msgs::OccupancyGrid grid = gridHeader(map, frame_id, stamp);
  for (VertexId id = 0; id < map.cellCount(); ++id) {
    std::int8_t value = -1;
    if (map.isFree(id)) {
      const int c = std::max(0, std::min(counts[id], scale));
      value = static_cast<std::int8_t>(std::lround(100.0 * c / scale));
    }
    grid.data[gridIndex(map, id)] = value;
  }
  return grid;
}

nav_msgs::Path toPathMessage(const GridMap& map, const Path& path, double z, const std::string& frame_id,
                             const ros::Time& stamp) {
  nav_msgs::Path message;
  message.header.frame_id = frame_id;
  message.header.stamp = stamp;
  message.poses.reserve(path.size());
  for (VertexId v : path) {
    if (!map.contains(v)) throw std::out_of_range("toPathMessage: vertex " + std::to_string(v) + " is not a cell");
    message.poses.push_back(toPoseStamped(Eigen::Vector3d(map.cellCenterX(v), map.cellCenterY(v), z), frame_id, stamp));
  }
  return message;
}

Eigen::Vector3d positionOf(const geometry_msgs::PoseStamped& pose) {
  return Eigen::Vector3d(pose.pose.position.x, pose.pose.position.y, pose.pose.position.z);
}

geometry_msgs::PoseStamped toPoseStamped(const Eigen::Vector3d& position, const std::string& frame_id,
                                         const ros::Time& stamp) {
  geometry_msgs::PoseStamped pose;
  pose.header.frame_id = frame_id;
  pose.header.stamp = stamp;
  pose.pose.position.x = position.x();
  pose.pose.position.y = position.y();
  pose.pose.position.z = position.z();
  pose.pose.orientation.w = 1.0;
  return pose;
}

geometry_msgs::PoseStamped toPoseStamped(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                                         const std::string& frame_id, const ros::Time& stamp) {
  geometry_msgs::PoseStamped pose = toPoseStamped(position, frame_id, stamp);
  pose.pose.orientation.w = orientation.w();
  pose.pose.orientation.x = orientation.x();
  pose.pose.orientation.y = orientation.y();
  pose.pose.orientation.z = orientation.z();
  return pose;
}

Eigen::Quaterniond orientationOf(const geometry_msgs::PoseStamped& pose) {
  const auto& q = pose.pose.orientation;
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z);
}

double yawOf(const geometry_msgs::PoseStamped& pose) {
  const auto& q = pose.pose.orientation;
  const double norm = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (!(norm > 1e-9)) return 0.0;
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

}  // namespace swarm_coverage
