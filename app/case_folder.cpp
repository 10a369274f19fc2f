#include "app/case_folder.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>

#include "app/output_folder.hpp"
#include "core/atomic_file.hpp"
#include "core/hash.hpp"
#include "sim/checkpoint.hpp"

namespace soilbin {

namespace fs = std::filesystem;

namespace {

// (Cases run before scenes composed recorded `scene_hash`, the hash of the files' text;
// `text_hash` reads them.)
std::uint64_t with_mesh(const Scene& scene, std::uint64_t h) {
  if (scene.tool.present && scene.tool.kind == "stl") {
    std::ifstream in(scene.tool.file, std::ios::binary);
    const std::string mesh((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    h = fnv1a(mesh.data(), mesh.size(), h);
  }
  return h;
}
std::string text_hash(const Scene& scene) { return hex64(with_mesh(scene, fnv1a(scene.text))); }

}  // namespace

std::string values_hash(const Scene& scene) { return hex64(with_mesh(scene, fnv1a(scene.resolved))); }

// A case recorded under the old text hash that still matches its scene gets the values hash
// added, so that it survives its scene being split into files or commented.
CaseState case_state(const std::string& folder, const Scene& scene) {
  const fs::path dir(folder);
  const fs::path record = dir / "case.json";
  std::ifstream in(record);
  if (!in) return fs::exists(dir / "summary.json") ? CaseState::stale : CaseState::absent;
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(in);
  } catch (const std::exception&) {
    return CaseState::stale;
  }
  in.close();
  bool same = false;
  if (j.contains("values_hash") && j["values_hash"].is_string()) {
    same = j["values_hash"] == values_hash(scene);
  } else if (j.contains("scene_hash") && j["scene_hash"].is_string() && j["scene_hash"] == text_hash(scene)) {
    same = true;
    j["values_hash"] = values_hash(scene);
    write_file_atomically(record.string(), j.dump(2) + "\n");
  }
  if (!same) return fs::exists(dir / "summary.json") || fs::exists(dir / "pass.sbck") ? CaseState::stale : CaseState::absent;
  if (fs::exists(dir / "summary.json")) return CaseState::finished;
  if (fs::exists(dir / "failed.txt")) return CaseState::failed;
  if (fs::exists(dir / "pass.sbck")) return CaseState::partial;
  return CaseState::absent;
}

const char* case_state_name(CaseState s) {
  switch (s) {
    case CaseState::absent: return "to run";
    case CaseState::partial: return "killed (will resume)";
    case CaseState::finished: return "finished";
    case CaseState::failed: return "failed (failed.txt says why; --overwrite to run it again)";
    case CaseState::stale: return "stale (its scene changed; --overwrite to run it again)";
  }
  return "?";
}

PassResult run_case(const Scene& scene, const std::string& dir, nlohmann::ordered_json record, bool quiet, bool fresh) {
  const bool resume = !fresh && case_state(dir, scene) == CaseState::partial;
  if (!resume) {
    claim_output_folder(dir, FolderPolicy::overwrite);
    record["values_hash"] = values_hash(scene);
    write_file_atomically((fs::path(dir) / "case.json").string(), record.dump(2) + "\n");
  }
  try {
    return run_pass(scene, dir, quiet, resume ? FolderPolicy::resume : FolderPolicy::prepared);
  } catch (const ResumableError&) {
    throw;  // (the case stays as killed: run again, it resumes)
  } catch (const std::exception& e) {
    write_file_atomically((fs::path(dir) / "failed.txt").string(), std::string(e.what()) + "\n");
    throw;
  }
}

}  // namespace soilbin
