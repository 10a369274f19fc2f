#pragma once
// A bed read from a file instead of built (`[bed] from`): soilbin's CSV export, a LIGGGHTS data
// file or text dump (app/bed_file.hpp). Each sphere takes the scene's material; the bonds come
// from the file (a data file's Bonds) or the bonds file beside it, else the scene's rule bonds
// the bed; contact springs from the contacts file beside it.
#include <string>

#include "sim/bed_builder.hpp"
#include "sim/world.hpp"

namespace soilbin {

// Which spheres of a bed file above `[bed] height` are trimmed ([bed] from_trim):
//  automatic: none when the file brings its contact springs (the contacts file beside it: a
//             settled bed of soilbin's, whose surface may lie a little above the height it was
//             trimmed to before its last settling), every one otherwise;
//  height:    every sphere whose centre lies above the height;
//  none:      none.
enum class BedTrim { automatic, height, none };

// The bytes of the bed's files (the particles, and the bonds and contacts files if present),
// which key the cache.
std::string bed_file_contents(const std::string& path);

// Reads and checks the bed: a missing or extra column, a number that is not finite, a radius
// not above zero, a repeated id, a sphere whose centre is outside the bin, two spheres
// overlapping by more than half the smaller radius, a bond or contact naming an unknown sphere
// or spheres that do not touch, are refused with the file, the line and the reason, before any
// step. `trim` says which spheres above the bed height are trimmed, with their bonds and
// contact springs. `model` holds the walls, damping and bonds.
Data import_bed(const std::string& path, const BedSpec& spec, const Model& model, BedTrim trim = BedTrim::automatic);

}  // namespace soilbin
