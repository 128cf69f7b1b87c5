// The GL backends this build has (each file is compiled only when its library was found).
#pragma once

#include <memory>

#include "sim/render/gl_context.h"

namespace romie::sim {

std::unique_ptr<GlContext> make_osmesa_context();
std::unique_ptr<GlContext> make_egl_context();

}  // namespace romie::sim
