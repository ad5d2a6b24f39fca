# Fuzzing of the scene reader and validator.
#   fuzz_replay  - the fuzz entry point with a plain main, replaying the seed
#                  corpus (resources/scenes) and the regression inputs in
#                  corpus/ once; any compiler; ctest label quick.
#   fuzz_scene   - the libFuzzer binary; clang only (scripts/fuzz.sh builds it
#                  with -fsanitize=fuzzer,address,undefined and runs it).
indentlab_isolate_test_tmp() # cmake/TestTmp.cmake
add_executable(fuzz_replay fuzz_scene.cpp replay_main.cpp)
target_link_libraries(fuzz_replay PRIVATE IndentLab::solver)
indentlab_set_warnings(fuzz_replay)
add_test(NAME fuzz.replay_corpus
         COMMAND fuzz_replay ${PROJECT_SOURCE_DIR}/resources/scenes ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties(fuzz.replay_corpus PROPERTIES LABELS quick TIMEOUT 120)

if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_scene fuzz_scene.cpp)
  target_link_libraries(fuzz_scene PRIVATE IndentLab::solver)
  target_compile_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
  indentlab_set_warnings(fuzz_scene)
endif()

# The dictionary keeps up with the schema (quick).
indentlab_add_test(test_fuzz_dictionary quick test_dictionary.cpp)
target_compile_definitions(test_fuzz_dictionary PRIVATE INDENTLAB_FUZZ_DICT="${CMAKE_CURRENT_SOURCE_DIR}/scene.dict")
