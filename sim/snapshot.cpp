#include "sim/snapshot.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <iterator>

#include "core/atomic_file.hpp"
#include "core/binary_io.hpp"
#include "core/hash.hpp"
#include "sim/checkpoint.hpp"

namespace soilbin {

namespace {

constexpr char kMagic[8] = {'S', 'B', 'S', 'N', 'A', 'P', '\x1a', '\n'};

}  // namespace

std::vector<std::array<Index, 2>> bond_ids(const Data& d) {
  std::vector<std::array<Index, 2>> out;
  const Particles& p = d.particles;
  for (std::size_t k = 0; k < d.bonds.size(); ++k) {
    if (!d.bonds.intact[k]) continue;
    const Index a = p.id[d.bonds.i[k]], b = p.id[d.bonds.j[k]];
    out.push_back({std::min(a, b), std::max(a, b)});
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::array<Index, 2>> broken_bonds(const Data& d, const std::vector<std::array<Index, 2>>& at_start) {
  std::vector<std::array<Index, 2>> out;
  if (at_start.empty()) return out;
  const Particles& p = d.particles;
  const std::vector<std::array<Index, 2>> now = bond_ids(d);
  Index max_id = 0;
  for (Index id : p.id) max_id = std::max(max_id, id);
  constexpr Index none = std::numeric_limits<Index>::max();
  std::vector<Index> index_of(static_cast<std::size_t>(max_id) + 1, none);
  for (std::size_t k = 0; k < p.size(); ++k) index_of[p.id[k]] = static_cast<Index>(k);
  for (const auto& b : at_start) {
    if (std::binary_search(now.begin(), now.end(), b)) continue;
    if (b[0] > max_id || b[1] > max_id) continue;
    const Index i = index_of[b[0]], j = index_of[b[1]];
    if (i == none || j == none) continue;
    out.push_back({i, j});
  }
  return out;
}

Snapshot take_snapshot(const Data& d, const TriangleMesh& placed_tool,
                       const std::vector<std::array<Index, 2>>* bonds_at_start) {
  Snapshot s;
  const Particles& p = d.particles;
  s.position = p.position;
  s.start = p.start;
  s.velocity = p.velocity;
  s.radius = p.radius;
  for (std::size_t k = 0; k < d.pairs.size(); ++k) {
    const float f = d.pairs.result[k].force_on_i.norm();
    if (!(f > 0.0f)) continue;
    s.link.push_back({d.pairs.i[k], d.pairs.j[k]});
    s.link_force.push_back(f);
    const std::int32_t b = d.pairs.bond[k];
    s.link_bonded.push_back(b >= 0 && d.bonds.intact[static_cast<std::size_t>(b)] ? 1 : 0);
  }
  if (bonds_at_start) s.broken_bond = broken_bonds(d, *bonds_at_start);
  s.tool = placed_tool;
  if (!d.tools.empty() && !placed_tool.faces.empty()) {
    const ToolState& t = d.tools[0];
    for (std::size_t k = 0; k < t.particle.size(); ++k) {
      const float f = t.result[k].force_on_i.norm();
      if (!(f > 0.0f)) continue;
      s.tool_particle.push_back(t.particle[k]);
      s.tool_point.push_back(t.point[k]);
      s.tool_force.push_back(f);
    }
  }
  return s;
}

void save_snapshot(const std::string& path, const Snapshot& s) {
  BinaryWriter w;
  w.put_vector(std::vector<char>(s.scene.begin(), s.scene.end()));
  w.put(s.time); w.put(s.tip); w.put(s.tool_speed); w.put(s.tool_lateral);
  w.put(s.bin_lo); w.put(s.bin_hi); w.put(s.diameter);
  w.put_vector(s.position); w.put_vector(s.start); w.put_vector(s.velocity); w.put_vector(s.radius);
  w.put_vector(s.link); w.put_vector(s.link_force); w.put_vector(s.link_bonded); w.put_vector(s.broken_bond);
  w.put_vector(s.tool.vertices); w.put_vector(s.tool.faces);
  w.put_vector(s.tool_particle); w.put_vector(s.tool_point); w.put_vector(s.tool_force);
  std::string file(kMagic, sizeof kMagic);
  BinaryWriter head;
  head.put(kSnapshotVersion);
  head.put<std::uint64_t>(w.bytes().size());
  head.put(fnv1a(w.bytes().data(), w.bytes().size()));
  file += head.bytes();
  file += w.bytes();
  write_file_atomically(path, file);
}

Snapshot load_snapshot(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("snapshot " + path + ": cannot open");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t header = sizeof kMagic + 4 + 8 + 8;
  BinaryReader top(bytes, 0, bytes.size(), "snapshot", path);
  if (bytes.size() < header || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    top.fail("not a soilbin snapshot (bad magic or too short)");
  BinaryReader h(bytes, sizeof kMagic, header, "snapshot", path);
  const auto version = h.get<std::uint32_t>();
  const auto payload = h.get<std::uint64_t>();
  const auto sum = h.get<std::uint64_t>();
  if (version != kSnapshotVersion)
    top.fail("format version " + std::to_string(version) + ", this build reads version " +
             std::to_string(kSnapshotVersion));
  if (payload != bytes.size() - header) top.fail("truncated or padded (payload size does not match)");
  if (sum != fnv1a(bytes.data() + header, payload)) top.fail("checksum mismatch: the file is corrupt");
  BinaryReader r(bytes, header, bytes.size(), "snapshot", path);
  Snapshot s;
  std::vector<char> scene;
  r.get_vector(scene);
  s.scene.assign(scene.begin(), scene.end());
  s.time = r.get<double>(); s.tip = r.get<double>(); s.tool_speed = r.get<double>(); s.tool_lateral = r.get<double>();
  s.bin_lo = r.get<Vec3>(); s.bin_hi = r.get<Vec3>(); s.diameter = r.get<double>();
  r.get_vector(s.position); r.get_vector(s.start); r.get_vector(s.velocity); r.get_vector(s.radius);
  r.get_vector(s.link); r.get_vector(s.link_force); r.get_vector(s.link_bonded); r.get_vector(s.broken_bond);
  r.get_vector(s.tool.vertices); r.get_vector(s.tool.faces);
  r.get_vector(s.tool_particle); r.get_vector(s.tool_point); r.get_vector(s.tool_force);
  const std::size_t n = s.position.size();
  if (s.start.size() != n || s.velocity.size() != n || s.radius.size() != n)
    r.fail("particle sections disagree in length");
  if (s.link_force.size() != s.link.size() || s.link_bonded.size() != s.link.size())
    r.fail("network sections disagree in length");
  for (const auto& l : s.link)
    if (l[0] >= n || l[1] >= n) r.fail("a link names a particle that does not exist");
  for (const auto& l : s.broken_bond)
    if (l[0] >= n || l[1] >= n) r.fail("a broken bond names a particle that does not exist");
  for (const auto& f : s.tool.faces)
    for (Index v : f)
      if (v >= s.tool.vertices.size()) r.fail("a tool face names a vertex that does not exist");
  if (s.tool_point.size() != s.tool_particle.size() || s.tool_force.size() != s.tool_particle.size())
    r.fail("tool contact sections disagree in length");
  for (Index q : s.tool_particle)
    if (q >= n) r.fail("a tool contact names a particle that does not exist");
  return s;
}

}  // namespace soilbin
