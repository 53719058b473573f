// The OSMesa and OpenGL functions the renderer calls, taken from libOSMesa with
// dlopen the first time a frame is drawn. Linking libOSMesa instead would load it,
// and the LLVM it pulls in, in every run: about 80 ms at each start on this kind of
// machine, most of a short sweep run's time, for runs that draw nothing.
#pragma once

#include <GL/osmesa.h>
// osmesa.h brings in GL/gl.h: legacy fixed-function OpenGL is all the renderer needs.

namespace scout::render {

// clang-format off
// Each entry X(name) is the function gl<name>.
#define SCOUTSIM_GL_FUNCTIONS(X)                                                    \
  X(Begin) X(BindTexture) X(BlendFunc) X(Clear) X(ClearColor) X(ClearStencil)        \
  X(Color3fv) X(Color4f) X(ColorMaterial) X(ColorPointer) X(CullFace) X(Disable)     \
  X(DisableClientState) X(DrawElements) X(Enable) X(EnableClientState) X(End)        \
  X(Finish) X(GenTextures) X(LightModelfv) X(Lightfv) X(LoadIdentity)                \
  X(LoadMatrixd) X(Materialf) X(Materialfv) X(MatrixMode) X(MultMatrixd)             \
  X(NormalPointer) X(PixelStorei) X(PopMatrix) X(PushMatrix) X(ShadeModel)           \
  X(StencilFunc) X(StencilOp) X(TexCoord2d) X(TexEnvi) X(TexImage2D)                 \
  X(TexParameteri) X(Vertex2d) X(Vertex3d) X(VertexPointer) X(Viewport)

// Each entry X(name) is the function OSMesa<name>.
#define SCOUTSIM_OSMESA_FUNCTIONS(X) \
  X(CreateContextExt) X(DestroyContext) X(MakeCurrent) X(PixelStore)
// clang-format on

struct GlLibrary {
#define SCOUTSIM_GL_MEMBER(name) decltype(&::gl##name) name = nullptr;
  SCOUTSIM_GL_FUNCTIONS(SCOUTSIM_GL_MEMBER)
#undef SCOUTSIM_GL_MEMBER
#define SCOUTSIM_OSMESA_MEMBER(name) decltype(&::OSMesa##name) OSMesa##name = nullptr;
  SCOUTSIM_OSMESA_FUNCTIONS(SCOUTSIM_OSMESA_MEMBER)
#undef SCOUTSIM_OSMESA_MEMBER
};

// Opens libOSMesa on the first call and keeps it open. Throws Error, naming the
// library and what the loader said, when it is missing or lacks a function; a later
// call tries again.
const GlLibrary& gl_library();

// True when libOSMesa has been opened in this process (for tests: a run that draws
// no frame must not open it).
bool gl_library_opened();

}  // namespace scout::render
