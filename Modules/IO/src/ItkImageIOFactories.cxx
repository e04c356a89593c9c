#include "ItkImageIOFactories.h"

#include <mutex>

#include <itkGDCMImageIOFactory.h>
#include <itkMetaImageIOFactory.h>
#include <itkNiftiImageIOFactory.h>
#include <itkNrrdImageIOFactory.h>
#include <itkObject.h>
#include <itkTIFFImageIOFactory.h>

namespace dsc::detail {

void registerImageIOFactories() {
  static std::once_flag once;
  std::call_once(once, [] {
    // ITK and GDCM print warnings to stderr; our own checks report every problem as one
    // error line instead, so the toolkit's chatter is switched off.
    itk::Object::GlobalWarningDisplayOff();
    itk::NrrdImageIOFactory::RegisterOneFactory();
    itk::NiftiImageIOFactory::RegisterOneFactory();
    itk::MetaImageIOFactory::RegisterOneFactory();
    itk::TIFFImageIOFactory::RegisterOneFactory();
    itk::GDCMImageIOFactory::RegisterOneFactory();
  });
}

}  // namespace dsc::detail
