#pragma once
// The back ends' factories, for context.cc alone. Each returns a context made current on this
// thread with the GL entry points loaded, or nullptr with `error` saying why.
#include <memory>
#include <string>

#include "render/gl/context.h"

namespace aeroform::gl::internal {

/// A GL entry point by name, as eglGetProcAddress and OSMesaGetProcAddress give them.
using ProcLoader = void (*(*)(const char* name))();

/// Loads the GL 3.3 core entry points through `load` into the renderer's function table; false
/// and `error` set when the context does not provide them.
bool LoadGl(ProcLoader load, std::string* error);

std::unique_ptr<Context> CreateEglSurfaceless(std::string* error);
std::unique_ptr<Context> CreateEglDevice(std::string* error);
std::unique_ptr<Context> CreateOsMesa(std::string* error);

}  // namespace aeroform::gl::internal
