# app/: thin executables. They parse and start; no physics, no drawing.
add_executable(indentlab-batch batch_main.cpp)
if(INDENTLAB_HAVE_RENDER)
  # Frame export (--frames, issue 4): the GL shims, libOSMesa ahead of libGL,
  # -rdynamic, and INDENTLAB_HAVE_RENDER. Must come before other links.
  indentlab_use_offscreen(indentlab-batch)
endif()
target_link_libraries(indentlab-batch PRIVATE IndentLab::solver)
indentlab_set_warnings(indentlab-batch)
install(TARGETS indentlab-batch RUNTIME DESTINATION bin)

if(INDENTLAB_HAVE_GUI)
  # The visualiser (issue 3): Qt6 widgets and the VTK field view.
  add_executable(indentlab gui_main.cpp)
  target_link_libraries(indentlab PRIVATE IndentLab::gui)
  indentlab_set_warnings(indentlab)
  install(TARGETS indentlab RUNTIME DESTINATION bin)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/indentlab.desktop DESTINATION share/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/indentlab.svg
          DESTINATION share/icons/hicolor/scalable/apps)
endif()

# Parameter sweeps (issue 9): local pool, --resume, Slurm job arrays.
add_executable(indentlab-sweep sweep_main.cpp)
if(INDENTLAB_HAVE_RENDER)
  # The regime map (SVG, and PNG through the offscreen renderer).
  indentlab_use_offscreen(indentlab-sweep)
endif()
target_link_libraries(indentlab-sweep PRIVATE IndentLab::solver)
indentlab_set_warnings(indentlab-sweep)
install(TARGETS indentlab-sweep RUNTIME DESTINATION bin)
