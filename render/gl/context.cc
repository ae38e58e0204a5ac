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

Status LoadGl(ProcLoader load) {
  if (gladLoadGL(load) != 0) return {};
  return Status::Fail("the context does not provide the OpenGL 3.3 core entry points");
}

}  // namespace internal

namespace {

internal::MadeContext CreateBackend(Backend backend) {
  switch (backend) {
#if AEROFORM_HAVE_EGL
    case Backend::kEgl:
      return internal::CreateEglSurfaceless();
    case Backend::kEglDevice:
      return internal::CreateEglDevice();
#endif
#if AEROFORM_HAVE_OSMESA
    case Backend::kOsMesa:
      return internal::CreateOsMesa();
#endif
    default:
      return internal::MadeContext::Fail("not compiled into this build");
  }
}

std::string CompiledList() {
  std::string names;
  for (const Backend b : CompiledBackends()) names += (names.empty() ? "" : ", ") + std::string(BackendName(b));
  return names.empty() ? "none" : names;
}

}  // namespace

Result<std::unique_ptr<Context>> CreateContext() {
  const char* env = std::getenv("AEROFORM_GL");
  return CreateContext(env != nullptr ? env : "");
}

Result<std::unique_ptr<Context>> CreateContext(std::string_view request) {
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  std::vector<Backend> order;
  if (request.empty() || request == "auto") {
    order = CompiledBackends();
  } else {
    for (const Backend b : {Backend::kEgl, Backend::kEglDevice, Backend::kOsMesa}) {
      if (request == BackendName(b)) order = {b};
    }
    if (order.empty()) {
      return internal::MadeContext::Fail("AEROFORM_GL must be one of auto, egl, egl-device, osmesa; got '" +
                                         std::string(request) + "'");
    }
  }
  std::string tried;
  for (const Backend b : order) {
    internal::MadeContext made = CreateBackend(b);
    if (made.ok()) return made;
    tried += "\n  " + std::string(BackendName(b)) + ": " + made.Message();
  }
  return internal::MadeContext::Fail("no OpenGL context (AEROFORM_GL=" + std::string(request.empty() ? "auto" : request) +
                                     "; compiled in: " + CompiledList() + "):" +
                                     (tried.empty() ? "\n  no back end to try" : tried));
}

}  // namespace aeroform::gl
