// EGL without a display: Mesa's surfaceless platform (llvmpipe when there is no GPU), or the device
// platform, which enumerates GPUs (and Mesa's software device) and gives a headless context on each.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>

#include "render/gl/backends.h"
#include "render/gl/gl.h"

namespace aeroform::gl::internal {
namespace {

std::string EglErrorName(EGLint code) {
  switch (code) {
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    default: return "EGL error " + std::to_string(code);
  }
}

std::string Failed(const char* call) { return std::string(call) + " failed (" + EglErrorName(eglGetError()) + ")"; }

bool HasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p != nullptr; p = std::strstr(p + n, name)) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

class EglContext final : public Context {
 public:
  EglContext(Backend backend, EGLDisplay display, EGLContext context)
      : backend_(backend), display_(display), context_(context) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    // no eglTerminate: eglGetPlatformDisplay gives every caller the same display, terminating would
    // end it for all of them and unload Mesa's driver, whose allocations LeakSanitizer then reports
    // from an unknown module; an initialised display stays for the life of the process
    eglReleaseThread();
  }
  Backend backend() const override { return backend_; }

 private:
  Backend backend_;
  EGLDisplay display_;
  EGLContext context_;
};

// An OpenGL 3.3 core context on `display`, current with no surface (EGL_KHR_surfaceless_context).
MadeContext ContextOn(Backend backend, EGLDisplay display) {
  EGLint major = 0, minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) return MadeContext::Fail(Failed("eglInitialize"));
  auto give_up = [](std::string why) { return MadeContext::Fail(std::move(why)); };
  if (!HasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
    return give_up("the display has no EGL_KHR_surfaceless_context");
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) return give_up(Failed("eglBindAPI(EGL_OPENGL_API)"));
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                   EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (eglChooseConfig(display, config_attribs, &config, 1, &configs) != EGL_TRUE || configs == 0) {
    return give_up("no EGL config renders OpenGL into a pbuffer with 8-bit RGBA");
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) return give_up(Failed("eglCreateContext (OpenGL 3.3 core)"));
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
    const std::string why = Failed("eglMakeCurrent");
    eglDestroyContext(display, context);
    return give_up(why);
  }
  auto ctx = std::make_unique<EglContext>(backend, display, context);
  if (const Status loaded = LoadGl(&eglGetProcAddress); !loaded.ok()) return {std::nullopt, loaded.diagnostics};
  return MadeContext::Of(std::move(ctx));
}

template <typename F>
F Extension(const char* name) {
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

}  // namespace

MadeContext CreateEglSurfaceless() {
  if (!HasExtension(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS), "EGL_MESA_platform_surfaceless")) {
    return MadeContext::Fail("EGL has no EGL_MESA_platform_surfaceless (not Mesa's EGL?)");
  }
  auto get_display = Extension<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (get_display == nullptr) return MadeContext::Fail("EGL has no eglGetPlatformDisplayEXT");
  EGLDisplay display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) {
    return MadeContext::Fail(Failed("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)"));
  }
  return ContextOn(Backend::kEgl, display);
}

MadeContext CreateEglDevice() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!HasExtension(client, "EGL_EXT_platform_device") || !HasExtension(client, "EGL_EXT_device_enumeration")) {
    return MadeContext::Fail("EGL has no EGL_EXT_platform_device with EGL_EXT_device_enumeration");
  }
  auto query_devices = Extension<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto get_display = Extension<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  auto device_string = Extension<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  EGLDeviceEXT devices[16];
  EGLint count = 0;
  if (query_devices == nullptr || get_display == nullptr || query_devices(16, devices, &count) != EGL_TRUE) {
    return MadeContext::Fail(Failed("eglQueryDevicesEXT"));
  }
  if (count == 0) return MadeContext::Fail("eglQueryDevicesEXT lists no device");
  int first = 0, last = count;
  if (const char* pick = std::getenv("AEROFORM_EGL_DEVICE"); pick != nullptr && *pick != '\0') {
    char* end = nullptr;
    const long index = std::strtol(pick, &end, 10);
    if (*end != '\0' || index < 0 || index >= count) {
      return MadeContext::Fail("AEROFORM_EGL_DEVICE must be a device index from 0 to " + std::to_string(count - 1) +
                               "; got '" + pick + "'");
    }
    first = static_cast<int>(index);
    last = first + 1;
  }
  std::string tried;
  for (int i = first; i < last; ++i) {
    const char* extensions = device_string != nullptr ? device_string(devices[i], EGL_EXTENSIONS) : nullptr;
    const std::string name = HasExtension(extensions, "EGL_MESA_device_software") ? "software" : "hardware";
    EGLDisplay display = get_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    std::string why;
    if (display == EGL_NO_DISPLAY) {
      why = Failed("eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT)");
    } else if (MadeContext made = ContextOn(Backend::kEglDevice, display); made.ok()) {
      return made;
    } else {
      why = made.Message();
    }
    tried += (tried.empty() ? "" : "; ") + ("device " + std::to_string(i) + " (" + name + "): ") + why;
  }
  return MadeContext::Fail(tried);
}

}  // namespace aeroform::gl::internal
