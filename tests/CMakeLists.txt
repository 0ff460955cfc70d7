include(GoogleTest)

# dcv_add_test_suite(name LABEL l TIMEOUT s [PREFIX p] SOURCES... LIBS...): one executable per
# module folder (two for integrators: the slow closed-loop runs apart). Labels (docs/testing.md):
#   unit      one function or class against known answers, milliseconds
#   scenario  short closed-loop runs and the CLI as a process, seconds
#   slow      real maps and stress sweeps, tens of seconds each (`ctest -LE slow` skips them)
# TIMEOUT is per test, in seconds of this machine's Release build; ten times that in the
# sanitizer build (DCV_SANITIZE).
function(dcv_add_test_suite name)
  cmake_parse_arguments(ARG "" "LABEL;TIMEOUT;PREFIX" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  # Shared test helpers: #include "support/…" (tests/support/).
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    DCV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DCV_CLI_PATH="$<TARGET_FILE:discoverage>")
  dcv_target_warnings(${name})
  # ctest names carry the module: `maps.Ring.ShoelaceAreaSignFollowsOrientation`, so that
  # `ctest -R 'maps|cli'` selects suites.
  string(REGEX REPLACE "^dcv_(.*)_tests$" "\\1." prefix ${name})
  if(ARG_PREFIX)
    set(prefix ${ARG_PREFIX})
  endif()
  set(timeout ${ARG_TIMEOUT})
  if(DCV_SANITIZE)
    math(EXPR timeout "${timeout} * 10")  # ASan + UBSan at -O1: 3–10× slower
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX ${prefix}
    PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${timeout})
endfunction()

dcv_add_test_suite(dcv_maps_tests LABEL unit TIMEOUT 60
  SOURCES
    maps/angles_test.cpp
    maps/vec2_test.cpp
    maps/ring_test.cpp
    maps/point_location_test.cpp
    maps/map_io_test.cpp
    maps/grid_import_test.cpp
    maps/json_input_test.cpp
    maps/map_limits_test.cpp
  LIBS dcv::maps)

dcv_add_test_suite(dcv_engine_tests LABEL unit TIMEOUT 120
  SOURCES
    engine/domains/star_domain_test.cpp
    engine/visibility/visibility_test.cpp
    engine/visibility/contracted_visibility_test.cpp
    engine/visibility/visibility_expansion_test.cpp
    engine/geodesic/geodesic_test.cpp
    engine/geodesic/arc_runs_test.cpp
    engine/geodesic/voronoi_test.cpp
    engine/explored/explored_set_test.cpp
    engine/explored/explored_set_union_test.cpp
    engine/explored/explored_set_lattice_test.cpp
    engine/explored/explored_set_stress_test.cpp
    engine/domains/star_domain_ops_test.cpp
    engine/domains/density_test.cpp
    engine/domains/quadrature_test.cpp
    engine/geometry/map_geometry_test.cpp
    engine/geometry/map_corners_test.cpp
    engine/geometry/contraction_test.cpp
    engine/geometry/library_passages_test.cpp
    engine/strategies/strategy_test.cpp
    engine/strategies/frontier_cells_test.cpp
    engine/strategies/critical_point_test.cpp
  LIBS dcv::engine PkgConfig::POLYCLIPPING Boost::headers)
# The explored set's private headers (engine/src/explored/*.h) include each other from there.
target_include_directories(dcv_engine_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)

dcv_add_test_suite(dcv_integrators_tests LABEL scenario TIMEOUT 300
  SOURCES
    integrators/cvode_integrator_test.cpp
    integrators/runge_kutta_integrator_test.cpp
    integrators/admissible_move_test.cpp
    integrators/exploration_test.cpp
    integrators/failure_test.cpp
    integrators/cell_measure_test.cpp
    integrators/dynamics_test.cpp
    integrators/physics_reference_test.cpp
    integrators/scenario_test.cpp
  LIBS dcv::integrators)

dcv_add_test_suite(dcv_integrators_slow_tests LABEL slow TIMEOUT 600 PREFIX integrators.
  SOURCES
    integrators/real_maps_test.cpp
    integrators/closed_loop_stress_test.cpp
  LIBS dcv::integrators)

dcv_add_test_suite(dcv_analysis_tests LABEL unit TIMEOUT 60
  SOURCES
    analysis/range_bounds_test.cpp
    analysis/batch_plan_test.cpp
    analysis/batch_statistics_test.cpp
  LIBS dcv::analysis)

# The analysis module on closed-loop runs (replays, Lyapunov checks, fields, verification,
# continuous versus discrete time): seconds each.
dcv_add_test_suite(dcv_analysis_scenario_tests LABEL scenario TIMEOUT 300 PREFIX analysis.
  SOURCES
    analysis/replay_test.cpp
    analysis/lyapunov_test.cpp
    analysis/theorem_verification_test.cpp
    analysis/time_mode_comparison_test.cpp
    analysis/vector_field_test.cpp
  LIBS dcv::analysis)

dcv_add_test_suite(dcv_cli_tests LABEL scenario TIMEOUT 300
  SOURCES
    cli/cli_harness.cpp
    cli/cli_test.cpp
    cli/run_config_test.cpp
    cli/run_command_test.cpp
    cli/hostile_input_test.cpp
    cli/lyapunov_command_test.cpp
    cli/verify_command_test.cpp
    cli/compare_command_test.cpp
    cli/field_command_test.cpp
    cli/batch_command_test.cpp
    cli/stats_command_test.cpp
  LIBS dcv_cli)
add_dependencies(dcv_cli_tests discoverage)

# What the CLI writes (library and imported maps, traces of every strategy and time mode)
# against the JSON Schemas in docs/ (python3-jsonschema; skipped, exit 77, without it).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME cli.JsonSchemas.WrittenMapsAndTracesConform
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/validate_json_schemas.py
            --cli $<TARGET_FILE:discoverage>)
  set(schema_timeout 300)
  if(DCV_SANITIZE)
    set(schema_timeout 3000)
  endif()
  set_tests_properties(cli.JsonSchemas.WrittenMapsAndTracesConform PROPERTIES
    LABELS scenario TIMEOUT ${schema_timeout} SKIP_RETURN_CODE 77)
endif()

# Hostile input (docs/fuzzing.md): one entry point per parser, shared by the seeded mutation
# test (every build) and the libFuzzer programs (DCV_BUILD_FUZZERS, clang only).
add_library(dcv_fuzz_targets STATIC fuzz/fuzz_targets.cpp)
target_link_libraries(dcv_fuzz_targets PUBLIC dcv_cli)
dcv_target_warnings(dcv_fuzz_targets)

dcv_add_test_suite(dcv_fuzz_tests LABEL unit TIMEOUT 300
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
