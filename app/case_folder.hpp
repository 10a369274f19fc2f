#pragma once
// A case folder: one pass of a sweep or a study, with case.json saying which scene it ran
// (the hash of its resolved values), so that a finished case is reused only for that very
// scene, a killed one resumes and one of another scene is never taken for this one.
#include <nlohmann/json.hpp>
#include <string>

#include "app/pass.hpp"
#include "app/scene.hpp"

namespace soilbin {

// Nothing, a killed pass, a finished or failed one of this scene, or results of another.
enum class CaseState { absent, partial, finished, failed, stale };

// The resolved scene's values and a user tool's mesh: what makes a case's result.
std::string values_hash(const Scene& scene);

CaseState case_state(const std::string& dir, const Scene& scene);

// "to run", "killed (will resume)", ...: for listings.
const char* case_state_name(CaseState state);

// Runs the case's pass in `dir`: a killed one (CaseState::partial) resumes from its checkpoint
// unless `fresh`; anything else starts afresh in the emptied folder, `record` (with the values
// hash added) written as case.json first. A failure is recorded in failed.txt and rethrown.
PassResult run_case(const Scene& scene, const std::string& dir, nlohmann::ordered_json record, bool quiet, bool fresh);

}  // namespace soilbin
