#pragma once
// `aeroform compare A B`: two PNGs, or two folders of them by file name.
#include <string>

#include "render/image/compare.h"

namespace aeroform::cli {

/// Compares two PNGs or two folders of them; 0 when they agree, 1 when not, 2 for bad input, 3
/// when a diff image cannot be written. `diff` (a file, or a folder for folders) receives a diff
/// image of every pair that does not agree.
int Compare(const std::string& a, const std::string& b, const image::CompareOptions& options, const std::string& diff);

}  // namespace aeroform::cli
