#include "swarm_coverage/sim/scene_renderer.h"

#include <GL/osmesa.h>
#include <sys/stat.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

#include "swarm_coverage/core/atomic_file.h"
#include "swarm_coverage/sim/png_image.h"

namespace swarm_coverage {

constexpr const char* SceneRenderer::kTopViewFile;
constexpr const char* SceneRenderer::kPerspectiveViewFile;
constexpr const char* SceneRenderer::kHeatMapFile;

namespace {

constexpr double kPi = 3.14159265358979323846;

constexpr Rgb kPalette[kVehiclePaletteSize] = {
    {31, 119, 180}, {255, 127, 14},  {44, 160, 44}, {214, 39, 40},  {148, 103, 189},
    {140, 86, 75},  {227, 119, 194}, {57, 59, 121}, {188, 189, 34}, {23, 190, 207},
};

// Brightness of a building's side walls in the perspective view, by outward normal (tops are 1).
constexpr double kShadeWest = 0.70;
constexpr double kShadeEast = 0.60;
constexpr double kShadeSouth = 0.85;
constexpr double kShadeNorth = 0.75;

Rgb shaded(Rgb colour, double factor) {
  Rgb out;
  out.r = static_cast<std::uint8_t>(std::lround(colour.r * factor));
  out.g = static_cast<std::uint8_t>(std::lround(colour.g * factor));
  out.b = static_cast<std::uint8_t>(std::lround(colour.b * factor));
  return out;
}

std::string glErrorName(GLenum code) {
  switch (code) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default: {
      char text[32];
      std::snprintf(text, sizeof(text), "0x%04x", static_cast<unsigned>(code));
      return text;
    }
  }
}

/// mkdir -p. Returns false with `error` set if a component cannot be created or is not a directory.
bool makeDirectories(const std::string& folder, std::string* error) {
  if (folder.empty()) {
    *error = "empty folder name";
    return false;
  }
  std::size_t pos = 0;
  while (pos != std::string::npos) {
    pos = folder.find('/', pos + 1);
    const std::string prefix = folder.substr(0, pos);
    struct stat info;
    if (::stat(prefix.c_str(), &info) == 0) {
      if (!S_ISDIR(info.st_mode)) {
        *error = prefix + ": not a directory";
        return false;
      }
      continue;
    }
    if (::mkdir(prefix.c_str(), 0755) != 0 && errno != EEXIST) {
      *error = prefix + ": cannot create directory (" + std::strerror(errno) + ")";
      return false;
    }
  }
  return true;
}

/// Width of the heat map's colour bar strip in glyph units: gap 4, bar 6, gap 2, 7 digits of 4.
constexpr int kColourBarStripUnits = 40;

/// 3x5 pixel digits, one row per entry (bit 2 = left column).
constexpr std::uint8_t kDigitRows[10][5] = {
    {7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7}, {5, 5, 7, 1, 1},
    {7, 4, 7, 1, 7}, {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1}, {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7},
};

/// Draws the digits of `text` (other characters are skipped) with their top-left corner at (x, y), each
/// glyph pixel a unit x unit square, 4 units per character.
void drawDigits(RgbImage* image, const std::string& text, int x, int y, int unit) {
  for (char ch : text) {
    if (ch < '0' || ch > '9') continue;
    for (int row = 0; row < 5; ++row) {
      for (int col = 0; col < 3; ++col) {
        if (!(kDigitRows[ch - '0'][row] & (4 >> col))) continue;
        for (int dy = 0; dy < unit; ++dy) {
          for (int dx = 0; dx < unit; ++dx) {
            const int px = x + col * unit + dx, py = y + row * unit + dy;
            if (image->contains(px, py)) image->set(px, py, kLabelColour);
          }
        }
      }
    }
    x += 4 * unit;
  }
}

void checkPoint(const Eigen::Vector3d& p, const char* what) {
  if (!p.allFinite()) throw std::invalid_argument(std::string("SceneRenderer: non-finite ") + what + " point");
}

/// Appends x y z (relative to `origin`) of the points of `line` a polyline needs to pass within about
/// 2 `tolerance` [m] of every original point (Reumann-Witkam: a point is left out while it stays in the strip
/// of half-width `tolerance` around the line from the last kept point along the current direction, without
/// going back along it). Linear time. First and last points are always kept, so a simulator's trail,
/// hundreds of points per straight leg, shrinks to about its corners.
void simplifyPolyline(const std::vector<Eigen::Vector3d>& line, double tolerance, const Eigen::Vector3d& origin,
                      std::vector<GLfloat>* out) {
  auto emit = [&](std::size_t k) {
    out->push_back(static_cast<GLfloat>(line[k].x() - origin.x()));
    out->push_back(static_cast<GLfloat>(line[k].y() - origin.y()));
    out->push_back(static_cast<GLfloat>(line[k].z() - origin.z()));
  };
  std::size_t anchor = 0, previous = 0;
  bool has_direction = false;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double reach = 0.0;  // furthest projection onto `direction` so far
  auto aim = [&](std::size_t k) {
    const Eigen::Vector3d v = line[k] - line[anchor];
    reach = v.norm();
    has_direction = reach > tolerance;
    if (has_direction) direction = v / reach;
  };
  emit(0);
  for (std::size_t k = 1; k < line.size(); ++k) {
    if (!has_direction) {  // still within `tolerance` of the anchor: covered by it
      aim(k);
      previous = k;
      continue;
    }
    const Eigen::Vector3d v = line[k] - line[anchor];
    const double along = v.dot(direction);
    if ((v - along * direction).norm() <= tolerance && along >= reach - tolerance) {
      reach = std::max(reach, along);
      previous = k;
      continue;
    }
    anchor = previous;  // line[k] leaves the strip: the last point inside it becomes a corner
    emit(anchor);
    aim(k);
    previous = k;
  }
  if (line.size() > 1 && anchor != line.size() - 1) emit(line.size() - 1);
}

void checkState(const SceneState& state) {
  for (const std::vector<Eigen::Vector3d>& trail : state.trails) {
    for (const Eigen::Vector3d& p : trail) checkPoint(p, "trail");
  }
  for (const Eigen::Vector3d& p : state.vehicles) checkPoint(p, "vehicle");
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

/// The OSMesa context and the RGBA buffer it renders into (row 0 = bottom row, OSMesa's default).
struct SceneRenderer::Context {
  struct Destroy {
    void operator()(osmesa_context* context) const { OSMesaDestroyContext(context); }
  };
  std::unique_ptr<osmesa_context, Destroy> handle;
  std::vector<GLubyte> buffer;
};

/// Vertices (relative to the map centre) with one colour each, drawn as one primitive type.
struct SceneRenderer::Mesh {
  GLenum mode = GL_TRIANGLES;
  std::vector<GLfloat> positions;  ///< x y z per vertex
  std::vector<GLubyte> colours;    ///< r g b per vertex

  void add(double x, double y, double z, Rgb c) {
    positions.push_back(static_cast<GLfloat>(x));
    positions.push_back(static_cast<GLfloat>(y));
    positions.push_back(static_cast<GLfloat>(z));
    colours.push_back(c.r);
    colours.push_back(c.g);
    colours.push_back(c.b);
  }
  /// Quad a-b-c-d (in order around its border) as two triangles.
  void addQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d,
               Rgb colour) {
    for (const Eigen::Vector3d* p : {&a, &b, &c, &a, &c, &d}) add(p->x(), p->y(), p->z(), colour);
  }
  void draw() const {
    if (positions.empty()) return;
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions.data());
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, colours.data());
    glDrawArrays(mode, 0, static_cast<GLsizei>(positions.size() / 3));
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
  }
};

