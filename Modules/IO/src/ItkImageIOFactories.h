// Internal: explicit registration of the ITK image IO factories the project uses.
#pragma once

namespace dsc::detail {

// Registers NRRD, NIfTI, MetaImage, TIFF and GDCM once per process (thread-safe).
void registerImageIOFactories();

}  // namespace dsc::detail
