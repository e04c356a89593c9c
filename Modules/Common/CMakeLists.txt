# dsccommon: header-only pieces every module shares (errors).
add_library(dsccommon INTERFACE)
target_include_directories(dsccommon INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
