# A project of a DSCSeg user: an ITK pipeline that reads a NRRD, rescales it to [0, 1],
# segments it with itk::DSCSegmentationImageFilter and writes the mesh.
cmake_minimum_required(VERSION 3.16)
project(DSCSegItkPipeline LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(DSCSeg 0.1 REQUIRED COMPONENTS ITK Export)
find_package(ITK 5.2 REQUIRED COMPONENTS ITKIONRRD ITKImageIntensity)
include(${ITK_USE_FILE})
add_executable(segment_nrrd segment_nrrd.cxx)
target_link_libraries(segment_nrrd PRIVATE DSCSeg::ITK DSCSeg::Export ${ITK_LIBRARIES})
