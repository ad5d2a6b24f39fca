# GUI tests (label gui): the main window under Xvfb. Qt's offscreen platform
# has no QOpenGLWidget, so every test command runs through xvfb-run (the
# CROSSCOMPILING_EMULATOR is used for discovery and for the test commands).
# Qt's runtime directory one for all of them, in this build tree: without
# XDG_RUNTIME_DIR Qt makes TMPDIR/runtime-USER and keeps it for the next
# program (as it keeps /tmp/runtime-USER), which the leak check would report.
set(xdg_runtime ${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime)
file(MAKE_DIRECTORY ${xdg_runtime})
file(CHMOD ${xdg_runtime} DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
indentlab_isolate_test_tmp(XDG_RUNTIME_DIR=set:${xdg_runtime}) # cmake/TestTmp.cmake
# The plots' tick algorithm, the hand-off, frame buffers (no display needed).
add_executable(test_plot_ticks test_plot_ticks.cpp test_plot_markers.cpp test_speed_readout.cpp test_drawn_text.cpp
                               test_worker_hand_off.cpp test_frame_buffer.cpp test_frame_stock.cpp)
target_link_libraries(test_plot_ticks PRIVATE IndentLab::gui GTest::gtest_main)
indentlab_set_warnings(test_plot_ticks)
gtest_discover_tests(test_plot_ticks PROPERTIES LABELS quick DISCOVERY_TIMEOUT 60)

find_program(INDENTLAB_XVFB_RUN xvfb-run)
if(NOT INDENTLAB_XVFB_RUN)
  message(WARNING "xvfb-run not found: the GUI tests are not registered")
  return()
endif()
set(_xvfb ${INDENTLAB_XVFB_RUN} -a -s "-screen 0 1600x1200x24")

# indentlab_add_gui_test(<name> <sources...> [LABELS <labels>] [TIMEOUT <s>]
#     [PASSIVE_OMP] [EGL_VIEW] [BATCH] [SWEEP] [LIBS <libs>] [DEFINES <defs>]
#     [SCREEN <Xvfb screen>] [ENV <VAR=value>]): a GUI test program run through
# xvfb-run (one at a time: RESOURCE_LOCK xvfb), its GoogleTest cases
# registered with the labels (default gui) and the timeout (default 120 s).
# PASSIVE_OMP: OMP_WAIT_POLICY=passive, as the indentlab executable runs the
# solver; EGL_VIEW: the field view on surfaceless EGL where it works, as the
# application draws it; BATCH, SWEEP: INDENTLAB_BATCH_EXE, INDENTLAB_SWEEP_EXE
# defined and built first; SCREEN: the Xvfb screen instead of 1600x1200x24;
# ENV: one variable set in the test's environment (not with PASSIVE_OMP).
# tests/ is on the include path (the helpers of tests/support/). Every
# program's main is gui_test_main.cpp: a QApplication set up as the
# application's, the settings in a scratch directory of the program's own.
add_library(indentlab_gui_test_main OBJECT gui_test_main.cpp)
target_link_libraries(indentlab_gui_test_main PRIVATE IndentLab::gui GTest::gtest)
target_include_directories(indentlab_gui_test_main PRIVATE ${PROJECT_SOURCE_DIR}/tests)
indentlab_set_warnings(indentlab_gui_test_main)
function(indentlab_add_gui_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "PASSIVE_OMP;EGL_VIEW;BATCH;SWEEP"
                        "TIMEOUT;SCREEN;ENV" "LABELS;LIBS;DEFINES")
  if(NOT arg_LABELS)
    set(arg_LABELS gui)
  endif()
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 120)
  endif()
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE indentlab_gui_test_main IndentLab::gui GTest::gtest ${arg_LIBS})
  set(defines ${arg_DEFINES})
  if(arg_BATCH)
    list(PREPEND defines INDENTLAB_BATCH_EXE="$<TARGET_FILE:indentlab-batch>")
    add_dependencies(${name} indentlab-batch)
  endif()
  if(arg_SWEEP)
    list(PREPEND defines INDENTLAB_SWEEP_EXE="$<TARGET_FILE:indentlab-sweep>")
    add_dependencies(${name} indentlab-sweep)
  endif()
  if(defines)
    target_compile_definitions(${name} PRIVATE ${defines})
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  indentlab_set_warnings(${name})
  if(arg_SCREEN)
    set_target_properties(${name} PROPERTIES CROSSCOMPILING_EMULATOR "${INDENTLAB_XVFB_RUN};-a;-s;${arg_SCREEN}")
  else()
    set_target_properties(${name} PROPERTIES CROSSCOMPILING_EMULATOR "${_xvfb}")
  endif()
  # One LABELS pair per label: gtest_discover_tests splits a "gui;render" value
  # into words and reads "render" as a property name, which shifts every
  # property after it (the tests lost their second label, timeout and lock).
  set(properties RESOURCE_LOCK xvfb TIMEOUT ${arg_TIMEOUT})
  foreach(label IN LISTS arg_LABELS)
    list(APPEND properties LABELS ${label})
  endforeach()
  if(arg_PASSIVE_OMP AND arg_ENV)
    message(FATAL_ERROR "indentlab_add_gui_test(${name}): ENV and PASSIVE_OMP together")
  endif()
  if(arg_PASSIVE_OMP)
    list(APPEND properties ENVIRONMENT OMP_WAIT_POLICY=passive)
  endif()
  if(arg_ENV)
    list(APPEND properties ENVIRONMENT ${arg_ENV})
  endif()
  gtest_discover_tests(${name} PROPERTIES ${properties} DISCOVERY_TIMEOUT 60)
  if(arg_EGL_VIEW)
    indentlab_use_egl_view(${name})
  endif()
