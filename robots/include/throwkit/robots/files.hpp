// throwkit::robots -- crash-safe file output.
#pragma once

#include <cstddef>
#include <string>

namespace throwkit::robots
{

/// Write bytes through a temporary file in the same folder (".<name>.tmp.XXXXXX", locked while it is written),
/// fsync, rename and fsync the folder: a reader never sees half a file, and on any failure the temporary file is
/// removed. \throws InputError naming `path` and the cause (missing folder, a folder in the way, disk full, ...).
void writeFileAtomic(const std::string& path, const void* data, std::size_t size);
void writeFileAtomic(const std::string& path, const std::string& content);

}  // namespace throwkit::robots
