// VTK XML output: the files are well-formed, each appended block is where its tag says and
// as long as its tag implies, the fields hold what they should, and a .pvd lists the frames.
// Where python3-vtk9 is installed, VTK's own reader loads a series written this way.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "app/vtk_xml.hpp"
#include "geometry/shapes.hpp"
#include "tests/cli_helpers.hpp"
#include "tests/helpers.hpp"

using namespace soilbin;
namespace fs = std::filesystem;

namespace {

struct Array {
  std::string type, name;
  std::size_t components = 0, tuples = 0, offset = 0;
};

std::string attribute(const std::string& tag, const std::string& name) {
  const std::size_t at = tag.find(" " + name + "=\"");
  if (at == std::string::npos) return "";
  const std::size_t begin = at + name.size() + 3;
  return tag.substr(begin, tag.find('"', begin) - begin);
}

std::size_t type_size(const std::string& type) {
  if (type == "Float32" || type == "Int32") return 4;
  if (type == "Float64" || type == "Int64") return 8;
  ADD_FAILURE() << "unexpected type " << type;
  return 0;
}

// A .vtp of ours taken apart: its arrays by name, checked against the appended block.
struct ParsedVtp {
  std::string xml;                   // everything before the appended bytes
  std::map<std::string, Array> arrays;
  std::string data;                  // the appended bytes (after the '_')

  template <class T>
  T value(const std::string& name, std::size_t index) const {
    const Array& a = arrays.at(name);
    T v;
    std::memcpy(&v, data.data() + a.offset + 8 + index * sizeof(T), sizeof(T));  // (this host is little-endian)
    return v;
  }
};

ParsedVtp parse_vtp(const std::string& text) {
  ParsedVtp p;
  const std::string open = "<AppendedData encoding=\"raw\">\n   _", close = "\n  </AppendedData>\n</VTKFile>\n";
  const std::size_t at = text.find(open);
  EXPECT_NE(at, std::string::npos);
  EXPECT_EQ(text.compare(text.size() - close.size(), close.size(), close), 0) << "the file's end";
  p.xml = text.substr(0, at + open.size() - 1);
  p.data = text.substr(at + open.size(), text.size() - close.size() - at - open.size());
  // Every element opened is closed, in order (AppendedData and VTKFile by the end above).
  std::vector<std::string> open_elements;
  EXPECT_EQ(p.xml.rfind("<?xml version=\"1.0\"?>\n", 0), 0u);
  for (std::size_t k = p.xml.find('<', 1); k != std::string::npos; k = p.xml.find('<', k + 1)) {
    const std::size_t end = p.xml.find('>', k);
    EXPECT_NE(end, std::string::npos);
    const std::string tag = p.xml.substr(k, end - k + 1);
    const std::string name = tag.substr(tag[1] == '/' ? 2 : 1, tag.find_first_of(" />", 2) - (tag[1] == '/' ? 2 : 1));
    if (tag[1] == '/') {
      EXPECT_FALSE(open_elements.empty()) << tag;
      if (open_elements.empty()) break;
      EXPECT_EQ(open_elements.back(), name);
      open_elements.pop_back();
    } else if (tag[tag.size() - 2] != '/') {
      open_elements.push_back(name);
    }
    if (name == "DataArray" && tag[1] != '/') {
      Array a{attribute(tag, "type"), attribute(tag, "Name"), std::stoul(attribute(tag, "NumberOfComponents")),
              std::stoul(attribute(tag, "NumberOfTuples")), std::stoul(attribute(tag, "offset"))};
      EXPECT_EQ(attribute(tag, "format"), "appended") << a.name;
      p.arrays[a.name] = a;
    }
  }
  EXPECT_EQ(open_elements, (std::vector<std::string>{"VTKFile", "AppendedData"}));
  // The blocks follow each other in tag order, each a UInt64 byte count and its bytes, to the end.
  std::vector<Array> by_offset;
  for (const auto& [name, a] : p.arrays) by_offset.push_back(a);
  std::sort(by_offset.begin(), by_offset.end(), [](const Array& x, const Array& y) { return x.offset < y.offset; });
  std::size_t expected_offset = 0;
  for (const Array& a : by_offset) {
    EXPECT_EQ(a.offset, expected_offset) << a.name;
    std::uint64_t bytes = 0;
    EXPECT_LE(a.offset + 8, p.data.size()) << a.name;
    if (a.offset + 8 > p.data.size()) break;
    std::memcpy(&bytes, p.data.data() + a.offset, 8);
    EXPECT_EQ(bytes, a.tuples * a.components * type_size(a.type)) << a.name;
    expected_offset = a.offset + 8 + bytes;
  }
  EXPECT_EQ(expected_offset, p.data.size()) << "bytes after the last block";
  return p;
}

}  // namespace

