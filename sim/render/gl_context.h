// An off-screen OpenGL context with no display and no GPU: OSMesa (the default) or EGL on Mesa's
// surfaceless platform, both Mesa's llvmpipe. The GL calls the renderer makes are resolved from
// the chosen backend (its GetProcAddress), because the two libraries each carry their own GL and
// a process may use either. A requested backend that cannot start is an error, never a silent
// fallback to the other.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace romie::sim {

// the renderer cannot start or draw (no such backend, no context, a GL error)
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// clang-format off
#define ROMIE_GL_FUNCTIONS(X)                                                                          \
  X(glGetString) X(glGetError) X(glViewport) X(glClearColor) X(glClear) X(glEnable) X(glDisable)      \
  X(glBlendFunc) X(glHint) X(glLineWidth) X(glMatrixMode) X(glLoadIdentity) X(glOrtho) X(glFrustum)  \
  X(glPushMatrix) X(glPopMatrix) X(glTranslated) X(glRotated) X(glScaled) X(glMultMatrixd)           \
  X(glBegin) X(glEnd) X(glVertex2d) X(glVertex3d) X(glNormal3d) X(glColor4ub) X(glDepthFunc)         \
  X(glDepthMask) X(glPolygonOffset) X(glShadeModel) X(glLightfv) X(glLightModelfv) X(glPointSize)   \
  X(glColorMaterial) X(glPixelStorei) X(glReadPixels) X(glFinish) X(glLineStipple)                   \
  X(glGenFramebuffers) X(glBindFramebuffer) X(glDeleteFramebuffers) X(glCheckFramebufferStatus)      \
  X(glGenRenderbuffers) X(glBindRenderbuffer) X(glDeleteRenderbuffers)                               \
  X(glRenderbufferStorageMultisample) X(glFramebufferRenderbuffer) X(glBlitFramebuffer)
// clang-format on

// the GL entry points, resolved once from the backend
struct GlFunctions {
#define ROMIE_GL_MEMBER(f) decltype(&::f) f = nullptr;
  ROMIE_GL_FUNCTIONS(ROMIE_GL_MEMBER)
#undef ROMIE_GL_MEMBER
};

// an RGB image, rows top to bottom
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3
  const std::uint8_t* at(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  const GlFunctions& gl() const { return gl_; }
  const std::string& backend() const { return backend_; }
  std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

  // an off-screen target of this size (multisampled, then resolved for reading); bind before drawing
  void begin_frame(int width, int height, int samples = 4);
  Image read_frame();  // resolves and reads what was drawn since begin_frame

 protected:
  void resolve_functions(void* (*lookup)(const char*));
  // the framebuffer objects, deleted while the context is still current (backends' destructors)
  void release_targets();
  std::string backend_;

 private:
  GlFunctions gl_;
  int width_ = 0, height_ = 0, samples_ = 0;
  GLuint draw_fbo_ = 0, read_fbo_ = 0, colour_ms_ = 0, depth_ms_ = 0, colour_ = 0;
};

// the backends this build has: "osmesa", "egl" (either may be missing at configure time)
std::vector<std::string> gl_backends();

// "osmesa" or "egl"; throws RenderError naming the backend and why it would not start
std::unique_ptr<GlContext> make_gl_context(const std::string& backend);

}  // namespace romie::sim
