#include "parameter_file.h"

#include "common/error.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace app {

namespace {

std::string trim(const std::string &s) {
  const std::size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

bool starts_with_word(const std::string &line, const char *word) {
  const std::string w(word);
  return line.compare(0, w.size(), w) == 0 && (line.size() == w.size() || line[w.size()] == ' ');
}

bool ends_with(const std::string &s, const std::string &end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// The whole content of `path`; false if it cannot be opened.
bool read_file(const std::string &path, std::string &text) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return false;
  std::stringstream content;
  content << in.rdbuf();
  text = content.str();
  return true;
}

} // namespace

std::string ParameterFile::key(const std::string &path) {
  std::string out, part;
  std::istringstream in(path);
  while (std::getline(in, part, '/'))
    out += (out.empty() ? "" : "/") + trim(part);
  return out;
}

ParameterFile::ParameterFile(const std::string &path) : path_(path), prm_(ends_with(path, ".prm")) {
  if (!prm_)
    return;
  if (!read_file(path, text_))
    throw common::InputError("parameter file '" + path + "' cannot be opened");
  // The UTF-8 encoding of U+FEFF: some editors start a file with it.
  if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0)
    text_.erase(0, 3);
  std::vector<std::string> sections, including{path};
  scan(path, text_, sections, including);
}

void ParameterFile::scan(const std::string &file, const std::string &text, std::vector<std::string> &sections,
                         std::vector<std::string> &including) {
  // The same reading as ParameterHandler::parse_input: a line ending in a backslash continues
  // on the next one (the entry is reported at the line where it starts), '#' starts a comment,
  // tabs are spaces, `subsection`/`end` nest, an included file must close what it opens.
  const std::vector<std::string> outer = sections;
  std::istringstream lines(text);
  std::string line, joined;
  unsigned int number = 0, first = 0;
  while (std::getline(lines, line)) {
    ++number;
    line = trim(line);
    if (joined.empty())
      first = number;
    if (!line.empty() && line.back() == '\\') {
      line.pop_back();
      joined += line;
      continue;
    }
    joined += line;
    std::string statement = joined.substr(0, joined.find('#'));
    joined.clear();
    std::replace(statement.begin(), statement.end(), '\t', ' ');
    statement = trim(statement);
    const std::string here = file + ":" + std::to_string(first);
    if (starts_with_word(statement, "subsection") || starts_with_word(statement, "SUBSECTION")) {
      sections.push_back(trim(statement.substr(10)));
    } else if (statement == "end" || statement == "END") {
      if (sections.size() > outer.size())
        sections.pop_back();
    } else if ((starts_with_word(statement, "set") || starts_with_word(statement, "SET")) &&
               statement.find('=') != std::string::npos) {
      std::string entry;
      for (const std::string &s : sections)
        entry += s + "/";
      entry += trim(statement.substr(4, statement.find('=') - 4));
      const auto [it, fresh] = set_at_.emplace(entry, std::make_pair(file, first));
      if (!fresh) {
        const auto &[first_file, first_line] = it->second;
        throw common::InputError(here + ": " + entry + " is set a second time (first " +
                                 (first_file == file ? "on line " + std::to_string(first_line)
                                                     : "at " + first_file + ":" + std::to_string(first_line)) +
                                 "): keep one of them");
      }
      origins_[entry] = here;
    } else if (starts_with_word(statement, "include") || starts_with_word(statement, "INCLUDE")) {
      const std::string name = trim(statement.substr(7));
      std::string content;
      if (name.empty() || !read_file(name, content))
        continue; // ParameterHandler names the line
      std::error_code error;
      const auto same = [&](const std::string &f) { return std::filesystem::equivalent(f, name, error); };
      if (std::any_of(including.begin(), including.end(), same)) {
        std::string chain;
        for (const std::string &f : including)
          chain += f + " -> ";
        throw common::InputError(here + ": the file includes itself (" + chain + name + "); remove the include");
      }
      including.push_back(name);
      scan(name, content, sections, including);
      including.pop_back();
    }
  }
  sections = outer; // ParameterHandler refuses a file that leaves a subsection open
}

void ParameterFile::add_override(const std::string &assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq != std::string::npos)
    origins_[key(assignment.substr(0, eq))] = "--set '" + assignment + "'";
}

std::string ParameterFile::origin(const std::string &entry) const {
  const auto it = origins_.find(entry);
  if (it != origins_.end())
    return it->second;
  return prm_ ? path_ + " (default)" : path_;
}

} // namespace app
