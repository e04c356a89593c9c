# A project that uses the DSC engine alone: no ITK, no VTK.
cmake_minimum_required(VERSION 3.16)
project(DSCSegEngineOnly LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(DSCSeg 0.1 REQUIRED COMPONENTS Mesh)
add_executable(engine_only engine_only.cxx)
target_link_libraries(engine_only PRIVATE DSCSeg::Mesh)
