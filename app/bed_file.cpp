#include "app/bed_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace soilbin {

void fail_at(const std::string& file, std::size_t line, const std::string& why) {
  throw std::runtime_error(file + ":" + std::to_string(line) + ": " + why);
}

namespace {

// A whitespace-separated line's words, a '#' comment dropped.
std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line.substr(0, line.find('#')));
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

double to_number(const std::string& file, std::size_t line, const std::string& what, const std::string& cell) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || *end != '\0' || !std::isfinite(v))
    fail_at(file, line, what + " = '" + cell + "' is not a finite number");
  return v;
}

Index to_id(const std::string& file, std::size_t line, const std::string& what, const std::string& cell) {
  const double v = to_number(file, line, what, cell);
  if (v < 0 || v != std::floor(v) || v > 4e9) fail_at(file, line, what + " = '" + cell + "' is not an id");
  return static_cast<Index>(v);
}

// A LIGGGHTS atom id (from 1) as a sphere id (from 0).
Index to_atom(const std::string& file, std::size_t line, const std::string& what, const std::string& cell) {
  const Index id = to_id(file, line, what, cell);
  if (id == 0) fail_at(file, line, what + " = 0: LIGGGHTS counts atoms from 1");
  return id - 1;
}

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> cells(1);
  for (char ch : line) {
    if (ch == ',') cells.emplace_back();
    else if (ch != '\r') cells.back().push_back(ch);
  }
  return cells;
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the bed file");
  std::vector<std::string> lines;
  for (std::string text; std::getline(in, text);) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    lines.push_back(std::move(text));
  }
  return lines;
}

void read_soilbin_csv(BedFile& f) {
  const CsvTable t = read_csv(f.path, {{"id", "x", "y", "z", "radius", "vx", "vy", "vz", "wx", "wy", "wz"},
                                       {"id", "x", "y", "z", "radius"}});
  f.has_motion = t.columns.size() == 11;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    BedFileSphere s;
    s.id = t.id(r, 0);
    s.position = Vec3(t.number(r, 1), t.number(r, 2), t.number(r, 3));
    s.radius = t.number(r, 4);
    if (f.has_motion) {
      s.velocity = Vec3(t.number(r, 5), t.number(r, 6), t.number(r, 7));
      s.spin = Vec3(t.number(r, 8), t.number(r, 9), t.number(r, 10));
    }
    s.line = t.line[r];
    f.spheres.push_back(s);
  }
}

bool is_section_name(const std::vector<std::string>& w) {
  return !w.empty() && std::isalpha(static_cast<unsigned char>(w[0][0]));
}

// A read_data file's header: the counts it announces (and their lines) and the box.
struct DataHeader {
  std::map<std::string, std::size_t> count, count_line;  // "atoms", "bonds"
  double box[3][2] = {{0, 0}, {0, 0}, {0, 0}};
};

// Reads the header lines (after the title line) up to the first section name; returns the
// index of the line it stopped at.
std::size_t read_data_header(const BedFile& f, const std::vector<std::string>& lines, DataHeader& h) {
  std::size_t k = 1;
  for (; k < lines.size(); ++k) {
    const std::vector<std::string> w = words(lines[k]);
    if (w.empty()) continue;
    if (is_section_name(w)) break;
    const std::string last = w.back();
    if ((last == "atoms" || last == "bonds") && w.size() == 2) {
      h.count[last] = static_cast<std::size_t>(to_id(f.path, k + 1, "the number of " + last, w[0]));
      h.count_line[last] = k + 1;
    }
    if (w.size() == 6 && w[3] == "xy")
      for (int t = 0; t < 3; ++t)
        if (to_number(f.path, k + 1, "a tilt", w[t]) != 0.0)
          fail_at(f.path, k + 1, "a tilted (triclinic) box: soilbin reads orthogonal boxes");
    for (int a = 0; a < 3; ++a)
      if (w.size() == 4 && w[2] == std::string(1, "xyz"[a]) + "lo")
        for (int e = 0; e < 2; ++e) h.box[a][e] = to_number(f.path, k + 1, "the box", w[e]);
  }
  return k;
}

// The sections' rows, read into the bed file as they come.
struct DataSections {
  BedFile& f;
  const DataHeader& header;
  std::unordered_map<Index, std::size_t> at;  // sphere id -> its index in f.spheres
  std::size_t velocities = 0;
  std::vector<std::size_t> velocity_line;  // each sphere's line in Velocities (0: none yet)

