#pragma once
#include <string>

namespace aeroform {

/// The assets folder (fonts, density tables): $AEROFORM_ASSETS if set, else the source tree's assets/.
std::string AssetsDir();

}  // namespace aeroform
