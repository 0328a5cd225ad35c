#include "output_folder.h"

#include "common/error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <unistd.h>

namespace app {

namespace fs = std::filesystem;

namespace {
[[noreturn]] void refuse(const std::string &path, const std::string &why) {
  throw common::InputError("output folder '" + path + "' (--output) " + why);
}

std::string join(const std::vector<std::string> &names) {
  std::string list;
  for (const std::string &n : names)
    list += (list.empty() ? "" : ", ") + n;
  return list;
}
} // namespace

OutputFolder::OutputFolder(std::string path, std::vector<std::string> outputs, bool overwrite)
    : path_(std::move(path)), outputs_(std::move(outputs)), overwrite_(overwrite) {
  if (path_.empty())
    refuse(path_, "is empty");
  std::error_code ec;
  const fs::path folder(path_);
  if (fs::exists(folder, ec)) {
    if (!fs::is_directory(folder, ec))
      refuse(path_, "exists and is not a folder");
    if (!overwrite_ && !fs::is_empty(folder, ec))
      refuse(path_,
             "is not empty (it may hold the results of an earlier run): choose another folder, empty it, or "
             "give --overwrite to replace the program's own files in it (" +
                 join(outputs_) + ")");
  }
  // The folders this check creates, outermost first, to be removed again.
  std::vector<fs::path> created;
  for (fs::path p = fs::absolute(folder, ec); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created.insert(created.begin(), p);
    if (p == p.parent_path())
      break;
  }
  const auto undo = [&] {
    for (auto it = created.rbegin(); it != created.rend(); ++it)
      fs::remove(*it, ec);
  };
  for (const fs::path &p : created)
    if (!fs::create_directory(p, ec)) {
      const std::string why = ec.message();
      undo();
      refuse(path_, "cannot be created (" + p.string() + ": " + why + ")");
    }
  // A file is the real test: permissions, read-only mounts and pseudo file systems all show.
  const std::string probe = file(".triaxial-write-test-" + std::to_string(::getpid()));
  bool written = false;
  int error = 0;
  if (std::FILE *f = std::fopen(probe.c_str(), "w")) {
    const bool put = std::fputs("test\n", f) >= 0;
    written = std::fclose(f) == 0 && put;
    error = errno;
    std::remove(probe.c_str());
  } else {
    error = errno;
  }
  undo();
  if (!written)
    refuse(path_, std::string("cannot be written (") + std::strerror(error) + ")");
}

void OutputFolder::prepare() const {
  fs::create_directories(path_);
  if (!overwrite_)
    return;
  // A numbered series ("prefix*suffix") is every file that matches it.
  std::vector<fs::path> own;
  for (const fs::directory_entry &e : fs::directory_iterator(path_))
    for (const std::string &o : outputs_)
      if (e.is_regular_file() && is_output(e.path().filename().string(), o))
        own.push_back(e.path());
  for (const fs::path &f : own)
    fs::remove(f);
}

bool is_output(const std::string &name, const std::string &output) {
  const std::size_t star = output.find('*');
  if (star == std::string::npos)
    return name == output;
  const std::string prefix = output.substr(0, star), suffix = output.substr(star + 1);
  return name.size() >= prefix.size() + suffix.size() && name.rfind(prefix, 0) == 0 &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

} // namespace app
