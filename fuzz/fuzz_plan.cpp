// libFuzzer target: the study and sweep readers, then every pass's scene they plan (at most 16
// of a sweep's cases). Each input is written into a copy of the repository's scenes/quick and
// scenes/paper, so that the scenes a real study or sweep names are found.
#include <cstdint>
#include <cmath>

#include "app/scene.hpp"
#include "app/sweep.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = soilbin_fuzz::input_in_scenes(data, size, SOILBIN_FUZZ_SCENES);
  try {
    const soilbin::Study study = soilbin::load_study(path);
    soilbin::study_scene(study, study.calibration_scene, study.values.empty() ? NAN : study.values[0],
                         study.seeds.empty() ? -1 : study.seeds[0]);
    for (const soilbin::StudyPoint& p : study.points) soilbin::study_scene(study, p.scene, NAN, -1);
    soilbin_fuzz::tell("a study:", (std::to_string(study.points.size()) + " points").c_str());
  } catch (const soilbin::SceneError& e) {
    soilbin_fuzz::tell("not a study:", e.what());
  }
  try {
    const soilbin::SweepSpec spec = soilbin::load_sweep(path);
    const std::vector<soilbin::SweepSetting> settings = soilbin::sweep_settings(spec);
    const std::vector<soilbin::SweepCase> cases = soilbin::sweep_cases(spec, settings, "/nonexistent/sweep");
    for (std::size_t c = 0; c < cases.size() && c < 16; ++c)
      soilbin::load_scene(spec.scenes[cases[c].scene], cases[c].overlay, "case " + std::to_string(c));
    soilbin_fuzz::tell("a sweep:", (std::to_string(cases.size()) + " cases").c_str());
  } catch (const soilbin::SceneError& e) {
    soilbin_fuzz::tell("not a sweep:", e.what());
  }
  return 0;
}