TEST(VtkXml, ParticlesFileIsWellFormedWithEveryFieldWhereItsTagSays) {
  Model model = soilbin::testing::bare_model();
  Data d;
  d.particles.add(Vec3(0.25, -0.5, 1.5), 0.01, 2760, 1e4, 1e4, 0.5);
  d.particles.add(Vec3(0.268, -0.5, 1.5), 0.01, 2760, 1e4, 1e4, 0.5);  // touching the first
  d.particles.add(Vec3(1, 2, 3), 0.02, 2760, 1e4, 1e4, 0.5);            // alone
  d.particles.set_velocity(2, Vec3(0, 0, -2));
  d.particles.set_spin(1, Vec3(3, 0, 0));
  d.time = 0.125;
  update_neighbors(model, d);
  // A bond between 0 and 2 at the start that is not there now: both count it broken.
  const std::vector<std::array<Index, 2>> bonds_at_start{{0, 2}};
  const std::string path = (fs::temp_directory_path() / "soilbin_particles.vtp").string();
  write_particles_vtp(path, d, bonds_at_start);
  const ParsedVtp p = parse_vtp(soilbin::testing::slurp(path));
  EXPECT_NE(p.xml.find("<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">"),
            std::string::npos);
  EXPECT_NE(p.xml.find("NumberOfPoints=\"3\" NumberOfVerts=\"3\""), std::string::npos);
  for (const char* name : {"radius", "velocity", "speed", "displacement", "angular_velocity", "force", "contacts",
                           "bonds_broken", "id", "Points", "connectivity", "offsets", "TimeValue"})
    EXPECT_EQ(p.arrays.count(name), 1u) << name;
  EXPECT_EQ(p.arrays.at("Points").components, 3u);
  EXPECT_EQ(p.arrays.at("Points").tuples, 3u);
  EXPECT_FLOAT_EQ(p.value<float>("Points", 1), -0.5f);
  EXPECT_FLOAT_EQ(p.value<float>("Points", 8), 3.0f);
  EXPECT_FLOAT_EQ(p.value<float>("radius", 2), 0.02f);
  EXPECT_FLOAT_EQ(p.value<float>("speed", 2), 2.0f);
  EXPECT_FLOAT_EQ(p.value<float>("angular_velocity", 3), 3.0f);
  EXPECT_EQ(p.value<std::int32_t>("contacts", 0), 1);
  EXPECT_EQ(p.value<std::int32_t>("contacts", 1), 1);
  EXPECT_EQ(p.value<std::int32_t>("contacts", 2), 0);
  EXPECT_EQ(p.value<std::int32_t>("bonds_broken", 0), 1);
  EXPECT_EQ(p.value<std::int32_t>("bonds_broken", 1), 0);
  EXPECT_EQ(p.value<std::int32_t>("bonds_broken", 2), 1);
  EXPECT_EQ(p.value<std::int32_t>("offsets", 2), 3);
  EXPECT_EQ(p.value<double>("TimeValue", 0), 0.125);
  std::remove(path.c_str());
}

TEST(VtkXml, MeshFileListsEveryTriangle) {
  const TriangleMesh box = box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const std::string path = (fs::temp_directory_path() / "soilbin_mesh.vtp").string();
  write_mesh_vtp(path, box, 2.5);
  const ParsedVtp p = parse_vtp(soilbin::testing::slurp(path));
  EXPECT_NE(p.xml.find("NumberOfPoints=\"8\""), std::string::npos);
  EXPECT_NE(p.xml.find("NumberOfPolys=\"12\""), std::string::npos);
  EXPECT_EQ(p.arrays.at("connectivity").tuples, 36u);
  EXPECT_EQ(p.value<std::int32_t>("connectivity", 35), static_cast<std::int32_t>(box.faces[11][2]));
  EXPECT_EQ(p.value<std::int32_t>("offsets", 11), 36);
  EXPECT_EQ(p.value<double>("TimeValue", 0), 2.5);
  std::remove(path.c_str());
}

TEST(VtkXml, CollectionListsTheFramesAndReadsBack) {
  const std::string path = (fs::temp_directory_path() / "soilbin_series.pvd").string();
  const std::vector<SeriesFrame> frames{{0.0, "particles_tip00150.vtp"}, {0.1 / 3.0, "particles_tip00177.vtp"}};
  write_pvd(path, frames);
  const std::string text = soilbin::testing::slurp(path);
  EXPECT_NE(text.find("<VTKFile type=\"Collection\""), std::string::npos);
  EXPECT_NE(text.find("file=\"particles_tip00177.vtp\""), std::string::npos);
  const std::vector<SeriesFrame> back = read_pvd(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].time, frames[1].time);  // (printed to 17 digits: exact)
  EXPECT_EQ(back[1].file, frames[1].file);
  EXPECT_TRUE(read_pvd(path + ".missing").empty());
  std::remove(path.c_str());
}

