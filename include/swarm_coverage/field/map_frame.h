/// @file map_frame.h
/// What the field bridge needs to know about the map (issue 12): its metric frame (cell size, bounds) and where
/// each robot starts, computed by the project's own map loader so the bridge agrees with every coverage node.
#pragma once

#include <string>

namespace swarm_coverage {

/// The map frame as JSON, one object:
///   {"map": FILE, "width": W, "height": H, "free_cells": n, "cell_size": S, "origin_x": X0, "origin_y": Y0,
///    "bounds": {"x_min":, "x_max":, "y_min":, "y_max":}, "starts": [V...], "start_positions": [[x, y], ...]}
/// [m] in the map's ENU frame (GridMap: cell centres cellCenterX/Y). `starts_text` follows the nodes' ~starts rule
/// (empty: every robot at the first free cell; one id for all; or one per robot).
/// @throw std::invalid_argument naming the bad input: an unreadable or malformed map ("FILE:LINE: ..."), robots < 1,
/// a bad start list or a start off the free cells.
std::string mapFrameJson(const std::string& map_file, int robots, const std::string& starts_text);

}  // namespace swarm_coverage
