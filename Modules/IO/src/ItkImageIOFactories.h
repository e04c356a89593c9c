// Internal: explicit registration of the ITK image IO factories the project uses.
#pragma once

namespace dsc::detail {

// Registers NRRD, NIfTI, MetaImage, TIFF and GDCM once per process (thread-safe), and
// switches off ITK's warning output (stderr), which would break the one-line errors.
void registerImageIOFactories();

}  // namespace dsc::detail
