/// @file scene_renderer.h
/// Headless pictures of a coverage run through OSMesa (software OpenGL, no display, no GPU): a top-down and a
/// perspective view of the city with every vehicle's trail in its own colour (thesis Figs. 5.4/5.5) and the
/// visit-count heat map (thesis Figs. 3.2-3.5). Issue 6 part 5. Takes plain data, no physics engine types.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/sim/camera_framing.h"
#include "swarm_coverage/sim/rgb_image.h"

namespace swarm_coverage {

class OffscreenContext;
struct SceneMesh;

/// OSMesa or OpenGL failed (no context, an OpenGL error while drawing).
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Fixed colours of the pictures.
/// Top and perspective views: white background, light grey ground, grey buildings (their top faces exactly
/// kBuildingColour; side walls darker in the perspective view), trails in the vehicle palette.
constexpr Rgb kBackgroundColour{255, 255, 255};
constexpr Rgb kGroundColour{225, 225, 218};
constexpr Rgb kGridLineColour{200, 200, 193};
constexpr Rgb kBuildingColour{120, 124, 136};
constexpr Rgb kVehicleOutlineColour{0, 0, 0};
/// Heat map: blocked cells dark grey, never visited free cells white, others heatColour(); black labels.
constexpr Rgb kHeatBlockedColour{40, 40, 40};
constexpr Rgb kHeatUnvisitedColour{255, 255, 255};
constexpr Rgb kLabelColour{0, 0, 0};

/// Smallest on-screen cell [px] for which RenderOptions::draw_grid draws cell borders.
constexpr double kMinGridCellPx = 6.0;

/// Number of distinct trail colours; vehicle i uses palette entry i mod kVehiclePaletteSize.
constexpr int kVehiclePaletteSize = 10;

/// Colour of vehicle `index`'s trail and marker: the Tableau-10 palette with its grey replaced by dark indigo
/// so that no trail colour is close to the ground or building grey. Entries 0..9: blue (31, 119, 180),
/// orange (255, 127, 14), green (44, 160, 44), red (214, 39, 40), purple (148, 103, 189), brown (140, 86, 75),
/// pink (227, 119, 194), indigo (57, 59, 121), olive (188, 189, 34), cyan (23, 190, 207).
/// @throw std::invalid_argument for a negative index.
Rgb vehicleColour(int index);

/// The heat map's colour scale: fully saturated hues at value 0.95 from blue (hue 240 deg, t = 0, fewest
/// visits) through cyan, green and yellow to red (hue 0 deg, t = 1, most visits), linear in hue like the
/// jet-style colour bars of thesis Figs. 3.2-3.5. `t` is clamped to [0, 1].
Rgb heatColour(double t);

/// Image size and drawing parameters.
struct RenderOptions {
  int width = 800;                ///< image width [px], 1..16384
  int height = 800;               ///< image height [px], 1..16384
  double margin_px = 16.0;        ///< blank border around the map in the top-down views [px], >= 0
  double trail_width_px = 4.0;    ///< trail line width [px], in [1, 255]
  double vehicle_size_px = 14.0;  ///< side of a vehicle's square marker [px], in [1, 250]
  /// Thin cell borders on the ground (top view) and in the heat map; left out anyway when a cell is smaller
  /// than kMinGridCellPx on screen, where lines would merge into a grey wash.
  bool draw_grid = true;
  int heat_max_count = 0;  ///< visits mapped to the hottest colour; 0 = the largest count of a free cell
  /// Heat map: a vertical colour bar right of the map, heatColour(0) at the bottom labelled "0" and
  /// heatColour(1) at the top labelled with the count it stands for (like the thesis's colour bars). It takes
  /// a strip of 40 glyph units (a unit is max(1, round(min(width, height) / 400)) px) off the map's width and
  /// is left out when that would leave the map less than half the image width.
  bool heat_colour_bar = true;
  /// Perspective view, in (0, 120) deg: the camera stands where the scene's bounding sphere just fills a
  /// cone of this opening angle (smaller = farther away = flatter perspective); the picture is then framed
  /// tightly around the scene's bounding box.
  double perspective_fov_deg = 40;
  double camera_elevation_deg = 40;  ///< perspective view: camera elevation above the ground plane (0, 89]
};

/// What changes during a run: trails, current positions and visit counts. All positions are in the map frame
/// of GridMap (x, y [m], see grid_map.h) with z [m] the altitude above the ground.
struct SceneState {
  /// trails[i]: the points vehicle i flew through, in order; drawn as a polyline in vehicleColour(i). Dense
  /// trails are fine (they are simplified to within about half a top-view pixel before drawing), but sampling
  /// them every few centimetres rather than every physics step keeps memory small.
  std::vector<std::vector<Eigen::Vector3d>> trails;
  /// Optional current positions; vehicles[i] is drawn as a square marker in vehicleColour(i) with a black rim.
  std::vector<Eigen::Vector3d> vehicles;
  /// Optional visits per cell id (size map.cellCount(), values >= 0); needed only for the heat map.
  std::vector<int> visit_counts;
};

/// Renders pictures of one city (the jobs around it have their own files: the OSMesa context
/// src/sim/offscreen_context.h, the meshes src/sim/scene_meshes.h, the cameras camera_framing.h, the label digits
/// bitmap_digits.h, the trail thinning polyline_simplification.h): a GridMap whose blocked cells are buildings (boxes
/// of one cell each, all `building_height` tall) on a ground plane covering the map.
///
/// Top-down views (top view, heat map) are orthographic, north (row 0) up, the map extent scaled uniformly to
/// fit the image inside margin_px and centred (in the heat map, centred in the part left of the colour bar;
/// projectTopView and projectHeatMap give the exact mappings). The perspective view
/// looks at the map centre from above the map's lower-left (origin) corner, at camera_elevation_deg, from the
/// distance at which the bounding sphere of the scene (the map, its buildings and the highest trail point or
/// vehicle) fills perspective_fov_deg; the frustum is then fitted to the scene's bounding box plus 4% per side.
/// In the top view trails and markers are drawn over the buildings; in the perspective view they are
/// depth-tested, so buildings hide them.
///
/// Owns an OSMesa context and its colour buffer. Not thread-safe: use one renderer from one thread at a time.
class SceneRenderer {
 public:
  /// @throw std::invalid_argument for an empty map, a non-finite or non-positive building height or invalid
  /// options; RenderError if the OSMesa context cannot be created.
  SceneRenderer(const GridMap& map, double building_height, const RenderOptions& options = RenderOptions());
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  const GridMap& map() const { return map_; }
  const RenderOptions& options() const { return options_; }

