#pragma once
// `aeroform compare A B`: two PNGs, or two folders of them by file name.
#include <string>

namespace aeroform::cli {

/// Compares two PNGs or two folders of them; 0 when they agree, 1 when not, 2 for bad input, 3
/// when a diff image cannot be written.
int Compare(const std::string& a, const std::string& b, int tolerance, double max_fraction, const std::string& diff);

}  // namespace aeroform::cli
