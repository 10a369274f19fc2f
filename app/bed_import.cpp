#include "app/bed_import.hpp"

#include "app/bed_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace soilbin {

namespace fs = std::filesystem;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

[[noreturn]] void fail(const std::string& file, std::size_t line, const std::string& why) {
  throw std::runtime_error(file + ":" + std::to_string(line) + ": " + why);
}

// A CSV file of ours: a header naming the columns, then rows of as many cells.
struct CsvTable {
  std::string file;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> line;  // each row's line in the file

  double number(std::size_t r, std::size_t c) const {
    const std::string& cell = rows[r][c];
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    if (cell.empty() || *end != '\0' || !std::isfinite(v))
      fail(file, line[r], "column '" + columns[c] + "' = '" + cell + "' is not a finite number");
    return v;
  }
  Index id(std::size_t r, std::size_t c) const {
    const double v = number(r, c);
    if (v < 0 || v != std::floor(v) || v > 4e9) fail(file, line[r], "column '" + columns[c] + "' = '" + rows[r][c] + "' is not an id");
    return static_cast<Index>(v);
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells(1);
  for (char ch : line) {
    if (ch == ',') cells.emplace_back();
    else if (ch != '\r') cells.back().push_back(ch);
  }
  return cells;
}

CsvTable read_csv(const std::string& file, const std::vector<std::vector<std::string>>& headers) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot read the bed file");
  CsvTable t;
  t.file = file;
  std::string text;
  std::getline(in, text);
  t.columns = split(text);
  if (std::find(headers.begin(), headers.end(), t.columns) == headers.end()) {
    std::string expected;
    for (const auto& h : headers) {
      std::string joined;
      for (const auto& c : h) joined += (joined.empty() ? "" : ",") + c;
      expected += (expected.empty() ? "" : " or ") + joined;
    }
    fail(file, 1, "the header '" + text + "' is not " + expected);
  }
  for (std::size_t n = 2; std::getline(in, text); ++n) {
    if (text.empty() || text == "\r") continue;
    std::vector<std::string> cells = split(text);
    if (cells.size() != t.columns.size())
      fail(file, n, std::to_string(cells.size()) + " columns where the header has " + std::to_string(t.columns.size()));
    t.rows.push_back(std::move(cells));
    t.line.push_back(n);
  }
  return t;
}

void read_particles(const std::string& path, const BedSpec& spec, Data& d, std::vector<std::size_t>& line_of) {
  const CsvTable t = read_csv(path, {{"id", "x", "y", "z", "radius", "vx", "vy", "vz", "wx", "wy", "wz"},
                                     {"id", "x", "y", "z", "radius"}});
  Particles& p = d.particles;
  const Material& m = spec.material;
  std::unordered_map<Index, std::size_t> seen;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const Index id = t.id(r, 0);
    const Vec3 x(t.number(r, 1), t.number(r, 2), t.number(r, 3));
    const double radius = t.number(r, 4);
    if (!(radius > 0.0)) fail(path, t.line[r], "radius " + t.rows[r][4] + " is not above zero");
    if (x.x() < 0.0 || x.x() > spec.bin.length || std::abs(x.y()) > 0.5 * spec.bin.width || x.z() < 0.0)
      fail(path, t.line[r], "sphere " + t.rows[r][0] + " at (" + t.rows[r][1] + ", " + t.rows[r][2] + ", " + t.rows[r][3] +
                                ") is outside the bin (0..length, -width/2..width/2, above the floor)");
    if (!seen.emplace(id, t.line[r]).second)
      fail(path, t.line[r], "id " + t.rows[r][0] + " again (first on line " + std::to_string(seen[id]) + ")");
    if (x.z() > spec.height) continue;  // trimmed to the bed height
    const Index k = p.add(x, radius, m.density, m.kn, m.ks, m.friction);
    p.id[k] = id;
    if (t.columns.size() == 11) {
      p.velocity[k] = Vec3(t.number(r, 5), t.number(r, 6), t.number(r, 7));
      p.spin[k] = Vec3(t.number(r, 8), t.number(r, 9), t.number(r, 10));
    }
    line_of.push_back(t.line[r]);
  }
  if (p.size() == 0) throw std::runtime_error(path + ": no sphere in the bed (below its height)");
}

void check_overlaps(const std::string& path, const Data& d, const std::vector<std::size_t>& line_of) {
  const Particles& p = d.particles;
  for (std::size_t k = 0; k < d.pairs.size(); ++k) {
    const Index i = d.pairs.i[k], j = d.pairs.j[k];
    const double overlap = p.radius[i] + p.radius[j] - (p.position[j] - p.position[i]).norm();
    if (overlap > 0.5 * std::min(p.radius[i], p.radius[j]))
      fail(path, line_of[i], "the sphere overlaps the one on line " + std::to_string(line_of[j]) + " by " +
                                 std::to_string(overlap * 1000.0) + " mm, more than half the smaller radius");
  }
}

