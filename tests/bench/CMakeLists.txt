# Benchmarks: executables that print figures; not part of ctest's pass/fail.
add_executable(bench_throughput bench_throughput.cpp)
target_link_libraries(bench_throughput PRIVATE IndentLab::solver)
target_compile_options(bench_throughput PRIVATE -O3)
indentlab_set_warnings(bench_throughput)

add_executable(bench_accuracy bench_accuracy.cpp)
target_link_libraries(bench_accuracy PRIVATE IndentLab::solver)
indentlab_set_warnings(bench_accuracy)

add_executable(bench_axisym bench_axisym.cpp)
target_link_libraries(bench_axisym PRIVATE IndentLab::solver)
indentlab_set_warnings(bench_axisym)
