#include "engine/core/version.h"

namespace aeroform {

extern const char* const kGitCommit;  // git_commit.cc, generated at build time

const char* Version() { return AEROFORM_VERSION; }
const char* GitCommit() { return kGitCommit; }

}  // namespace aeroform
