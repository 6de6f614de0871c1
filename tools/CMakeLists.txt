# tools/: the hexgap command line (file formats live in tools/io).
# The arguments' pure step to the library's options and the events' words,
# unit-tested on their own.
# The validator's checks and the JSON reports, shared by the programs and the
# Python module: kernel + robust + io only.
add_library(hexgap_cli_validation STATIC cli/validation.cpp cli/report.cpp)
target_link_libraries(hexgap_cli_validation PUBLIC hexgap_robust hexgap_io hexgap_kernel nlohmann_json::nlohmann_json
  PRIVATE hexgap_warnings)
add_library(hexgap_cli_options STATIC cli/mesh_args.cpp cli/event_text.cpp cli/mesh_report.cpp)
target_link_libraries(hexgap_cli_options PUBLIC hexgap_algorithms hexgap_cli_validation hexgap_kernel
  nlohmann_json::nlohmann_json PRIVATE hexgap_warnings)
target_compile_definitions(hexgap_cli_options PRIVATE HEXGAP_VERSION="${PROJECT_VERSION}")
add_executable(hexgap
  cli/main.cpp
  cli/cmd_mesh.cpp
  cli/cmd_validate.cpp
  cli/cmd_stats.cpp
  cli/cmd_surface_check.cpp
  cli/cmd_report.cpp
  cli/html_report.cpp
  cli/progress_line.cpp
  cli/run_command.cpp
)
target_link_libraries(hexgap PRIVATE hexgap_cli_options hexgap_algorithms hexgap_robust hexgap_io hexgap_kernel
  CLI11::CLI11 nlohmann_json::nlohmann_json hexgap_warnings)
target_compile_definitions(hexgap PRIVATE HEXGAP_VERSION="${PROJECT_VERSION}")
# The validator alone: kernel + robust + io, never the algorithms it judges.
add_executable(hexgap-validate cli/validate_main.cpp cli/cmd_validate.cpp cli/run_command.cpp)
target_link_libraries(hexgap-validate PRIVATE hexgap_cli_validation hexgap_robust hexgap_io hexgap_kernel
  CLI11::CLI11 nlohmann_json::nlohmann_json hexgap_warnings)

add_subdirectory(bench)
