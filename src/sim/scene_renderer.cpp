#include "swarm_coverage/sim/scene_renderer.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "offscreen_context.h"
#include "scene_meshes.h"
#include "swarm_coverage/core/atomic_file.h"
#include "swarm_coverage/core/file_paths.h"
#include "swarm_coverage/sim/bitmap_digits.h"
#include "swarm_coverage/sim/png_image.h"
#include "swarm_coverage/sim/polyline_simplification.h"

namespace swarm_coverage {

constexpr const char* SceneRenderer::kTopViewFile;
constexpr const char* SceneRenderer::kPerspectiveViewFile;
constexpr const char* SceneRenderer::kHeatMapFile;

namespace {

constexpr Rgb kPalette[kVehiclePaletteSize] = {
    {31, 119, 180}, {255, 127, 14},  {44, 160, 44}, {214, 39, 40},  {148, 103, 189},
    {140, 86, 75},  {227, 119, 194}, {57, 59, 121}, {188, 189, 34}, {23, 190, 207},
};

/// Width of the heat map's colour bar strip in glyph units: gap 4, bar 6, gap 2, 7 digits of 4.
constexpr int kColourBarStripUnits = 40;

void checkPoint(const Eigen::Vector3d& p, const char* what) {
  if (!p.allFinite()) throw std::invalid_argument(std::string("SceneRenderer: non-finite ") + what + " point");
}

void checkState(const SceneState& state) {
  for (const std::vector<Eigen::Vector3d>& trail : state.trails) {
    for (const Eigen::Vector3d& p : trail) checkPoint(p, "trail");
  }
  for (const Eigen::Vector3d& p : state.vehicles) checkPoint(p, "vehicle");
}

/// @throw std::invalid_argument naming the first input out of its range (scene_renderer.h).
void checkInputs(const GridMap& map, double building_height, const RenderOptions& o) {
  if (map.cellCount() == 0) throw std::invalid_argument("SceneRenderer: empty map");
  if (!std::isfinite(building_height) || building_height <= 0.0) {
    throw std::invalid_argument("SceneRenderer: building height must be positive and finite");
  }
  if (o.width <= 0 || o.height <= 0 || o.width > 16384 || o.height > 16384) {
    throw std::invalid_argument("SceneRenderer: image size must be in 1..16384 px");
  }
  if (!(o.margin_px >= 0.0) || 2.0 * o.margin_px >= std::min(o.width, o.height)) {
    throw std::invalid_argument("SceneRenderer: margin must be >= 0 and leave room for the map");
  }
  if (!(o.trail_width_px >= 1.0 && o.trail_width_px <= 255.0)) {
    throw std::invalid_argument("SceneRenderer: trail width must be in [1, 255] px");
  }
  if (!(o.vehicle_size_px >= 1.0 && o.vehicle_size_px <= 250.0)) {
    throw std::invalid_argument("SceneRenderer: vehicle marker size must be in [1, 250] px");
  }
  if (o.heat_max_count < 0) throw std::invalid_argument("SceneRenderer: heat_max_count must be >= 0");
  if (!(o.perspective_fov_deg > 0.0 && o.perspective_fov_deg < 120.0)) {
    throw std::invalid_argument("SceneRenderer: perspective field of view must be in (0, 120) deg");
  }
  if (!(o.camera_elevation_deg > 0.0 && o.camera_elevation_deg <= 89.0)) {
    throw std::invalid_argument("SceneRenderer: camera elevation must be in (0, 89] deg");
  }
}

}  // namespace

Rgb vehicleColour(int index) {
  if (index < 0) throw std::invalid_argument("vehicleColour: negative index " + std::to_string(index));
  return kPalette[index % kVehiclePaletteSize];
}

Rgb heatColour(double t) {
  if (!(t > 0.0)) t = 0.0;  // also maps NaN to 0
  if (t > 1.0) t = 1.0;
  // HSV with S = 1, V = 0.95, hue from 240 deg down to 0 deg.
  const double hue = 240.0 * (1.0 - t) / 60.0;  // sector 0..4
  const double value = 0.95 * 255.0;
  const int sector = std::min(3, static_cast<int>(std::floor(hue)));
  const double f = hue - sector;
  double r = 0.0, g = 0.0, b = 0.0;
  switch (sector) {
    case 0:  // red -> yellow
      r = 1.0, g = f, b = 0.0;
      break;
    case 1:  // yellow -> green
      r = 1.0 - f, g = 1.0, b = 0.0;
      break;
    case 2:  // green -> cyan
      r = 0.0, g = 1.0, b = f;
      break;
    default:  // cyan -> blue
      r = 0.0, g = 1.0 - f, b = 1.0;
      break;
  }
  Rgb out;
  out.r = static_cast<std::uint8_t>(std::lround(r * value));
  out.g = static_cast<std::uint8_t>(std::lround(g * value));
  out.b = static_cast<std::uint8_t>(std::lround(b * value));
  return out;
}

SceneRenderer::SceneRenderer(const GridMap& map, double building_height, const RenderOptions& options)
    : map_(map), building_height_(building_height), options_(options) {
  checkInputs(map, building_height, options);
  const RenderOptions& o = options;
  const double extent_x = map.width() * map.cellSize();
  const double extent_y = map.height() * map.cellSize();
  centre_x_ = map.originX() + 0.5 * extent_x;
  centre_y_ = map.originY() + 0.5 * extent_y;
  top_frame_ = topViewFrame(extent_x, extent_y, o.width, o.height, o.margin_px);
  heat_frame_ = top_frame_;
  glyph_px_ = std::max(1, static_cast<int>(std::lround(std::min(o.width, o.height) / 400.0)));
  const double strip = kColourBarStripUnits * glyph_px_;
  const double heat_width = o.width - 2.0 * o.margin_px - strip;
  heat_bar_ = o.heat_colour_bar && heat_width >= 0.5 * o.width;
  if (heat_bar_) heat_frame_ = frameLeftOfColourBar(extent_x, extent_y, heat_width, o.height, o.margin_px);
  ground_ = std::make_unique<SceneMesh>(groundMesh(map));
  buildings_ = std::make_unique<SceneMesh>(buildingsMesh(map, building_height));
  grid_ = std::make_unique<SceneMesh>(cellBordersMesh(map));
  context_ = std::make_unique<OffscreenContext>(o.width, o.height);
}

SceneRenderer::~SceneRenderer() = default;

bool SceneRenderer::drawsGrid(const TopDownFrame& frame) const {
  return options_.draw_grid && frame.scale * map_.cellSize() >= kMinGridCellPx;
}

ImagePoint SceneRenderer::projectTopView(double x, double y) const {
  return top_frame_.project(x - centre_x_, y - centre_y_);
}

ImagePoint SceneRenderer::projectHeatMap(double x, double y) const {
  return heat_frame_.project(x - centre_x_, y - centre_y_);
}

bool SceneRenderer::heatColourBar(int* left, int* right, int* top, int* bottom) const {
  if (!heat_bar_) return false;
  const double half_w = 0.5 * map_.width() * map_.cellSize() * heat_frame_.scale;
  const double half_h = 0.5 * map_.height() * map_.cellSize() * heat_frame_.scale;
  *left = static_cast<int>(std::lround(heat_frame_.u + half_w)) + 4 * glyph_px_;
  *right = *left + 6 * glyph_px_;
  *top = static_cast<int>(std::lround(heat_frame_.v - half_h));
  *bottom = static_cast<int>(std::lround(heat_frame_.v + half_h));
  return true;
}

void SceneRenderer::drawColourBar(RgbImage* image, int max_count) const {
  int left = 0, right = 0, top = 0, bottom = 0;
  if (!heatColourBar(&left, &right, &top, &bottom) || bottom - top < 2) return;
  for (int y = top; y < bottom; ++y) {
    const Rgb colour = heatColour((bottom - 1.0 - y) / (bottom - top - 1.0));  // 1 at the top row
    for (int x = left; x < right; ++x) {
      if (image->contains(x, y)) image->set(x, y, colour);
    }
  }
  // A one-pixel frame, then the labels right of the bar, centred on its ends.
  for (int x = left - 1; x <= right; ++x) {
    for (int y : {top - 1, bottom}) {
      if (image->contains(x, y)) image->set(x, y, kLabelColour);
    }
  }
  for (int y = top - 1; y <= bottom; ++y) {
    for (int x : {left - 1, right}) {
      if (image->contains(x, y)) image->set(x, y, kLabelColour);
    }
  }
  const int label_x = right + 2 * glyph_px_;
  const int half_glyph = 5 * glyph_px_ / 2;
  drawDigits(image, std::to_string(max_count), label_x, std::max(0, top - half_glyph), glyph_px_, kLabelColour);
  drawDigits(image, "0", label_x, std::min(image->height() - 5 * glyph_px_, bottom - half_glyph), glyph_px_,
             kLabelColour);
}

void SceneRenderer::setTopDownProjection(const TopDownFrame& frame) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  // Image column u shows x = (u - frame.u) / scale relative to the map centre, row v (from the top) shows
  // y = (frame.v - v) / scale. Looking down -z: everything between z = -1 and just above the roofs is visible.
  glOrtho(-frame.u / frame.scale, (options_.width - frame.u) / frame.scale, -(options_.height - frame.v) / frame.scale,
          frame.v / frame.scale, -(building_height_ + 1.0), 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void SceneRenderer::drawTrails(const SceneState& state) {
  const GLfloat width = static_cast<GLfloat>(options_.trail_width_px);
  // A quarter of a top-view pixel [m]: trail simplification within about half a pixel is invisible.
  const double tolerance = 0.25 / top_frame_.scale;
  std::vector<GLfloat> vertices;
  for (std::size_t i = 0; i < state.trails.size(); ++i) {
    const std::vector<Eigen::Vector3d>& trail = state.trails[i];
    if (trail.empty()) continue;
    vertices.clear();
    for (std::size_t k : simplifyPolyline(trail, tolerance)) {
      vertices.push_back(static_cast<GLfloat>(trail[k].x() - centre_x_));
      vertices.push_back(static_cast<GLfloat>(trail[k].y() - centre_y_));
      vertices.push_back(static_cast<GLfloat>(trail[k].z()));
    }
    const Rgb c = vehicleColour(static_cast<int>(i));
    glColor3ub(c.r, c.g, c.b);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, vertices.data());
    const GLsizei count = static_cast<GLsizei>(vertices.size() / 3);
    glLineWidth(width);
    glDrawArrays(GL_LINE_STRIP, 0, count);
    // Square points of the line's width fill the notches thick lines leave at their joints.
    glPointSize(width);
    glDrawArrays(GL_POINTS, 0, count);
    glDisableClientState(GL_VERTEX_ARRAY);
  }
  const GLfloat size = static_cast<GLfloat>(options_.vehicle_size_px);
  for (std::size_t i = 0; i < state.vehicles.size(); ++i) {
    const Eigen::Vector3d& p = state.vehicles[i];
    const Rgb c = vehicleColour(static_cast<int>(i));
    glPointSize(size + 4.0f);
    glColor3ub(kVehicleOutlineColour.r, kVehicleOutlineColour.g, kVehicleOutlineColour.b);
    glBegin(GL_POINTS);
    glVertex3d(p.x() - centre_x_, p.y() - centre_y_, p.z());
    glEnd();
    glPointSize(size);
    glColor3ub(c.r, c.g, c.b);
    glBegin(GL_POINTS);
    glVertex3d(p.x() - centre_x_, p.y() - centre_y_, p.z());
    glEnd();
  }
  glLineWidth(1.0f);
  glPointSize(1.0f);
}

RgbImage SceneRenderer::renderTopView(const SceneState& state) {
  checkState(state);
  context_->begin(kBackgroundColour);
  setTopDownProjection(top_frame_);
  // Painter's order for the flat ground layers, depth-tested buildings (their walls are edge-on from above),
  // then trails and markers over everything.
  glDisable(GL_DEPTH_TEST);
  ground_->draw();
  if (drawsGrid(top_frame_)) grid_->draw();
  glEnable(GL_DEPTH_TEST);
  buildings_->draw();
  glDisable(GL_DEPTH_TEST);
  drawTrails(state);
  return context_->finish("top view");
}

RgbImage SceneRenderer::renderPerspectiveView(const SceneState& state) {
  checkState(state);
  double top = building_height_;
  for (const std::vector<Eigen::Vector3d>& trail : state.trails) {
    for (const Eigen::Vector3d& p : trail) top = std::max(top, p.z());
  }
  for (const Eigen::Vector3d& p : state.vehicles) top = std::max(top, p.z());

  const double extent_x = map_.width() * map_.cellSize(), extent_y = map_.height() * map_.cellSize();
  const PerspectiveFrame camera =
      framePerspective(extent_x, extent_y, top, options_.perspective_fov_deg, options_.camera_elevation_deg,
                       static_cast<double>(options_.width) / options_.height);
  context_->begin(kBackgroundColour);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(camera.left, camera.right, camera.bottom, camera.top, camera.near_plane, camera.far_plane);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(camera.view);

  ground_->draw();
  buildings_->draw();
  drawTrails(state);
  return context_->finish("perspective view");
}

RgbImage SceneRenderer::renderHeatMap(const std::vector<int>& visit_counts) {
  if (static_cast<int>(visit_counts.size()) != map_.cellCount()) {
    throw std::invalid_argument("SceneRenderer::renderHeatMap: " + std::to_string(visit_counts.size()) +
                                " visit counts for " + std::to_string(map_.cellCount()) + " cells");
  }
  int max_count = options_.heat_max_count;
  for (VertexId id = 0; id < map_.cellCount(); ++id) {
    if (visit_counts[id] < 0) throw std::invalid_argument("SceneRenderer::renderHeatMap: negative visit count");
    if (options_.heat_max_count == 0 && map_.isFree(id)) max_count = std::max(max_count, visit_counts[id]);
  }
  const SceneMesh cells = heatCellsMesh(map_, visit_counts, max_count);
  context_->begin(kBackgroundColour);
  setTopDownProjection(heat_frame_);
  glDisable(GL_DEPTH_TEST);
  cells.draw();
  if (drawsGrid(heat_frame_)) grid_->draw();
  RgbImage image = context_->finish("heat map");
  drawColourBar(&image, std::max(max_count, 1));
  return image;
}

std::vector<std::string> SceneRenderer::writeImages(const SceneState& state, const std::string& folder) {
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back(folder + "/" + kTopViewFile, encodePng(renderTopView(state)));
  files.emplace_back(folder + "/" + kPerspectiveViewFile, encodePng(renderPerspectiveView(state)));
  if (!state.visit_counts.empty()) {
    files.emplace_back(folder + "/" + kHeatMapFile, encodePng(renderHeatMap(state.visit_counts)));
  }
  makeDirectories(folder);
  writeFilesAtomically(files);
  std::vector<std::string> written;
  for (const auto& file : files) written.push_back(file.first);
  return written;
}

std::string SceneRenderer::framePath(const std::string& folder, int index) {
  if (index < 0) throw std::invalid_argument("SceneRenderer::framePath: negative index " + std::to_string(index));
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%05d.png", index);
  return folder + "/" + name;
}

std::string SceneRenderer::writeFrame(const SceneState& state, const std::string& folder, int index) {
  const std::string file = framePath(folder, index);
  const std::string bytes = encodePng(renderTopView(state));
  makeDirectories(folder);
  writeFileAtomically(file, bytes);
  return file;
}

}  // namespace swarm_coverage
