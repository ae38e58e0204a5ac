// OSMesa: Mesa's off-screen software context (llvmpipe). Mesa removed it in 25.1; kept as a fallback.
#include <GL/osmesa.h>

#include <vector>

#include "render/gl/backends.h"

namespace aeroform::gl::internal {
namespace {

class OsMesaContext final : public Context {
 public:
  explicit OsMesaContext(OSMesaContext ctx) : ctx_(ctx), buffer_(16 * 16 * 4) {}
  ~OsMesaContext() override { OSMesaDestroyContext(ctx_); }
  bool MakeCurrent() { return OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 16, 16) != 0; }
  Backend backend() const override { return Backend::kOsMesa; }

 private:
  OSMesaContext ctx_;
  std::vector<unsigned char> buffer_;  // the default framebuffer, unused: drawing goes to FBOs
};

}  // namespace

MadeContext CreateOsMesa() {
  // RGBA: an OSMESA_RGB context renders wrong colours (measured on Mesa 22.3)
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext raw = OSMesaCreateContextAttribs(attribs, nullptr);
  if (raw == nullptr) return MadeContext::Fail("OSMesaCreateContextAttribs gave no OpenGL 3.3 core context");
  auto ctx = std::make_unique<OsMesaContext>(raw);
  if (!ctx->MakeCurrent()) return MadeContext::Fail("OSMesaMakeCurrent failed");
  if (const Status loaded = LoadGl(&OSMesaGetProcAddress); !loaded.ok()) return {std::nullopt, loaded.diagnostics};
  return MadeContext::Of(std::move(ctx));
}

}  // namespace aeroform::gl::internal