  void atom(const std::vector<std::string>& w, std::size_t n, const std::string& style, std::size_t head_line) {
    if (!style.empty() && style != "granular" && style != "sphere")
      fail_at(f.path, head_line, "Atoms in style '" + style + "': soilbin reads atom_style granular (or sphere)");
    if (w.size() != 7 && w.size() != 10)
      fail_at(f.path, n, std::to_string(w.size()) + " columns in Atoms, where atom_style granular has 7 "
                         "(id type diameter density x y z) or 10 (and the image flags)");
    BedFileSphere s;
    s.id = to_atom(f.path, n, "the atom id", w[0]);
    s.radius = 0.5 * to_number(f.path, n, "the diameter", w[2]);
    for (int a = 0; a < 3; ++a) {
      s.position[a] = to_number(f.path, n, std::string(1, "xyz"[a]), w[4 + a]);
      if (w.size() == 10)
        s.position[a] += to_number(f.path, n, "an image flag", w[7 + a]) * (header.box[a][1] - header.box[a][0]);
    }
    s.line = n;
    if (const auto [it, fresh] = at.emplace(s.id, f.spheres.size()); !fresh)
      fail_at(f.path, n, "atom id " + w[0] + " again (first on line " + std::to_string(f.spheres[it->second].line) + ")");
    f.spheres.push_back(s);
  }

  void velocity(const std::vector<std::string>& w, std::size_t n) {
    if (w.size() != 7) fail_at(f.path, n, std::to_string(w.size()) + " columns in Velocities, where granular has 7 (id vx vy vz wx wy wz)");
    velocity_line.resize(f.spheres.size(), 0);
    const auto it = at.find(to_atom(f.path, n, "the atom id", w[0]));
    if (it == at.end()) fail_at(f.path, n, "a velocity of atom " + w[0] + ", which is not in Atoms (before it)");
    if (velocity_line[it->second] != 0)
      fail_at(f.path, n, "a second velocity of atom " + w[0] + " (the first on line " +
                             std::to_string(velocity_line[it->second]) + ")");
    velocity_line[it->second] = n;
    BedFileSphere& s = f.spheres[it->second];
    for (int a = 0; a < 3; ++a) {
      s.velocity[a] = to_number(f.path, n, "a velocity", w[1 + a]);
      s.spin[a] = to_number(f.path, n, "an angular velocity", w[4 + a]);
    }
    ++velocities;
  }

  void bond(const std::vector<std::string>& w, std::size_t n) {
    if (w.size() != 4) fail_at(f.path, n, std::to_string(w.size()) + " columns in Bonds, where there are 4 (id type atom1 atom2)");
    f.bonds.push_back({to_atom(f.path, n, "atom1", w[2]), to_atom(f.path, n, "atom2", w[3])});
    f.bond_line.push_back(n);
    f.has_bonds = true;
  }

  // What was read against what the header announced.
  void check_counts() {
    std::map<std::string, std::size_t> count = header.count, count_line = header.count_line;
    if (f.spheres.empty()) throw std::runtime_error(f.path + ": a LIGGGHTS data file without an Atoms section");
    if (count.count("atoms") && count["atoms"] != f.spheres.size())
      fail_at(f.path, count_line["atoms"], "the header says " + std::to_string(count["atoms"]) + " atoms, Atoms lists " +
                                               std::to_string(f.spheres.size()) + " distinct ones");
    if (count.count("bonds") && count["bonds"] != f.bonds.size())
      fail_at(f.path, count_line["bonds"], "the header says " + std::to_string(count["bonds"]) + " bonds, Bonds lists " +
                                               std::to_string(f.bonds.size()));
    if (velocities > 0 && velocities != f.spheres.size())
      throw std::runtime_error(f.path + ": Velocities gives " + std::to_string(velocities) + " of the " +
                               std::to_string(f.spheres.size()) + " atoms");
  }
};

// LAMMPS's read_data layout: a title line, header lines ("N atoms", "lo hi xlo xhi", ...),
// then sections, each a name line followed by its rows.
void read_data_file(BedFile& f, const std::vector<std::string>& lines) {
  DataHeader header;
  std::size_t k = read_data_header(f, lines, header);
  DataSections sections{f, header, {}, 0, {}};
  while (k < lines.size()) {
    const std::vector<std::string> head = words(lines[k]);
    const std::size_t head_line = k + 1;
    const std::string section = head.empty() ? "" : head[0];
    std::string style;  // "Atoms # granular": the style LAMMPS writes as a comment
    if (const auto hash = lines[k].find('#'); hash != std::string::npos) {
      const std::vector<std::string> s = words(lines[k].substr(hash + 1));
      if (!s.empty()) style = s[0];
    }
    for (++k; k < lines.size(); ++k) {
      const std::vector<std::string> w = words(lines[k]);
      if (w.empty()) continue;
      if (is_section_name(w)) break;
      if (section == "Atoms") sections.atom(w, k + 1, style, head_line);
      else if (section == "Velocities") sections.velocity(w, k + 1);
      else if (section == "Bonds") sections.bond(w, k + 1);
      // (other sections, Masses and coefficients, say nothing a bed needs)
    }
  }
  sections.check_counts();
  f.has_motion = sections.velocities > 0;
}