SceneRenderer::SceneRenderer(const GridMap& map, double building_height, const RenderOptions& options)
    : map_(map), building_height_(building_height), options_(options) {
  if (map.cellCount() == 0) throw std::invalid_argument("SceneRenderer: empty map");
  if (!std::isfinite(building_height) || building_height <= 0.0) {
    throw std::invalid_argument("SceneRenderer: building height must be positive and finite");
  }
  const RenderOptions& o = options;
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

  const double size = map.cellSize();
  const double extent_x = map.width() * size;
  const double extent_y = map.height() * size;
  centre_x_ = map.originX() + 0.5 * extent_x;
  centre_y_ = map.originY() + 0.5 * extent_y;
  top_frame_.scale = std::min((o.width - 2.0 * o.margin_px) / extent_x, (o.height - 2.0 * o.margin_px) / extent_y);
  top_frame_.u = 0.5 * o.width;
  top_frame_.v = 0.5 * o.height;
  heat_frame_ = top_frame_;
  glyph_px_ = std::max(1, static_cast<int>(std::lround(std::min(o.width, o.height) / 400.0)));
  const double strip = kColourBarStripUnits * glyph_px_;
  const double heat_width = o.width - 2.0 * o.margin_px - strip;
  heat_bar_ = o.heat_colour_bar && heat_width >= 0.5 * o.width;
  if (heat_bar_) {
    heat_frame_.scale = std::min(heat_width / extent_x, (o.height - 2.0 * o.margin_px) / extent_y);
    heat_frame_.u = o.margin_px + 0.5 * heat_width;
  }

  // Ground and buildings, relative to the map centre. A wall is built only where it faces a free cell or the
  // map border, so neighbouring buildings merge into blocks.
  ground_.reset(new Mesh());
  buildings_.reset(new Mesh());
  const double x0 = -0.5 * extent_x, x1 = 0.5 * extent_x;
  const double y0 = -0.5 * extent_y, y1 = 0.5 * extent_y;
  ground_->addQuad({x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}, kGroundColour);
  const double h = building_height;
  auto blocked = [&map](int row, int col) { return map.contains(row, col) && map.isBlocked(row, col); };
  for (int row = 0; row < map.height(); ++row) {
    for (int col = 0; col < map.width(); ++col) {
      if (!map.isBlocked(row, col)) continue;
      const VertexId id = map.idOf(row, col);
      const double cx = map.cellCenterX(id) - centre_x_, cy = map.cellCenterY(id) - centre_y_;
      const double w = cx - 0.5 * size, e = cx + 0.5 * size, s = cy - 0.5 * size, n = cy + 0.5 * size;
      buildings_->addQuad({w, s, h}, {e, s, h}, {e, n, h}, {w, n, h}, kBuildingColour);
      if (!blocked(row + 1, col)) {
        buildings_->addQuad({w, s, 0}, {e, s, 0}, {e, s, h}, {w, s, h}, shaded(kBuildingColour, kShadeSouth));
      }
      if (!blocked(row - 1, col)) {
        buildings_->addQuad({e, n, 0}, {w, n, 0}, {w, n, h}, {e, n, h}, shaded(kBuildingColour, kShadeNorth));
      }
      if (!blocked(row, col - 1)) {
        buildings_->addQuad({w, n, 0}, {w, s, 0}, {w, s, h}, {w, n, h}, shaded(kBuildingColour, kShadeWest));
      }
      if (!blocked(row, col + 1)) {
        buildings_->addQuad({e, s, 0}, {e, n, 0}, {e, n, h}, {e, s, h}, shaded(kBuildingColour, kShadeEast));
      }
    }
  }
  grid_.reset(new Mesh());
  grid_->mode = GL_LINES;
  for (int col = 0; col <= map.width(); ++col) {
    grid_->add(x0 + col * size, y0, 0, kGridLineColour);
    grid_->add(x0 + col * size, y1, 0, kGridLineColour);
  }
  for (int row = 0; row <= map.height(); ++row) {
    grid_->add(x0, y0 + row * size, 0, kGridLineColour);
    grid_->add(x1, y0 + row * size, 0, kGridLineColour);
  }

  context_.reset(new Context());
  context_->handle.reset(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr));
  if (!context_->handle) throw RenderError("SceneRenderer: OSMesaCreateContextExt failed");
  context_->buffer.assign(static_cast<std::size_t>(o.width) * o.height * 4, 0);
}

