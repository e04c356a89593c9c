#include "SyntheticDicom.h"

#include <filesystem>
#include <sstream>

#include <itkGDCMImageIO.h>
#include <itkImage.h>
#include <itkImageFileWriter.h>
#include <itkMetaDataObject.h>

namespace dsc::test {

std::vector<std::array<double, 3>> stackPositions(int slices, double dz, double z0) {
  std::vector<std::array<double, 3>> p;
  for (int k = 0; k < slices; ++k) p.push_back({0.0, 0.0, z0 + k * dz});
  return p;
}

void writeSyntheticSeries(const std::string& directory, const std::string& prefix, const SyntheticSeries& s) {
  std::filesystem::create_directories(directory);
  using ImageType = itk::Image<short, 3>;
  for (std::size_t k = 0; k < s.positions.size(); ++k) {
    auto image = ImageType::New();
    ImageType::SizeType size;
    size[0] = static_cast<itk::SizeValueType>(s.columns);
    size[1] = static_cast<itk::SizeValueType>(s.rows);
    size[2] = 1;
    image->SetRegions(size);
    ImageType::SpacingType spacing;
    spacing[0] = spacing[1] = s.pixelSpacing;
    spacing[2] = 1.0;
    image->SetSpacing(spacing);
    ImageType::PointType origin;
    for (unsigned a = 0; a < 3; ++a) origin[a] = s.positions[k][a];
    image->SetOrigin(origin);
    image->Allocate();
    for (int j = 0; j < s.rows; ++j) {
      for (int i = 0; i < s.columns; ++i) {
        ImageType::IndexType idx{{i, j, 0}};
        // GDCMImageIO applies the inverse of the rescale tags on write: pass real values.
        const bool padded = s.paddingValue && i < s.paddedColumns;
        const int slice = static_cast<int>(k);
        image->SetPixel(idx, padded    ? static_cast<short>(*s.paddingValue)
                             : s.value ? s.value(i, j, slice)
                                       : static_cast<short>(syntheticValue(i, j, slice)));
      }
    }
    auto& dict = image->GetMetaDataDictionary();
    auto set = [&dict](const char* tag, const std::string& value) { itk::EncapsulateMetaData<std::string>(dict, tag, value); };
    std::ostringstream ipp, sop, instance, intercept;
    ipp << s.positions[k][0] << "\\" << s.positions[k][1] << "\\" << s.positions[k][2];
    sop << s.seriesUid << "." << (k + 1);
    instance << (k + 1);
    intercept << s.rescaleIntercept;
    set("0008|0060", "CT");
    set("0008|0008", s.imageType);
    set("0008|103e", s.description);
    set("0010|0010", "Phantom^Synthetic");
    set("0020|000d", s.studyUid);
    if (!s.patientId.empty()) set("0010|0020", s.patientId);
    set("0020|000e", s.seriesUid);
    set("0008|0018", sop.str());
    set("0020|0013", instance.str());
    set("0020|0032", ipp.str());
    set("0020|0037", "1\\0\\0\\0\\1\\0");
    set("0028|1052", intercept.str());
    set("0028|1053", "1");
    if (s.paddingValue) set("0028|0120", std::to_string(static_cast<int>(*s.paddingValue - s.rescaleIntercept)));
    auto io = itk::GDCMImageIO::New();
    io->KeepOriginalUIDOn();
    auto writer = itk::ImageFileWriter<ImageType>::New();
    writer->SetImageIO(io);
    writer->SetInput(image);
    writer->SetFileName(directory + "/" + prefix + std::to_string(k + 1) + ".dcm");
    writer->Update();
  }
}

}  // namespace dsc::test
