#include "dem/io/packing_csv.h"

#include "dem/io/atomic_file.h"
#include "dem/common_names.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace dem {

namespace {
const char *const position_header = "x,y,z,r";
const char *const motion_header = "x,y,z,r,vx,vy,vz,wx,wy,wz";
const char *const column_names[] = {"x", "y", "z", "r", "vx", "vy", "vz", "wx", "wy", "wz"};

std::vector<std::string> split(const std::string &line) {
  std::vector<std::string> fields(1);
  for (const char c : line)
    if (c == ',')
      fields.emplace_back();
    else
      fields.back() += c;
  return fields;
}

// The whole field must be a number (surrounding blanks allowed) and finite.
double parse_field(const std::string &field, const std::string &where) {
  const char *begin = field.c_str();
  char *end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  while (end && (*end == ' ' || *end == '\t'))
    ++end;
  if (end == begin || *end != '\0')
    throw InputError(where + ": '" + field + "' is not a number");
  if (!std::isfinite(value))
    throw InputError(where + ": '" + field + "' is not finite");
  return value;
}
} // namespace

PackingData read_packing_csv(const std::string &path) {
  std::ifstream in(path);
  if (!in)
    throw InputError("cannot open packing file '" + path + "'");
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r')
    line.pop_back();
  if (line != position_header && line != motion_header)
    throw InputError(path + ":1: header '" + line + "' must be '" + position_header + "' or '" + motion_header + "'");
  const std::size_t columns = split(line).size();
  PackingData p;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (line.empty())
      continue;
    const std::vector<std::string> fields = split(line);
    const std::string at = path + ":" + std::to_string(number);
    if (fields.size() != columns)
      throw InputError(at + ": " + std::to_string(fields.size()) + " columns: the header has " +
                       std::to_string(columns));
    double v[10];
    for (std::size_t c = 0; c < columns; ++c)
      v[c] = parse_field(fields[c], at + ": column " + std::to_string(c + 1) + " (" + column_names[c] + ")");
    require(v[3] > 0.0, at + ": column 4 (r)", v[3], "> 0 (m)");
    p.positions.emplace_back(v[0], v[1], v[2]);
    p.radii.push_back(v[3]);
    if (columns == 10) {
      p.velocities.emplace_back(v[4], v[5], v[6]);
      p.spins.emplace_back(v[7], v[8], v[9]);
    }
  }
  return p;
}

void write_packing_csv(const std::string &path, const PackingData &p) {
  p.validate(path);
  write_atomically(path, [&](const std::string &temporary) {
    std::FILE *f = std::fopen(temporary.c_str(), "w");
    if (!f)
      throw std::runtime_error("cannot create '" + temporary + "' (for '" + path + "')");
    // %.17g: 17 significant digits identify every double uniquely.
    std::fprintf(f, "%s\n", p.has_motion() ? motion_header : position_header);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 &x = p.positions[i];
      std::fprintf(f, "%.17g,%.17g,%.17g,%.17g", x.x(), x.y(), x.z(), p.radii[i]);
      if (p.has_motion()) {
        const Vec3 &v = p.velocities[i], &w = p.spins[i];
        std::fprintf(f, ",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", v.x(), v.y(), v.z(), w.x(), w.y(), w.z());
      }
      std::fputc('\n', f);
    }
    const bool ok = !std::ferror(f);
    if (std::fclose(f) != 0 || !ok)
      throw std::runtime_error("cannot write '" + temporary + "' (for '" + path + "')");
  });
}

} // namespace dem
