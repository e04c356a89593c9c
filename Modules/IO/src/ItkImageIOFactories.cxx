#include "ItkImageIOFactories.h"

#include <cstdarg>
#include <mutex>

#include <itkMetaImageIOFactory.h>
#include <itkNiftiImageIOFactory.h>
#include <itkNrrdImageIOFactory.h>
#include <itkObject.h>
#include <itkTIFFImageIOFactory.h>

// ITK's own copy of libtiff (its symbols carry an itk_ prefix); ITK routes libtiff's
// errors into its exceptions but leaves the warnings on stderr ("Unknown field with tag"),
// which would otherwise be quoted as the reason of an unrelated error (StderrCapture).
extern "C" {
typedef void (*ItkTiffHandler)(const char*, const char*, va_list);
ItkTiffHandler itk_TIFFSetWarningHandler(ItkTiffHandler);
}

namespace dsc::detail {

void registerImageIOFactories() {
  static std::once_flag once;
  std::call_once(once, [] {
    // ITK and GDCM print warnings to stderr; our own checks report every problem as one
    // error line instead, so the toolkit's chatter is switched off.
    itk::Object::GlobalWarningDisplayOff();
    itk_TIFFSetWarningHandler(nullptr);
    itk::NrrdImageIOFactory::RegisterOneFactory();
    itk::NiftiImageIOFactory::RegisterOneFactory();
    itk::MetaImageIOFactory::RegisterOneFactory();
    itk::TIFFImageIOFactory::RegisterOneFactory();
    // No GDCM factory: DICOM series are read through GDCMImageIO directly, after the
    // structure walk (DicomSeriesReader.cxx), and its probe would parse every other file.
  });
}

}  // namespace dsc::detail
