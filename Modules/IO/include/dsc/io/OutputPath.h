// Checking an output path before any work is done.
#pragma once

#include <string>

namespace dsc {

// Throws OutputError("<path>: <problem>") unless a file can be created at `path`: the
// path is not empty and not a directory, its directory exists, and a probe file can be
// created there (and is removed again). Works for root too, who ignores permissions.
void requireWritableOutput(const std::string& path);

}  // namespace dsc
