#pragma once
// Text forms of scene values shared by the reader, the writer and the schema.
#include <string>
#include <string_view>

#include "engine/core/number_text.h"
#include "engine/scene/spec.h"

namespace aeroform {

/// The same as a TOML float (always with a '.', an exponent, inf or nan).
std::string FormatTomlFloat(double value);
/// A TOML basic string with escapes.
std::string FormatTomlString(std::string_view value);
/// The valid values of a field as text, e.g. "> 0", "[0, 90]", "\"a\", \"b\""; empty if any.
std::string DescribeValid(const FieldMeta& meta);
/// Whether a number satisfies the meta's range.
bool InRange(double value, const FieldMeta& meta);
/// Edit distance between two keys (for "did you mean" hints).
int EditDistance(std::string_view a, std::string_view b);

}  // namespace aeroform
