# Reliability tests (issue 6): bad inputs through the real batch runner,
# numerical stress, long runs, crash and interrupt safety of the run file.
indentlab_add_test(test_bad_inputs quick test_bad_inputs.cpp)
add_dependencies(test_bad_inputs indentlab-batch)
indentlab_add_test(test_stress quick test_stress.cpp)
indentlab_add_test(test_crash_safety quick test_crash_safety.cpp)
add_dependencies(test_crash_safety indentlab-batch)
indentlab_add_test(test_signals slow test_signals.cpp)
add_dependencies(test_signals indentlab-batch)
indentlab_add_test(test_long_run slow test_long_run.cpp)
