/// @file conversions.h
/// The one place where ROS messages meet the core types (house style: grid_map's GridMapRosConverter).
/// Every converter is round-trip tested without a roscore (test/ros/conversions_test.cpp).
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/time.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "swarm_coverage/CountUpdateStamped.h"
#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/online/count_map.h"

namespace swarm_coverage {

/// The message of a core count update (topic updateLRTACount, thesis Fig. 3.1), stamped `stamp`.
CountUpdateStamped toMessage(const CountUpdate& update, const ros::Time& stamp);

/// The core count update of a message (the header is dropped).
CountUpdate fromMessage(const CountUpdateStamped& message);

/// Occupancy value written for a blocked cell, and the smallest value read back as blocked.
constexpr std::int8_t kOccupiedValue = 100;
constexpr std::int8_t kOccupiedThreshold = 50;

/// A GridMap as nav_msgs/OccupancyGrid (free 0, blocked 100), in frame `frame_id`.
///
/// Row flip: OccupancyGrid data start at the cell at info.origin and go row by row towards +y, so its row 0
/// is the BOTTOM map row; our row 0 is the TOP one (first text line / top image row, interfaces.md). Our
/// cell (r, c) is data[(height - 1 - r) * width + c]. info.resolution = cell size [m]; info.origin.position
/// (x, y) = GridMap origin [m] (both are the lower-left corner of the bottom row), orientation identity, z 0.
nav_msgs::OccupancyGrid toOccupancyGrid(const GridMap& map, const std::string& frame_id, const ros::Time& stamp);

/// The GridMap of an OccupancyGrid (inverse of toOccupancyGrid, same row flip): values >= kOccupiedThreshold and
/// unknown (-1) cells are blocked, the rest free.
/// @throw std::invalid_argument if data.size() != width * height, the resolution is not positive, or the
/// origin is rotated (only identity orientations are supported).
GridMap fromOccupancyGrid(const nav_msgs::OccupancyGrid& grid);

/// A per-cell count array (indexed by vertex id, e.g. visit counts) as an OccupancyGrid for rviz: free cells get
/// round(100 * min(count, full_scale) / full_scale), blocked cells -1 (unknown, drawn apart from the counts).
/// `full_scale` is the count drawn as 100; <= 0 means the largest count (at least 1). Same frame and row flip as
/// toOccupancyGrid. @throw std::invalid_argument if counts.size() != map.cellCount().
nav_msgs::OccupancyGrid countsToOccupancyGrid(const GridMap& map, const std::vector<int>& counts, int full_scale,
                                              const std::string& frame_id, const ros::Time& stamp);

/// A vertex path as nav_msgs/Path: one pose per vertex at its cell centre (GridMap::cellCenterX/Y) and height
/// `z` [m], identity orientation, every pose stamped `stamp` in `frame_id`.
/// @throw std::out_of_range for a vertex outside the map.
nav_msgs::Path toPathMessage(const GridMap& map, const Path& path, double z, const std::string& frame_id,
                             const ros::Time& stamp);

/// The position of a pose [m].
Eigen::Vector3d positionOf(const geometry_msgs::PoseStamped& pose);

/// A pose at `position` [m] with identity orientation.
geometry_msgs::PoseStamped toPoseStamped(const Eigen::Vector3d& position, const std::string& frame_id,
                                         const ros::Time& stamp);

/// A pose at `position` [m] with `orientation` (body to world, e.g. SimWorld's VehicleState::orientation).
geometry_msgs::PoseStamped toPoseStamped(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                                         const std::string& frame_id, const ros::Time& stamp);

/// The orientation of a pose (body to world), as stored (not normalised).
Eigen::Quaterniond orientationOf(const geometry_msgs::PoseStamped& pose);

/// Yaw [rad] of a pose's orientation, in (-pi, pi]: the heading about +z of the ZYX Euler angles; 0 for a
/// zero (unset) quaternion, which geometry_msgs gives when a publisher leaves the orientation out.
double yawOf(const geometry_msgs::PoseStamped& pose);

}  // namespace swarm_coverage
