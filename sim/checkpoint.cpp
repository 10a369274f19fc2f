#include "sim/checkpoint.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <type_traits>

#include "core/atomic_file.hpp"
#include "core/binary_io.hpp"
#include "core/hash.hpp"

namespace soilbin {

namespace {

constexpr char kMagic[8] = {'S', 'O', 'I', 'L', 'B', 'I', 'N', '\x1a'};

template <class T>
std::size_t count_of(const std::vector<T>& v) { return v.size(); }

}  // namespace

void save_checkpoint(const std::string& path, const Data& d, std::uint64_t model_key, const std::string& extra) {
  BinaryWriter w;
  w.put(d.step);
  w.put(d.time);
  w.put(d.list_builds);
  const Particles& p = d.particles;
  w.put_vector(p.position); w.put_vector(p.velocity); w.put_vector(p.spin); w.put_vector(p.start);
  w.put_vector(p.force); w.put_vector(p.torque);
  w.put_vector(p.radius); w.put_vector(p.inv_mass); w.put_vector(p.inv_inertia);
  w.put_vector(p.kn); w.put_vector(p.ks); w.put_vector(p.friction); w.put_vector(p.id);
  w.put_vector(d.pairs.i); w.put_vector(d.pairs.j); w.put_vector(d.pairs.shear); w.put_vector(d.pairs.bond);
  w.put_vector(d.wall_contacts.particle); w.put_vector(d.wall_contacts.wall); w.put_vector(d.wall_contacts.shear);
  const BondList& b = d.bonds;
  w.put_vector(b.i); w.put_vector(b.j); w.put_vector(b.normal_force); w.put_vector(b.shear_force);
  w.put_vector(b.twist_moment); w.put_vector(b.bend_moment); w.put_vector(b.intact);
  w.put<std::uint64_t>(b.broken_total);
  w.put_vector(d.position_at_build); w.put_vector(d.radius_at_build);
  w.put<std::uint8_t>(d.lists_stale ? 1 : 0);
  w.put<std::uint64_t>(d.tools.size());
  for (const ToolState& t : d.tools) {
    w.put_vector(t.particle); w.put_vector(t.key); w.put_vector(t.shear);
    for (int c = 0; c < 3; ++c) w.put(t.force[c]);
    for (int c = 0; c < 3; ++c) w.put(t.torque[c]);
  }
  w.put_vector(std::vector<char>(extra.begin(), extra.end()));

  std::string file(kMagic, sizeof kMagic);
  BinaryWriter head;
  head.put(kCheckpointVersion);
  head.put<std::uint32_t>(0);
  head.put(model_key);
  head.put<std::uint64_t>(w.bytes().size());
  file += head.bytes();
  file += w.bytes();
  BinaryWriter tail;
  tail.put(fnv1a(w.bytes().data(), w.bytes().size()));
  file += tail.bytes();
  write_file_atomically(path, file);
}

Data load_checkpoint(const std::string& path, std::uint64_t model_key, std::string* extra) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("checkpoint " + path + ": cannot open");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t header = sizeof kMagic + 4 + 4 + 8 + 8;
  BinaryReader top(bytes, 0, bytes.size(), "checkpoint", path);
  if (bytes.size() < header + 8 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    top.fail("not a soilbin checkpoint (bad magic or too short)");
  BinaryReader h(bytes, sizeof kMagic, header, "checkpoint", path);
  const auto version = h.get<std::uint32_t>();
  h.get<std::uint32_t>();
  const auto key = h.get<std::uint64_t>();
  const auto payload = h.get<std::uint64_t>();
  if (version != kCheckpointVersion)
    top.fail("format version " + std::to_string(version) + ", this build reads version " +
             std::to_string(kCheckpointVersion));
  if (payload != bytes.size() - header - 8) top.fail("truncated or padded (payload size does not match)");
  std::uint64_t stored_sum;
  std::memcpy(&stored_sum, bytes.data() + header + payload, 8);
  if (stored_sum != fnv1a(bytes.data() + header, payload)) top.fail("checksum mismatch: the file is corrupt");
  if (model_key != 0 && key != model_key)
    top.fail("written for another model (key " + hex64(key) + ", expected " + hex64(model_key) + ")");

  BinaryReader r(bytes, header, header + payload, "checkpoint", path);
  Data d;
  d.step = r.get<std::uint64_t>();
  d.time = r.get<double>();
  d.list_builds = r.get<std::uint64_t>();
  Particles& p = d.particles;
  r.get_vector(p.position); r.get_vector(p.velocity); r.get_vector(p.spin); r.get_vector(p.start);
  r.get_vector(p.force); r.get_vector(p.torque);
  r.get_vector(p.radius); r.get_vector(p.inv_mass); r.get_vector(p.inv_inertia);
  r.get_vector(p.kn); r.get_vector(p.ks); r.get_vector(p.friction); r.get_vector(p.id);
  r.get_vector(d.pairs.i); r.get_vector(d.pairs.j); r.get_vector(d.pairs.shear); r.get_vector(d.pairs.bond);
  if (d.pairs.j.size() != d.pairs.i.size() || d.pairs.shear.size() != d.pairs.i.size() ||
      d.pairs.bond.size() != d.pairs.i.size())
    r.fail("contact sections disagree in length");
  d.pairs.resize(d.pairs.i.size());
  r.get_vector(d.wall_contacts.particle); r.get_vector(d.wall_contacts.wall); r.get_vector(d.wall_contacts.shear);
  d.wall_contacts.resize(d.wall_contacts.particle.size());
  BondList& b = d.bonds;
  r.get_vector(b.i); r.get_vector(b.j); r.get_vector(b.normal_force); r.get_vector(b.shear_force);
  r.get_vector(b.twist_moment); r.get_vector(b.bend_moment); r.get_vector(b.intact);
  b.broken_total = r.get<std::uint64_t>();
  for (const std::size_t m : {count_of(b.j), count_of(b.normal_force), count_of(b.shear_force),
                              count_of(b.twist_moment), count_of(b.bend_moment), count_of(b.intact)})
    if (m != b.i.size()) r.fail("bond sections disagree in length");
  r.get_vector(d.position_at_build); r.get_vector(d.radius_at_build);
  d.lists_stale = r.get<std::uint8_t>() != 0;
  const auto tools = r.get<std::uint64_t>();
  if (tools > 1024) r.fail("implausible number of tools");
  d.tools.resize(tools);
  for (ToolState& t : d.tools) {
    r.get_vector(t.particle); r.get_vector(t.key); r.get_vector(t.shear);
    for (int c = 0; c < 3; ++c) t.force[c] = r.get<double>();
    for (int c = 0; c < 3; ++c) t.torque[c] = r.get<double>();
    if (t.key.size() != t.particle.size() || t.shear.size() != t.particle.size())
      r.fail("tool contact sections disagree in length");
    t.point.assign(t.particle.size(), Vec3::Zero());
    t.normal_force.assign(t.particle.size(), 0.0);
    t.result.assign(t.particle.size(), PairResult{});
  }
  std::vector<char> blob;
  r.get_vector(blob);
  if (extra) extra->assign(blob.begin(), blob.end());

  const std::size_t n = p.size();
  for (const std::size_t m : {count_of(p.velocity), count_of(p.spin), count_of(p.start), count_of(p.force), count_of(p.torque), count_of(p.radius),
                              count_of(p.inv_mass), count_of(p.inv_inertia), count_of(p.kn), count_of(p.ks),
                              count_of(p.friction), count_of(p.id)})
    if (m != n) r.fail("particle sections disagree in length");
  for (std::size_t k = 0; k < d.pairs.size(); ++k)
    if (d.pairs.i[k] >= n || d.pairs.j[k] >= n || d.pairs.bond[k] < -1 ||
        d.pairs.bond[k] >= static_cast<std::int64_t>(b.size()))
      r.fail("a contact names a particle or bond that does not exist");
  for (std::size_t k = 1; k < d.pairs.size(); ++k)
    if (d.pairs.i[k - 1] > d.pairs.i[k] || (d.pairs.i[k - 1] == d.pairs.i[k] && d.pairs.j[k - 1] >= d.pairs.j[k]))
      r.fail("the contacts are not sorted by particle");
  for (std::size_t k = 0; k < d.wall_contacts.size(); ++k)
    if (d.wall_contacts.particle[k] >= n) r.fail("a wall contact names a particle that does not exist");
  for (std::size_t k = 0; k < b.size(); ++k)
    if (b.i[k] >= n || b.j[k] >= n) r.fail("a bond names a particle that does not exist");
  for (const ToolState& t : d.tools)
    for (Index q : t.particle)
      if (q >= n) r.fail("a tool contact names a particle that does not exist");
  d.pair_incidence.build(n, d.pairs.i, d.pairs.j);
  d.wall_incidence.build_one_sided(n, d.wall_contacts.particle);
  return d;
}

}  // namespace soilbin
