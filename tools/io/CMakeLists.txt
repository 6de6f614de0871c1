# tools/io: file formats. Links kernel only.
add_library(hexgap_io STATIC
  text_scanner.cpp
  surface_readers.cpp
  ply_reader.cpp
  medit.cpp
  gmsh.cpp
  gmsh_binary.cpp
  gmsh_blocks.cpp
  vtk.cpp
  vtu_binary.cpp
  abaqus.cpp
  tetgen_files.cpp
  param_file.cpp
  mesh_io.cpp
  atomic_file.cpp
)
find_package(ZLIB REQUIRED)
target_link_libraries(hexgap_io PUBLIC hexgap_kernel PRIVATE ZLIB::ZLIB hexgap_warnings)
