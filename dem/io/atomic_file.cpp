#include "dem/io/atomic_file.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace dem {

void write_atomically(const std::string &path, const std::function<void(const std::string &)> &write) {
  // The process id keeps two programs writing the same target from sharing a temporary.
  const std::string temporary = path + ".tmp" + std::to_string(::getpid());
  try {
    write(temporary);
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec)
      throw std::runtime_error("cannot rename '" + temporary + "' to '" + path + "': " + ec.message());
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
}

} // namespace dem
