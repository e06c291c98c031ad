#include "swarm_coverage/sim/scene_renderer.h"

#include <dirent.h>
#include <gtest/gtest.h>
#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "common/test_folders.h"
#include "swarm_coverage/core/atomic_file.h"
#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/sim/png_image.h"

namespace swarm_coverage {
namespace {

// ---- helpers ---------------------------------------------------------------------------------------------

/// Decodes PNG bytes to RGB with libpng's simplified API (test-only reader). Empty image on failure.
RgbImage decodePng(const std::string& bytes) {
  png_image info;
  std::memset(&info, 0, sizeof(info));
  info.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&info, bytes.data(), bytes.size())) return RgbImage();
  info.format = PNG_FORMAT_RGB;
  RgbImage image(static_cast<int>(info.width), static_cast<int>(info.height));
  if (!png_image_finish_read(&info, nullptr, image.data().data(), 0, nullptr)) {
    png_image_free(&info);
    return RgbImage();
  }
  return image;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

RgbImage readPng(const std::string& path) { return decodePng(readFile(path)); }

std::set<std::string> listFolder(const std::string& folder) {
  std::set<std::string> names;
  DIR* dir = ::opendir(folder.c_str());
  if (dir == nullptr) return names;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (name != "." && name != "..") names.insert(name);
  }
  ::closedir(dir);
  return names;
}

/// A fresh empty folder for one test.
std::string freshFolder(const std::string& name) { return testing_support::freshTestDir("scene_renderer_" + name); }

::testing::AssertionResult hasColour(const RgbImage& image, int x, int y, Rgb expected) {
  if (!image.contains(x, y)) return ::testing::AssertionFailure() << "pixel (" << x << ", " << y << ") is outside";
  const Rgb actual = image.at(x, y);
  if (actual == expected) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "pixel (" << x << ", " << y << ") is (" << int(actual.r) << ", "
                                       << int(actual.g) << ", " << int(actual.b) << "), expected (" << int(expected.r)
                                       << ", " << int(expected.g) << ", " << int(expected.b) << ")";
}

int countPixels(const RgbImage& image, Rgb colour) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) n += image.at(x, y) == colour ? 1 : 0;
  }
  return n;
}

/// Hue in degrees [0, 360) of a saturated colour.
double hueOf(Rgb c) {
  const double r = c.r / 255.0, g = c.g / 255.0, b = c.b / 255.0;
  const double mx = std::max(r, std::max(g, b)), mn = std::min(r, std::min(g, b));
  const double d = mx - mn;
  if (d <= 0.0) return -1.0;
  double h = 0.0;
  if (mx == r) {
    h = 60.0 * std::fmod((g - b) / d, 6.0);
  } else if (mx == g) {
    h = 60.0 * ((b - r) / d + 2.0);
  } else {
    h = 60.0 * ((r - g) / d + 4.0);
  }
  return h < 0.0 ? h + 360.0 : h;
}

/// 4x4 map, 1 m cells, origin (0, 0), cell (1, 2) blocked. At 800x800 px with no margin every cell is a
/// 200x200 px square: cell (r, c) covers columns [200c, 200c+200) and rows [200r, 200r+200).
GridMap tinyMap() {
  GridMap map(4, 4);
  map.setBlocked(1, 2, true);
  return map;
}

RenderOptions noMargin() {
  RenderOptions options;
  options.margin_px = 0.0;
  return options;
}

/// No margin and no colour bar: the heat map has the top view's 200x200 px cells.
RenderOptions plainHeatMap() {
  RenderOptions options = noMargin();
  options.heat_colour_bar = false;
  return options;
}

// ---- image and PNG ---------------------------------------------------------------------------------------

TEST(RgbImage, PixelsAreAddressedFromTheTopLeft) {
  RgbImage image(3, 2, Rgb{1, 2, 3});
  image.set(2, 1, Rgb{9, 8, 7});
  EXPECT_EQ(image.at(0, 0), (Rgb{1, 2, 3}));
  EXPECT_EQ(image.at(2, 1), (Rgb{9, 8, 7}));
  EXPECT_EQ(image.data()[(1 * 3 + 2) * 3], 9);
  EXPECT_THROW(image.at(3, 0), std::out_of_range);
  EXPECT_THROW(image.set(0, -1, Rgb()), std::out_of_range);
  EXPECT_THROW(RgbImage(-1, 2), std::invalid_argument);
}