void read_bonds(const std::string& file, const std::unordered_map<Index, Index>& index_of, Data& d) {
  const CsvTable t = read_csv(file, {{"id_i", "id_j"}});
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    Index ends[2];
    for (int c = 0; c < 2; ++c) {
      const auto it = index_of.find(t.id(r, c));
      if (it == index_of.end()) fail(file, t.line[r], "bond to sphere " + t.rows[r][c] + ", which is not in the bed");
      ends[c] = it->second;
    }
    if (ends[0] == ends[1]) fail(file, t.line[r], "a bond of a sphere to itself");
    const std::size_t b = d.bonds.size();
    d.bonds.resize(b + 1);
    d.bonds.i[b] = std::min(ends[0], ends[1]);
    d.bonds.j[b] = std::max(ends[0], ends[1]);
  }
  sort_bonds(d);
  d.lists_stale = true;
}

void read_contacts(const std::string& file, const std::unordered_map<Index, Index>& index_of, Data& d) {
  const CsvTable t = read_csv(file, {{"kind", "id_i", "other", "shear_x", "shear_y", "shear_z", "normal_force"}});
  std::map<std::pair<Index, Index>, std::size_t> pair_at, wall_at;
  for (std::size_t k = 0; k < d.pairs.size(); ++k) pair_at[{d.pairs.i[k], d.pairs.j[k]}] = k;
  for (std::size_t k = 0; k < d.wall_contacts.size(); ++k) wall_at[{d.wall_contacts.particle[k], d.wall_contacts.wall[k]}] = k;
  auto sphere = [&](std::size_t r, std::size_t c) {
    const auto it = index_of.find(t.id(r, c));
    if (it == index_of.end()) fail(file, t.line[r], "contact of sphere " + t.rows[r][c] + ", which is not in the bed");
    return it->second;
  };
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const Vec3 shear(t.number(r, 3), t.number(r, 4), t.number(r, 5));
    const double normal = t.number(r, 6);
    const Index i = sphere(r, 1);
    if (t.rows[r][0] == "pair") {
      const Index j = sphere(r, 2);
      const auto it = pair_at.find({std::min(i, j), std::max(i, j)});
      if (it == pair_at.end()) fail(file, t.line[r], "spheres " + t.rows[r][1] + " and " + t.rows[r][2] + " are not in reach of each other");
      d.pairs.shear[it->second] = shear;
      d.pairs.normal_force[it->second] = normal;
    } else if (t.rows[r][0] == "wall") {
      const auto it = wall_at.find({i, static_cast<Index>(t.id(r, 2))});
      if (it == wall_at.end()) fail(file, t.line[r], "sphere " + t.rows[r][1] + " is not in reach of wall " + t.rows[r][2]);
      d.wall_contacts.shear[it->second] = shear;
      d.wall_contacts.normal_force[it->second] = normal;
    } else {
      fail(file, t.line[r], "kind '" + t.rows[r][0] + "' is neither pair nor wall");
    }
  }
}

}  // namespace

std::string bed_file_contents(const std::string& path) {
  if (!fs::exists(path)) throw std::runtime_error(path + ": no such bed file ([bed] from)");
  std::string text = slurp(path);
  for (const std::string& f : {bed_bonds_file(path), bed_contacts_file(path)})
    text += "\n--- " + fs::path(f).filename().string() + "\n" + (fs::exists(f) ? slurp(f) : "(none)");
  return text;
}

Data import_bed(const std::string& path, const BedSpec& spec, const Model& model) {
  Data d;
  std::vector<std::size_t> line_of;
  read_particles(path, spec, d, line_of);
  std::unordered_map<Index, Index> index_of;
  for (std::size_t k = 0; k < d.particles.size(); ++k) index_of[d.particles.id[k]] = static_cast<Index>(k);
  Model lists = model;
  lists.reorder_every_steps = 0;  // (the file's order is the bed's: kept)
  update_neighbors(lists, d);
  check_overlaps(path, d, line_of);
  const std::string bonds = bed_bonds_file(path), contacts = bed_contacts_file(path);
  if (fs::exists(bonds)) {
    read_bonds(bonds, index_of, d);
    update_neighbors(lists, d);
  } else if (spec.bonds) {
    install_bonds(lists, d, spec.bond_gap);
    sort_bonds(d);
    d.lists_stale = true;
    update_neighbors(lists, d);
  }
  if (fs::exists(contacts)) read_contacts(contacts, index_of, d);
  return d;
}

}  // namespace soilbin
