#pragma once
// The pass's VTK frames: particles and tool every `[run] vtk_every` metres of travel, named by
// the tip's position in mm; as XML each frame joins particles.pvd and tool.pvd, the time
// series ParaView opens (legacy .vtk files are single frames).
#include <array>
#include <string>
#include <vector>

#include "app/run_driver.hpp"
#include "app/scene.hpp"
#include "app/scene_tool.hpp"
#include "app/vtk_xml.hpp"

namespace soilbin {

class VtkFrames {
 public:
  // `next_tip`: the travel of the next frame (a checkpoint's, when resumed: the frames listed up
  // to its time are kept and later ones rewritten).
  VtkFrames(const Scene& scene, const PreparedTool& tool, const Data& data,
            const std::vector<std::array<Index, 2>>& bonds_at_start, std::string out, double next_tip, bool resumed);

  // The first frame's travel for a fresh pass starting at `tip0` (never, without vtk_every).
  static double first_tip(const Scene& scene, double tip0);

  double next_tip() const { return next_; }
  void on_travel(const RunMoment& m);  // one frame, and the next one's travel set

 private:
  void add_frame(std::vector<SeriesFrame>& frames, const std::string& file, const char* series);

  const Scene& scene_;
  const PreparedTool& tool_;
  const Data& data_;
  const std::vector<std::array<Index, 2>>& bonds_at_start_;
  std::string out_;
  double next_;
  std::vector<SeriesFrame> particle_frames_, tool_frames_;
};

}  // namespace soilbin
