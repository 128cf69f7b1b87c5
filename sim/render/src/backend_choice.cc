#include "sim/render/src/backends.h"

namespace romie::sim {

std::vector<std::string> gl_backends() {
  std::vector<std::string> out;
#ifdef ROMIE_HAVE_OSMESA
  out.push_back("osmesa");
#endif
#ifdef ROMIE_HAVE_EGL
  out.push_back("egl");
#endif
  return out;
}

std::unique_ptr<GlContext> make_gl_context(const std::string& backend) {
#ifdef ROMIE_HAVE_OSMESA
  if (backend == "osmesa") return make_osmesa_context();
#endif
#ifdef ROMIE_HAVE_EGL
  if (backend == "egl") return make_egl_context();
#endif
  std::string have;
  for (const std::string& b : gl_backends()) have += (have.empty() ? "" : ", ") + b;
  throw RenderError("no GL backend '" + backend + "' in this build (it has: " + (have.empty() ? "none" : have) + ")");
}

}  // namespace romie::sim
