#include "sim/render/gl_context.h"

namespace romie::sim {

std::string GlContext::renderer() const {
  const GLubyte* r = gl_.glGetString(GL_RENDERER);
  return r ? reinterpret_cast<const char*>(r) : "unknown";
}

void GlContext::resolve_functions(void* (*lookup)(const char*)) {
#define ROMIE_GL_RESOLVE(f)                                                              \
  gl_.f = reinterpret_cast<decltype(gl_.f)>(lookup(#f));                                 \
  if (!gl_.f) throw RenderError("the " + backend_ + " GL backend has no " + std::string(#f));
  ROMIE_GL_FUNCTIONS(ROMIE_GL_RESOLVE)
#undef ROMIE_GL_RESOLVE
}

void GlContext::release_targets() {
  if (!gl_.glDeleteFramebuffers) return;  // never got as far as resolving
  if (draw_fbo_) gl_.glDeleteFramebuffers(1, &draw_fbo_);
  if (read_fbo_) gl_.glDeleteFramebuffers(1, &read_fbo_);
  const GLuint rbs[] = {colour_ms_, depth_ms_, colour_};
  for (GLuint rb : rbs)
    if (rb) gl_.glDeleteRenderbuffers(1, &rb);
  draw_fbo_ = read_fbo_ = colour_ms_ = depth_ms_ = colour_ = 0;
}

void GlContext::begin_frame(int width, int height, int samples) {
  if (width != width_ || height != height_ || samples != samples_) {
    release_targets();
    width_ = width, height_ = height, samples_ = samples;
    gl_.glGenRenderbuffers(1, &colour_ms_);
    gl_.glBindRenderbuffer(GL_RENDERBUFFER, colour_ms_);
    gl_.glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    gl_.glGenRenderbuffers(1, &depth_ms_);
    gl_.glBindRenderbuffer(GL_RENDERBUFFER, depth_ms_);
    gl_.glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    gl_.glGenFramebuffers(1, &draw_fbo_);
    gl_.glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
    gl_.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_ms_);
    gl_.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_ms_);
    if (gl_.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("the " + backend_ + " backend cannot make a " + std::to_string(width) + "x" + std::to_string(height) + " target");
    gl_.glGenRenderbuffers(1, &colour_);
    gl_.glBindRenderbuffer(GL_RENDERBUFFER, colour_);
    gl_.glRenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, width, height);
    gl_.glGenFramebuffers(1, &read_fbo_);
    gl_.glBindFramebuffer(GL_FRAMEBUFFER, read_fbo_);
    gl_.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  }
  gl_.glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  gl_.glViewport(0, 0, width, height);
}

Image GlContext::read_frame() {
  gl_.glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
  gl_.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, read_fbo_);
  gl_.glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl_.glBindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo_);
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width_) * height_ * 4);
  gl_.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  if (const GLenum e = gl_.glGetError(); e != GL_NO_ERROR) throw RenderError("GL error " + std::to_string(e) + " reading the frame");
  Image img;
  img.width = width_, img.height = height_;
  img.rgb.resize(static_cast<std::size_t>(width_) * height_ * 3);
  for (int y = 0; y < height_; ++y)  // GL's rows run bottom to top
    for (int x = 0; x < width_; ++x)
      for (int c = 0; c < 3; ++c)
        img.rgb[(static_cast<std::size_t>(y) * width_ + x) * 3 + c] = rgba[(static_cast<std::size_t>(height_ - 1 - y) * width_ + x) * 4 + c];
  gl_.glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  return img;
}

}  // namespace romie::sim
