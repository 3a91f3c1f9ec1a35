// TestSupport.h: helpers shared by the test files.
#pragma once

#include <string>

namespace Acres::Tests
{
/// The repository root (compile-time path of the checkout that built the tests).
inline std::string RepoPath(const std::string& Relative) { return std::string(ACRES_SOURCE_DIR) + "/" + Relative; }
} // namespace Acres::Tests
