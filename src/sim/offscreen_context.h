/// @file offscreen_context.h
/// The OSMesa context of the scene renderer (private to src/sim): software OpenGL into a colour buffer, no
/// display, no GPU; one frame is begin() ... drawing ... finish().
#pragma once

#include <GL/osmesa.h>

#include <memory>
#include <vector>

#include "swarm_coverage/sim/rgb_image.h"

namespace swarm_coverage {

/// An OSMesa RGBA context with a 24-bit depth buffer and its width x height colour buffer.
class OffscreenContext {
 public:
  /// @throw RenderError if OSMesa cannot create the context.
  OffscreenContext(int width, int height);

  /// Makes the context current and clears colour and depth, with flat, exact colours (no lighting, blending,
  /// dithering, smoothing) and depth testing on; the model-view matrix is the identity.
  /// @throw RenderError if the context cannot be made current.
  void begin(Rgb background);
  /// Waits for OpenGL and reads the frame back, top row first. @throw RenderError naming `what` ("top view")
  /// on an OpenGL error.
  RgbImage finish(const char* what);

 private:
  struct Destroy {
    void operator()(osmesa_context* context) const { OSMesaDestroyContext(context); }
  };
  int width_;
  int height_;
  std::unique_ptr<osmesa_context, Destroy> handle_;
  std::vector<GLubyte> buffer_;  ///< RGBA, row 0 = bottom row (OSMesa's default)
};

}  // namespace swarm_coverage
