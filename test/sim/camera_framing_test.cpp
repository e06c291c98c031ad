// The renderer's cameras: top-down framings fit the map inside the margin, the perspective camera sees the box.
#include "swarm_coverage/sim/camera_framing.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace swarm_coverage {
namespace {

TEST(CameraFraming, TopViewFitsTheLongerSideInsideTheMargin) {
  // A 20 m x 10 m map in an 800 x 800 image with a 16 px margin: x limits, 768 px / 20 m.
  const TopDownFrame frame = topViewFrame(20.0, 10.0, 800, 800, 16);
  EXPECT_DOUBLE_EQ(frame.scale, 768.0 / 20.0);
  const ImagePoint west_north = frame.project(-10.0, 5.0);
  EXPECT_DOUBLE_EQ(west_north.u, 16.0);
  EXPECT_DOUBLE_EQ(west_north.v, 400.0 - 5.0 * 38.4);  // north is up
  const ImagePoint centre = frame.project(0.0, 0.0);
  EXPECT_DOUBLE_EQ(centre.u, 400.0);
  EXPECT_DOUBLE_EQ(centre.v, 400.0);
}

TEST(CameraFraming, TheHeatMapFrameStaysLeftOfTheColourBar) {
  const TopDownFrame frame = frameLeftOfColourBar(10.0, 10.0, 600, 800, 16);
  EXPECT_DOUBLE_EQ(frame.scale, 60.0);  // 600 px / 10 m (the height would allow 76.8)
  EXPECT_DOUBLE_EQ(frame.project(-5.0, 0.0).u, 16.0);
  EXPECT_DOUBLE_EQ(frame.project(5.0, 0.0).u, 616.0);
}

TEST(CameraFraming, ThePerspectiveCameraSeesEveryCornerOfTheBoxFromTheOriginCorner) {
  const double ex = 20.0, ey = 10.0, top = 5.0, aspect = 4.0 / 3.0;
  const PerspectiveFrame camera = framePerspective(ex, ey, top, 40.0, 40.0, aspect);
  const Eigen::Matrix4d view = Eigen::Map<const Eigen::Matrix4d>(camera.view);  // column-major
  const Eigen::Vector3d eye = -view.topLeftCorner<3, 3>().transpose() * view.topRightCorner<3, 1>();
  EXPECT_LT(eye.x(), -ex / 2);  // above the lower-left (origin) corner
  EXPECT_LT(eye.y(), -ey / 2);
  EXPECT_NEAR(std::atan2(eye.z() - 0.5 * top, std::hypot(eye.x(), eye.y())) * 180.0 / 3.14159265358979323846, 40.0,
              1e-9);
  EXPECT_NEAR((camera.right - camera.left) / (camera.top - camera.bottom), aspect, 1e-12);
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector4d p((corner & 1 ? 0.5 : -0.5) * ex, (corner & 2 ? 0.5 : -0.5) * ey, corner & 4 ? top : 0.0,
                            1.0);
    const Eigen::Vector4d c = view * p;  // camera frame: looking down -z
    const double depth = -c.z();
    ASSERT_GT(depth, camera.near_plane);
    ASSERT_LT(depth, camera.far_plane);
    EXPECT_GT(c.x() / depth * camera.near_plane, camera.left);
    EXPECT_LT(c.x() / depth * camera.near_plane, camera.right);
    EXPECT_GT(c.y() / depth * camera.near_plane, camera.bottom);
    EXPECT_LT(c.y() / depth * camera.near_plane, camera.top);
  }
}

}  // namespace
}  // namespace swarm_coverage
