#include "sensors/gl_api.h"

#include <GL/osmesa.h>

#include "core/error.h"

namespace grove::sensors::gl {

Api Load() {
  Api api;
#define GROVE_GL_LOAD(name)                                                     \
  api.name = reinterpret_cast<decltype(api.name)>(OSMesaGetProcAddress(#name)); \
  if (api.name == nullptr) throw core::RuntimeError("OSMesa does not provide " #name);
  GROVE_GL_FUNCTIONS(GROVE_GL_LOAD)
#undef GROVE_GL_LOAD
  return api;
}

}  // namespace grove::sensors::gl