TEST(VtkXml, VtksOwnReaderLoadsTheSeries) {
  // (Debian's python3 first: a python3 of one's own on PATH rarely has Debian's VTK)
  std::string python;
  for (const char* candidate : {"/usr/bin/python3", "python3"})
    if (python.empty() && std::system((std::string(candidate) + " -c 'import vtk' > /dev/null 2>&1").c_str()) == 0)
      python = candidate;
  if (python.empty()) {
    // (.ci/run installs it and sets SOILBIN_REQUIRE_PEERS: there a missing reader is a failure)
    if (std::getenv("SOILBIN_REQUIRE_PEERS")) FAIL() << "python3-vtk9 is not installed, and SOILBIN_REQUIRE_PEERS is set";
    GTEST_SKIP() << "python3-vtk9 is not installed (apt-get install python3-vtk9)";
  }
  const fs::path dir = fs::temp_directory_path() / "soilbin_vtk_series";
  fs::remove_all(dir);
  fs::create_directories(dir);
  Model model = soilbin::testing::bare_model();
  Data d;
  for (int k = 0; k < 5; ++k) d.particles.add(Vec3(0.03 * k, 0, 0), 0.01, 2760, 1e4, 1e4, 0.5);
  update_neighbors(model, d);
  std::vector<SeriesFrame> frames;
  for (int f = 0; f < 2; ++f) {
    d.time = 0.5 * f;
    const std::string file = "particles_" + std::to_string(f) + ".vtp";
    write_particles_vtp((dir / file).string(), d, {});
    frames.push_back({d.time, file});
  }
  write_pvd((dir / "particles.pvd").string(), frames);
  // Every frame the collection lists, read by VTK: its points and the contact counts.
  std::ofstream(dir / "read.py")
      << "import sys, os, vtk, xml.etree.ElementTree as ET\n"
         "pvd = sys.argv[1]\n"
         "for ds in ET.parse(pvd).getroot().iter('DataSet'):\n"
         "    r = vtk.vtkXMLPolyDataReader()\n"
         "    r.SetFileName(os.path.join(os.path.dirname(pvd), ds.get('file')))\n"
         "    r.Update()\n"
         "    out = r.GetOutput()\n"
         "    print(ds.get('timestep'), out.GetNumberOfPoints(), out.GetNumberOfVerts(),\n"
         "          out.GetPointData().GetArray('speed').GetNumberOfTuples(),\n"
         "          out.GetFieldData().GetArray('TimeValue').GetValue(0))\n";
  const std::string command = python + " " + (dir / "read.py").string() + " " + (dir / "particles.pvd").string() + " > " +
                              (dir / "read.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << soilbin::testing::slurp(dir / "read.txt");
  EXPECT_EQ(soilbin::testing::slurp(dir / "read.txt"), "0 5 5 5 0.0\n0.5 5 5 5 0.5\n");
  fs::remove_all(dir);
}