TEST(PngImage, EncodedImageDecodesToTheSamePixels) {
  RgbImage image(5, 3);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) image.set(x, y, Rgb{std::uint8_t(40 * x), std::uint8_t(80 * y), 7});
  }
  const std::string bytes = encodePng(image);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_EQ(decodePng(bytes), image);
  EXPECT_THROW(encodePng(RgbImage()), std::invalid_argument);
}

TEST(PngImage, UnwritablePathFailsCleanlyAndLeavesNothing) {
  const std::string folder = freshFolder("png_unwritable");
  const std::string blocker = folder + "/not_a_folder";
  std::ofstream(blocker) << "x";
  std::string error;
  EXPECT_FALSE(writePng(blocker + "/image.png", RgbImage(2, 2), &error));
  EXPECT_NE(error.find("not_a_folder/image.png"), std::string::npos) << error;
  EXPECT_FALSE(writePng(folder + "/empty.png", RgbImage(), &error));
  EXPECT_EQ(listFolder(folder), (std::set<std::string>{"not_a_folder"}));

  EXPECT_TRUE(writePng(folder + "/ok.png", RgbImage(2, 1, Rgb{5, 6, 7}), &error)) << error;
  EXPECT_EQ(readPng(folder + "/ok.png"), RgbImage(2, 1, Rgb{5, 6, 7}));
}

// ---- colours ---------------------------------------------------------------------------------------------

TEST(SceneColours, PaletteIsDistinctAndAwayFromTheCityGreys) {
  std::set<std::vector<int>> seen;
  for (int i = 0; i < kVehiclePaletteSize; ++i) {
    const Rgb c = vehicleColour(i);
    seen.insert({c.r, c.g, c.b});
    for (Rgb grey : {kGroundColour, kBuildingColour, kBackgroundColour, kVehicleOutlineColour}) {
      const int distance = std::abs(c.r - grey.r) + std::abs(c.g - grey.g) + std::abs(c.b - grey.b);
      EXPECT_GT(distance, 60) << "palette entry " << i;
    }
  }
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(kVehiclePaletteSize));
  EXPECT_EQ(vehicleColour(kVehiclePaletteSize + 3), vehicleColour(3));
  EXPECT_THROW(vehicleColour(-1), std::invalid_argument);
}

TEST(SceneColours, HeatScaleRunsFromBlueToRed) {
  EXPECT_NEAR(hueOf(heatColour(0.0)), 240.0, 1.0);
  EXPECT_NEAR(hueOf(heatColour(0.5)), 120.0, 1.0);
  EXPECT_NEAR(hueOf(heatColour(1.0)), 0.0, 1.0);
  double previous = 1000.0;
  for (int k = 0; k <= 20; ++k) {
    const double hue = hueOf(heatColour(k / 20.0));
    EXPECT_LT(hue, previous) << "t = " << k / 20.0;
    previous = hue;
  }
  EXPECT_EQ(heatColour(-3.0), heatColour(0.0));
  EXPECT_EQ(heatColour(7.0), heatColour(1.0));
}

// ---- top view --------------------------------------------------------------------------------------------

