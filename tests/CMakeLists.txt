include(GoogleTest)

# dcv_add_test_suite(name SOURCES... LIBS...): one executable per module folder.
function(dcv_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    DCV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DCV_CLI_PATH="$<TARGET_FILE:discoverage>")
  dcv_target_warnings(${name})
  # ctest names carry the module: `maps.Ring.ShoelaceAreaSignFollowsOrientation`, so that
  # `ctest -R 'maps|cli'` selects suites.
  string(REGEX REPLACE "^dcv_(.*)_tests$" "\\1." prefix ${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX ${prefix})
endfunction()

dcv_add_test_suite(dcv_maps_tests
  SOURCES
    maps/ring_test.cpp
    maps/map_io_test.cpp
    maps/grid_import_test.cpp
    maps/json_input_test.cpp
    maps/map_limits_test.cpp
  LIBS dcv::maps)

dcv_add_test_suite(dcv_engine_tests
  SOURCES
    engine/radial_bound_test.cpp
    engine/visibility_test.cpp
    engine/contracted_visibility_test.cpp
    engine/geodesic_test.cpp
    engine/voronoi_test.cpp
    engine/explored_set_test.cpp
    engine/explored_set_union_test.cpp
    engine/explored_set_stress_test.cpp
    engine/star_domain_ops_test.cpp
    engine/density_test.cpp
    engine/quadrature_test.cpp
    engine/map_geometry_test.cpp
    engine/map_corners_test.cpp
    engine/contraction_test.cpp
    engine/library_passages_test.cpp
    engine/strategy_test.cpp
  LIBS dcv::engine PkgConfig::POLYCLIPPING Boost::headers)

dcv_add_test_suite(dcv_integrators_tests
  SOURCES
    integrators/cvode_integrator_test.cpp
    integrators/admissible_move_test.cpp
    integrators/exploration_test.cpp
    integrators/dynamics_test.cpp
    integrators/scenario_test.cpp
    integrators/real_maps_test.cpp
    integrators/closed_loop_stress_test.cpp
  LIBS dcv::integrators)

dcv_add_test_suite(dcv_analysis_tests
  SOURCES
    analysis/range_bounds_test.cpp
  LIBS dcv::analysis)

dcv_add_test_suite(dcv_cli_tests
  SOURCES
    cli/cli_harness.cpp
    cli/cli_test.cpp
    cli/run_config_test.cpp
    cli/run_command_test.cpp
    cli/hostile_input_test.cpp
  LIBS dcv_cli)
add_dependencies(dcv_cli_tests discoverage)

# Hostile input (docs/fuzzing.md): one entry point per parser, shared by the seeded mutation
# test (every build) and the libFuzzer programs (DCV_BUILD_FUZZERS, clang only).
add_library(dcv_fuzz_targets STATIC fuzz/fuzz_targets.cpp)
target_link_libraries(dcv_fuzz_targets PUBLIC dcv_cli)
dcv_target_warnings(dcv_fuzz_targets)

dcv_add_test_suite(dcv_fuzz_tests
  SOURCES
    fuzz/mutator.cpp
    fuzz/mutation_test.cpp
  LIBS dcv_fuzz_targets)

option(DCV_BUILD_FUZZERS "Build the libFuzzer programs dcv_fuzz_<parser> (clang only)" OFF)
if(DCV_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DCV_BUILD_FUZZERS needs clang: -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # No vptr check: CGAL 5.5's arrangement iterators (Arrangement_2_iterators.h:340, used by
  # every Polygon_set_2 merge) downcast a face to a type it is not, on valid maps.
  set(sanitizers -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined)
  # The parsers' libraries carry libFuzzer's coverage instrumentation and the sanitizers;
  # whatever links them links the sanitizer runtimes.
  foreach(lib dcv_maps dcv_cli dcv_fuzz_targets)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${sanitizers})
    target_link_options(${lib} INTERFACE ${sanitizers})
  endforeach()
  foreach(parser map_json run_config ros_map ascii_grid)
    add_executable(dcv_fuzz_${parser} fuzz/fuzz_${parser}.cpp)
    target_link_libraries(dcv_fuzz_${parser} PRIVATE dcv_fuzz_targets)
    target_compile_options(dcv_fuzz_${parser} PRIVATE -fsanitize=fuzzer ${sanitizers})
    target_link_options(dcv_fuzz_${parser} PRIVATE -fsanitize=fuzzer)
    dcv_target_warnings(dcv_fuzz_${parser})
  endforeach()
endif()
