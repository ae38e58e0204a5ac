#include "engine/core/number_text.h"

#include <charconv>
#include <cmath>

namespace aeroform {

std::string FormatNumber(double value) {
  std::string s;
  AppendNumber(s, value);
  return s;
}

void AppendNumber(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "nan";
  } else if (std::isinf(value)) {
    out += value > 0 ? "inf" : "-inf";
  } else {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, r.ptr);
  }
}

}  // namespace aeroform
