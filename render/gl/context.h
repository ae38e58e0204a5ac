#pragma once
// The GL context behind one small interface: OSMesa now, room for EGL (Mesa removed OSMesa in 25.1).
#include <memory>
#include <string>

namespace aeroform::gl {

/// An OpenGL 3.3+ core context, current on the thread that created it. The renderer draws into
/// its own framebuffer objects, so a context needs no visible surface.
class Context {
 public:
  virtual ~Context() = default;
  /// Renderer and version, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6".
  virtual std::string Describe() const = 0;
};

/// An OSMesa (software, llvmpipe) context made current on this thread; nullptr and `error` set
/// when it cannot be had. Sets LP_NUM_THREADS=0 unless the environment sets it: more rasteriser
/// threads do not speed up these scenes, and the second core encodes PNGs.
std::unique_ptr<Context> CreateOsMesaContext(std::string* error);

}  // namespace aeroform::gl
