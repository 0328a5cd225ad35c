#include "parameter_file.h"

#include "common/error.h"

#include <fstream>
#include <sstream>
#include <vector>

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
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw common::InputError("parameter file '" + path + "' cannot be opened");
  std::stringstream content;
  content << in.rdbuf();
  text_ = content.str();
  // The UTF-8 encoding of U+FEFF: some editors start a file with it.
  if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0)
    text_.erase(0, 3);

  // The same reading as ParameterHandler::parse_input: a line ending in a backslash continues
  // on the next one (the entry is reported at the line where it starts), '#' starts a comment,
  // tabs are spaces, `subsection`/`end` nest.  Malformed lines are left to ParameterHandler.
  std::vector<std::string> sections;
  std::map<std::string, unsigned int> lines;
  std::istringstream text(text_);
  std::string line, joined;
  unsigned int number = 0, first = 0;
  while (std::getline(text, line)) {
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
    for (char &c : statement)
      if (c == '\t')
        c = ' ';
    statement = trim(statement);
    if (starts_with_word(statement, "subsection") || starts_with_word(statement, "SUBSECTION")) {
      sections.push_back(trim(statement.substr(10)));
    } else if (statement == "end" || statement == "END") {
      if (!sections.empty())
        sections.pop_back();
    } else if ((starts_with_word(statement, "set") || starts_with_word(statement, "SET")) &&
               statement.find('=') != std::string::npos) {
      std::string entry;
      for (const std::string &s : sections)
        entry += s + "/";
      entry += trim(statement.substr(4, statement.find('=') - 4));
      const auto [it, fresh] = lines.emplace(entry, first);
      if (!fresh)
        throw common::InputError(path + ":" + std::to_string(first) + ": " + entry +
                              " is set a second time (first on line " + std::to_string(it->second) +
                              "): keep one of them");
      origins_[entry] = path + ":" + std::to_string(first);
    }
  }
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
