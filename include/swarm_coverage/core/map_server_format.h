/// @file map_server_format.h
/// ROS map_server maps: a YAML file plus a PGM or PNG image (extensions `.yaml`, `.yml`).
///
/// YAML keys (flat `key: value` lines; `#` comments; values plain, 'single' or "double" quoted, or a
/// one-line flow list `[a, b, c]`; unknown keys are ignored, nested mappings and multi-line values are
/// rejected):
///   - `image` (required): image path, relative to the YAML file's directory unless absolute;
///   - `resolution` (required): cell size [m], > 0 (becomes GridMap::cellSize());
///   - `origin` (required): `[x, y, yaw]`, position [m] of the lower-left pixel's corner (becomes
///     GridMap::setOrigin(x, y)); yaw must be 0 (rotated maps are not supported);
///   - `occupied_thresh`, `free_thresh` (required): in [0, 1] with free_thresh < occupied_thresh;
///   - `negate` (optional, default 0): 0/1 or false/true;
///   - `mode` (optional, default trinary): trinary, scale or raw. All three give the same free/blocked
///     result here, because the grid is binary.
///
/// Images: PGM P5 (8 bit, or 16 bit when maxval > 255) and P2, scaled to 0..255 when maxval != 255;
/// PNG (gray, gray+alpha, RGB, RGBA, palette; 16-bit channels are cut to their high byte), chosen by
/// the file's magic bytes, not its name. Each pixel becomes v = the integer average of its colour
/// channels (alpha excluded; ROS 1 map_server averages alpha in in trinary mode, we do not), then, as
/// map_server does: occ = (255 - v) / 255, or v / 255 when negate; occ > occupied_thresh -> blocked;
/// occ < free_thresh -> free; otherwise the pixel is unknown and is loaded as BLOCKED, because drones
/// cannot plan coverage over unknown space.
///
/// Rows: row 0 of the GridMap is the TOP image row (interfaces.md). nav_msgs/OccupancyGrid stores the
/// BOTTOM image row first, so a converter to/from ROS messages must flip the rows (grid row r is
/// message row height-1-r); the metric frame of GridMap already follows map_server's origin.
///
/// Saving writes `NAME.yaml` and `NAME.pgm` next to each other (image: NAME.pgm; P5, free 254,
/// blocked 0; negate 0, occupied_thresh 0.65, free_thresh 0.196, mode trinary).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarm_coverage/core/grid_map.h"

namespace swarm_coverage {

/// How map_server interprets pixel values (`mode`).
enum class MapServerMode { kTrinary, kScale, kRaw };

/// The keys of a map_server YAML file.
struct MapServerMetadata {
  std::string image;        ///< image path as written in the YAML
  int image_line = 0;       ///< 1-based line of the `image` key (errors about the image file point here)
  double resolution = 0.0;  ///< [m] per cell
  double origin_x = 0.0;    ///< [m]
  double origin_y = 0.0;    ///< [m]
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  bool negate = false;
  MapServerMode mode = MapServerMode::kTrinary;
};

/// Parses a map_server YAML text; `file` only names the source in errors.
/// @throw MapFormatError for syntax the reader does not accept, a missing required key, a duplicate
/// key, a bad number, origin not a list of 3 numbers, yaw != 0, resolution <= 0, thresholds outside
/// [0, 1] or free_thresh >= occupied_thresh, a bad negate or mode (each with its line).
MapServerMetadata parseMapServerYaml(const std::string& text, const std::string& file);

/// A decoded image reduced to one 0..255 value per pixel (the channel average), row 0 = top row.
struct GrayImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  ///< row-major, width * height values
};

/// Decodes a PGM (P5 8/16 bit, P2). Header errors carry their line; errors in P5 binary pixel data
/// carry line 0. Sizes are limited like every map (10000 per side, 2^26 pixels).
/// @throw MapFormatError for a bad magic, header or maxval, truncated pixel data or values > maxval.
GrayImage parsePgm(const std::string& bytes, const std::string& file);

/// Decodes a PNG with libpng (errors carry line 0, libpng's message included).
/// @throw MapFormatError for anything libpng rejects or an image over the size limits.
GrayImage parsePng(const std::string& bytes, const std::string& file);

/// parsePgm or parsePng, chosen by the magic bytes. @throw MapFormatError (line 0) for other data.
GrayImage parseMapImage(const std::string& bytes, const std::string& file);

/// Thresholds `image` as map_server does (see the file comment) and applies resolution and origin.
GridMap mapFromImage(const GrayImage& image, const MapServerMetadata& metadata);

/// The PGM (P5) that saveMap writes: free 254, blocked 0.
std::string formatPgm(const GridMap& map);

/// The YAML that saveMap writes for `map` with the image file name `image`.
std::string formatMapServerYaml(const GridMap& map, const std::string& image);

}  // namespace swarm_coverage