TEST(SceneRenderer, TopViewShowsBuildingsTrailsAndGroundWhereExpected) {
  const GridMap map = tinyMap();
  SceneRenderer renderer(map, 10.0, noMargin());
  SceneState state;
  // Trail 0 along the bottom row (row 3, y = 0.5 m) at 2 m altitude, trail 1 down column 0 from row 0 to
  // row 2 (x = 0.5 m), trail 2 straight over the building (row 1, x from 1.5 to 3.5 m), below its roof.
  state.trails.push_back({{0.5, 0.5, 2.0}, {1.5, 0.5, 2.0}, {2.5, 0.5, 2.0}, {3.5, 0.5, 2.0}});
  state.trails.push_back({{0.5, 3.5, 2.0}, {0.5, 2.5, 2.0}, {0.5, 1.5, 2.0}});
  state.trails.push_back({{1.5, 2.3, 2.0}, {3.5, 2.3, 2.0}});
  const RgbImage image = renderer.renderTopView(state);
  ASSERT_EQ(image.width(), 800);
  ASSERT_EQ(image.height(), 800);

  EXPECT_TRUE(hasColour(image, 500, 300, kBuildingColour));   // centre of blocked cell (1, 2)
  EXPECT_TRUE(hasColour(image, 560, 250, kBuildingColour));   // elsewhere on its roof
  EXPECT_TRUE(hasColour(image, 500, 500, kGroundColour));     // free cell (2, 2), away from trails
  EXPECT_TRUE(hasColour(image, 700, 100, kGroundColour));     // free cell (0, 3)
  EXPECT_TRUE(hasColour(image, 300, 700, vehicleColour(0)));  // on trail 0, between cells (3, 1), (3, 2)
  EXPECT_TRUE(hasColour(image, 300, 701, vehicleColour(0)));  // 4 px thick: rows 698..701
  EXPECT_TRUE(hasColour(image, 300, 690, kGroundColour));     // just beside it
  EXPECT_TRUE(hasColour(image, 100, 300, vehicleColour(1)));  // on trail 1, cell (1, 0)
  EXPECT_TRUE(hasColour(image, 110, 300, kGroundColour));
  EXPECT_TRUE(hasColour(image, 500, 340, vehicleColour(2)));  // trail 2 over the roof (y = 2.3 m -> v = 340)
  EXPECT_TRUE(hasColour(image, 100, 700, vehicleColour(0)));  // trail 0 reaches the centre of cell (3, 0)
  EXPECT_TRUE(hasColour(image, 100, 500, vehicleColour(1)));  // trail 1 ends at the centre of cell (2, 0)
  EXPECT_TRUE(hasColour(image, 100, 520, kGroundColour));     // and goes no further
}

TEST(SceneRenderer, TopViewMarksVehiclesWithARim) {
  SceneRenderer renderer(tinyMap(), 10.0, noMargin());
  SceneState state;
  state.vehicles = {{3.5, 3.5, 2.0}, {0.5, 0.5, 2.0}};  // centres of cells (0, 3) and (3, 0)
  const RgbImage image = renderer.renderTopView(state);
  // Marker 14 px, rim 2 px: colour over [693, 707), black over [691, 709) around (700, 100).
  EXPECT_TRUE(hasColour(image, 700, 100, vehicleColour(0)));
  EXPECT_TRUE(hasColour(image, 694, 106, vehicleColour(0)));
  EXPECT_TRUE(hasColour(image, 708, 100, kVehicleOutlineColour));
  EXPECT_TRUE(hasColour(image, 700, 91, kVehicleOutlineColour));
  EXPECT_TRUE(hasColour(image, 712, 100, kGroundColour));
  EXPECT_TRUE(hasColour(image, 100, 700, vehicleColour(1)));
}

/// Points every `step` [m] from a to b, without b.
void appendDense(std::vector<Eigen::Vector3d>* trail, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double step) {
  const int n = static_cast<int>(std::round((b - a).norm() / step));
  for (int k = 0; k < n; ++k) trail->push_back(a + (b - a) * (static_cast<double>(k) / n));
}

int countDifferentPixels(const RgbImage& a, const RgbImage& b) {
  int n = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) n += a.at(x, y) != b.at(x, y) ? 1 : 0;
  }
  return n;
}