SceneRenderer::~SceneRenderer() = default;

bool SceneRenderer::drawsGrid(const TopDownFrame& frame) const {
  return options_.draw_grid && frame.scale * map_.cellSize() >= kMinGridCellPx;
}

ImagePoint SceneRenderer::project(const TopDownFrame& frame, double x, double y) const {
  ImagePoint p;
  p.u = frame.u + (x - centre_x_) * frame.scale;
  p.v = frame.v - (y - centre_y_) * frame.scale;
  return p;
}

ImagePoint SceneRenderer::projectTopView(double x, double y) const { return project(top_frame_, x, y); }

ImagePoint SceneRenderer::projectHeatMap(double x, double y) const { return project(heat_frame_, x, y); }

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
  drawDigits(image, std::to_string(max_count), label_x, std::max(0, top - half_glyph), glyph_px_);
  drawDigits(image, "0", label_x, std::min(image->height() - 5 * glyph_px_, bottom - half_glyph), glyph_px_);
}

void SceneRenderer::beginFrame(Rgb background) {
  if (!OSMesaMakeCurrent(context_->handle.get(), context_->buffer.data(), GL_UNSIGNED_BYTE, options_.width,
                         options_.height)) {
    throw RenderError("SceneRenderer: OSMesaMakeCurrent failed");
  }
  while (glGetError() != GL_NO_ERROR) {
  }
  glViewport(0, 0, options_.width, options_.height);
  glDisable(GL_LIGHTING);
  glDisable(GL_BLEND);
  glDisable(GL_DITHER);  // exact flat colours
  glDisable(GL_CULL_FACE);
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_POINT_SMOOTH);
  glShadeModel(GL_FLAT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glClearColor(background.r / 255.0f, background.g / 255.0f, background.b / 255.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

RgbImage SceneRenderer::finishFrame(const char* what) {
  glFinish();
  const GLenum code = glGetError();
  if (code != GL_NO_ERROR) {
    while (glGetError() != GL_NO_ERROR) {
    }
    throw RenderError(std::string("SceneRenderer: OpenGL error ") + glErrorName(code) + " while rendering the " + what);
  }
  const int w = options_.width, h = options_.height;
  RgbImage image(w, h);
  std::vector<std::uint8_t>& out = image.data();
  const std::vector<GLubyte>& in = context_->buffer;
  for (int y = 0; y < h; ++y) {
    const GLubyte* src = &in[static_cast<std::size_t>(h - 1 - y) * w * 4];  // buffer row 0 is the bottom
    std::uint8_t* dst = &out[static_cast<std::size_t>(y) * w * 3];
    for (int x = 0; x < w; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return image;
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
    simplifyPolyline(trail, tolerance, Eigen::Vector3d(centre_x_, centre_y_, 0.0), &vertices);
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
  beginFrame(kBackgroundColour);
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
  return finishFrame("top view");
}

RgbImage SceneRenderer::renderPerspectiveView(const SceneState& state) {
  checkState(state);
  double top = building_height_;
  for (const std::vector<Eigen::Vector3d>& trail : state.trails) {
    for (const Eigen::Vector3d& p : trail) top = std::max(top, p.z());
  }
  for (const Eigen::Vector3d& p : state.vehicles) top = std::max(top, p.z());

  const double extent_x = map_.width() * map_.cellSize(), extent_y = map_.height() * map_.cellSize();
  const Eigen::Vector3d target(0.0, 0.0, 0.5 * top);
  const double radius = 0.5 * std::sqrt(extent_x * extent_x + extent_y * extent_y + top * top);
  const double half_fov = 0.5 * options_.perspective_fov_deg * kPi / 180.0;
  const double distance = radius / std::sin(half_fov);
  const double elevation = options_.camera_elevation_deg * kPi / 180.0;
  const Eigen::Vector2d towards_corner = Eigen::Vector2d(-extent_x, -extent_y).normalized();
  const Eigen::Vector3d eye =
      target + distance * Eigen::Vector3d(std::cos(elevation) * towards_corner.x(),
                                          std::cos(elevation) * towards_corner.y(), std::sin(elevation));

  // Look-at matrix (column-major), z up.
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d u = s.cross(f);
  const GLdouble view[16] = {s.x(), u.x(), -f.x(), 0.0, s.y(),       u.y(),       -f.y(),     0.0,
                             s.z(), u.z(), -f.z(), 0.0, -s.dot(eye), -u.dot(eye), f.dot(eye), 1.0};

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
  const double aspect = static_cast<double>(options_.width) / options_.height;
  double span_x = 1.08 * (right - left), span_y = 1.08 * (top_slope - bottom);
  if (span_x < span_y * aspect) {
    span_x = span_y * aspect;
  } else {
    span_y = span_x / aspect;
  }
  const double mid_x = 0.5 * (left + right), mid_y = 0.5 * (bottom + top_slope);
  const double near_plane = 0.5 * nearest, far_plane = 1.5 * farthest;

  beginFrame(kBackgroundColour);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(near_plane * (mid_x - 0.5 * span_x), near_plane * (mid_x + 0.5 * span_x),
            near_plane * (mid_y - 0.5 * span_y), near_plane * (mid_y + 0.5 * span_y), near_plane, far_plane);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view);

  ground_->draw();
  buildings_->draw();
  drawTrails(state);
  return finishFrame("perspective view");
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
  Mesh cells;
  const double size = map_.cellSize();
  for (VertexId id = 0; id < map_.cellCount(); ++id) {
    Rgb colour = kHeatBlockedColour;
    if (map_.isFree(id)) {
      colour = visit_counts[id] == 0 ? kHeatUnvisitedColour
                                     : heatColour(static_cast<double>(visit_counts[id]) / std::max(max_count, 1));
    }
    const double cx = map_.cellCenterX(id) - centre_x_, cy = map_.cellCenterY(id) - centre_y_;
    const double w = cx - 0.5 * size, e = cx + 0.5 * size, s = cy - 0.5 * size, n = cy + 0.5 * size;
    cells.addQuad({w, s, 0}, {e, s, 0}, {e, n, 0}, {w, n, 0}, colour);
  }
  beginFrame(kBackgroundColour);
  setTopDownProjection(heat_frame_);
  glDisable(GL_DEPTH_TEST);
  cells.draw();
  if (drawsGrid(heat_frame_)) grid_->draw();
  RgbImage image = finishFrame("heat map");
  drawColourBar(&image, std::max(max_count, 1));
  return image;
}

bool SceneRenderer::writeImages(const SceneState& state, const std::string& folder, std::vector<std::string>* written,
                                std::string* error) {
  std::string why;
  try {
    std::vector<std::pair<std::string, std::string>> files;
    files.emplace_back(folder + "/" + kTopViewFile, encodePng(renderTopView(state)));
    files.emplace_back(folder + "/" + kPerspectiveViewFile, encodePng(renderPerspectiveView(state)));
    if (!state.visit_counts.empty()) {
      files.emplace_back(folder + "/" + kHeatMapFile, encodePng(renderHeatMap(state.visit_counts)));
    }
    if (!makeDirectories(folder, &why)) {
      if (error != nullptr) *error = why;
      return false;
    }
    // One file at a time, removing this call's earlier pictures if a later one fails: all or none.
    std::vector<std::string> done;
    for (const auto& file : files) {
      try {
        writeFileAtomically(file.first, file.second);
      } catch (const std::exception&) {
        for (const std::string& path : done) std::remove(path.c_str());
        throw;
      }
      done.push_back(file.first);
    }
    if (written != nullptr) {
      written->clear();
      for (const auto& file : files) written->push_back(file.first);
    }
    return true;
  } catch (const std::exception& e) {
    if (error != nullptr) *error = e.what();
    return false;
  }
}

std::string SceneRenderer::framePath(const std::string& folder, int index) {
  if (index < 0) throw std::invalid_argument("SceneRenderer::framePath: negative index " + std::to_string(index));
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%05d.png", index);
  return folder + "/" + name;
}

bool SceneRenderer::writeFrame(const SceneState& state, const std::string& folder, int index, std::string* path,
                               std::string* error) {
  std::string why;
  try {
    const std::string file = framePath(folder, index);
    const std::string bytes = encodePng(renderTopView(state));
    if (!makeDirectories(folder, &why)) {
      if (error != nullptr) *error = why;
      return false;
    }
    writeFileAtomically(file, bytes);
    if (path != nullptr) *path = file;
    return true;
  } catch (const std::exception& e) {
    if (error != nullptr) *error = e.what();
    return false;
  }
}

}  // namespace swarm_coverage
