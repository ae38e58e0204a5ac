#include "engine/scene/format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace aeroform {

std::string FormatTomlFloat(double value) {
  std::string s = FormatNumber(value);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // "n": inf, nan
  return s;
}

std::string FormatTomlString(std::string_view value) {
  std::string out = "\"";
  for (const char c : value) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          char esc[8];
          std::snprintf(esc, sizeof esc, "\\u%04x", static_cast<unsigned>(c));
          out += esc;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string DescribeValid(const FieldMeta& m) {
  if (!m.choices.empty()) {
    std::string s;
    for (const std::string_view c : m.choices) {
      if (!s.empty()) s += ", ";
      s += FormatTomlString(c);
    }
    return s;
  }
  const bool has_min = std::isfinite(m.min), has_max = std::isfinite(m.max);
  if (has_min && has_max) {
    return std::string(m.min_open ? "(" : "[") + FormatNumber(m.min) + ", " + FormatNumber(m.max) +
           (m.max_open ? ")" : "]");
  }
  if (has_min) return std::string(m.min_open ? "> " : ">= ") + FormatNumber(m.min);
  if (has_max) return std::string(m.max_open ? "< " : "<= ") + FormatNumber(m.max);
  return "";
}

bool InRange(double v, const FieldMeta& m) {
  if (m.min_open ? !(v > m.min) : !(v >= m.min)) return false;
  if (m.max_open ? !(v < m.max) : !(v <= m.max)) return false;
  return true;
}

int EditDistance(std::string_view a, std::string_view b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diag = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace aeroform
