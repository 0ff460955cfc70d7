# Google Benchmark programs for the hot paths (see docs/performance.md).
# Each: add_executable(dcv_bench_<topic> <topic>_bench.cpp) linked to benchmark::benchmark_main.
