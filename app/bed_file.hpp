#pragma once
// The particles of a bed file, in any of the formats `[bed] from` reads (docs/scenes.md):
//  - soilbin's CSV (`soilbin bed --export`): id, x, y, z, radius [, vx, vy, vz, wx, wy, wz];
//  - a LIGGGHTS (or LAMMPS) data file for atom_style granular / sphere: the Atoms section
//    (id type diameter density x y z [ix iy iz]), Velocities (id vx vy vz wx wy wz) and Bonds
//    (id type atom1 atom2) where present;
//  - a LIGGGHTS (or LAMMPS) text dump (`dump custom`): its last snapshot, the columns by name
//    (id; x y z, xu yu zu or xs ys zs; radius or diameter; vx vy vz and omegax omegay omegaz
//    where present).
// The format is told from the contents, not the name. Numbers are SI, as the bin's. LIGGGHTS
// counts atoms from 1: a sphere's id is its atom id - 1 (the inverse of the export's).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace soilbin {

struct BedFileSphere {
  Index id = 0;
  Vec3 position = Vec3::Zero();
  double radius = 0.0;
  Vec3 velocity = Vec3::Zero();
  Vec3 spin = Vec3::Zero();
  std::size_t line = 0;  // its line in the file, for messages
};

struct BedFile {
  std::string path;
  std::string format;  // "soilbin CSV", "LIGGGHTS data file", "LIGGGHTS text dump"
  std::vector<BedFileSphere> spheres;
  Index id_offset = 0;  // add it to an id to name the sphere as the file does (1 for LIGGGHTS)
  bool has_motion = false;                    // velocities and spins were given
  bool has_bonds = false;                     // a data file's Bonds section was given
  std::vector<std::array<Index, 2>> bonds;    // by sphere id
  std::vector<std::size_t> bond_line;
};

// Reads the file; a malformed line (a missing or extra column, a number that is not finite,
// a section or snapshot shorter than its count) is refused naming the file and the line.
// The checks against the scene (inside the bin, radius above zero, ids unique) are the
// importer's (app/bed_import.hpp).
BedFile read_bed_file(const std::string& path);

// How many spheres the file holds, as its own count says (a dump's last snapshot, a data file's
// header, a CSV's rows), without reading them: for estimates. Throws if it cannot be read.
std::size_t count_bed_spheres(const std::string& path);

// A CSV file of ours: a header naming the columns (one of `headers`), then rows of as many cells.
struct CsvTable {
  std::string file;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> line;  // each row's line in the file

  double number(std::size_t r, std::size_t c) const;
  Index id(std::size_t r, std::size_t c) const;
};
CsvTable read_csv(const std::string& file, const std::vector<std::vector<std::string>>& headers);

[[noreturn]] void fail_at(const std::string& file, std::size_t line, const std::string& why);

}  // namespace soilbin
