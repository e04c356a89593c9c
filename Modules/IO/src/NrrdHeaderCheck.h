// A line-by-line check of a NRRD header before ITK's reader (teem's NrrdIO) parses it.
// NrrdIO formats its complaint about a line it cannot parse into a fixed buffer, line
// included, and a long unparsable line (binary data where the blank line that ends the
// header is missing) overflows it: the process aborts. Such headers are refused here.
#pragma once

#include <string>

namespace dsc::detail {

// "" for a file that does not start with "NRRD" (another reader decides) or whose header
// lines, up to the blank line, are each the magic, a comment, "key:=value", or a known
// field ("sizes: ...") of at most 1000 characters; otherwise what is wrong, e.g.
// "header line 14 is not a NRRD field (a missing blank line before the data?)".
std::string nrrdHeaderProblem(const std::string& path);

}  // namespace dsc::detail
