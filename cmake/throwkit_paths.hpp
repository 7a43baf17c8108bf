// Force-included (-include) into every test and benchmark source: the checkout's folders, defined once in the
// generated <build>/throwkit_paths.cpp rather than as -D strings on every compile line. The strings differ per
// checkout, so -D strings would make each clone miss the shared ccache for every test file (see test.sh).
#pragma once

namespace throwkit::paths
{
extern const char* const kSourceDir;  ///< the checkout (PROJECT_SOURCE_DIR)
extern const char* const kBinaryDir;  ///< the build tree (PROJECT_BINARY_DIR)
extern const char* const kSharedDir;  ///< the shared/ folder beside the checkout (THROWKIT_SHARED_DIR)
}  // namespace throwkit::paths

#define THROWKIT_SOURCE_DIR (::throwkit::paths::kSourceDir)
#define THROWKIT_BINARY_DIR (::throwkit::paths::kBinaryDir)
#define THROWKIT_SHARED_DIR (::throwkit::paths::kSharedDir)
