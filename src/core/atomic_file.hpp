#pragma once
/// \file atomic_file.hpp
/// Writes a result file atomically: the content goes to `path.tmp.<pid>` and is renamed over `path`
/// only once complete and flushed, so a crash never leaves a half-written result.
///
/// Example:
///   write_file_atomically("out/summary.json", json.dump(2));

#include <filesystem>
#include <string_view>

namespace heddle {

/// Throws std::runtime_error (naming the path) when the file cannot be written.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// Removes the temporaries (`NAME.tmp.<pid>`) that a killed process left in `dir` (not recursive):
/// those whose process no longer exists. Returns how many were removed; a missing dir is none.
int remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace heddle
