/// @file png_image.h
/// PNG output of RgbImage through libpng (issue 6, headless pictures).
#pragma once

#include <string>

#include "swarm_coverage/sim/rgb_image.h"

namespace swarm_coverage {

/// Encodes `image` as an 8-bit RGB PNG file held in memory.
/// @throw std::invalid_argument for an empty image; std::runtime_error if libpng fails (e.g. out of memory).
std::string encodePng(const RgbImage& image);

/// Writes `image` as a PNG file at `path`, atomically (a temporary beside it, then a rename): on failure no
/// file is left behind, neither the target nor a temporary. Returns false and sets `*error` (when not null)
/// to a message naming the file if the image is empty or the file cannot be written.
bool writePng(const std::string& path, const RgbImage& image, std::string* error = nullptr);

}  // namespace swarm_coverage
