// A multi-page TIFF is read as a volume of its pages, which ITK assumes all alike: a page
// of another size or pixel type among them is read as garbage without a word. This walks
// the page directories (classic and BigTIFF, either byte order) before ITK reads them.
#pragma once

#include <string>

namespace dsc::detail {

// "" when `path` is not a TIFF or every page has the first page's width, height, samples,
// bits and sample format; otherwise what differs ("page 3 is 32-bit float where page 0 is
// 8-bit unsigned", "page 5 lies beyond the end of the file").
std::string tiffPageProblem(const std::string& path);

}  // namespace dsc::detail
