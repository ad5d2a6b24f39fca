# app/: thin executables. They parse and start; no physics, no drawing.
add_executable(indentlab-batch batch_main.cpp)
target_link_libraries(indentlab-batch PRIVATE IndentLab::solver)
indentlab_set_warnings(indentlab-batch)
install(TARGETS indentlab-batch RUNTIME DESTINATION bin)
