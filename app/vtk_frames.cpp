#include "app/vtk_frames.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/vtk.hpp"

namespace soilbin {

namespace fs = std::filesystem;

VtkFrames::VtkFrames(const Scene& scene, const PreparedTool& tool, const Data& data,
                     const std::vector<std::array<Index, 2>>& bonds_at_start, std::string out, double next_tip,
                     bool resumed)
    : scene_(scene), tool_(tool), data_(data), bonds_at_start_(bonds_at_start), out_(std::move(out)), next_(next_tip) {
  if (!resumed || scene.run.vtk_legacy) return;
  auto frames_so_far = [&](const char* series) {  // (those up to the checkpoint)
    std::vector<SeriesFrame> frames = read_pvd((fs::path(out_) / series).string());
    frames.erase(std::remove_if(frames.begin(), frames.end(),
                                [&](const SeriesFrame& f) { return f.time > data_.time; }),
                 frames.end());
    return frames;
  };
  particle_frames_ = frames_so_far("particles.pvd");
  tool_frames_ = frames_so_far("tool.pvd");
}

// (1e300, not infinity, for "never": the value goes into the checkpoint, as it always has.)
double VtkFrames::first_tip(const Scene& scene, double tip0) { return scene.run.vtk_every > 0 ? tip0 : 1e300; }

void VtkFrames::on_travel(const RunMoment& m) {
  char name[64];
  std::snprintf(name, sizeof name, "%s%05ld", m.tip < 0 ? "m" : "", std::lround(std::abs(m.tip) * 1000));
  TriangleMesh placed = tool_.mesh;
  placed.transform(Eigen::Matrix3d::Identity(), tool_.model.origin_at(data_.time));
  const std::string particles = std::string("particles_tip") + name, tool_file = std::string("tool_tip") + name;
  if (scene_.run.vtk_legacy) {
    write_particles_vtk((fs::path(out_) / (particles + ".vtk")).string(), data_);
    write_mesh_vtk((fs::path(out_) / (tool_file + ".vtk")).string(), placed);
  } else {
    write_particles_vtp((fs::path(out_) / (particles + ".vtp")).string(), data_, bonds_at_start_);
    write_mesh_vtp((fs::path(out_) / (tool_file + ".vtp")).string(), placed, data_.time);
    add_frame(particle_frames_, particles + ".vtp", "particles.pvd");
    add_frame(tool_frames_, tool_file + ".vtp", "tool.pvd");
  }
  next_ += scene_.run.vtk_every;
}

void VtkFrames::add_frame(std::vector<SeriesFrame>& frames, const std::string& file, const char* series) {
  // (a frame written again after a failed write replaces its entry)
  frames.erase(std::remove_if(frames.begin(), frames.end(), [&](const SeriesFrame& f) { return f.file == file; }),
               frames.end());
  frames.push_back({data_.time, file});
  write_pvd((fs::path(out_) / series).string(), frames);
}

}  // namespace soilbin
