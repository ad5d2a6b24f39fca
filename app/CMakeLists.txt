# app/: thin executables. They parse and start; no physics, no drawing.
# indentlab_use_render_plugin(<exe>): <exe> draws through the renderer plugin,
# opened with dlopen only when something is drawn (render_loader.hpp): until
# then no VTK, Mesa/LLVM or ICU is mapped. The plugin links no solver of its
# own: the executable holds the whole solver archive and exports it
# (-rdynamic), whatever part of it the plugin uses.
function(indentlab_use_render_plugin target)
  target_link_libraries(${target} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,indentlab_solver>")
  target_sources(${target} PRIVATE render_loader.cpp)
  target_include_directories(${target} PRIVATE
    $<TARGET_PROPERTY:indentlab_render,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(${target} PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(${target} PRIVATE INDENTLAB_HAVE_RENDER
    INDENTLAB_RENDER_PLUGIN_PATH="${INDENTLAB_RENDER_PLUGIN_RELPATH}")
  set_target_properties(${target} PROPERTIES ENABLE_EXPORTS ON)
  add_dependencies(${target} indentlab_render_plugin)
endfunction()

# scene_args.cpp: the command line the batch runner and the visualiser share
# (the scene, --preset, --set; scene_args.hpp), and the option reader all
# three programs use, compiled into each.
add_executable(indentlab-batch batch_main.cpp batch/args.cpp batch/prepare.cpp batch/run.cpp
               batch/signals.cpp scene_args.cpp)
if(INDENTLAB_HAVE_RENDER)
  # Frames, films and paper figures.
  target_sources(indentlab-batch PRIVATE batch/budget.cpp batch/paper_figure.cpp)
  indentlab_use_render_plugin(indentlab-batch)
else()
  target_link_libraries(indentlab-batch PRIVATE IndentLab::solver)
endif()
target_include_directories(indentlab-batch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
indentlab_set_warnings(indentlab-batch)
install(TARGETS indentlab-batch RUNTIME DESTINATION bin)

if(INDENTLAB_HAVE_GUI)
  # The visualiser: Qt6 widgets and the VTK field view.
  add_executable(indentlab gui_main.cpp scene_args.cpp)
  target_link_libraries(indentlab PRIVATE IndentLab::gui)
  indentlab_use_egl_view(indentlab) # the field view may draw on surfaceless EGL
  indentlab_set_warnings(indentlab)
  install(TARGETS indentlab RUNTIME DESTINATION bin)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/indentlab.desktop DESTINATION share/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/indentlab.svg
          DESTINATION share/icons/hicolor/scalable/apps)
endif()

# Parameter sweeps: local pool, --resume, Slurm job arrays.
add_executable(indentlab-sweep sweep_main.cpp scene_args.cpp)
if(INDENTLAB_HAVE_RENDER)
  # The regime map (SVG, and PNG through the offscreen renderer), drawn at
  # the end of a complete sweep: the cases run without VTK in the process.
  indentlab_use_render_plugin(indentlab-sweep)
else()
  target_link_libraries(indentlab-sweep PRIVATE IndentLab::solver)
endif()
indentlab_set_warnings(indentlab-sweep)
install(TARGETS indentlab-sweep RUNTIME DESTINATION bin)

# The Python module indentlab (docs/python.md).
if(INDENTLAB_BUILD_PYTHON)
  add_subdirectory(python)
endif()
