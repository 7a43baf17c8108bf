// throwkit::srm -- the map cache: $XDG_CACHE_HOME/throwkit/srm/ (default ~/.cache/throwkit/srm/), one file per
// set of inputs, named <robot>_<group>_<ee>_<key>.srm where <key> is the XXH64 (hex) of the canonical JSON of
// every input that changes the map (SrmBuilder::keyJson(): robot content hash, group, ee, samples, d, K, seed,
// fixed joints, collision filter and options, shard, format version, RNG and keep rule).
#pragma once

#include <throwkit/srm/builder.hpp>
#include <throwkit/srm/map.hpp>

#include <string>

namespace throwkit::srm
{

/// The cache folder: `override` when not empty, else $XDG_CACHE_HOME/throwkit/srm, else $HOME/.cache/throwkit/srm.
/// \throws InputError when neither variable is set and no override is given.
std::string cacheDirectory(const std::string& override = "");

/// The cache file a build with these options would write (the folder is not created).
std::string cachePath(const SrmBuilder& builder, const std::string& cacheDir = "");

/// What findOrBuild() did.
struct CacheReport
{
    std::string path;
    bool cacheHit = false;  ///< true: the file existed, was valid, and was loaded without rebuilding
    bool rebuiltDamaged = false;  ///< a damaged cache file was replaced
    BuildStats stats;  ///< build counts (a hit: kept and cells only)
};

/// Find the map for (model, options) in the cache, or build it there (creating the folder), then load it.
/// This is what the throw planner calls. A cache file that fails to load (damaged, other version) is rebuilt.
/// \param force rebuild even when the file exists.
/// \throws InputError for bad options or an unwritable cache folder.
SparseReachableMap findOrBuild(const robots::Model& model, const BuildOptions& options,
                               const std::string& cacheDir = "", CacheReport* report = nullptr, bool force = false);

}  // namespace throwkit::srm