// The last snapshot of a `dump custom` text file.
void read_text_dump(BedFile& f, const std::vector<std::string>& lines) {
  std::size_t last = lines.size();  // the last "ITEM: TIMESTEP"
  for (std::size_t k = 0; k < lines.size(); ++k)
    if (lines[k].rfind("ITEM: TIMESTEP", 0) == 0) last = k;
  std::size_t expected = 0, expected_line = 0;
  double box[3][2] = {{0, 1}, {0, 1}, {0, 1}};
  std::size_t k = last;
  for (; k < lines.size(); ++k) {
    const std::string& l = lines[k];
    if (l.rfind("ITEM: NUMBER OF ATOMS", 0) == 0 && k + 1 < lines.size()) {
      expected = static_cast<std::size_t>(to_id(f.path, k + 2, "the number of atoms", words(lines[k + 1]).empty() ? "" : words(lines[k + 1])[0]));
      expected_line = k + 2;
    } else if (l.rfind("ITEM: BOX BOUNDS", 0) == 0) {
      for (int a = 0; a < 3; ++a) {
        const std::vector<std::string> w = k + 1 + a < lines.size() ? words(lines[k + 1 + a]) : std::vector<std::string>{};
        if (w.size() != 2) fail_at(f.path, k + 2 + a, "a box bound line of " + std::to_string(w.size()) + " numbers: soilbin reads orthogonal boxes (lo hi)");
        for (int e = 0; e < 2; ++e) box[a][e] = to_number(f.path, k + 2 + a, "the box", w[e]);
      }
    } else if (l.rfind("ITEM: ATOMS", 0) == 0) {
      break;
    }
  }
  if (k == lines.size()) throw std::runtime_error(f.path + ": the dump's last snapshot has no ITEM: ATOMS");
  const std::vector<std::string> all = words(lines[k]);
  const std::vector<std::string> columns(all.begin() + 2, all.end());
  auto column = [&](std::initializer_list<const char*> names) -> int {
    for (const char* name : names) {
      const auto it = std::find(columns.begin(), columns.end(), name);
      if (it != columns.end()) return static_cast<int>(it - columns.begin());
    }
    return -1;
  };
  const int id = column({"id"});
  int pos[3], image[3], vel[3], spin[3];
  bool scaled[3], wrapped[3];  // per axis: xs (or xsu) scaled by the box; x (or xs) wrapped into it
  for (int a = 0; a < 3; ++a) {
    const std::string c(1, "xyz"[a]);
    const std::string names[] = {c, c + "u", c + "s", c + "su"};
    int form = -1;  // which of the names the dump has
    pos[a] = -1;
    for (int f = 0; f < 4 && form < 0; ++f)
      if ((pos[a] = column({names[f].c_str()})) >= 0) form = f;
    scaled[a] = form >= 2;
    wrapped[a] = form == 0 || form == 2;
    image[a] = column({("i" + c).c_str()});
    vel[a] = column({("v" + c).c_str()});
    spin[a] = column({("omega" + c).c_str()});
  }
  const int radius = column({"radius"}), diameter = column({"diameter"});
  if (id < 0 || pos[0] < 0 || pos[1] < 0 || pos[2] < 0 || (radius < 0 && diameter < 0)) {
    std::string named;
    for (const std::string& c : columns) named += (named.empty() ? "" : " ") + c;
    fail_at(f.path, k + 1, "the dump's columns '" + named + "' lack id, x y z (or xu yu zu, xs ys zs) or radius (or diameter)");
  }
  f.has_motion = vel[0] >= 0 && vel[1] >= 0 && vel[2] >= 0;
  const bool has_spin = spin[0] >= 0 && spin[1] >= 0 && spin[2] >= 0;
  for (++k; k < lines.size(); ++k) {
    const std::vector<std::string> w = words(lines[k]);
    if (w.empty()) continue;
    const std::size_t n = k + 1;
    if (w.size() != columns.size())
      fail_at(f.path, n, std::to_string(w.size()) + " columns where ITEM: ATOMS names " + std::to_string(columns.size()));
    BedFileSphere s;
    s.id = to_atom(f.path, n, "id", w[id]);
    s.radius = radius >= 0 ? to_number(f.path, n, "radius", w[radius]) : 0.5 * to_number(f.path, n, "diameter", w[diameter]);
    for (int a = 0; a < 3; ++a) {
      const double length = box[a][1] - box[a][0];
      double x = to_number(f.path, n, columns[pos[a]], w[pos[a]]);
      if (wrapped[a] && image[a] >= 0) x += to_number(f.path, n, columns[image[a]], w[image[a]]) * (scaled[a] ? 1.0 : length);
      s.position[a] = scaled[a] ? box[a][0] + x * length : x;
      if (f.has_motion) s.velocity[a] = to_number(f.path, n, columns[vel[a]], w[vel[a]]);
      if (has_spin) s.spin[a] = to_number(f.path, n, columns[spin[a]], w[spin[a]]);
    }
    s.line = n;
    f.spheres.push_back(s);
  }
  if (expected_line > 0 && f.spheres.size() != expected)
    fail_at(f.path, expected_line, "the last snapshot says " + std::to_string(expected) + " atoms and lists " +
                                       std::to_string(f.spheres.size()) + " (a dump cut short?)");
}

}  // namespace

