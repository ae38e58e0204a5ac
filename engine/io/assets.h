#pragma once
#include <string>

namespace aeroform {

/// The assets folder (fonts, density tables): $AEROFORM_ASSETS if set; else the folder given to
/// SetInstalledAssetsDir; else, for an installed program, `../share/aeroform` beside the folder of
/// the running executable (/proc/self/exe); else the source tree's assets/, which programs in the
/// build tree use.
std::string AssetsDir();

/// Where an installed library's assets are when the running executable says nothing about them
/// (the Python module, loaded by python3: its install's share/aeroform). Ignored unless the
/// folder holds the fonts.
void SetInstalledAssetsDir(const std::string& dir);

}  // namespace aeroform
