# Google Benchmark programs for the hot paths (figures in docs/performance.md).
# dcv_add_benchmark(topic [extra libraries...]): build/bench/dcv_bench_<topic> from <topic>_bench.cpp.
function(dcv_add_benchmark topic)
  add_executable(dcv_bench_${topic} ${topic}_bench.cpp)
  target_link_libraries(dcv_bench_${topic} PRIVATE dcv::engine ${ARGN} benchmark::benchmark_main)
  target_compile_definitions(dcv_bench_${topic} PRIVATE DCV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  dcv_target_warnings(dcv_bench_${topic})
endfunction()

dcv_add_benchmark(geodesic)
dcv_add_benchmark(visibility CGAL::CGAL)  # the exact-boolean baseline uses CGAL directly
dcv_add_benchmark(quadrature)
dcv_add_benchmark(explored_set)
dcv_add_benchmark(frontier_centroid)
dcv_add_benchmark(closed_loop dcv::integrators)  # one right-hand side of the closed loop
# Its state is the one of tests/support/closed_loop_scene.h (shared with PhysicsReference.*).
target_include_directories(dcv_bench_closed_loop PRIVATE ${PROJECT_SOURCE_DIR}/tests)
dcv_add_benchmark(map_size dcv::integrators)  # a discrete iteration against the map's size
