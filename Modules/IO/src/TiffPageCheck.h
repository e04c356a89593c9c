// A multi-page TIFF is read as a volume of its pages, which ITK assumes all alike: a page
// of another size or pixel type among them is read as garbage without a word. This walks
// the page directories (classic and BigTIFF, either byte order) before ITK reads them, and
// before ITK's probe does: its libtiff follows a looping or bogus page chain for ever.
#pragma once

#include <string>

namespace dsc::detail {

// "" when `path` is not a TIFF or every page has the first page's width, height, samples,
// bits (8, 16, 32 or 64) and sample format, and its strips and tag values lie in the file;
// otherwise what is wrong ("page 3 is 32-bit float where page 0 is 8-bit unsigned",
// "truncated: page 5 lies beyond the end of the file", "page 2 repeats an earlier
// directory (a loop)", "more than 65536 pages").
std::string tiffPageProblem(const std::string& path);

}  // namespace dsc::detail
