#pragma once
// Base64 (RFC 4648, with padding) of bytes, for typed arrays inlined in a review page.
#include <cstddef>
#include <cstdint>
#include <string>

namespace aeroform::review {

std::string Base64(const uint8_t* bytes, size_t size);

}  // namespace aeroform::review
