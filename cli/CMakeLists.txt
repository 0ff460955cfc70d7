add_executable(discoverage
  main.cpp
  # one file per subcommand
)
target_link_libraries(discoverage PRIVATE dcv::maps dcv::engine dcv::analysis
  nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(discoverage PRIVATE DCV_VERSION="${PROJECT_VERSION}")
dcv_target_warnings(discoverage)
