#include "offscreen_context.h"

#include <cstdio>
#include <string>

#include "swarm_coverage/sim/scene_renderer.h"

namespace swarm_coverage {

namespace {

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

}  // namespace

OffscreenContext::OffscreenContext(int width, int height)
    : width_(width), height_(height), handle_(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr)) {
  if (!handle_) throw RenderError("SceneRenderer: OSMesaCreateContextExt failed");
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
}

void OffscreenContext::begin(Rgb background) {
  if (!OSMesaMakeCurrent(handle_.get(), buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw RenderError("SceneRenderer: OSMesaMakeCurrent failed");
  }
  while (glGetError() != GL_NO_ERROR) {
  }
  glViewport(0, 0, width_, height_);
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

RgbImage OffscreenContext::finish(const char* what) {
  glFinish();
  const GLenum code = glGetError();
  if (code != GL_NO_ERROR) {
    while (glGetError() != GL_NO_ERROR) {
    }
    throw RenderError(std::string("SceneRenderer: OpenGL error ") + glErrorName(code) + " while rendering the " + what);
  }
  const int w = width_, h = height_;
  RgbImage image(w, h);
  std::vector<std::uint8_t>& out = image.data();
  for (int y = 0; y < h; ++y) {
    const GLubyte* src = &buffer_[static_cast<std::size_t>(h - 1 - y) * w * 4];  // buffer row 0 is the bottom
    std::uint8_t* dst = &out[static_cast<std::size_t>(y) * w * 3];
    for (int x = 0; x < w; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return image;
}

}  // namespace swarm_coverage
