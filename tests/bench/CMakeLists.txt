# Benchmarks (Google Benchmark): built with the tests, run by hand, never timed in a test.
foreach(bench bench_coupling bench_deformation bench_flow bench_unsteady bench_viscous)
  add_executable(${bench} ${bench}.cpp)
  target_link_libraries(${bench} PRIVATE gustwb_test_support benchmark::benchmark
                                         benchmark::benchmark_main)
  add_dependencies(${bench} ${plugin_targets})
endforeach()
