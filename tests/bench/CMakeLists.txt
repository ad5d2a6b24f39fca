# Benchmarks: executables that print figures; not part of ctest's pass/fail.
include(CheckCCompilerFlag)
check_c_compiler_flag(-march=native INDENTLAB_HAVE_MARCH_NATIVE)

# The plain C reference loop: built for this machine (-march=native), as a
# user would build a hand-written loop; the benchmark is not installed.
add_library(bench_plain_stencil STATIC plain_stencil.c)
target_compile_options(bench_plain_stencil PRIVATE -O3 -Wall -Wextra
  $<$<BOOL:${INDENTLAB_HAVE_MARCH_NATIVE}>:-march=native>)
if(INDENTLAB_WERROR)
  target_compile_options(bench_plain_stencil PRIVATE -Werror)
endif()
if(OpenMP_CXX_FOUND)
  find_package(OpenMP COMPONENTS C)
  if(OpenMP_C_FOUND)
    target_link_libraries(bench_plain_stencil PUBLIC OpenMP::OpenMP_C)
  endif()
endif()

add_executable(bench_throughput bench_throughput.cpp)
target_link_libraries(bench_throughput PRIVATE IndentLab::solver bench_plain_stencil)
target_compile_options(bench_throughput PRIVATE -O3)
indentlab_set_warnings(bench_throughput)

add_executable(bench_accuracy bench_accuracy.cpp)
target_link_libraries(bench_accuracy PRIVATE IndentLab::solver)
indentlab_set_warnings(bench_accuracy)

add_executable(bench_axisym bench_axisym.cpp)
target_link_libraries(bench_axisym PRIVATE IndentLab::solver)
indentlab_set_warnings(bench_axisym)
