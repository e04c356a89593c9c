# dscio: reading and writing volumes with ITK. Only the sources see ITK; the public
# headers expose dsc::Volume, so the rest of the project compiles without ITK headers.
add_library(dscio
  src/ItkImageIOFactories.cxx
  src/ItkErrorMessage.cxx
  src/ImageReader.cxx
  src/ChildProcessRead.cxx
  src/HeaderText.cxx
  src/DetachedData.cxx
  src/NrrdHeaderCheck.cxx
  src/MetaImageHeaderCheck.cxx
  src/NiftiHeaderCheck.cxx
  src/DataSizeCheck.cxx
  src/TiffPageCheck.cxx
  src/DicomSeriesReader.cxx
  src/DicomFileCheck.cxx
  src/DicomInventory.cxx
  src/SliceStack.cxx
  src/OutputPath.cxx
  src/ImageWriter.cxx
  src/StderrCapture.cxx
)
dscseg_library(dscio IO)
target_include_directories(dscio SYSTEM PRIVATE ${ITK_INCLUDE_DIRS} ${ITKGDCM_INCLUDE_DIRS})
find_package(ZLIB REQUIRED)  # the decompressed size of .nii.gz files (DataSizeCheck.cxx)
target_link_libraries(dscio PUBLIC dscimage dsccommon PRIVATE ${ITK_LIBRARIES} ${ITKTIFF_LIBRARIES} ${ITKGDCM_LIBRARIES} ZLIB::ZLIB)  # GDCM: the series of a file list (DicomSeriesReader.cxx)
dscseg_warnings(dscio)
