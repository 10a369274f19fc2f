#pragma once
// Output folders: a run never silently replaces an earlier run's results.
#include <string>

namespace soilbin {

enum class FolderPolicy {
  refuse,     // the folder must be absent or empty (the default)
  overwrite,  // an earlier soilbin folder is emptied first (--overwrite)
  resume,     // the folder holds a killed run to continue (--resume); its half-written files go
  prepared,   // the caller has just claimed the folder and put its own files there (a sweep's case.json)
};

// Makes `dir` ready for a run's output under `policy`, and marks it as soilbin's (a file
// `.soilbin-output`). Throws, naming the folder and what to do, when it holds earlier
// results and the policy is `refuse`, or when `overwrite` is asked of a folder soilbin did
// not make (which is never emptied).
void claim_output_folder(const std::string& dir, FolderPolicy policy);

}  // namespace soilbin
