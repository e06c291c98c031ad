/// @file camera_framing.h
/// Where the scene renderer's cameras stand (scene_renderer.h): the top-down framings of the map in an image
/// and the perspective camera that frames the city tightly. Plain geometry, no OpenGL; all scene coordinates
/// are relative to the map centre [m], z up.
#pragma once

namespace swarm_coverage {

/// Continuous image coordinates [px]: column u from the left edge, row v from the top edge; the pixel
/// (x, y) covers [x, x+1) x [y, y+1).
struct ImagePoint {
  double u = 0.0;
  double v = 0.0;
};

/// A top-down orthographic framing (north up): `scale` [px/m], and the map centre lands on image point (u, v).
struct TopDownFrame {
  double scale = 1.0;
  double u = 0.0;
  double v = 0.0;

  /// Where the point (dx, dy) [m] relative to the map centre lands.
  ImagePoint project(double dx, double dy) const { return ImagePoint{u + dx * scale, v - dy * scale}; }
};

/// A map of extent_x x extent_y [m] scaled uniformly to fit a width_px x height_px image inside margin_px on
/// every side, centred.
TopDownFrame topViewFrame(double extent_x, double extent_y, double width_px, double height_px, double margin_px);

/// As topViewFrame, but in the map_width_px columns right of the left margin (the rest of the image holds the
/// heat map's colour bar), centred there.
TopDownFrame frameLeftOfColourBar(double extent_x, double extent_y, double map_width_px, double height_px,
                                  double margin_px);

/// A perspective camera in OpenGL's terms: the view matrix (column-major, glLoadMatrixd) and the frustum
/// (glFrustum's left, right, bottom, top at the near plane, and the near and far distances).
struct PerspectiveFrame {
  double view[16] = {};
  double left = 0.0;
  double right = 0.0;
  double bottom = 0.0;
  double top = 0.0;
  double near_plane = 0.0;
  double far_plane = 0.0;
};

/// The camera looking at the centre of the box extent_x x extent_y x top [m] (the map, its buildings and the
/// highest trail point) at half its height, from above the map's lower-left (origin) corner at elevation_deg,
/// from the distance at which the box's bounding sphere fills a cone of fov_deg; the frustum is then fitted to
/// the box's corners plus 4% per side and widened on one axis to the image's `aspect` (width / height).
PerspectiveFrame framePerspective(double extent_x, double extent_y, double top, double fov_deg, double elevation_deg,
                                  double aspect);

}  // namespace swarm_coverage
