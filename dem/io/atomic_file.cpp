#include "dem/io/atomic_file.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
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

void write_text_atomically(const std::string &path, const std::string &text) {
  write_atomically(path, [&](const std::string &temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    out.close();
    if (!out)
      throw std::runtime_error("cannot write '" + temporary + "' (for '" + path + "')");
  });
}

} // namespace dem
