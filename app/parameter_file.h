#pragma once
// Where each entry of a `triaxial run` came from.  deal.II's ParameterHandler keeps the values
// but not their lines, so the checks after parsing (a zero radius, a contradiction between two
// entries) could not say where to fix the input.  This scanner reads a .prm file as
// ParameterHandler::parse_input does (`subsection X` ... `end`, `set A = v`, `include FILE`,
// `#` comments, a trailing backslash continuing a line) and records the file and line of every
// "Section/Entry" set, and the text of every --set override.  `include FILE` is followed as
// ParameterHandler follows it: FILE as written (a relative path from the working directory),
// read in the subsection where the line stands, its lines counted from 1 and named by FILE, as
// deal.II's own errors name them ("Line <N> of file <FILE>").  It also
//   - strips a UTF-8 byte order mark (an editor's, invisible to the user) of the file given, so
//     that the text handed to ParameterHandler::parse_input parses as the user sees it, lines
//     unchanged;
//   - refuses an entry set twice (ParameterHandler silently keeps the last value), naming both
//     places, and a file that includes itself (ParameterHandler would recurse without end).
// Lines it cannot read (an `end` too many, an include that cannot be opened) are left to
// ParameterHandler, whose error names them.  Files other than .prm (.json, .xml) are handed to
// ParameterHandler whole; their entries are then located by the file name only.
#include <map>
#include <string>
#include <vector>

namespace app {

class ParameterFile {
public:
  /// Reads and scans `path` and the files it includes; throws common::InputError if `path`
  /// cannot be read, an entry is set twice, or a file includes itself.
  explicit ParameterFile(const std::string &path);

  const std::string &path() const { return path_; }
  /// Whether the file is in .prm syntax (scanned line by line).
  bool is_prm() const { return prm_; }
  /// The content without a byte order mark (.prm only).
  const std::string &text() const { return text_; }

  /// Records an override "Section/Entry=value" (after the file; a later override wins).
  void add_override(const std::string &assignment);
  /// Whether "Section/Entry" is set explicitly, in the file (.prm) or by an override.
  bool is_set(const std::string &entry) const { return origins_.count(entry) > 0; }
  /// Where "Section/Entry" got its value: "FILE:LINE" (FILE the one that sets it, the given
  /// file or an included one), "--set 'Section/Entry=value'", or "FILE (default)" when neither
  /// sets it (for a .json or .xml file: "FILE").
  std::string origin(const std::string &entry) const;

  /// "Section / Entry" with the spaces around each name removed, as ParameterHandler matches them.
  static std::string key(const std::string &path);

private:
  /// Scans `text`, the content of `file`, inside `sections`; `including`: the files whose
  /// include lines led here, `file` last.
  void scan(const std::string &file, const std::string &text, std::vector<std::string> &sections,
            std::vector<std::string> &including);

  std::string path_, text_;
  bool prm_ = false;
  std::map<std::string, std::string> origins_;
  std::map<std::string, std::pair<std::string, unsigned int>> set_at_; // file entries: (file, line)
};

} // namespace app
