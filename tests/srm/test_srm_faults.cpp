// Crash safety of the SRM cache (docs/interfaces.md "SRM file"): `throwkit srm build` killed at random moments,
// concurrent builds of one key, a full disk and a read-only cache folder. Small maps (20,000 samples) so each
// build takes well under a second; every random choice takes a fixed seed.
#include "../common/spawn.hpp"

#include <throwkit/robots/errors.hpp>
#include <throwkit/srm/builder.hpp>
#include <throwkit/srm/map.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <sys/file.h>
#include <sys/mount.h>

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using throwkit::test::ChildResult;

namespace
{

struct TempDir
{
    fs::path path;
    explicit TempDir(const std::string& tag)
    {
        path = fs::temp_directory_path() / ("throwkit_faults_" + tag + "_" + std::to_string(::getpid()));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir()
    {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

std::vector<std::string> buildArgs(const fs::path& cacheDir, int samples = 20000)
{
    return {throwkit::test::cliPath(), "srm", "build", "--group", "right_arm", "--ee", "Body_RWP", "--samples",
            std::to_string(samples), "--seed", "7", "--threads", "2", "--cache-dir", cacheDir.string()};
}

bool isTemp(const fs::path& p)
{
    return p.filename().string().find(".tmp.") != std::string::npos;
}

/// Every file of the folder: final maps (must load and equal `reference` when given) and temporaries.
struct Listing
{
    std::vector<fs::path> maps, temps;
};

Listing list(const fs::path& dir)
{
    Listing l;
    for (const auto& e : fs::directory_iterator(dir))
        (isTemp(e.path()) ? l.temps : l.maps).push_back(e.path());
    return l;
}

/// The one map of a completed build, built once per test binary.
const std::string& referenceBytes(fs::path* name = nullptr)
{
    static fs::path file;
    static const std::string bytes = [] {
        static TempDir dir("reference");
        const ChildResult r = throwkit::test::run(buildArgs(dir.path), "reference");
        EXPECT_EQ(r.exitCode, 0) << r.err;
        const Listing l = list(dir.path);
        EXPECT_EQ(l.maps.size(), 1u);
        EXPECT_TRUE(l.temps.empty());
        file = l.maps.at(0).filename();
        return throwkit::test::slurpFile(l.maps.at(0));
    }();
    if (name != nullptr)
        *name = file;
    return bytes;
}

/// The child has not exited yet (it stays waitable).
bool running(pid_t pid)
{
    siginfo_t info{};
    return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == 0;
}

void expectOnlyWholeMaps(const fs::path& dir, const std::string& context)
{
    fs::path name;
    const std::string& ref = referenceBytes(&name);
    for (const fs::path& m : list(dir).maps)
    {
        EXPECT_EQ(m.filename(), name) << context;
        EXPECT_NO_THROW(throwkit::srm::SparseReachableMap::load(m.string())) << context << ": " << m;
        EXPECT_TRUE(throwkit::test::slurpFile(m) == ref) << context << ": " << m << " differs from a whole build";
    }
}

}  // namespace

TEST(SrmFaults, SigkillAtRandomMomentsLeavesWholeMapsOrNothing)
{
    referenceBytes();
    // How long a build takes here, to spread the kills over its whole run (load, sampling, assembly, write).
    TempDir timing("timing");
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(throwkit::test::run(buildArgs(timing.path), "timing").exitCode, 0);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    std::mt19937 rng(20261214);
    std::uniform_real_distribution<double> early(0.0, 1.0), late(0.6, 1.5);
    int killed = 0, temps = 0;
    for (int trial = 0; trial < 16; ++trial)
    {
        TempDir dir("kill" + std::to_string(trial));
        // Half the kills late in the run (or after it), where the file is assembled, written and renamed.
        const double at = seconds * (trial % 2 == 0 ? early(rng) : late(rng));
        const throwkit::test::Child c = throwkit::test::spawn(buildArgs(dir.path), "kill");
        if (trial % 4 == 3)
        {
            // Aim at the write itself: kill as soon as the temporary file appears (the build's last moments).
            const auto end = std::chrono::steady_clock::now() + 60s;
            while (list(dir.path).temps.empty() && std::chrono::steady_clock::now() < end &&
                   running(c.pid))
                std::this_thread::sleep_for(50us);
        }
        else
        {
            std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(at * 1e6)));
        }
        ::kill(c.pid, SIGKILL);
        const ChildResult r = throwkit::test::wait(c);
        const std::string context = "trial " + std::to_string(trial) + " (SIGKILL after " + std::to_string(at) + " s)";
        killed += r.signal == SIGKILL;
        EXPECT_TRUE(r.signal == SIGKILL || r.exitCode == 0) << context << "\n" << r.err;
        expectOnlyWholeMaps(dir.path, context);
        const Listing before = list(dir.path);
        temps += static_cast<int>(before.temps.size());
        // A later build trusts nothing but a whole map: it reuses one, or builds one and removes dead temporaries.
        const ChildResult again = throwkit::test::run(buildArgs(dir.path), "again");
        EXPECT_EQ(again.exitCode, 0) << context << "\n" << again.err;
        const Listing after = list(dir.path);
        EXPECT_EQ(after.maps.size(), 1u) << context;
        EXPECT_TRUE(after.temps.empty()) << context << ": " << after.temps.size() << " temporary files left";
        expectOnlyWholeMaps(dir.path, context + ", rebuilt");
    }
    EXPECT_GT(killed, 8) << "most kills should land before the build ends";
    EXPECT_GT(temps, 0) << "no kill hit the write (the targeted trials should)";
    std::printf("%d of 16 builds killed, %d temporary files left behind and cleaned\n", killed, temps);
}

TEST(SrmFaults, StaleTemporaryIsIgnoredAndRemovedLiveOneIsKept)
{
    fs::path name;
    const std::string& ref = referenceBytes(&name);
    TempDir dir("stale");
    // A half-written temporary of a dead writer, and a live one (we hold its lock, as a running writer does).
    const fs::path stale = dir.path / ("." + name.string() + ".tmp.AbC123");
    const fs::path live = dir.path / ("." + name.string() + ".tmp.LiVe42");
    std::ofstream(stale, std::ios::binary) << ref.substr(0, ref.size() / 2);
    std::ofstream(live, std::ios::binary) << ref.substr(0, 100);
    const int fd = ::open(live.c_str(), O_RDONLY);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
    const ChildResult r = throwkit::test::run(buildArgs(dir.path), "stale");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_FALSE(fs::exists(stale));
    EXPECT_TRUE(fs::exists(live)) << "a live writer's temporary file was removed";
    ::close(fd);
    EXPECT_EQ(throwkit::srm::removeStaleTempFiles(dir.path.string()), 1u);
    expectOnlyWholeMaps(dir.path, "stale");
    EXPECT_EQ(list(dir.path).maps.size(), 1u);
}

TEST(SrmFaults, ConcurrentBuildsOfOneKeyLeaveOneValidFile)
{
    referenceBytes();
    for (int round = 0; round < 3; ++round)
    {
        TempDir dir("concurrent" + std::to_string(round));
        std::vector<throwkit::test::Child> children;
        for (int k = 0; k < 3; ++k)
            children.push_back(throwkit::test::spawn(buildArgs(dir.path), "concurrent" + std::to_string(k)));
        for (const auto& c : children)
        {
            const ChildResult r = throwkit::test::wait(c);
            EXPECT_EQ(r.exitCode, 0) << r.err;
        }
        const Listing l = list(dir.path);
        EXPECT_EQ(l.maps.size(), 1u);
        EXPECT_TRUE(l.temps.empty());
        expectOnlyWholeMaps(dir.path, "concurrent round " + std::to_string(round));
    }
}

namespace
{

/// Run `srm build` under `ulimit -f <kib>` (so the write fails part-way with EFBIG).
ChildResult buildUnderFileLimit(const fs::path& cacheDir, int kib, const std::string& extra = "")
{
    std::string cmd = "ulimit -f " + std::to_string(kib) + " && exec";
    for (const auto& a : buildArgs(cacheDir))
        cmd += " '" + a + "'";
    return throwkit::test::run({"/bin/sh", "-c", cmd + extra}, "ulimit");
}

}  // namespace

TEST(SrmFaults, FileSizeLimitGivesAClearErrorAndNoPartialFile)
{
    TempDir dir("ulimit");
    const ChildResult r = buildUnderFileLimit(dir.path, 64);  // the map is about 1.4 MB
    EXPECT_EQ(r.signal, 0) << "died of a signal (SIGXFSZ?)";
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(dir.path.string()), std::string::npos) << "the message must name the path:\n" << r.err;
    EXPECT_TRUE(fs::is_empty(dir.path)) << "a partial or temporary file was left";
    // -o FILE takes the same path.
    const fs::path out = dir.path / "map.srm";
    const ChildResult o = buildUnderFileLimit(dir.path, 64, " -o '" + out.string() + "'");
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find(out.string()), std::string::npos) << o.err;
    EXPECT_TRUE(fs::is_empty(dir.path));
}

