// The OSMesa backend: Mesa's off-screen library, rendering with llvmpipe into memory. (Mesa 25.1
// removed OSMesa; Debian 12's Mesa 22.3 has it.)
// first: gl_context.h asks for GL's prototypes, which osmesa.h's own include of GL/gl.h would not
#include "sim/render/src/backends.h"

#include <GL/osmesa.h>

namespace romie::sim {

namespace {

void* lookup(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

class OsMesaContext : public GlContext {
 public:
  OsMesaContext() {
    backend_ = "osmesa";
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw RenderError("OSMesa: cannot create a context");
    // a small buffer to be current on; frames are drawn into framebuffer objects of their own size
    if (!OSMesaMakeCurrent(ctx_, buffer_, GL_UNSIGNED_BYTE, 4, 4)) {
      OSMesaDestroyContext(ctx_);
      throw RenderError("OSMesa: cannot make the context current");
    }
    resolve_functions(lookup);
  }
  ~OsMesaContext() override {
    release_targets();
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);  // unbound first, so the context frees its framebuffer
    OSMesaDestroyContext(ctx_);
  }

 private:
  OSMesaContext ctx_ = nullptr;
  unsigned char buffer_[4 * 4 * 4] = {};
};

}  // namespace

std::unique_ptr<GlContext> make_osmesa_context() { return std::make_unique<OsMesaContext>(); }

}  // namespace romie::sim
