#include "results_file.h"

#include "hdf5_file.h"

#include "dem/io/atomic_file.h"

#include <cstdio>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace app {

ResultsFile::ResultsFile(std::string dir) : dir_(std::move(dir)) {}

ResultsFile::~ResultsFile() {
  if (profiles_)
    std::fclose(profiles_);
}

namespace {
void write_profile(Hdf5Writer &f, const std::string &group, const triaxial::Profile &p) {
  f.group(group);
  const std::pair<const char *, const std::vector<double> *> fields[] = {
      {"low", &p.low},           {"high", &p.high},
      {"volume", &p.volume},     {"particles", &p.particles},
      {"porosity", &p.porosity}, {"coordination", &p.coordination},
      {"sigma_zz", &p.sigma_zz}, {"sigma_rr", &p.sigma_rr},
      {"sigma_tt", &p.sigma_tt}, {"q", &p.q},
      {"rotation", &p.rotation}};
  for (const auto &[name, values] : fields)
    f.write(group + "/" + name, *values);
}
} // namespace

void ResultsFile::append_profiles(const Snapshot &s) {
  if (s.height.size() + s.radial.size() == 0)
    return;
  if (!profiles_) {
    const std::string path = dir_ + "/" + profiles_file;
    profiles_ = std::fopen(path.c_str(), "w");
    if (!profiles_)
      throw std::runtime_error("cannot create '" + path + "'");
    std::fputs(
        "time,history_row,stage,direction,bin,low,high,particles,porosity,coordination_number,sigma_zz,"
        "sigma_rr,sigma_tt,q,mean_rotation,membrane_radial_displacement\n",
        profiles_);
  }
  const auto rows = [&](const triaxial::Profile &p, const char *direction,
                        const std::vector<double> &membrane) {
    for (std::size_t b = 0; b < p.size(); ++b) {
      std::fprintf(profiles_, "%.9g,%zu,%s,%s,%zu,%.9g,%.9g,%.0f,%.9g,%.6g,%.9g,%.9g,%.9g,%.9g,%.6g,", s.time,
                   s.history_row, s.stage.c_str(), direction, b, p.low[b], p.high[b], p.particles[b],
                   p.porosity[b], p.coordination[b], p.sigma_zz[b], p.sigma_rr[b], p.sigma_tt[b], p.q[b],
                   p.rotation[b]);
      if (b < membrane.size())
        std::fprintf(profiles_, "%.9g", membrane[b]);
      std::fputc('\n', profiles_);
    }
  };
  rows(s.height, "height", s.membrane_radial_displacement);
  rows(s.radial, "radius", {});
  std::fflush(profiles_);
}

void ResultsFile::write_snapshot(const Snapshot &s) {
  char name[32];
  std::snprintf(name, sizeof name, "results_%05zu.h5", snapshots_.size());
  const std::string path = dir_ + "/" + name;
  dem::write_atomically(path, [&](const std::string &temporary) {
    Hdf5Writer f(temporary, path);
    f.attribute("/", "time", s.time);
    f.attribute("/", "step", static_cast<std::int64_t>(s.step));
    f.attribute("/", "stage", s.stage);
    f.attribute("/", "history_row", static_cast<std::int64_t>(s.history_row));
    f.group("/particles");
    f.write("/particles/id", s.id);
    f.write("/particles/position", s.position, 3);
    f.write("/particles/radius", s.radius);
    f.write("/particles/velocity", s.velocity, 3);
    f.write("/particles/spin", s.spin, 3);
    f.write("/particles/force", s.force, 3);
    f.write("/particles/rotation", s.rotation, 3);
    f.group("/contacts");
    f.write("/contacts/ids", s.contact_ids, 2);
    f.write("/contacts/surface", s.surface);
    f.attribute("/contacts/surface", "meaning",
                "-1 particle, 0 bottom platen, 1 top platen, 2 lateral boundary");
    f.write("/contacts/point", s.point, 3);
    f.write("/contacts/normal", s.normal, 3);
    f.write("/contacts/normal_force", s.normal_force, 3);
    f.write("/contacts/tangential_force", s.tangential_force, 3);
    f.write("/contacts/sliding", s.sliding);
    f.write("/contacts/branch", s.branch, 3);
    if (s.n_nodes() > 0) {
      f.group("/membrane");
      f.write("/membrane/position", s.node_position, 3);
      f.write("/membrane/displacement", s.node_displacement, 3);
      f.write("/membrane/contact_pressure", s.contact_pressure);
      f.write("/membrane/quads", s.quads, 4);
      f.write("/membrane/stretch_1", s.stretch_1);
      f.write("/membrane/stretch_2", s.stretch_2);
    }
    if (s.height.size() + s.radial.size() > 0) {
      f.group("/profiles");
      write_profile(f, "/profiles/height", s.height);
      if (!s.membrane_radial_displacement.empty())
        f.write("/profiles/height/membrane_radial_displacement", s.membrane_radial_displacement);
      write_profile(f, "/profiles/radius", s.radial);
    }
    f.flush();
  });
  append_profiles(s);
  snapshots_.push_back(
      {name, s.time, s.history_row, s.n_particles(), s.n_contacts(), s.n_nodes(), s.n_quads()});
  write_table();
  write_xdmf();
}

