#include "render/gl/context.h"

#include <cstdlib>

#include "render/gl/backends.h"
#include "render/gl/gl.h"

namespace aeroform::gl {

std::string_view BackendName(Backend backend) {
  switch (backend) {
    case Backend::kEgl:
      return "egl";
    case Backend::kEglDevice:
      return "egl-device";
    case Backend::kOsMesa:
      return "osmesa";
  }
  return "?";
}

std::vector<Backend> CompiledBackends() {
  std::vector<Backend> all;
#if AEROFORM_HAVE_EGL
  all.push_back(Backend::kEgl);
  all.push_back(Backend::kEglDevice);
#endif
#if AEROFORM_HAVE_OSMESA
  all.push_back(Backend::kOsMesa);
#endif
  return all;
}

std::string Context::Describe() const {
  return std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + ", " +
         reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

namespace internal {

bool LoadGl(ProcLoader load, std::string* error) {
  if (gladLoadGL(load) != 0) return true;
  if (error) *error = "the context does not provide the OpenGL 3.3 core entry points";
  return false;
}

}  // namespace internal

namespace {

std::unique_ptr<Context> CreateBackend(Backend backend, std::string* error) {
  switch (backend) {
#if AEROFORM_HAVE_EGL
    case Backend::kEgl:
      return internal::CreateEglSurfaceless(error);
    case Backend::kEglDevice:
      return internal::CreateEglDevice(error);
#endif
#if AEROFORM_HAVE_OSMESA
    case Backend::kOsMesa:
      return internal::CreateOsMesa(error);
#endif
    default:
      if (error) *error = "not compiled into this build";
      return nullptr;
  }
}

std::string CompiledList() {
  std::string names;
  for (const Backend b : CompiledBackends()) names += (names.empty() ? "" : ", ") + std::string(BackendName(b));
  return names.empty() ? "none" : names;
}

}  // namespace

std::unique_ptr<Context> CreateContext(std::string* error) {
  const char* env = std::getenv("AEROFORM_GL");
  return CreateContext(env != nullptr ? env : "", error);
}

std::unique_ptr<Context> CreateContext(std::string_view request, std::string* error) {
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  std::vector<Backend> order;
  if (request.empty() || request == "auto") {
    order = CompiledBackends();
  } else {
    for (const Backend b : {Backend::kEgl, Backend::kEglDevice, Backend::kOsMesa}) {
      if (request == BackendName(b)) order = {b};
    }
    if (order.empty()) {
      if (error) {
        *error = "AEROFORM_GL must be one of auto, egl, egl-device, osmesa; got '" + std::string(request) + "'";
      }
      return nullptr;
    }
  }
  std::string tried;
  for (const Backend b : order) {
    std::string why;
    if (auto ctx = CreateBackend(b, &why)) return ctx;
    tried += "\n  " + std::string(BackendName(b)) + ": " + why;
  }
  if (error) {
    *error = "no OpenGL context (AEROFORM_GL=" + std::string(request.empty() ? "auto" : request) +
             "; compiled in: " + CompiledList() + "):" + (tried.empty() ? "\n  no back end to try" : tried);
  }
  return nullptr;
}

}  // namespace aeroform::gl