endfunction()

indentlab_add_gui_test(test_gui test_gui.cpp BATCH PASSIVE_OMP EGL_VIEW)
indentlab_add_gui_test(test_teach test_teach.cpp PASSIVE_OMP EGL_VIEW)
# The Regime tab: its sweeps against indentlab-sweep.
indentlab_add_gui_test(test_regime test_regime.cpp SWEEP PASSIVE_OMP EGL_VIEW)
# The GUI of an impact: panel, separation status, p/P plots, gauge.
indentlab_add_gui_test(test_impact_gui test_impact_gui.cpp BATCH LABELS gui render TIMEOUT 180 PASSIVE_OMP EGL_VIEW)
# The GUI of an axisymmetric run: geometry switch, hoop
# stress, revolved 3-D view, Hertz and Sneddon overlays.
indentlab_add_gui_test(test_axisym_gui test_axisym_gui.cpp BATCH LABELS gui render PASSIVE_OMP
                       EGL_VIEW)
# The plots' background cache: the cached picture is the
# picture drawn directly, rebuilt when a range, style or size changes; a
# curve stroked without its points beyond the clip is the whole curve's stroke.
indentlab_add_gui_test(test_plot_cache test_plot_cache.cpp test_polyline_clip.cpp test_plot_trail.cpp)
# The plots' dense curves thinned to their device pixel columns: the thinning
# against a brute-force cut, and the presets' own curves against Qt's stroke
# of every point (the same picture on the default grid, bounded differences
# and the same column extents on the 4x finer one).
indentlab_add_gui_test(test_polyline_thin test_polyline_thin.cpp)
indentlab_add_gui_test(test_thinned_plots test_thinned_plots.cpp LABELS gui slow TIMEOUT 600)
# The field view's lines without the inner vertices of their flat runs: the
# same stroke as the whole lines, pixel for pixel.
indentlab_add_gui_test(test_section_polyline test_section_polyline.cpp)
indentlab_add_gui_test(test_straightened test_straightened.cpp)
# The painted field on a HiDPI screen (device pixel ratio 2): resampled at
# the device pixels, against the same view at ratio 1 and twice the size.
indentlab_add_gui_test(test_field_view_hidpi test_field_view_hidpi.cpp ENV QT_SCALE_FACTOR=2)
# The GUI under faults of the machine: full and read-only places, .partial files.
indentlab_add_gui_test(test_gui_faults test_gui_faults.cpp PASSIVE_OMP EGL_VIEW)
# What the window shows: one field state, the plots' ranges, zoom
# and pan, the colour range's clipping, the status readouts, receivers; the
# worker's passes and frames; the window's background threads.
indentlab_add_gui_test(test_view test_field_state.cpp test_plot_view.cpp test_worker_passes.cpp
                       test_window_background.cpp test_colour_clip.cpp test_small_items.cpp PASSIVE_OMP EGL_VIEW)
