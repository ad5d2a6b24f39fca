# Reliability tests: bad inputs through the real batch runner,
# numerical stress, long runs, crash and interrupt safety of the run file.
indentlab_isolate_test_tmp() # cmake/TestTmp.cmake
indentlab_add_test(test_bad_inputs quick test_bad_inputs.cpp)
add_dependencies(test_bad_inputs indentlab-batch)
indentlab_add_test(test_stress quick test_stress.cpp)
indentlab_add_test(test_crash_safety quick test_crash_safety.cpp)
add_dependencies(test_crash_safety indentlab-batch)
indentlab_add_test(test_signals slow test_signals.cpp)
add_dependencies(test_signals indentlab-batch)
indentlab_add_test(test_long_run slow test_long_run.cpp)
# The fault table: faults of the machine around a run. faultfs is
# the LD_PRELOAD shim that fills a directory up without mounting anything.
add_library(faultfs SHARED faultfs.c)
target_link_libraries(faultfs PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(faultfs PROPERTIES C_STANDARD 11)
# gompcount: counts OpenMP parallel regions (scheme.threads = 1 starts none).
add_library(gompcount SHARED gompcount.c)
target_link_libraries(gompcount PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(gompcount PROPERTIES C_STANDARD 11)
foreach(group quick slow)
  set(name test_faults)
  if(group STREQUAL "slow")
    set(name test_faults_midrun)
  endif()
  indentlab_add_test(${name} ${group} test_faults.cpp)
  add_dependencies(${name} indentlab-batch faultfs gompcount)
  target_compile_definitions(${name} PRIVATE INDENTLAB_FAULTFS_LIB="$<TARGET_FILE:faultfs>"
                                             INDENTLAB_GOMPCOUNT_LIB="$<TARGET_FILE:gompcount>")
  if(group STREQUAL "slow")
    target_compile_definitions(${name} PRIVATE INDENTLAB_FAULTS_MIDRUN)
  endif()
  if(INDENTLAB_HAVE_RENDER)
    target_compile_definitions(${name} PRIVATE INDENTLAB_HAVE_RENDER)
  endif()
  if(TARGET indentlab-sweep)
    add_dependencies(${name} indentlab-sweep)
    target_compile_definitions(${name} PRIVATE INDENTLAB_SWEEP_EXE="$<TARGET_FILE:indentlab-sweep>")
  endif()
endforeach()
# The soak: 40 s in the suite; INDENTLAB_SOAK_SECONDS for longer (scripts/soak.sh).
indentlab_add_test(test_soak slow test_soak.cpp)
add_dependencies(test_soak indentlab-batch faultfs)
target_compile_definitions(test_soak PRIVATE INDENTLAB_FAULTFS_LIB="$<TARGET_FILE:faultfs>")
if(TARGET indentlab-sweep)
  add_dependencies(test_soak indentlab-sweep)
  target_compile_definitions(test_soak PRIVATE INDENTLAB_SWEEP_EXE="$<TARGET_FILE:indentlab-sweep>")
endif()
# killwrite: SIGKILL at the N-th write to the run file (test_kill_points).
add_library(killwrite SHARED killwrite.c)
target_include_directories(killwrite SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(killwrite PRIVATE ${CMAKE_DL_LIBS} ${HDF5_C_LIBRARIES})
set_target_properties(killwrite PROPERTIES C_STANDARD 11)
indentlab_add_test(test_kill_points quick test_kill_points.cpp)
add_dependencies(test_kill_points indentlab-batch killwrite)
target_compile_definitions(test_kill_points PRIVATE INDENTLAB_KILLWRITE_LIB="$<TARGET_FILE:killwrite>")
target_link_libraries(test_kill_points PRIVATE ${CMAKE_DL_LIBS})
# The fault table of every other writer: the sweep's folder and
# tables, and with the renderer frames and paper figures.
if(TARGET indentlab-sweep)
  indentlab_add_test(test_faults_writers quick test_faults_writers.cpp)
  add_dependencies(test_faults_writers indentlab-batch indentlab-sweep faultfs)
  target_compile_definitions(test_faults_writers PRIVATE INDENTLAB_FAULTFS_LIB="$<TARGET_FILE:faultfs>"
                                                         INDENTLAB_SWEEP_EXE="$<TARGET_FILE:indentlab-sweep>")
  if(INDENTLAB_HAVE_RENDER)
    target_compile_definitions(test_faults_writers PRIVATE INDENTLAB_HAVE_RENDER)
  endif()
endif()
# scripts/sanitize.sh against stand-ins for cmake, ctest and clang++ (label
# quick): every mode builds TARGETS alone and runs TESTS alone, everything
# without them.
add_test(NAME reliability.SanitizeBuildsTargetsAndRunsTests
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sanitize_options.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(reliability.SanitizeBuildsTargetsAndRunsTests PROPERTIES LABELS quick)
