#pragma once
#include <string>

namespace aeroform {

/// The assets folder (fonts, density tables): $AEROFORM_ASSETS if set; else, for an installed
/// program, `../share/aeroform` beside the folder of the running executable (/proc/self/exe);
/// else the source tree's assets/, which programs in the build tree use.
std::string AssetsDir();

}  // namespace aeroform