TEST(SceneRenderer, DenseTrailsLookLikeTheirCorners) {
  // A simulator logs thousands of points per leg; the picture must be that of the corner polyline, with the
  // corners and the turning point of a U-turn kept.
  SceneRenderer renderer(tinyMap(), 10.0, noMargin());
  const Eigen::Vector3d a(0.5, 0.5, 2.0), b(3.5, 0.5, 2.0), c(3.5, 3.5, 2.0), d(2.5, 3.5, 2.0);
  SceneState sparse, dense;
  sparse.trails.push_back({a, b, c, d});
  dense.trails.emplace_back();
  appendDense(&dense.trails[0], a, b, 0.001);
  appendDense(&dense.trails[0], b, c, 0.001);
  appendDense(&dense.trails[0], c, d, 0.001);
  dense.trails[0].push_back(d);
  const RgbImage sparse_image = renderer.renderTopView(sparse);
  const RgbImage dense_image = renderer.renderTopView(dense);
  EXPECT_LT(countDifferentPixels(sparse_image, dense_image), 20);
  EXPECT_TRUE(hasColour(dense_image, 700, 700, vehicleColour(0)));  // corner b
  EXPECT_TRUE(hasColour(dense_image, 700, 100, vehicleColour(0)));  // corner c

  // Out along row 3 and back: the far end (x = 3.5 m -> u = 700) stays drawn.
  SceneState u_turn;
  u_turn.trails.emplace_back();
  appendDense(&u_turn.trails[0], a, b, 0.001);
  appendDense(&u_turn.trails[0], b, a, 0.001);
  u_turn.trails[0].push_back(a);
  const RgbImage u_image = renderer.renderTopView(u_turn);
  EXPECT_TRUE(hasColour(u_image, 699, 700, vehicleColour(0)));
  EXPECT_TRUE(hasColour(u_image, 500, 700, vehicleColour(0)));
}

TEST(SceneRenderer, TopViewFitsANonSquareMapCentredInsideTheMargin) {
  GridMap map(4, 2);  // 8 m x 4 m with 2 m cells, origin (10, -3)
  map.setCellSize(2.0);
  map.setOrigin(10.0, -3.0);
  map.setBlocked(0, 3, true);
  RenderOptions options;
  options.width = 400;
  options.height = 300;
  options.margin_px = 20.0;
  SceneRenderer renderer(map, 5.0, options);
  // Scale min((400 - 40) / 8, (300 - 40) / 4) = 45 px/m: the map spans u in [20, 380), v in [60, 240).
  const ImagePoint corner = renderer.projectTopView(10.0, 1.0);  // top-left corner of the map
  EXPECT_DOUBLE_EQ(corner.u, 20.0);
  EXPECT_DOUBLE_EQ(corner.v, 60.0);
  const ImagePoint blocked = renderer.projectTopView(map.cellCenterX(3), map.cellCenterY(3));
  EXPECT_DOUBLE_EQ(blocked.u, 335.0);
  EXPECT_DOUBLE_EQ(blocked.v, 105.0);

  const RgbImage image = renderer.renderTopView(SceneState());
  ASSERT_EQ(image.width(), 400);
  ASSERT_EQ(image.height(), 300);
  EXPECT_TRUE(hasColour(image, 335, 105, kBuildingColour));
  EXPECT_TRUE(hasColour(image, 60, 200, kGroundColour));      // cell (1, 0)
  EXPECT_TRUE(hasColour(image, 200, 30, kBackgroundColour));  // above the map
  EXPECT_TRUE(hasColour(image, 200, 270, kBackgroundColour));
  EXPECT_TRUE(hasColour(image, 10, 150, kBackgroundColour));  // the margin
  EXPECT_TRUE(hasColour(image, 385, 150, kBackgroundColour));
}

TEST(SceneRenderer, TopViewOfTheCityMapHasABuildingOnEveryBlockedCell) {
  const GridMap city = loadMap(std::string(SWARM_COVERAGE_SOURCE_DIR) + "/maps/city_20x20.txt");
  ASSERT_EQ(city.cellCount(), 400);
  SceneRenderer renderer(city, 12.0);  // default 800x800, 16 px margin: 38.4 px cells
  const RgbImage image = renderer.renderTopView(SceneState());
  int buildings = 0;
  for (VertexId id = 0; id < city.cellCount(); ++id) {
    const ImagePoint p = renderer.projectTopView(city.cellCenterX(id), city.cellCenterY(id));
    const int x = static_cast<int>(p.u), y = static_cast<int>(p.v);
    EXPECT_TRUE(hasColour(image, x, y, city.isBlocked(id) ? kBuildingColour : kGroundColour)) << "cell " << id;
    buildings += city.isBlocked(id) ? 1 : 0;
  }
  EXPECT_GT(buildings, 100);
  EXPECT_TRUE(hasColour(image, 8, 400, kBackgroundColour));  // the margin
}

