#pragma once
// dem2d's identity (`dem2d --version`): version, git commit, build type, compiler.
#include <string>

namespace dem2d {
std::string version_text();
}  // namespace dem2d