# The headless screenshot path of the executable (--screenshot).
add_test(NAME gui.ScreenshotOption
  COMMAND ${_xvfb} $<TARGET_FILE:indentlab> --preset fig3 --screenshot
          ${CMAKE_CURRENT_BINARY_DIR}/screenshot_test.png --steps 40 --size 1200x800)
set_tests_properties(gui.ScreenshotOption PROPERTIES LABELS gui RESOURCE_LOCK xvfb TIMEOUT 120)
# Bad input is refused before any window opens: exit code 2, the key named.
add_test(NAME gui.BadInputExitsTwo
  COMMAND sh -c "$<TARGET_FILE:indentlab> --set grid.dx=5 2>&1 | grep -q grid.dx && { $<TARGET_FILE:indentlab> --set grid.dx=5 2>/dev/null; test $? -eq 2; }")
set_tests_properties(gui.BadInputExitsTwo PROPERTIES LABELS gui)
# --sweep of something that is no sweep: exit 2 naming --sweep, before any window.
add_test(NAME gui.BadSweepExitsTwo
  COMMAND sh -c "$<TARGET_FILE:indentlab> --sweep /nonexistent/sweep 2>&1 | grep -q -- '--sweep.*nonexistent/sweep' && { $<TARGET_FILE:indentlab> --sweep /nonexistent/sweep 2>/dev/null; test $? -eq 2; }")
set_tests_properties(gui.BadSweepExitsTwo PROPERTIES LABELS gui)
# The visualiser ended by SIGTERM or SIGINT mid-run: its temporary run file
# removed, exit 128 + the signal.
indentlab_add_gui_test(test_quit_signals test_quit_signals.cpp DEFINES INDENTLAB_GUI_EXE="$<TARGET_FILE:indentlab>"
                       PASSIVE_OMP)
add_dependencies(test_quit_signals indentlab)

# Layouts that hold: the window at three sizes and in presenter mode, every
# drawn text checked for overlap and clipping. Its own screen of 1920 x 1080
# (presenter mode is full screen at that size).
indentlab_add_gui_test(test_layout test_layout.cpp SWEEP DEFINES INDENTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                       SCREEN "-screen 0 1920x1080x24" TIMEOUT 300 PASSIVE_OMP EGL_VIEW)

# The window's keys (a field being edited takes Space and the arrows) and
# the PNG export at a size asked.
find_package(Qt6 REQUIRED COMPONENTS Test)
indentlab_add_gui_test(test_window_keys test_window_keys.cpp LIBS Qt6::Test PASSIVE_OMP EGL_VIEW)

# The field view's EGL context against its GLX one: the
# same picture within the render tests' thresholds.
indentlab_add_gui_test(test_field_view_gl test_field_view_gl.cpp LABELS gui render EGL_VIEW)

# Benchmark (not a test): solver throughput with the GUI attached against
# run_scene headless, and the redraw rate at the default grid.
if(INDENTLAB_BUILD_BENCHMARKS)
  add_executable(bench_gui bench_gui.cpp)
  target_link_libraries(bench_gui PRIVATE IndentLab::gui)
  indentlab_use_egl_view(bench_gui)
  target_compile_definitions(bench_gui PRIVATE INDENTLAB_BATCH_EXE="$<TARGET_FILE:indentlab-batch>")
  add_dependencies(bench_gui indentlab-batch)
  indentlab_set_warnings(bench_gui)
endif()

# The parameter panel with physical units: SI values beside the fields and
# values with units, against conversions worked by hand.
indentlab_add_gui_test(test_scene_panel_units test_scene_panel_units.cpp PASSIVE_OMP EGL_VIEW)

# The Scene panel's sliding speed: set, cleared, and refused with the scene's range.
indentlab_add_gui_test(test_scene_panel_slide test_scene_panel_slide.cpp LABELS gui quick TIMEOUT 60)

# Friction in the GUI: the contact bar by node state, the surface shear plot
# and their replay, against indentlab-batch's run file of the same scene.
indentlab_add_gui_test(test_friction_gui test_friction_gui.cpp BATCH LABELS gui render TIMEOUT 180 PASSIVE_OMP
                       EGL_VIEW)

# The field view of a sliding punch: the painted Mach lines against asin(c/U).
indentlab_add_gui_test(test_slide_view test_slide_view.cpp)
