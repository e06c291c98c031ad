// Trail thinning before drawing: straight legs shrink to their ends, corners stay, tolerance respected.
#include "swarm_coverage/sim/polyline_simplification.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace swarm_coverage {
namespace {

TEST(PolylineSimplification, AStraightLegKeepsOnlyItsEnds) {
  std::vector<Eigen::Vector3d> line;
  for (int k = 0; k <= 100; ++k) line.emplace_back(0.01 * k, 0.0, 1.0);
  EXPECT_EQ(simplifyPolyline(line, 0.05), (std::vector<std::size_t>{0, 100}));
}

TEST(PolylineSimplification, AnLShapeKeepsItsCorner) {
  std::vector<Eigen::Vector3d> line;
  for (int k = 0; k <= 50; ++k) line.emplace_back(0.02 * k, 0.0, 1.0);  // 0 .. 1 m along x
  for (int k = 1; k <= 50; ++k) line.emplace_back(1.0, 0.02 * k, 1.0);  // then 1 m along y
  const std::vector<std::size_t> kept = simplifyPolyline(line, 0.05);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), 100u);
  // The corner point is the last one within the tolerance strip of the first leg: at most 2 tolerances away.
  EXPECT_LE((line[kept[1]] - Eigen::Vector3d(1.0, 0.0, 1.0)).norm(), 0.1);
}

/// Distance [m] from p to the polyline through line[kept[0]], line[kept[1]], ...
double distanceToPolyline(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& line,
                          const std::vector<std::size_t>& kept) {
  double best = (p - line[kept.front()]).norm();
  for (std::size_t k = 1; k < kept.size(); ++k) {
    const Eigen::Vector3d a = line[kept[k - 1]], b = line[kept[k]];
    const double t = std::max(0.0, std::min(1.0, (p - a).dot(b - a) / (b - a).squaredNorm()));
    best = std::min(best, (p - (a + t * (b - a))).norm());
  }
  return best;
}

TEST(PolylineSimplification, AnArcShrinksAndNoPointStraysFartherThanTwiceTheTolerance) {
  std::vector<Eigen::Vector3d> arc;  // half a circle of radius 2 m, a point every ~1.6 cm
  for (int k = 0; k <= 400; ++k) {
    const double angle = 3.14159265358979323846 * k / 400;
    arc.emplace_back(2.0 * std::cos(angle), 2.0 * std::sin(angle), 1.0);
  }
  const double tolerance = 0.02;
  const std::vector<std::size_t> kept = simplifyPolyline(arc, tolerance);
  EXPECT_LT(kept.size(), 60u);
  EXPECT_GT(kept.size(), 5u);
  for (std::size_t k = 1; k < kept.size(); ++k) EXPECT_LT(kept[k - 1], kept[k]);
  for (const Eigen::Vector3d& p : arc) EXPECT_LE(distanceToPolyline(p, arc, kept), 2.0 * tolerance);
}

TEST(PolylineSimplification, EmptyAndSinglePointLines) {
  EXPECT_TRUE(simplifyPolyline({}, 0.1).empty());
  EXPECT_EQ(simplifyPolyline({Eigen::Vector3d(1, 2, 3)}, 0.1), std::vector<std::size_t>{0});
  EXPECT_EQ(simplifyPolyline({Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, 2, 3)}, 0.1),
            (std::vector<std::size_t>{0, 1}));
}

}  // namespace
}  // namespace swarm_coverage
