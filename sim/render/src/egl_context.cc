// The EGL backend on Mesa's surfaceless platform (EGL_MESA_platform_surfaceless): no display, no
// window system, llvmpipe where there is no GPU; the context is made current with no surface
// (EGL_KHR_surfaceless_context) and frames go to framebuffer objects.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "sim/render/src/backends.h"

namespace romie::sim {

namespace {

void* lookup(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

std::string egl_error(const std::string& what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", eglGetError());
  return "EGL (surfaceless): " + what + " (error " + code + ")";
}

class EglContext : public GlContext {
 public:
  EglContext() {
    backend_ = "egl";
    const auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_display) throw RenderError("EGL: no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)");
    display_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, nullptr, nullptr)) throw RenderError(egl_error("no surfaceless display"));
    if (!eglBindAPI(EGL_OPENGL_API)) fail("cannot bind desktop OpenGL");
    // the surfaceless platform's configs are pbuffer ones (eglChooseConfig asks for windows unless told)
    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!eglChooseConfig(display_, config_attribs, &config, 1, &configs) || configs < 1) fail("no OpenGL config");
    const EGLint context_attribs[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT) fail("cannot create a compatibility-profile context");
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) fail("cannot make the context current without a surface");
    resolve_functions(lookup);
  }
  ~EglContext() override {
    release_targets();
    release();
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    const std::string message = egl_error(what);
    release();
    throw RenderError(message);
  }
  void release() {
    if (display_ == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    // the display stays initialised: it is the process's one surfaceless display (EGL hands the
    // same one back), and terminating it unloads Mesa's driver, whose few leaked bytes would then
    // show up under LeakSanitizer without a module to name them by
    display_ = EGL_NO_DISPLAY;
  }
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> make_egl_context() { return std::make_unique<EglContext>(); }

}  // namespace romie::sim
