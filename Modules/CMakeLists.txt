# Libraries, in dependency order: the DSC engine (no ITK), then what sits on it.
add_subdirectory(Mesh)
