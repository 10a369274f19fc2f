// libFuzzer target: the bed readers of `[bed] from` (soilbin's CSV with the bonds and contacts
// files beside it, a LIGGGHTS data file, a LIGGGHTS text dump) and the checks of the import.
// One input holds up to three files, split at lines "--- bonds" and "--- contacts": the bed
// file, then the files beside it. A refusal must name the bed file or a file beside it.
#include <cstdint>
#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "app/bed_export.hpp"
#include "app/bed_file.hpp"
#include "app/bed_import.hpp"
#include "fuzz/fuzz_input.hpp"

namespace {

// The part of `text` after `marker` up to the next marker line (or the end); empty if absent.
std::string part(const std::string& text, const std::string& marker, std::size_t& end_of_first) {
  const std::size_t at = text.find("\n--- " + marker + "\n");
  if (at == std::string::npos) return {};
  end_of_first = std::min(end_of_first, at);
  const std::size_t from = at + marker.size() + 6, next = text.find("\n--- ", from);
  return text.substr(from, next == std::string::npos ? std::string::npos : next - from);
}

bool names_a_file(const std::string& message, const std::string& dir) { return message.rfind(dir, 0) == 0; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::size_t end_of_bed = text.size();
  const std::string bonds = part(text, "bonds", end_of_bed), contacts = part(text, "contacts", end_of_bed);
  const std::string dir = soilbin_fuzz::input_folder();
  const std::string bed = dir + "/bed.bed";
  soilbin_fuzz::write(bed, text.substr(0, end_of_bed));
  soilbin_fuzz::write_or_remove(soilbin::bed_bonds_file(bed), bonds, text.find("\n--- bonds\n") != std::string::npos);
  soilbin_fuzz::write_or_remove(soilbin::bed_contacts_file(bed), contacts, text.find("\n--- contacts\n") != std::string::npos);
  soilbin::BedSpec spec;  // a 0.30 x 0.20 m bin, 0.10 m high, the default particles
  spec.bin.length = 0.30;
  spec.bin.width = 0.20;
  spec.height = 0.10;
  spec.bonds = true;
  for (const soilbin::BedTrim trim : {soilbin::BedTrim::automatic, soilbin::BedTrim::height, soilbin::BedTrim::none}) {
    try {
      soilbin::count_bed_spheres(bed);
      const soilbin::Data d = soilbin::import_bed(bed, spec, soilbin::Model{}, trim);
      soilbin_fuzz::tell("read:", (std::to_string(d.particles.size()) + " spheres, " + std::to_string(d.bonds.size()) + " bonds").c_str());
    } catch (const std::runtime_error& e) {
      soilbin_fuzz::tell("refused:", e.what());
      if (!names_a_file(e.what(), dir)) {
        std::fprintf(stderr, "a refusal that names no file: %s\n", e.what());
        __builtin_trap();
      }
    }
  }
  return 0;
}