TEST(SceneRenderer, GridLinesCanBeSwitchedOffAndVanishOnTinyCells) {
  RenderOptions options = noMargin();
  options.draw_grid = false;
  SceneRenderer plain(tinyMap(), 10.0, options);
  SceneRenderer gridded(tinyMap(), 10.0, noMargin());
  const RgbImage without_grid = plain.renderTopView(SceneState());
  const RgbImage with_grid = gridded.renderTopView(SceneState());
  // Without the grid the picture has exactly two colours: 15 ground cells and one roof.
  EXPECT_EQ(countPixels(without_grid, kBuildingColour), 200 * 200);
  EXPECT_EQ(countPixels(without_grid, kGroundColour), 15 * 200 * 200);
  EXPECT_GT(countPixels(with_grid, kGridLineColour), 3 * 800);
  EXPECT_EQ(countPixels(with_grid, kBuildingColour), 200 * 200);  // roofs cover the grid

  // 5 px cells are below kMinGridCellPx = 6: no grid; 8 px cells get one.
  RenderOptions small = plainHeatMap();
  small.width = small.height = 200;
  SceneRenderer fine(GridMap(40, 40), 10.0, small), coarse(GridMap(25, 25), 10.0, small);
  EXPECT_EQ(countPixels(fine.renderTopView(SceneState()), kGridLineColour), 0);
  EXPECT_EQ(countPixels(fine.renderHeatMap(std::vector<int>(1600, 0)), kGridLineColour), 0);
  EXPECT_GT(countPixels(coarse.renderTopView(SceneState()), kGridLineColour), 2 * 200);
  EXPECT_GT(countPixels(coarse.renderHeatMap(std::vector<int>(625, 0)), kGridLineColour), 2 * 200);
}

// ---- heat map --------------------------------------------------------------------------------------------

TEST(SceneRenderer, HeatMapColoursCellsByVisitCount) {
  const GridMap map = tinyMap();
  SceneRenderer renderer(map, 10.0, plainHeatMap());
  // Free cells get counts 0, 1, 2, ... in id order (cell 6 is blocked and gets a large count it must ignore).
  std::vector<int> counts(16, 0);
  int next = 0;
  for (VertexId id = 0; id < 16; ++id) counts[id] = map.isFree(id) ? next++ : 99;
  const RgbImage image = renderer.renderHeatMap(counts);
  auto centre = [&](VertexId id) { return image.at(200 * map.colOf(id) + 100, 200 * map.rowOf(id) + 100); };

  EXPECT_EQ(centre(6), kHeatBlockedColour);
  EXPECT_EQ(centre(0), kHeatUnvisitedColour);  // count 0
  EXPECT_EQ(centre(15), heatColour(1.0));      // the largest count (14) is red
  EXPECT_EQ(centre(1), heatColour(1.0 / 14));
  double previous_hue = 1000.0;
  for (VertexId id = 1; id < 16; ++id) {
    if (id == 6) continue;
    const double hue = hueOf(centre(id));
    EXPECT_LT(hue, previous_hue) << "cell " << id << " with " << counts[id] << " visits";
    previous_hue = hue;
  }
}

TEST(SceneRenderer, HeatMapScaleCanBeFixed) {
  RenderOptions options = plainHeatMap();
  options.heat_max_count = 28;
  SceneRenderer renderer(tinyMap(), 10.0, options);
  std::vector<int> counts(16, 14);
  counts[5] = 28;
  counts[9] = 40;  // above the scale: clamped to red
  const RgbImage image = renderer.renderHeatMap(counts);
  EXPECT_TRUE(hasColour(image, 100, 100, heatColour(0.5)));  // cell 0: 14 of 28 is green
  EXPECT_TRUE(hasColour(image, 300, 300, heatColour(1.0)));  // cell 5
  EXPECT_TRUE(hasColour(image, 300, 500, heatColour(1.0)));  // cell 9
  EXPECT_THROW(renderer.renderHeatMap(std::vector<int>(15, 1)), std::invalid_argument);
  counts[0] = -1;
  EXPECT_THROW(renderer.renderHeatMap(counts), std::invalid_argument);
}

