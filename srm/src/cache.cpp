// The SRM cache: find a map for (model, options) or build it there.
#include <throwkit/robots/errors.hpp>
#include <throwkit/srm/cache.hpp>

#include <nlohmann/json.hpp>

#include <cctype>
#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace throwkit::srm
{
namespace
{

std::string sanitize(const std::string& s)
{
    std::string out;
    for (char c : s)
        out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.') ? c : '_';
    return out.empty() ? "unnamed" : out.substr(0, 48);
}

}  // namespace

std::string cacheDirectory(const std::string& override)
{
    if (!override.empty())
        return override;
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    if (xdg != nullptr && xdg[0] == '/')  // the XDG spec: relative values are ignored
        return (fs::path(xdg) / "throwkit" / "srm").string();
    const char* home = std::getenv("HOME");
    if (home != nullptr && home[0] != '\0')
        return (fs::path(home) / ".cache" / "throwkit" / "srm").string();
    throw InputError("no SRM cache folder: neither XDG_CACHE_HOME nor HOME is set (pass --cache-dir)");
}

std::string cachePath(const SrmBuilder& builder, const std::string& cacheDir)
{
    const nlohmann::json key = nlohmann::json::parse(builder.keyJson());
    const auto& b = key.at("build");
    std::string name = sanitize(b.at("robot").at("name").get<std::string>()) + "_" +
                       sanitize(builder.options().group) + "_" + sanitize(builder.options().ee) + "_" +
                       builder.cacheKey() + ".srm";
    return (fs::path(cacheDirectory(cacheDir)) / name).string();
}

SparseReachableMap findOrBuild(const robots::Model& model, const BuildOptions& options, const std::string& cacheDir,
                               CacheReport* report, bool force)
{
    SrmBuilder builder(model, options);
    CacheReport rep;
    rep.path = cachePath(builder, cacheDir);
    const LoadExpectations expect = LoadExpectations::forModel(model, options.group, options.ee);
    std::error_code ec;
    if (!force && fs::exists(rep.path, ec))
    {
        try
        {
            SparseReachableMap map = SparseReachableMap::load(rep.path, expect);
            const auto stored = nlohmann::json::parse(map.info().json).at("build");
            if (stored.dump() == nlohmann::json::parse(builder.keyJson()).at("build").dump())
            {
                rep.cacheHit = true;
                rep.stats.samples = map.info().rangeEnd - map.info().rangeBegin;
                rep.stats.kept = map.info().kept;
                rep.stats.cells = map.info().cells;
                if (report != nullptr)
                    *report = rep;
                return map;
            }
        }
        catch (const InputError&)
        {
        }
        rep.rebuiltDamaged = true;
    }
    const fs::path dir = fs::path(rep.path).parent_path();
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        throw InputError("cannot create the SRM cache folder '" + dir.string() + "': " +
                         (ec ? ec.message() : std::string("not a folder")));
    removeStaleTempFiles(dir.string());
    rep.stats = builder.build(rep.path);
    SparseReachableMap map = SparseReachableMap::load(rep.path, expect);
    if (report != nullptr)
        *report = rep;
    return map;
}

}  // namespace throwkit::srm