  /// Top-down orthographic view: ground, buildings, trails and vehicle markers (thesis Figs. 5.4/5.5).
  /// @throw std::invalid_argument for a non-finite point; RenderError if OpenGL fails.
  RgbImage renderTopView(const SceneState& state);
  /// Perspective view from the elevated lower-left corner. @throw as renderTopView.
  RgbImage renderPerspectiveView(const SceneState& state);
  /// Top-down visit-count heat map: free cells coloured heatColour(count / max) (white if never visited),
  /// blocked cells kHeatBlockedColour; max is options().heat_max_count or, when 0, the largest count of a free cell.
  /// @throw std::invalid_argument unless visit_counts has map().cellCount() entries, all >= 0;
  /// RenderError if OpenGL fails.
  RgbImage renderHeatMap(const std::vector<int>& visit_counts);

  /// Where the map point (x, y) [m] lands in the top view.
  ImagePoint projectTopView(double x, double y) const;
  /// Where the map point (x, y) [m] lands in the heat map (as in the top view unless a colour bar is drawn).
  ImagePoint projectHeatMap(double x, double y) const;
  /// Heat map colour bar, when drawn: its image columns [left, right) and rows [top, bottom) [px].
  /// Returns false if the heat map has no colour bar.
  bool heatColourBar(int* left, int* right, int* top, int* bottom) const;

  /// File names written by writeImages inside its folder.
  static constexpr const char* kTopViewFile = "top_view.png";
  static constexpr const char* kPerspectiveViewFile = "perspective_view.png";
  static constexpr const char* kHeatMapFile = "heat_map.png";

  /// End-of-run pictures: renders the top view, the perspective view and, when state.visit_counts is not
  /// empty, the heat map, and writes them as PNG into `folder` (created if missing, core makeDirectories) under
  /// the names above, all or none (writeFilesAtomically). Returns the paths written, in that order.
  /// @throw std::invalid_argument for bad input (as the render functions), RenderError if OpenGL fails,
  /// FileWriteError naming the folder or file that cannot be written; then no picture file is left behind (a
  /// created folder may remain).
  std::vector<std::string> writeImages(const SceneState& state, const std::string& folder);

  /// Path of video frame `index` in `folder`: folder/frame_%05d.png. @throw std::invalid_argument if index < 0.
  static std::string framePath(const std::string& folder, int index);
  /// One video frame: the top view of `state` written atomically to framePath(folder, index), creating the
  /// folder if missing; returns that path. Call it every K seconds of simulated time with consecutive indices
  /// (ffmpeg -i folder/frame_%05d.png makes the video). @throw as writeImages.
  std::string writeFrame(const SceneState& state, const std::string& folder, int index);

 private:
  void setTopDownProjection(const TopDownFrame& frame);
  void drawTrails(const SceneState& state);
  bool drawsGrid(const TopDownFrame& frame) const;
  void drawColourBar(RgbImage* image, int max_count) const;

  GridMap map_;
  double building_height_;
  RenderOptions options_;
  double centre_x_;  ///< map centre [m]; geometry is sent to OpenGL relative to it (float precision)
  double centre_y_;
  TopDownFrame top_frame_;
  TopDownFrame heat_frame_;
  bool heat_bar_ = false;  ///< whether the heat map has a colour bar
  int glyph_px_ = 1;       ///< colour bar label glyph unit [px]
  std::unique_ptr<OffscreenContext> context_;
  std::unique_ptr<SceneMesh> ground_;
  std::unique_ptr<SceneMesh> buildings_;
  std::unique_ptr<SceneMesh> grid_;  ///< cell border lines
};

}  // namespace swarm_coverage