/// Rightmost column in [x0, x1) x [y0, y1) with the label colour; -1 if none.
int rightmostLabelColumn(const RgbImage& image, int x0, int x1, int y0, int y1) {
  int rightmost = -1;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      if (image.at(x, y) == kLabelColour) rightmost = std::max(rightmost, x);
    }
  }
  return rightmost;
}

TEST(SceneRenderer, HeatMapHasALabelledColourBar) {
  const GridMap map = tinyMap();
  SceneRenderer renderer(map, 10.0, noMargin());
  // 800 px: glyph unit 2 px, strip 80 px, so the map gets 720 px: 180 px cells, centred at (360, 400).
  const ImagePoint blocked = renderer.projectHeatMap(map.cellCenterX(6), map.cellCenterY(6));
  EXPECT_DOUBLE_EQ(blocked.u, 450.0);
  EXPECT_DOUBLE_EQ(blocked.v, 310.0);
  int left = 0, right = 0, top = 0, bottom = 0;
  ASSERT_TRUE(renderer.heatColourBar(&left, &right, &top, &bottom));
  EXPECT_EQ(left, 728);  // map edge 720 + 4 units
  EXPECT_EQ(right, 740);
  EXPECT_EQ(top, 40);
  EXPECT_EQ(bottom, 760);

  std::vector<int> counts(16, 3);
  counts[0] = 14;
  const RgbImage image = renderer.renderHeatMap(counts);
  EXPECT_TRUE(hasColour(image, 450, 310, kHeatBlockedColour));
  EXPECT_TRUE(hasColour(image, 90, 130, heatColour(1.0)));        // cell 0
  EXPECT_TRUE(hasColour(image, 724, 400, kBackgroundColour));     // between map and bar
  EXPECT_TRUE(hasColour(image, 734, top, heatColour(1.0)));       // the bar: red at the top ...
  EXPECT_TRUE(hasColour(image, 734, bottom - 1, heatColour(0)));  // ... blue at the bottom
  EXPECT_TRUE(hasColour(image, left - 1, 400, kLabelColour));     // its frame
  double previous_hue = -1.0;
  for (int y = top; y < bottom; y += 40) {
    const double hue = hueOf(image.at(734, y));
    EXPECT_GT(hue, previous_hue) << "row " << y;
    previous_hue = hue;
  }
  // Labels right of the bar: "14" at the top is wider than "0" at the bottom (4 units = 8 px per digit).
  const int top_label = rightmostLabelColumn(image, right + 1, 800, top - 6, top + 6);
  const int bottom_label = rightmostLabelColumn(image, right + 1, 800, bottom - 6, bottom + 6);
  EXPECT_EQ(top_label, right + 4 + 8 + 5);  // second glyph's last column
  EXPECT_EQ(bottom_label, right + 4 + 5);

  SceneRenderer without_bar(map, 10.0, plainHeatMap());
  EXPECT_FALSE(without_bar.heatColourBar(&left, &right, &top, &bottom));
  EXPECT_DOUBLE_EQ(without_bar.projectHeatMap(1.0, 2.0).u, without_bar.projectTopView(1.0, 2.0).u);
  EXPECT_EQ(countPixels(without_bar.renderHeatMap(counts), kLabelColour), 0);
}

// ---- perspective view ------------------------------------------------------------------------------------

/// Mean image row of the pixels with the roof colour; -1 if there are none.
double meanRoofRow(const RgbImage& image) {
  double sum = 0.0;
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (image.at(x, y) == kBuildingColour) {
        sum += y;
        ++n;
      }
    }
  }
  return n == 0 ? -1.0 : sum / n;
}

