// Internal: explicit registration of the ITK image IO factories the project uses.
#pragma once

namespace dsc::detail {

// Registers NRRD, NIfTI, MetaImage and TIFF once per process (thread-safe; DICOM goes
// through GDCMImageIO directly), and switches off ITK's warning output (stderr), which
// would break the one-line errors.
void registerImageIOFactories();

}  // namespace dsc::detail
