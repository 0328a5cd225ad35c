#pragma once
// Writing a file atomically: the content goes to a temporary file in the same directory (so
// that the final rename stays on one file system, where POSIX rename(2) is atomic), which then
// replaces the target.  A reader sees the old file or the complete new one, never half of it;
// if writing fails, the temporary is removed and the target is left as it was.
#include <functional>
#include <string>

namespace dem {

/// Calls write(temporary_path) to create the content, then renames it onto `path`.  Any
/// exception from `write` (or a failed rename, std::runtime_error naming the file) propagates
/// after the temporary has been removed.
void write_atomically(const std::string &path, const std::function<void(const std::string &temporary_path)> &write);
/// Writes `text` to `path` atomically; throws std::runtime_error naming the file if it fails.
void write_text_atomically(const std::string &path, const std::string &text);

} // namespace dem
