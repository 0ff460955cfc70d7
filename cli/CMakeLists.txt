# The command line: a library of subcommands (also linked by tests/cli) and the executable.
add_library(dcv_cli STATIC
  atomic_file.cpp
  batch_file.cpp
  batch_results_json.cpp
  batch_runner.cpp
  cli_common.cpp
  cmd_batch.cpp
  cmd_bounds.cpp
  cmd_compare.cpp
  cmd_field.cpp
  cmd_import_grid.cpp
  cmd_info.cpp
  cmd_lyapunov.cpp
  cmd_run.cpp
  cmd_stats.cpp
  cmd_validate.cpp
  cmd_verify.cpp
  field_svg.cpp
  line_plot_svg.cpp
  lyapunov_json.cpp
  run_config_json.cpp
  run_flags.cpp
  svg_picture.cpp
  trace_json.cpp
)
target_include_directories(dcv_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dcv_cli PUBLIC dcv::maps dcv::engine dcv::integrators dcv::analysis
  nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(dcv_cli PUBLIC DCV_VERSION="${PROJECT_VERSION}")
# `batch --mpi` (docs/batch.md): OpenMPI from Debian (libopenmpi-dev); without it the flag is
# refused with exit 2.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(dcv_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(dcv_cli PRIVATE DCV_HAVE_MPI)
endif()
find_package(Threads REQUIRED)
target_link_libraries(dcv_cli PUBLIC Threads::Threads)
dcv_target_warnings(dcv_cli)

add_executable(discoverage main.cpp)
target_link_libraries(discoverage PRIVATE dcv_cli)
dcv_target_warnings(discoverage)
