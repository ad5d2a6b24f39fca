# The Python module against the programs (pytest, label quick): one ctest per
# file, the module from the build tree, /usr/bin/python3 (Python_EXECUTABLE).
indentlab_isolate_test_tmp() # cmake/TestTmp.cmake
set(python_test_env
  "PYTHONPATH=${INDENTLAB_PYTHON_BUILD_DIR}"
  "INDENTLAB_BATCH_EXE=$<TARGET_FILE:indentlab-batch>"
  "INDENTLAB_SWEEP_EXE=$<TARGET_FILE:indentlab-sweep>"
  "OMP_NUM_THREADS=2")
foreach(part scene run run_memory friction_sliding sweep threads interrupt analytic)
  add_test(NAME python.${part}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${part}.py)
  set_tests_properties(python.${part} PROPERTIES LABELS quick TIMEOUT 300 ENVIRONMENT "${python_test_env}")
endforeach()

# The example notebooks, executed as Jupyter executes them (nbconvert with
# the python3 kernel, Debian's ipykernel); any error fails the test.
foreach(notebook lecturer_first_lecture student_regime_map)
  add_test(NAME examples.${notebook}
           COMMAND ${Python_EXECUTABLE} -m nbconvert --to notebook --execute
                   --ExecutePreprocessor.kernel_name=python3 --ExecutePreprocessor.timeout=300
                   --output-dir ${CMAKE_CURRENT_BINARY_DIR}/notebooks
                   ${PROJECT_SOURCE_DIR}/examples/${notebook}.ipynb)
  set_tests_properties(examples.${notebook} PROPERTIES LABELS "slow;notebook"
                       ENVIRONMENT "${python_test_env};PYDEVD_DISABLE_FILE_VALIDATION=1")
endforeach()
