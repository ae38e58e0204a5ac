#pragma once
// The GL context behind one small interface. Back ends: EGL on Mesa's surfaceless platform, EGL on
// an enumerated device (a GPU, or Mesa's software device), and OSMesa (which Mesa removed in 25.1).
// Every back end draws into the renderer's own framebuffer objects, so none needs a visible surface.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/io/result.h"

namespace aeroform::gl {

/// The back ends, in the order `auto` tries them.
enum class Backend { kEgl, kEglDevice, kOsMesa };

/// "egl", "egl-device", "osmesa": the names AEROFORM_GL takes.
std::string_view BackendName(Backend backend);

/// The back ends this build has, in `auto`'s order.
std::vector<Backend> CompiledBackends();

/// An OpenGL 3.3+ core context, current on the thread that created it, with the GL entry points
/// loaded for it.
class Context {
 public:
  virtual ~Context() = default;
  virtual Backend backend() const = 0;
  /// Renderer and version, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6".
  std::string Describe() const;
};

/// A context from the back end AEROFORM_GL names (auto, egl, egl-device, osmesa; unset or empty is
/// auto, which tries the compiled back ends in order). When none gives one, the diagnostic lists
/// every back end tried and why it failed. AEROFORM_EGL_DEVICE=N picks device N of the
/// device platform (default: the first that gives a context). Software back ends get
/// LP_NUM_THREADS=0 unless the environment sets it: more rasteriser threads do not speed up these
/// frames, and the second core encodes PNGs.
Result<std::unique_ptr<Context>> CreateContext();

/// The same for a request spelled as AEROFORM_GL is ("auto", "egl", ...).
Result<std::unique_ptr<Context>> CreateContext(std::string_view request);

}  // namespace aeroform::gl
