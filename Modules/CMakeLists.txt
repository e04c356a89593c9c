# Libraries, in dependency order: shared pieces first, the DSC engine (no ITK), then
# what faces the outside world (IO needs ITK).
add_subdirectory(Common)
add_subdirectory(Image)
add_subdirectory(Phantom)
add_subdirectory(Orientation)
add_subdirectory(Mesh)
add_subdirectory(Segmentation)
add_subdirectory(IO)
add_subdirectory(Export)
add_subdirectory(ITK)
add_subdirectory(Preview)
# The optional TetGen (AGPL-3.0) component: FEM-grade re-meshing (its parameters are
# there in every build).
add_subdirectory(FEM)