double CsvTable::number(std::size_t r, std::size_t c) const {
  return to_number(file, line[r], "column '" + columns[c] + "'", rows[r][c]);
}

Index CsvTable::id(std::size_t r, std::size_t c) const { return to_id(file, line[r], "column '" + columns[c] + "'", rows[r][c]); }

CsvTable read_csv(const std::string& file, const std::vector<std::vector<std::string>>& headers) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot read the bed file");
  CsvTable t;
  t.file = file;
  std::string text;
  std::getline(in, text);
  t.columns = split_commas(text);
  if (std::find(headers.begin(), headers.end(), t.columns) == headers.end()) {
    std::string expected;
    for (const auto& h : headers) {
      std::string joined;
      for (const auto& c : h) joined += (joined.empty() ? "" : ",") + c;
      expected += (expected.empty() ? "" : " or ") + joined;
    }
    fail_at(file, 1, "the header '" + text + "' is not " + expected);
  }
  for (std::size_t n = 2; std::getline(in, text); ++n) {
    if (text.empty() || text == "\r") continue;
    std::vector<std::string> cells = split_commas(text);
    if (cells.size() != t.columns.size())
      fail_at(file, n, std::to_string(cells.size()) + " columns where the header has " + std::to_string(t.columns.size()));
    t.rows.push_back(std::move(cells));
    t.line.push_back(n);
  }
  return t;
}

std::size_t count_bed_spheres(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the bed file ([bed] from)");
  std::string line, first;
  while (first.empty() && std::getline(in, line))
    if (!words(line).empty()) first = line;
  std::size_t count = 0, rows = 1;
  const bool dump = first.rfind("ITEM:", 0) == 0, csv = first.rfind("id,", 0) == 0;
  for (bool number_next = dump && first.rfind("ITEM: NUMBER OF ATOMS", 0) == 0; std::getline(in, line);) {
    const std::vector<std::string> w = words(line);
    if (w.empty()) continue;
    ++rows;
    if (number_next) count = std::strtoul(w[0].c_str(), nullptr, 10);
    number_next = dump && line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0;
    if (!dump && !csv && w.size() == 2 && w[1] == "atoms") return std::strtoul(w[0].c_str(), nullptr, 10);
  }
  return csv ? rows - 1 : count;
}

BedFile read_bed_file(const std::string& path) {
  BedFile f;
  f.path = path;
  const std::vector<std::string> lines = read_lines(path);
  std::size_t first = 0;
  while (first < lines.size() && words(lines[first]).empty()) ++first;
  if (first < lines.size() && lines[first].rfind("ITEM:", 0) == 0) {
    f.format = "LIGGGHTS text dump";
    f.id_offset = 1;
    read_text_dump(f, lines);
  } else if (first == 0 && !lines.empty() && lines[0].rfind("id,", 0) == 0) {
    f.format = "soilbin CSV";
    read_soilbin_csv(f);
  } else if (std::any_of(lines.begin(), lines.end(), [](const std::string& l) {
               const std::vector<std::string> w = words(l);
               return w.size() == 2 && w[1] == "atoms";
             })) {
    f.format = "LIGGGHTS data file";
    f.id_offset = 1;
    read_data_file(f, lines);
  } else {
    throw std::runtime_error(path + ": not a bed file soilbin reads: a CSV of `soilbin bed --export` (its header "
                             "starts 'id,x,y,z,radius'), a LIGGGHTS data file (atom_style granular, with 'N atoms' "
                             "in its header) or a LIGGGHTS text dump (dump custom, 'ITEM: TIMESTEP' ...)");
  }
  return f;
}

}  // namespace soilbin
