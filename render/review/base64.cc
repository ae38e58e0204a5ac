#include "render/review/base64.h"

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>

namespace aeroform::review {

std::string Base64(const uint8_t* bytes, size_t size) {
  namespace it = boost::archive::iterators;
  using Encoder = it::base64_from_binary<it::transform_width<const uint8_t*, 6, 8>>;
  std::string out(Encoder(bytes), Encoder(bytes + size));
  out.append((3 - size % 3) % 3, '=');  // the iterators leave the padding to the caller
  return out;
}

}  // namespace aeroform::review
