# ui/: what draws. render/ is the VTK scene of the half-space (no Qt), shared
# by the GUI and the headless exporter; qt/ holds the Qt6 widgets on top.
find_package(VTK 9.1 QUIET COMPONENTS
  CommonCore CommonDataModel CommonColor FiltersCore FiltersGeneral FiltersSources
  ImagingCore IOImage RenderingCore RenderingOpenGL2 RenderingAnnotation
  RenderingContextOpenGL2 RenderingFreeType InteractionStyle ChartsCore ViewsContext2D)
if(NOT VTK_FOUND)
  message(WARNING "VTK not found: building without the renderer and the GUI")
  return()
endif()
set(INDENTLAB_HAVE_RENDER ON PARENT_SCOPE)
add_subdirectory(render)
find_package(Qt6 6.4 QUIET COMPONENTS Core Gui Widgets OpenGL)
if(Qt6_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/qt/CMakeLists.txt)
  set(INDENTLAB_HAVE_GUI ON PARENT_SCOPE)
  add_subdirectory(qt)
else()
  message(WARNING "Qt6 not found: building without the GUI")
endif()
