// A line-by-line check of a MetaImage header (.mha, .mhd) before ITK's MetaIO parses it.
// MetaIO reads a field's name up to the next '=', across line ends, and copies it into a
// fixed buffer: a line without '=' followed by binary data (a header cut or spliced)
// overflows it and the process aborts. Such headers are refused here.
#pragma once

#include <string>

namespace dsc::detail {

// "" for a file not named .mha or .mhd (MetaIO reads no other) or whose header lines, up
// to and including ElementDataFile, are each blank or "Name = Value" with a name of at
// most 200, a value of at most 250 (MetaIO copies both into buffers of 255) and a line
// of at most 1000 characters, NDims 1 to 10 (MetaIO reads NDims
// values for each per-axis field: a huge count never ends); otherwise what is wrong,
// e.g. "header line 15 is not a 'Name = Value' field".
std::string metaImageHeaderProblem(const std::string& path);

}  // namespace dsc::detail
