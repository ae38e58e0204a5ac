#pragma once
// What this build is: the release version and, when built from a git checkout, the commit.
#include <string>

namespace aeroform {

/// "0.2.0".
const char* Version();
/// The commit the build came from ("1a2b3c4d5e6f", "-dirty" with local changes); empty when built
/// outside a checkout.
const char* GitCommit();

}  // namespace aeroform
