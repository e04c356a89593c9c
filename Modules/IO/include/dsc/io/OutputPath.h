// Checking an output path before any work is done.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace dsc {

// Throws OutputError("<path>: <problem>") unless a file can be created at `path`: the
// path is not empty and not a directory, its directory exists, and a probe file can be
// created there (and is removed again). Works for root too, who ignores permissions.
void requireWritableOutput(const std::string& path);

// A file a run reads or writes, with the option that names it (for the message).
using NamedPath = std::pair<std::string, std::string>;  // {option, path}

// Throws ParameterError("<path>: ...") when two outputs name one file, or an output names
// an input (the same path after resolving ".", ".." and links, or the same file through
// a hard link): the run would lose data it was given or one of its own results.
void requireDistinctPaths(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

}  // namespace dsc
