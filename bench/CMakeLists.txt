# Google Benchmark programs for the hot paths (see docs/performance.md).
# Each: add_executable(dcv_bench_<topic> <topic>_bench.cpp) linked to benchmark::benchmark_main.
add_executable(dcv_bench_geodesic geodesic_bench.cpp)
target_link_libraries(dcv_bench_geodesic PRIVATE dcv::engine benchmark::benchmark_main)
dcv_target_warnings(dcv_bench_geodesic)
add_executable(dcv_bench_visibility visibility_bench.cpp)
target_link_libraries(dcv_bench_visibility PRIVATE dcv::engine CGAL::CGAL benchmark::benchmark_main)
dcv_target_warnings(dcv_bench_visibility)
add_executable(dcv_bench_quadrature quadrature_bench.cpp)
target_link_libraries(dcv_bench_quadrature PRIVATE dcv::engine benchmark::benchmark_main)
dcv_target_warnings(dcv_bench_quadrature)
add_executable(dcv_bench_explored_set explored_set_bench.cpp)
target_link_libraries(dcv_bench_explored_set PRIVATE dcv::engine benchmark::benchmark_main)
dcv_target_warnings(dcv_bench_explored_set)
