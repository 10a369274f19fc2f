#include "app/vtk_xml.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "sim/checkpoint.hpp"
#include "sim/snapshot.hpp"

namespace soilbin {

namespace {

// Little-endian bytes whatever the host, as the files declare.
template <class Int>
void put_le(std::string& out, Int bits) {
  for (std::size_t k = 0; k < sizeof(Int); ++k) out.push_back(static_cast<char>((bits >> (8 * k)) & 0xffu));
}

void put_f32(std::string& out, double v) {
  const float f = static_cast<float>(v);
  std::uint32_t bits;
  std::memcpy(&bits, &f, 4);
  put_le(out, bits);
}

void put_f64(std::string& out, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, 8);
  put_le(out, bits);
}

// The arrays of one file: each a DataArray tag pointing into the appended block, which holds
// every array as a UInt64 byte count followed by its bytes, in the order added.
class AppendedArrays {
 public:
  // Starts an array; its values follow with the put_* calls on the returned string.
  std::string& begin(const char* type, const char* name, int components, std::size_t tuples) {
    finish();
    char tag[256];
    std::snprintf(tag, sizeof tag,
                  "<DataArray type=\"%s\" Name=\"%s\" NumberOfComponents=\"%d\" NumberOfTuples=\"%zu\" "
                  "format=\"appended\" offset=\"%zu\"/>",
                  type, name, components, tuples, data_.size());
    last_tag_ = tag;
    header_at_ = data_.size();
    put_le(data_, std::uint64_t{0});  // the byte count, filled in by finish()
    return data_;
  }
  // The tag of the array begun last.
  std::string tag() {
    finish();
    return last_tag_;
  }
  std::string appended() {
    finish();
    return data_;
  }

 private:
  void finish() {
    if (header_at_ == std::string::npos) return;
    std::uint64_t bytes = data_.size() - header_at_ - 8;
    for (std::size_t k = 0; k < 8; ++k) data_[header_at_ + k] = static_cast<char>((bytes >> (8 * k)) & 0xffu);
    header_at_ = std::string::npos;
  }
  std::string data_;
  std::string last_tag_;
  std::size_t header_at_ = std::string::npos;
};

std::string time_field(AppendedArrays& a, double time) {
  put_f64(a.begin("Float64", "TimeValue", 1, 1), time);
  return "    <FieldData>\n      " + a.tag() + "\n    </FieldData>\n";
}

std::string file_text(const std::string& head, AppendedArrays& a) {
  return "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
         "  <PolyData>\n" +
         head +
         "  </PolyData>\n"
         "  <AppendedData encoding=\"raw\">\n   _" +
         a.appended() + "\n  </AppendedData>\n</VTKFile>\n";
}

template <class Get>
std::string vectors(AppendedArrays& a, const char* name, std::size_t n, Get get) {
  std::string& out = a.begin("Float32", name, 3, n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 v = get(k);
    put_f32(out, v.x()); put_f32(out, v.y()); put_f32(out, v.z());
  }
  return "        " + a.tag() + "\n";
}

template <class Get>
std::string scalars(AppendedArrays& a, const char* type, const char* name, std::size_t n, Get get) {
  std::string& out = a.begin(type, name, 1, n);
  for (std::size_t k = 0; k < n; ++k) {
    if (type[0] == 'F') put_f32(out, static_cast<double>(get(k)));
    else put_le(out, static_cast<std::uint32_t>(get(k)));
  }
  return "        " + a.tag() + "\n";
}

// Contacts per particle: touching pairs, and wall and tool contacts that carry a load.
std::vector<std::int32_t> contact_counts(const Data& d) {
  const Particles& p = d.particles;
  std::vector<std::int32_t> count(p.size(), 0);
  for (std::size_t k = 0; k < d.pairs.size(); ++k) {
    const Index i = d.pairs.i[k], j = d.pairs.j[k];
    const double reach = p.radius[i] + p.radius[j];
    if ((p.position[j] - p.position[i]).squaredNorm() < reach * reach) {
      ++count[i];
      ++count[j];
    }
  }
  for (std::size_t k = 0; k < d.wall_contacts.size(); ++k)
    if (d.wall_contacts.normal_force[k] > 0.0) ++count[d.wall_contacts.particle[k]];
  for (const ToolState& t : d.tools)
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t.normal_force[k] > 0.0) ++count[t.particle[k]];
  return count;
}

