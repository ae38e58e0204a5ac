#pragma once
// The back ends' factories, for context.cc alone. Each returns a context made current on this
// thread with the GL entry points loaded, or why there is none.
#include <memory>
#include <string>

#include "render/gl/context.h"

namespace aeroform::gl::internal {

/// A GL entry point by name, as eglGetProcAddress and OSMesaGetProcAddress give them.
using ProcLoader = void (*(*)(const char* name))();

/// Loads the GL 3.3 core entry points through `load` into the renderer's function table; fails
/// when the context does not provide them.
Status LoadGl(ProcLoader load);

using MadeContext = Result<std::unique_ptr<Context>>;
MadeContext CreateEglSurfaceless();
MadeContext CreateEglDevice();
MadeContext CreateOsMesa();

}  // namespace aeroform::gl::internal
