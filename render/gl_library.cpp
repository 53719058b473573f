#include "render/gl_library.h"

#include <dlfcn.h>

#include <atomic>
#include <string>

#include "engine/error.h"

namespace scout::render {

namespace {

std::atomic<bool> g_opened{false};

// The library's soname, found when the build was configured (render/CMakeLists.txt);
// the unversioned name is the fallback for a machine whose libOSMesa differs.
constexpr const char* kLibraryNames[] = {SCOUTSIM_OSMESA_SONAME, "libOSMesa.so"};

void* open_library() {
  std::string tried;
  for (const char* name : kLibraryNames) {
    if (void* handle = dlopen(name, RTLD_NOW | RTLD_LOCAL)) return handle;
    const char* why = dlerror();
    tried += std::string(tried.empty() ? "" : "; ") + (why ? why : name);
  }
  throw Error("frames need OSMesa, which could not be loaded (" + tried +
              "); install it with: apt-get install libosmesa6");
}

template <typename Function>
void take(void* handle, const char* name, Function& out) {
  dlerror();
  void* symbol = dlsym(handle, name);
  if (!symbol)
    throw Error(std::string("frames need OSMesa, but the loaded libOSMesa has no ") + name);
  out = reinterpret_cast<Function>(symbol);
}

GlLibrary load() {
  void* handle = open_library();  // kept open: the renderer may draw again
  GlLibrary gl;
#define SCOUTSIM_TAKE_GL(name) take(handle, "gl" #name, gl.name);
  SCOUTSIM_GL_FUNCTIONS(SCOUTSIM_TAKE_GL)
#undef SCOUTSIM_TAKE_GL
#define SCOUTSIM_TAKE_OSMESA(name) take(handle, "OSMesa" #name, gl.OSMesa##name);
  SCOUTSIM_OSMESA_FUNCTIONS(SCOUTSIM_TAKE_OSMESA)
#undef SCOUTSIM_TAKE_OSMESA
  g_opened = true;
  return gl;
}

}  // namespace

const GlLibrary& gl_library() {
  static const GlLibrary gl = load();
  return gl;
}

bool gl_library_opened() { return g_opened; }

}  // namespace scout::render