TEST(SceneRenderer, PerspectiveViewShowsTheCityFromTheOriginCorner) {
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  GridMap map(4, 4);
  map.setBlocked(0, 3, true);  // the corner far from the camera (the map origin is below row 3, col 0)
  map.setBlocked(3, 0, true);  // the corner next to the camera
  SceneRenderer renderer(map, 1.5, options);
  SceneState state;
  state.trails.push_back({{0.5, 1.5, 0.5}, {3.5, 1.5, 0.5}});  // along row 2, in the open
  const RgbImage image = renderer.renderPerspectiveView(state);
  ASSERT_EQ(image.width(), 320);
  ASSERT_EQ(image.height(), 240);

  std::set<std::vector<int>> colours;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const Rgb c = image.at(x, y);
      colours.insert({c.r, c.g, c.b});
    }
  }
  EXPECT_GE(colours.size(), 5u);  // background, ground, roofs, walls in two shades, the trail
  EXPECT_GT(countPixels(image, kBuildingColour), 100);
  EXPECT_GT(countPixels(image, kGroundColour), 1000);
  EXPECT_GT(countPixels(image, vehicleColour(0)), 50);
  EXPECT_TRUE(hasColour(image, 0, 0, kBackgroundColour));
  EXPECT_TRUE(hasColour(image, 319, 0, kBackgroundColour));

  // Near things appear low in the picture, far things high: compare one building at a time.
  GridMap near_only(4, 4), far_only(4, 4);
  near_only.setBlocked(3, 0, true);
  far_only.setBlocked(0, 3, true);
  SceneRenderer near_renderer(near_only, 1.5, options), far_renderer(far_only, 1.5, options);
  const double near_row = meanRoofRow(near_renderer.renderPerspectiveView(SceneState()));
  const double far_row = meanRoofRow(far_renderer.renderPerspectiveView(SceneState()));
  EXPECT_GT(near_row, 120.0);
  EXPECT_GT(far_row, 0.0);
  EXPECT_LT(far_row, 120.0);
}

TEST(SceneRenderer, PerspectiveViewHidesATrailBehindABuilding) {
  // Seen from the lower-left corner, a low trail just behind (north-east of) a tall block is hidden; the same
  // trail far above it is not.
  GridMap map(3, 3);
  map.setBlocked(1, 1, true);
  SceneRenderer renderer(map, 3.0, RenderOptions());
  SceneState low, high;
  low.trails.push_back({{2.5, 2.5, 0.1}, {2.6, 2.6, 0.1}});
  high.trails.push_back({{2.5, 2.5, 6.0}, {2.6, 2.6, 6.0}});
  EXPECT_EQ(countPixels(renderer.renderPerspectiveView(low), vehicleColour(0)), 0);
  EXPECT_GT(countPixels(renderer.renderPerspectiveView(high), vehicleColour(0)), 0);
}

// ---- files -----------------------------------------------------------------------------------------------

TEST(SceneRenderer, WriteImagesWritesTheRenderedPictures) {
  const std::string folder = freshFolder("write_images") + "/run/pictures";  // created on demand
  SceneRenderer renderer(tinyMap(), 10.0, noMargin());
  SceneState state;
  state.trails.push_back({{0.5, 0.5, 2.0}, {3.5, 0.5, 2.0}});
  state.visit_counts = std::vector<int>(16, 1);
  std::vector<std::string> written = renderer.writeImages(state, folder);
  ASSERT_EQ(written, (std::vector<std::string>{folder + "/top_view.png", folder + "/perspective_view.png",
                                               folder + "/heat_map.png"}));
  EXPECT_EQ(listFolder(folder), (std::set<std::string>{"top_view.png", "perspective_view.png", "heat_map.png"}));
  const RgbImage top = readPng(written[0]);
  EXPECT_EQ(top, renderer.renderTopView(state));
  EXPECT_TRUE(hasColour(top, 500, 300, kBuildingColour));
  EXPECT_TRUE(hasColour(top, 300, 700, vehicleColour(0)));
  EXPECT_EQ(readPng(written[1]), renderer.renderPerspectiveView(state));
  EXPECT_EQ(readPng(written[2]), renderer.renderHeatMap(state.visit_counts));

  // Without visit counts there is no heat map.
  const std::string other = freshFolder("write_images_no_heat");
  state.visit_counts.clear();
  written = renderer.writeImages(state, other);
  EXPECT_EQ(written.size(), 2u);
  EXPECT_EQ(listFolder(other), (std::set<std::string>{"top_view.png", "perspective_view.png"}));
}