// Bonds of the start that are broken now, per particle.
std::vector<std::int32_t> broken_counts(const Data& d, const std::vector<std::array<Index, 2>>& at_start) {
  std::vector<std::int32_t> count(d.particles.size(), 0);
  for (const auto& b : broken_bonds(d, at_start)) {
    ++count[b[0]];
    ++count[b[1]];
  }
  return count;
}

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out.push_back(c);
    }
  }
  return out;
}

}  // namespace

void write_particles_vtp(const std::string& path, const Data& d,
                         const std::vector<std::array<Index, 2>>& bonds_at_start) {
  const Particles& p = d.particles;
  const std::size_t n = p.size();
  AppendedArrays a;
  std::string head = time_field(a, d.time);
  head += "    <Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfVerts=\"" + std::to_string(n) +
          "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
          "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  const std::vector<std::int32_t> contacts = contact_counts(d);
  const std::vector<std::int32_t> broken = broken_counts(d, bonds_at_start);
  head += scalars(a, "Float32", "radius", n, [&](std::size_t k) { return p.radius[k]; });
  head += vectors(a, "velocity", n, [&](std::size_t k) { return p.velocity[k]; });
  head += scalars(a, "Float32", "speed", n, [&](std::size_t k) { return p.velocity[k].norm(); });
  head += vectors(a, "displacement", n, [&](std::size_t k) { return Vec3(p.position[k] - p.start[k]); });
  head += vectors(a, "angular_velocity", n, [&](std::size_t k) { return p.spin[k]; });
  head += vectors(a, "force", n, [&](std::size_t k) { return p.force[k]; });
  head += scalars(a, "Int32", "contacts", n, [&](std::size_t k) { return contacts[k]; });
  head += scalars(a, "Int32", "bonds_broken", n, [&](std::size_t k) { return broken[k]; });
  head += scalars(a, "Int32", "id", n, [&](std::size_t k) { return p.id[k]; });
  head += "      </PointData>\n      <Points>\n";
  head += vectors(a, "Points", n, [&](std::size_t k) { return p.position[k]; });
  head += "      </Points>\n      <Verts>\n";
  head += scalars(a, "Int32", "connectivity", n, [](std::size_t k) { return k; });
  head += scalars(a, "Int32", "offsets", n, [](std::size_t k) { return k + 1; });
  head += "      </Verts>\n    </Piece>\n";
  write_file_atomically(path, file_text(head, a));
}

void write_mesh_vtp(const std::string& path, const TriangleMesh& m, double time) {
  const std::size_t nv = m.vertices.size(), nf = m.faces.size();
  AppendedArrays a;
  std::string head = time_field(a, time);
  head += "    <Piece NumberOfPoints=\"" + std::to_string(nv) +
          "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" + std::to_string(nf) +
          "\">\n      <Points>\n";
  head += vectors(a, "Points", nv, [&](std::size_t k) { return m.vertices[k]; });
  head += "      </Points>\n      <Polys>\n";
  head += scalars(a, "Int32", "connectivity", 3 * nf, [&](std::size_t k) { return m.faces[k / 3][k % 3]; });
  head += scalars(a, "Int32", "offsets", nf, [](std::size_t k) { return 3 * (k + 1); });
  head += "      </Polys>\n    </Piece>\n";
  write_file_atomically(path, file_text(head, a));
}

void write_pvd(const std::string& path, const std::vector<SeriesFrame>& frames) {
  std::string out =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const SeriesFrame& f : frames) {
    char time[32];
    std::snprintf(time, sizeof time, "%.17g", f.time);
    out += std::string("    <DataSet timestep=\"") + time + "\" part=\"0\" file=\"" + xml_escaped(f.file) + "\"/>\n";
  }
  out += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(path, out);
}

std::vector<SeriesFrame> read_pvd(const std::string& path) {
  std::vector<SeriesFrame> frames;
  std::ifstream in(path);
  if (!in) return frames;
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t t = line.find("timestep=\""), f = line.find("file=\"");
    if (t == std::string::npos || f == std::string::npos) continue;
    const std::size_t t_end = line.find('"', t + 10), f_end = line.find('"', f + 6);
    if (t_end == std::string::npos || f_end == std::string::npos)
      throw std::runtime_error(path + ": a DataSet line without its closing quote: " + line);
    SeriesFrame frame;
    frame.time = std::stod(line.substr(t + 10, t_end - t - 10));
    frame.file = line.substr(f + 6, f_end - f - 6);  // (our file names need no unescaping)
    frames.push_back(frame);
  }
  return frames;
}

}  // namespace soilbin
