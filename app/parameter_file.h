#pragma once
// Where each entry of a `triaxial run` came from.  deal.II's ParameterHandler keeps the values
// but not their lines, so the checks after parsing (a zero radius, a contradiction between two
// entries) could not say where to fix the input.  This small scanner of the .prm syntax
// (`subsection X` ... `end`, `set A = v`, `#` comments, a trailing backslash continuing a line)
// records the line of every "Section/Entry" set in the file, and the text of every --set
// override.  It also
//   - strips a UTF-8 byte order mark (an editor's, invisible to the user) so that the text
//     handed to ParameterHandler::parse_input parses as the user sees it, lines unchanged;
//   - refuses an entry set twice in the file (ParameterHandler silently keeps the last value),
//     naming both lines.
// Files other than .prm (.json, .xml) are handed to ParameterHandler whole; their entries are
// then located by the file name only.  `include` lines are not followed.
#include <map>
#include <string>

namespace app {

class ParameterFile {
public:
  /// Reads and scans `path`; throws common::InputError if it cannot be read or sets an entry twice.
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
  /// Where "Section/Entry" got its value: "FILE:LINE", "--set 'Section/Entry=value'", or
  /// "FILE (default)" when neither sets it (for a .json or .xml file: "FILE").
  std::string origin(const std::string &entry) const;

  /// "Section / Entry" with the spaces around each name removed, as ParameterHandler matches them.
  static std::string key(const std::string &path);

private:
  std::string path_, text_;
  bool prm_ = false;
  std::map<std::string, std::string> origins_;
};

} // namespace app
