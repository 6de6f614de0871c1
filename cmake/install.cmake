# `cmake --install`: the headers (under include/hexgap, with the tree's own
# paths: #include "algorithms/pipeline/mesh_pipeline.h"), the static
# libraries, the executables and a hexgapConfig.cmake for find_package.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(hexgap_library INTERFACE)
target_link_libraries(hexgap_library INTERFACE hexgap_algorithms hexgap_io hexgap_robust hexgap_kernel)
set_target_properties(hexgap_library PROPERTIES EXPORT_NAME hexgap)
add_library(hexgap::hexgap ALIAS hexgap_library)

foreach(target hexgap_kernel hexgap_robust hexgap_io hexgap_algorithms)
  target_include_directories(${target} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hexgap>)
endforeach()

foreach(dir kernel robust tools/io algorithms)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hexgap/${dir}
          FILES_MATCHING PATTERN "*.h")
endforeach()

install(TARGETS hexgap_library hexgap_algorithms hexgap_io hexgap_robust hexgap_kernel hexgap_tetgen hexgap_warnings
        EXPORT hexgapTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS hexgap hexgap-validate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT hexgapTargets NAMESPACE hexgap:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexgap)
# The pipeline's solver file links OpenMP when the compiler has it (algorithms/CMakeLists.txt).
find_package(OpenMP QUIET COMPONENTS CXX)  # the same answer as in algorithms/ (its result is scoped there)
set(HEXGAP_CONFIG_OPENMP "")
if(OpenMP_CXX_FOUND)
  set(HEXGAP_CONFIG_OPENMP "find_dependency(OpenMP COMPONENTS CXX)")
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hexgapConfig.cmake.in
  ${PROJECT_BINARY_DIR}/hexgapConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexgap)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hexgapConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hexgapConfig.cmake ${PROJECT_BINARY_DIR}/hexgapConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexgap)
