#include "swarm_coverage/sim/camera_framing.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace swarm_coverage {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

TopDownFrame topViewFrame(double extent_x, double extent_y, double width_px, double height_px, double margin_px) {
  TopDownFrame frame;
  frame.scale = std::min((width_px - 2.0 * margin_px) / extent_x, (height_px - 2.0 * margin_px) / extent_y);
  frame.u = 0.5 * width_px;
  frame.v = 0.5 * height_px;
  return frame;
}

TopDownFrame frameLeftOfColourBar(double extent_x, double extent_y, double map_width_px, double height_px,
                                  double margin_px) {
  TopDownFrame frame;
  frame.scale = std::min(map_width_px / extent_x, (height_px - 2.0 * margin_px) / extent_y);
  frame.u = margin_px + 0.5 * map_width_px;
  frame.v = 0.5 * height_px;
  return frame;
}

PerspectiveFrame framePerspective(double extent_x, double extent_y, double top, double fov_deg, double elevation_deg,
                                  double aspect) {
  const Eigen::Vector3d target(0.0, 0.0, 0.5 * top);
  const double radius = 0.5 * std::sqrt(extent_x * extent_x + extent_y * extent_y + top * top);
  const double half_fov = 0.5 * fov_deg * kPi / 180.0;
  const double distance = radius / std::sin(half_fov);
  const double elevation = elevation_deg * kPi / 180.0;
  const Eigen::Vector2d towards_corner = Eigen::Vector2d(-extent_x, -extent_y).normalized();
  const Eigen::Vector3d eye =
      target + distance * Eigen::Vector3d(std::cos(elevation) * towards_corner.x(),
                                          std::cos(elevation) * towards_corner.y(), std::sin(elevation));

  // Look-at matrix (column-major), z up.
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d u = s.cross(f);
  PerspectiveFrame frame;
  const double view[16] = {s.x(), u.x(), -f.x(), 0.0, s.y(),       u.y(),       -f.y(),     0.0,
                           s.z(), u.z(), -f.z(), 0.0, -s.dot(eye), -u.dot(eye), f.dot(eye), 1.0};
  std::copy(view, view + 16, frame.view);

  // Frame the bounding box tightly: the directions to its corners, as slopes x/depth and y/depth in the
  // camera frame, span the (off-centre) frustum; then pad it and widen one side to the image's aspect.
  double left = 1e300, right = -1e300, bottom = 1e300, top_slope = -1e300;
  double nearest = 1e300, farthest = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p((corner & 1 ? 0.5 : -0.5) * extent_x, (corner & 2 ? 0.5 : -0.5) * extent_y,
                            corner & 4 ? top : 0.0);
    const Eigen::Vector3d rel = p - eye;
    const double depth = rel.dot(f);  // > 0: the camera is outside the bounding sphere
    left = std::min(left, rel.dot(s) / depth);
    right = std::max(right, rel.dot(s) / depth);
    bottom = std::min(bottom, rel.dot(u) / depth);
    top_slope = std::max(top_slope, rel.dot(u) / depth);
    nearest = std::min(nearest, depth);
    farthest = std::max(farthest, depth);
  }
  double span_x = 1.08 * (right - left), span_y = 1.08 * (top_slope - bottom);
  if (span_x < span_y * aspect) {
    span_x = span_y * aspect;
  } else {
    span_y = span_x / aspect;
  }
  const double mid_x = 0.5 * (left + right), mid_y = 0.5 * (bottom + top_slope);
  frame.near_plane = 0.5 * nearest;
  frame.far_plane = 1.5 * farthest;
  frame.left = frame.near_plane * (mid_x - 0.5 * span_x);
  frame.right = frame.near_plane * (mid_x + 0.5 * span_x);
  frame.bottom = frame.near_plane * (mid_y - 0.5 * span_y);
  frame.top = frame.near_plane * (mid_y + 0.5 * span_y);
  return frame;
}

}  // namespace swarm_coverage
