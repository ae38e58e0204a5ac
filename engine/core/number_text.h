#pragma once
#include <string>

namespace aeroform {

/// Shortest text that reads back to the same double ("26", "0.1", "1e-11"); "nan", "inf".
std::string FormatNumber(double value);

}  // namespace aeroform
