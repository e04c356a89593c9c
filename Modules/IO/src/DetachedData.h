// A NRRD or MetaImage header may name its voxel data in another file ("data file:",
// "ElementDataFile ="): any path, a device, a FIFO. Read from someone else's file, that
// is a way to read (and encode into the outputs) files the user never meant to give.
// Detached data must be regular files inside the header's directory or below it.
#pragma once

#include <string>

namespace dsc::detail {

// Throws InputError("<header>: ...") when `header` (a NRRD or MetaImage file, told by its
// first bytes; other files pass) names data outside its directory, a non-regular file, or
// a missing one, or a file pattern of more than 100000 names. Reads at most the first MB.
void requireSafeDetachedData(const std::string& header);

}  // namespace dsc::detail