TEST(SrmFaults, FullFileSystemGivesAClearErrorAndNoPartialFile)
{
    TempDir dir("tmpfs");
    if (::mount("tmpfs", dir.path.c_str(), "tmpfs", 0, "size=256k") != 0)
        GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << "); the ulimit test covers EFBIG";
    const ChildResult r = throwkit::test::run(buildArgs(dir.path), "tmpfs");
    const bool empty = fs::is_empty(dir.path);
    ::umount(dir.path.c_str());
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(dir.path.string()), std::string::npos) << r.err;
    EXPECT_TRUE(empty) << "a partial or temporary file was left on the full file system";
}

TEST(SrmFaults, ReadOnlyCacheFolderGivesAClearError)
{
    // Root ignores permission bits, so use a genuinely read-only place: a read-only bind mount when this
    // process may mount, else sysfs (no regular files can be created there, even by root).
    TempDir dir("readonly");
    fs::path cache = dir.path;
    bool mounted = ::mount(dir.path.c_str(), dir.path.c_str(), nullptr, MS_BIND, nullptr) == 0;
    if (mounted && ::mount(nullptr, dir.path.c_str(), nullptr, MS_REMOUNT | MS_BIND | MS_RDONLY, nullptr) != 0)
    {
        ::umount(dir.path.c_str());
        mounted = false;
    }
    if (!mounted)
    {
        cache = "/sys/kernel";
        const int probe = ::open("/sys/kernel/throwkit_probe", O_WRONLY | O_CREAT | O_EXCL, 0644);
        if (probe >= 0)
        {
            ::close(probe);
            ::unlink("/sys/kernel/throwkit_probe");
            GTEST_SKIP() << "no read-only folder available here";
        }
    }
    const ChildResult r = throwkit::test::run(buildArgs(cache), "readonly");
    if (mounted)
        ::umount(dir.path.c_str());
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find(cache.string()), std::string::npos) << r.err;
    EXPECT_TRUE(r.err.find("Read-only file system") != std::string::npos ||
                r.err.find("Permission denied") != std::string::npos ||
                r.err.find("Operation not permitted") != std::string::npos)
        << r.err;
    if (mounted)
    {
        EXPECT_TRUE(fs::is_empty(dir.path));
    }
}
