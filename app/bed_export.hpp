#pragma once
// A settled bed written for other codes and for reading back (`soilbin bed --export`):
// CSV files of ours, or a LIGGGHTS data file (docs/scenes.md, "Beds from other codes").
#include <string>
#include <vector>

#include "sim/bed_builder.hpp"
#include "sim/world.hpp"

namespace soilbin {

enum class BedFormat { csv, liggghts };

// The files beside a CSV bed FILE: its bonds and its contact springs.
std::string bed_bonds_file(const std::string& path);
std::string bed_contacts_file(const std::string& path);

// The format `format` names ("csv", "liggghts"), or if it is empty the one the file's
// extension implies (.csv; .data, .lmp, .liggghts); throws naming the file otherwise.
BedFormat bed_format(const std::string& path, const std::string& format);

// Writes the bed; returns the files written, each atomically.
//  csv:      FILE (id, x, y, z, radius, vx, vy, vz, wx, wy, wz: one row per particle, in
//            storage order), FILE's stem + ".bonds.csv" (the intact bonds, by particle id) and
//            + ".contacts.csv" (each particle pair's and wall contact's shear spring and normal
//            force: what a pass inherits from the bed), every number to 17 digits;
//  liggghts: a read_data file for atom_style granular (Atoms: id type diameter density x y z,
//            the atom id the particle's id + 1, as LIGGGHTS counts from 1;
//            Velocities: id vx vy vz wx wy wz), every sphere of type 1 and type 2 left for the
//            walls and tools (their contact constants differ); the box the bin's, its top
//            `box_top` if above 0 (to hold a tool), else twice the bed; bonds and contact
//            springs have no place in it, so they are written beside it as beside a CSV.
std::vector<std::string> export_bed(const std::string& path, BedFormat format, const Data& data, const BinSpec& bin,
                                    double bed_height, double box_top = 0.0);

}  // namespace soilbin
