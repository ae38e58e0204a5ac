#include <GL/osmesa.h>

#include <cstdlib>
#include <vector>

#include "render/gl/context.h"
#include "render/gl/gl.h"

namespace aeroform::gl {
namespace {

class OsMesaContext final : public Context {
 public:
  OsMesaContext(OSMesaContext ctx) : ctx_(ctx), buffer_(16 * 16 * 4) {}
  ~OsMesaContext() override { OSMesaDestroyContext(ctx_); }
  bool MakeCurrent() {
    return OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 16, 16) == GL_TRUE;
  }
  std::string Describe() const override {
    return std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + ", " +
           reinterpret_cast<const char*>(glGetString(GL_VERSION));
  }

 private:
  OSMesaContext ctx_;
  std::vector<unsigned char> buffer_;  // the default framebuffer, unused: drawing goes to FBOs
};

}  // namespace

std::unique_ptr<Context> CreateOsMesaContext(std::string* error) {
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  // RGBA: an OSMESA_RGB context renders wrong colours (platform.md)
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext raw = OSMesaCreateContextAttribs(attribs, nullptr);
  if (raw == nullptr) {
    if (error) *error = "OSMesa could not create an OpenGL 3.3 core context";
    return nullptr;
  }
  auto ctx = std::make_unique<OsMesaContext>(raw);
  if (!ctx->MakeCurrent()) {
    if (error) *error = "OSMesa could not make its context current";
    return nullptr;
  }
  return ctx;
}

}  // namespace aeroform::gl
