# Google Benchmark micro-benchmarks of the growth phases. `sylva bench grow` is the user-facing figure;
# these isolate one phase on one tree. CTest only runs them briefly, to keep them building and working.
find_package(benchmark REQUIRED)
add_executable(growth_benchmarks growth_benchmarks.cpp)
target_link_libraries(growth_benchmarks PRIVATE sylva_growth benchmark::benchmark)
add_test(NAME bench.growth_smoke COMMAND growth_benchmarks --benchmark_min_time=0.01)
set_tests_properties(bench.growth_smoke PROPERTIES LABELS no-sanitizer)
