#pragma once
// Drawings of tools: each tool in a panel, seen whole from the side (orthographic, with a
// scale in metres) above a close-up of its point in perspective, with text lines beneath
// (its dimensions). One panel for `soilbin tool --png`; the four points side by side stand
// in for the paper's Figure 1.
#include <string>
#include <vector>

#include "geometry/mesh.hpp"

namespace soilbin {

struct ToolPanel {
  std::string name;
  TriangleMesh mesh;                 // tool frame: x forward, z up
  std::vector<std::string> lines;    // printed beneath, e.g. "L1 = 257 mm"
};

// Throws std::runtime_error when the figure cannot be drawn or written.
void draw_tool_figure(const std::vector<ToolPanel>& panels, const std::string& title, const std::string& png_path,
                      int panel_width = 440, int height = 1000);

}  // namespace soilbin
