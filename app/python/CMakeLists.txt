# The Python module indentlab (docs/python.md): the extension indentlab._core
# over the solver library, and the package's pure-Python part beside it. The
# build tree holds the package as it is installed, in
# ${INDENTLAB_PYTHON_BUILD_DIR}/indentlab: PYTHONPATH=build/python imports it.
set(INDENTLAB_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
# Where `cmake --install` puts the package, relative to the prefix (or
# absolute): Debian's system Python reads /usr/lib/python3/dist-packages.
set(INDENTLAB_PYTHON_SITEDIR "lib/python3/dist-packages" CACHE STRING
    "Directory (relative to the install prefix, or absolute) the package indentlab is installed in")

pybind11_add_module(indentlab_python MODULE
  analytic.cpp gil.cpp module.cpp run.cpp scene.cpp simulation.cpp sweep.cpp)
set_target_properties(indentlab_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${INDENTLAB_PYTHON_BUILD_DIR}/indentlab)
target_link_libraries(indentlab_python PRIVATE IndentLab::solver)
# Only PyInit__core is the module's interface: the solver's symbols stay inside.
target_link_options(indentlab_python PRIVATE -Wl,--exclude-libs,ALL)
indentlab_set_warnings(indentlab_python)

set(indentlab_python_files
  indentlab/__init__.py indentlab/_errors.py indentlab/_results.py indentlab/_sweep.py
  indentlab/analytic.py indentlab/analytic.pyi indentlab/_core.pyi indentlab/py.typed)
set(copied)
foreach(file IN LISTS indentlab_python_files)
  add_custom_command(OUTPUT ${INDENTLAB_PYTHON_BUILD_DIR}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${file} ${INDENTLAB_PYTHON_BUILD_DIR}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  list(APPEND copied ${INDENTLAB_PYTHON_BUILD_DIR}/${file})
endforeach()
add_custom_target(indentlab_python_files ALL DEPENDS ${copied})
add_dependencies(indentlab_python indentlab_python_files)

install(TARGETS indentlab_python LIBRARY DESTINATION ${INDENTLAB_PYTHON_SITEDIR}/indentlab)
list(TRANSFORM indentlab_python_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
install(FILES ${indentlab_python_files} DESTINATION ${INDENTLAB_PYTHON_SITEDIR}/indentlab)
