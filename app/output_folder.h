#pragma once
// The output folder of a run (--output), checked before any work.  A folder that already holds
// results is refused unless --overwrite is given: else results would be overwritten silently,
// and a failed rerun would leave a new history.csv beside the old summary.json.  A folder that
// cannot be created or written (under a regular file, in /proc, read-only) is refused here, not
// after the packing generation.
#include <string>
#include <vector>

namespace app {

/// Whether the file `name` is the output `output` ("prefix*suffix": one of its numbered series).
bool is_output(const std::string &name, const std::string &output);

class OutputFolder {
public:
  /// Checks, leaving no trace: the folder is empty or absent (or `overwrite`), and it can be
  /// created and written (the missing folders are created, a temporary file is written and
  /// removed, then the folders created are removed again, so that an input error found later
  /// leaves nothing behind).  `outputs`: the file names the program writes in it.  Throws
  /// common::InputError naming the folder.
  OutputFolder(std::string path, std::vector<std::string> outputs, bool overwrite);

  const std::string &path() const { return path_; }
  /// Joins a file name of the folder.
  std::string file(const std::string &name) const { return path_ + "/" + name; }
  /// Creates the folder and, with overwrite, removes the program's outputs of an earlier run
  /// (exactly the files `outputs`, nothing else; "prefix*suffix" names a numbered series) before
  /// any new one is written.
  void prepare() const;

private:
  std::string path_;
  std::vector<std::string> outputs_;
  bool overwrite_;
};

} // namespace app