void ResultsFile::write_table() const {
  const std::string path = dir_ + "/" + table_file;
  dem::write_atomically(path, [&](const std::string &temporary) {
    Hdf5Writer f(temporary, path);
    f.group("/history");
    for (std::size_t c = 0; c < n_history_columns; ++c) {
      const std::string column = std::string("/history/") + history_columns[c].name;
      if (c == stage_column) {
        std::vector<std::string> stages;
        for (const HistoryRow &r : rows_)
          stages.push_back(r.stage);
        f.write(column, stages);
      } else {
        std::vector<double> values;
        for (const HistoryRow &r : rows_)
          values.push_back(r.value[c]);
        f.write(column, values);
        f.attribute(column, "unit", history_columns[c].unit);
      }
    }
    f.group("/snapshots");
    std::vector<double> times;
    std::vector<std::int64_t> rows;
    for (const Entry &e : snapshots_) {
      f.external_link("/snapshots/" + e.file.substr(8, 5), e.file, "/");
      times.push_back(e.time);
      rows.push_back(static_cast<std::int64_t>(e.row));
    }
    f.write("/snapshot_time", times);
    f.write("/snapshot_row", rows);
    f.flush();
  });
}

namespace {
// An XDMF data item of an HDF5 dataset.
std::string item(const std::string &file, const std::string &dataset, std::size_t rows, std::size_t columns,
                 const char *type = "Float", int precision = 8) {
  std::ostringstream s;
  s << "<DataItem Dimensions=\"" << rows;
  if (columns > 1)
    s << ' ' << columns;
  s << "\" NumberType=\"" << type << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << file << ':'
    << dataset << "</DataItem>";
  return s.str();
}

std::string attribute(const char *name, const char *center, const std::string &data, bool vector) {
  return std::string("<Attribute Name=\"") + name + "\" AttributeType=\"" + (vector ? "Vector" : "Scalar") +
         "\" Center=\"" + center + "\">" + data + "</Attribute>\n";
}
} // namespace

void ResultsFile::write_xdmf() const {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n<Domain>\n"
    << "<Grid Name=\"specimen\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Entry &e : snapshots_) {
    const std::string &h = e.file;
    x << "<Grid Name=\"snapshot\" GridType=\"Collection\" CollectionType=\"Spatial\">\n<Time Value=\""
      << std::setprecision(12) << e.time << "\"/>\n";
    x << "<Grid Name=\"particles\" GridType=\"Uniform\">\n<Topology TopologyType=\"Polyvertex\" "
         "NumberOfElements=\""
      << e.particles << "\" NodesPerElement=\"1\"/>\n<Geometry GeometryType=\"XYZ\">"
      << item(h, "/particles/position", e.particles, 3) << "</Geometry>\n"
      << attribute("id", "Node", item(h, "/particles/id", e.particles, 1, "Int"), false)
      << attribute("radius", "Node", item(h, "/particles/radius", e.particles, 1), false)
      << attribute("velocity", "Node", item(h, "/particles/velocity", e.particles, 3), true)
      << attribute("spin", "Node", item(h, "/particles/spin", e.particles, 3), true)
      << attribute("force", "Node", item(h, "/particles/force", e.particles, 3), true)
      << attribute("rotation", "Node", item(h, "/particles/rotation", e.particles, 3), true) << "</Grid>\n";
    if (e.contacts > 0) // a line per contact, its two ends the rows 2c and 2c + 1 of /contacts/branch
      x << "<Grid Name=\"contacts\" GridType=\"Uniform\">\n<Topology TopologyType=\"Polyline\" "
           "NumberOfElements=\""
        << e.contacts << "\" NodesPerElement=\"2\"/>\n<Geometry GeometryType=\"XYZ\">"
        << item(h, "/contacts/branch", 2 * e.contacts, 3) << "</Geometry>\n"
        << attribute("surface", "Cell", item(h, "/contacts/surface", e.contacts, 1, "Int"), false)
        << attribute("normal_force", "Cell", item(h, "/contacts/normal_force", e.contacts, 3), true)
        << attribute("tangential_force", "Cell", item(h, "/contacts/tangential_force", e.contacts, 3), true)
        << attribute("sliding", "Cell", item(h, "/contacts/sliding", e.contacts, 1, "Int"), false)
        << "</Grid>\n";
    if (e.nodes > 0)
      x << "<Grid Name=\"membrane\" GridType=\"Uniform\">\n<Topology TopologyType=\"Quadrilateral\" "
        << "NumberOfElements=\"" << e.quads << "\">" << item(h, "/membrane/quads", e.quads, 4, "Int")
        << "</Topology>\n<Geometry GeometryType=\"XYZ\">" << item(h, "/membrane/position", e.nodes, 3)
        << "</Geometry>\n"
        << attribute("displacement", "Node", item(h, "/membrane/displacement", e.nodes, 3), true)
        << attribute("contact_pressure", "Node", item(h, "/membrane/contact_pressure", e.nodes, 1), false)
        << attribute("stretch_1", "Cell", item(h, "/membrane/stretch_1", e.quads, 1), false)
        << attribute("stretch_2", "Cell", item(h, "/membrane/stretch_2", e.quads, 1), false) << "</Grid>\n";
    x << "</Grid>\n";
  }
  x << "</Grid>\n</Domain>\n</Xdmf>\n";
  dem::write_text_atomically(dir_ + "/" + xdmf_file, x.str());
}

} // namespace app