/// The message of the FileWriteError that `write` throws ("" and a test failure when it throws none).
template <class Write>
std::string fileWriteError(Write write) {
  try {
    write();
  } catch (const FileWriteError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no FileWriteError";
  return "";
}

TEST(SceneRenderer, WriteImagesFailsCleanlyOnAnUnwritableFolder) {
  const std::string folder = freshFolder("write_images_unwritable");
  const std::string blocker = folder + "/plain_file";
  std::ofstream(blocker) << "x";
  SceneRenderer renderer(tinyMap(), 10.0, noMargin());
  SceneState state;
  state.visit_counts = std::vector<int>(16, 1);
  const std::string error = fileWriteError([&] { renderer.writeImages(state, blocker + "/pictures"); });
  EXPECT_NE(error.find("not a directory"), std::string::npos) << error;
  EXPECT_NE(error.find(blocker), std::string::npos) << error;
  EXPECT_THROW(renderer.writeFrame(state, blocker, 0), FileWriteError);
  EXPECT_EQ(listFolder(folder), (std::set<std::string>{"plain_file"}));

  // One picture's name taken by a folder: nothing is written, not even the other pictures.
  const std::string taken = freshFolder("write_images_taken");
  ASSERT_EQ(::mkdir((taken + "/perspective_view.png").c_str(), 0755), 0);
  EXPECT_NE(fileWriteError([&] { renderer.writeImages(state, taken); }).find("perspective_view.png"),
            std::string::npos);
  EXPECT_EQ(listFolder(taken), (std::set<std::string>{"perspective_view.png"}));

  // Bad input is a broken contract: thrown before anything is written.
  state.trails.push_back({{0.5, std::numeric_limits<double>::quiet_NaN(), 2.0}});
  try {
    renderer.writeImages(state, folder);
    FAIL() << "a non-finite trail point was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
  EXPECT_EQ(listFolder(folder), (std::set<std::string>{"plain_file"}));
}

TEST(SceneRenderer, FramesAreNumberedTopViews) {
  const std::string folder = freshFolder("frames") + "/video";
  SceneRenderer renderer(tinyMap(), 10.0, noMargin());
  SceneState state;
  state.trails.push_back({{0.5, 0.5, 2.0}});
  EXPECT_EQ(renderer.writeFrame(state, folder, 0), folder + "/frame_00000.png");
  state.trails[0].push_back({3.5, 0.5, 2.0});
  EXPECT_EQ(renderer.writeFrame(state, folder, 12), folder + "/frame_00012.png");
  EXPECT_EQ(listFolder(folder), (std::set<std::string>{"frame_00000.png", "frame_00012.png"}));
  EXPECT_TRUE(hasColour(readPng(folder + "/frame_00000.png"), 300, 700, kGroundColour));  // trail not yet there
  EXPECT_TRUE(hasColour(readPng(folder + "/frame_00012.png"), 300, 700, vehicleColour(0)));
  EXPECT_EQ(SceneRenderer::framePath("f", 123456), "f/frame_123456.png");
  EXPECT_THROW(SceneRenderer::framePath("f", -1), std::invalid_argument);
}

TEST(SceneRenderer, RejectsBrokenContracts) {
  RenderOptions options;
  EXPECT_THROW(SceneRenderer(GridMap(), 10.0, options), std::invalid_argument);
  EXPECT_THROW(SceneRenderer(tinyMap(), 0.0, options), std::invalid_argument);
  EXPECT_THROW(SceneRenderer(tinyMap(), std::nan(""), options), std::invalid_argument);
  options.width = 0;
  EXPECT_THROW(SceneRenderer(tinyMap(), 10.0, options), std::invalid_argument);
  options = RenderOptions();
  options.margin_px = 400.0;
  EXPECT_THROW(SceneRenderer(tinyMap(), 10.0, options), std::invalid_argument);
  options = RenderOptions();
  options.trail_width_px = 0.5;
  EXPECT_THROW(SceneRenderer(tinyMap(), 10.0, options), std::invalid_argument);
  options = RenderOptions();
  options.camera_elevation_deg = 90.0;
  EXPECT_THROW(SceneRenderer(tinyMap(), 10.0, options), std::invalid_argument);
  SceneRenderer renderer(tinyMap(), 10.0);
  SceneState state;
  state.vehicles.push_back({std::numeric_limits<double>::infinity(), 0.0, 0.0});
  EXPECT_THROW(renderer.renderTopView(state), std::invalid_argument);
  EXPECT_THROW(renderer.renderPerspectiveView(state), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
