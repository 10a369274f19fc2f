#pragma once
// Checkpoints: a versioned binary image of Data with a checksum, enough to continue a
// run bitwise (the interaction lists and their history are saved, not rebuilt).
#include <cstdint>
#include <string>

#include "sim/world.hpp"

namespace soilbin {

constexpr std::uint32_t kCheckpointVersion = 3;

// Writes atomically: a temporary file in the same folder, flushed, then renamed.
void save_checkpoint(const std::string& path, const Data& data, std::uint64_t model_key);
// Throws std::runtime_error naming the file when it is missing, truncated, corrupt, of
// another version, or (model_key != 0) made for another model.
Data load_checkpoint(const std::string& path, std::uint64_t model_key = 0);

// Writes `text` to `path` atomically (used for every output file).
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace soilbin
