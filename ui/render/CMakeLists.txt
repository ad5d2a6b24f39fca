# ui/render/: the VTK scene of the half-space (no Qt), shared by the GUI's
# field view and the headless frame exporter (docs/method.md section 5), and the
# offscreen renderer (OSMesa / EGL).
find_path(INDENTLAB_OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(INDENTLAB_OSMESA_LIBRARY NAMES OSMesa)
find_path(INDENTLAB_EGL_INCLUDE_DIR EGL/egl.h)
find_library(INDENTLAB_EGL_LIBRARY NAMES EGL)

add_library(indentlab_render STATIC
  src/field_scene.cpp
  src/revolved_scene.cpp
  src/colour_maps.cpp
  src/colour_legend.cpp
  src/field_style.cpp
  src/resample_rows.cpp
  src/resample_rows.hpp
  src/contact_bar.cpp
  src/mach_lines.cpp
  src/follow_view.cpp
  src/mach_overlay.cpp
  src/mach_overlay.hpp
  src/axisym_reference.cpp
  src/surface_plots.cpp
  src/offscreen.cpp
  src/offscreen_osmesa.cpp
  src/offscreen_egl.cpp
  src/image_compare.cpp
  src/frame_export.cpp
  src/child_process.cpp
  src/child_process.hpp
  src/ticks.cpp
  src/chart.cpp
  src/chart_svg.cpp
  src/chart_png.cpp
  src/paper_figure.cpp
  src/paper_figure_defs.cpp
  src/paper_figure_defs.hpp
  src/regime_map.cpp)
add_library(IndentLab::render ALIAS indentlab_render)
# The resampling's vector rows repeat the portable path's operations: no FMA
# contraction, so that every version gives the same bytes.
set_source_files_properties(src/resample_rows.cpp src/field_style.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_include_directories(indentlab_render PUBLIC include PRIVATE src)
target_link_libraries(indentlab_render PUBLIC IndentLab::solver PRIVATE ${VTK_LIBRARIES} ${CMAKE_DL_LIBS})
if(INDENTLAB_OSMESA_LIBRARY AND INDENTLAB_OSMESA_INCLUDE_DIR)
  target_compile_definitions(indentlab_render PRIVATE INDENTLAB_HAVE_OSMESA)
  target_include_directories(indentlab_render SYSTEM PRIVATE ${INDENTLAB_OSMESA_INCLUDE_DIR})
  target_link_libraries(indentlab_render PRIVATE ${INDENTLAB_OSMESA_LIBRARY})
else()
  message(WARNING "OSMesa not found: the offscreen renderer has no osmesa backend")
endif()
if(INDENTLAB_EGL_LIBRARY AND INDENTLAB_EGL_INCLUDE_DIR)
  target_compile_definitions(indentlab_render PRIVATE INDENTLAB_HAVE_EGL)
  target_include_directories(indentlab_render SYSTEM PRIVATE ${INDENTLAB_EGL_INCLUDE_DIR})
  target_link_libraries(indentlab_render PRIVATE ${INDENTLAB_EGL_LIBRARY})
else()
  message(WARNING "EGL not found: the offscreen renderer has no egl backend")
endif()
set_target_properties(indentlab_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
indentlab_set_warnings(indentlab_render)
# Without autoinit, vtkRenderWindow::New() and the font/annotation factories
# return null (or crash).
vtk_module_autoinit(TARGETS indentlab_render MODULES ${VTK_LIBRARIES})

# The GL symbol shims of the offscreen renderer: compiled into the
# executable that renders offscreen (the GUI links the EGL-only build
# below), exported with -rdynamic, and libOSMesa put ahead of libGL in the
# lookup order.
add_library(indentlab_gl_shims OBJECT src/gl_shims.cpp)
target_include_directories(indentlab_gl_shims SYSTEM PRIVATE
  ${INDENTLAB_OSMESA_INCLUDE_DIR} ${INDENTLAB_EGL_INCLUDE_DIR})
if(INDENTLAB_OSMESA_LIBRARY)
  target_compile_definitions(indentlab_gl_shims PRIVATE INDENTLAB_HAVE_OSMESA)
endif()
if(INDENTLAB_EGL_LIBRARY)
  target_compile_definitions(indentlab_gl_shims PRIVATE INDENTLAB_HAVE_EGL)
endif()
indentlab_set_warnings(indentlab_gl_shims)

# The same shims for the GUI: its field view renders on a
# surfaceless EGL context where asked or where GLX fails (FieldView::init_egl),
# and the painter fallback draws its revolved 3-D view through OSMesa
#. The shims answer from OSMesa or EGL only while such a
# context is current; otherwise (the GUI's GLX path, Qt) the real GLX
# answers. Only the shims' symbols are exported, not the whole executable's.
add_library(indentlab_gl_shims_egl OBJECT src/gl_shims.cpp)
target_include_directories(indentlab_gl_shims_egl SYSTEM PRIVATE
  ${INDENTLAB_OSMESA_INCLUDE_DIR} ${INDENTLAB_EGL_INCLUDE_DIR})
if(INDENTLAB_OSMESA_LIBRARY)
  target_compile_definitions(indentlab_gl_shims_egl PRIVATE INDENTLAB_HAVE_OSMESA)
endif()
if(INDENTLAB_EGL_LIBRARY)
  target_compile_definitions(indentlab_gl_shims_egl PRIVATE INDENTLAB_HAVE_EGL)
endif()
indentlab_set_warnings(indentlab_gl_shims_egl)

# indentlab_use_egl_view(<exe>): the GUI executable <exe> draws its field view
# on surfaceless EGL where GLX fails or INDENTLAB_FIELD_GL=egl asks.
function(indentlab_use_egl_view target)
  if(NOT INDENTLAB_EGL_LIBRARY)
    return()
  endif()
  target_sources(${target} PRIVATE $<TARGET_OBJECTS:indentlab_gl_shims_egl>)
  target_link_libraries(${target} PRIVATE ${INDENTLAB_OSMESA_LIBRARY} ${INDENTLAB_EGL_LIBRARY} ${CMAKE_DL_LIBS})
  target_link_options(${target} PRIVATE "LINKER:--export-dynamic-symbol=glXGetProcAddressARB"
    "LINKER:--export-dynamic-symbol=glxewInit" "LINKER:--export-dynamic-symbol=indentlab_gl_shims_installed"
    "LINKER:--export-dynamic-symbol=indentlab_gl_shims_osmesa")
endfunction()

# indentlab_use_offscreen(<exe>): make <exe> able to render offscreen. Call it
# BEFORE any other target_link_libraries of <exe> that pulls in VTK, so that
# libOSMesa comes ahead of libGL in the executable's DT_NEEDED list (else the
# OSMesa frames are silently blank).
function(indentlab_use_offscreen target)
  target_sources(${target} PRIVATE $<TARGET_OBJECTS:indentlab_gl_shims>)
  target_link_libraries(${target} PRIVATE
    -Wl,--push-state,--no-as-needed ${INDENTLAB_OSMESA_LIBRARY} ${INDENTLAB_EGL_LIBRARY} -Wl,--pop-state
    IndentLab::render ${CMAKE_DL_LIBS})
  set_target_properties(${target} PROPERTIES ENABLE_EXPORTS ON)
  target_compile_definitions(${target} PRIVATE INDENTLAB_HAVE_RENDER)
endfunction()

# libindentlab-render.so: indentlab-batch's renderer, opened with dlopen only
# for --frames, --video and --paper-figure (render_plugin.hpp), so that a run
# without them maps none of VTK, Mesa/LLVM and ICU (docs/engineering/reliability.md,
# "Memory caps"). The GL shims are in it (the batch runner no longer links
# them) and libOSMesa is first in its DT_NEEDED list; indentlab-batch opens
# it RTLD_GLOBAL so that libOSMesa answers the GL calls ahead of libGL. It
# holds no solver: its solver symbols are the executable's (which links the
# whole solver archive and exports it with -rdynamic), so there is one copy
# of the solver, its statics and its exception types in the process. Built
# into <build>/lib/indentlab and installed into <prefix>/lib/indentlab: the
# same path relative to indentlab-batch (bin/ and app/) in both.
set(INDENTLAB_RENDER_PLUGIN_RELPATH "../lib/indentlab/libindentlab-render.so" CACHE INTERNAL
    "the renderer plugin's path relative to indentlab-batch's directory")
add_library(indentlab_render_plugin MODULE src/render_plugin.cpp $<TARGET_OBJECTS:indentlab_gl_shims>)
target_include_directories(indentlab_render_plugin PRIVATE
  include $<TARGET_PROPERTY:indentlab_solver,INTERFACE_INCLUDE_DIRECTORIES>)
# The render archive by its file, not the target: the target would bring the
# solver archive along, and with it a second copy of the solver's objects.
add_dependencies(indentlab_render_plugin indentlab_render)
target_link_libraries(indentlab_render_plugin PRIVATE
  -Wl,--push-state,--no-as-needed ${INDENTLAB_OSMESA_LIBRARY} ${INDENTLAB_EGL_LIBRARY} -Wl,--pop-state
  $<TARGET_FILE:indentlab_render> ${VTK_LIBRARIES} nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
set_target_properties(indentlab_render_plugin PROPERTIES
  OUTPUT_NAME indentlab-render PREFIX lib
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/indentlab)
indentlab_set_warnings(indentlab_render_plugin)
install(TARGETS indentlab_render_plugin LIBRARY DESTINATION lib/indentlab)
