// Crash-safe file output shared by every writer (SRM files, plans, trajectories, SRDFs).
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/files.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace throwkit::robots
{
namespace fs = std::filesystem;

void writeFileAtomic(const std::string& path, const void* data, std::size_t size)
{
    const fs::path target(path);
    fs::path dir = target.parent_path();
    if (dir.empty())
        dir = ".";
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw InputError("cannot write '" + path + "': folder '" + dir.string() + "' does not exist");
    if (fs::is_directory(target, ec))
        throw InputError("cannot write '" + path + "': it is a folder");
    std::string tmpl = (dir / ("." + target.filename().string() + ".tmp.XXXXXX")).string();
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    const int fd = ::mkstemp(buf.data());
    if (fd < 0)
        throw InputError("cannot write '" + path + "': " + std::strerror(errno));
    const std::string tmp(buf.data());
    // The lock marks the temporary file as live until it is renamed: removeStaleTempFiles() deletes only
    // unlocked ones (their writer died; the kernel drops the lock with the process).
    ::flock(fd, LOCK_EX | LOCK_NB);
    auto failWith = [&](const std::string& why) {
        ::unlink(tmp.c_str());
        ::close(fd);
        throw InputError("cannot write '" + path + "': " + why + " (nothing was written)");
    };
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t written = 0;
    while (written < size)
    {
        const ssize_t w = ::write(fd, p + written, std::min<std::size_t>(size - written, std::size_t(1) << 26));
        if (w < 0)
        {
            if (errno == EINTR)
                continue;
            failWith(std::strerror(errno));
        }
        if (w == 0)
            failWith("the write made no progress (disk full?)");
        written += static_cast<std::size_t>(w);
    }
    if (::fsync(fd) != 0)
        failWith(std::strerror(errno));
    ::fchmod(fd, 0644);
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
        failWith(std::strerror(errno));
    if (::close(fd) != 0)
        throw InputError("cannot write '" + path + "': " + std::strerror(errno));
    // Make the rename itself durable (best effort: some file systems refuse fsync on a folder).
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (dfd >= 0)
    {
        ::fsync(dfd);
        ::close(dfd);
    }
}

void writeFileAtomic(const std::string& path, const std::string& content)
{
    writeFileAtomic(path, content.data(), content.size());
}

}  // namespace throwkit::robots
