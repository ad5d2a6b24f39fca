# GUI tests (label gui): the main window under Xvfb. Qt's offscreen platform
# has no QOpenGLWidget, so every test command runs through xvfb-run (the
# CROSSCOMPILING_EMULATOR is used for discovery and for the test commands).
# The plots' tick algorithm (no display needed).
add_executable(test_plot_ticks test_plot_ticks.cpp test_plot_markers.cpp test_speed_readout.cpp test_drawn_text.cpp
                               test_worker_hand_off.cpp)
target_link_libraries(test_plot_ticks PRIVATE IndentLab::gui GTest::gtest_main)
indentlab_set_warnings(test_plot_ticks)
gtest_discover_tests(test_plot_ticks PROPERTIES LABELS quick DISCOVERY_TIMEOUT 60)

find_program(INDENTLAB_XVFB_RUN xvfb-run)
if(NOT INDENTLAB_XVFB_RUN)
  message(WARNING "xvfb-run not found: the GUI tests are not registered")
  return()
endif()
set(_xvfb ${INDENTLAB_XVFB_RUN} -a -s "-screen 0 1600x1200x24")

add_executable(test_gui test_gui.cpp)
target_link_libraries(test_gui PRIVATE IndentLab::gui GTest::gtest)
target_compile_definitions(test_gui PRIVATE INDENTLAB_BATCH_EXE="$<TARGET_FILE:indentlab-batch>")
add_dependencies(test_gui indentlab-batch)
indentlab_set_warnings(test_gui)
set_target_properties(test_gui PROPERTIES CROSSCOMPILING_EMULATOR "${_xvfb}")
# OMP_WAIT_POLICY=passive: as the indentlab executable runs the solver.
gtest_discover_tests(test_gui
  PROPERTIES LABELS gui RESOURCE_LOCK xvfb TIMEOUT 120 ENVIRONMENT OMP_WAIT_POLICY=passive
  DISCOVERY_TIMEOUT 60)

add_executable(test_teach test_teach.cpp)
target_link_libraries(test_teach PRIVATE IndentLab::gui GTest::gtest)
indentlab_set_warnings(test_teach)
set_target_properties(test_teach PROPERTIES CROSSCOMPILING_EMULATOR "${_xvfb}")
gtest_discover_tests(test_teach
  PROPERTIES LABELS gui RESOURCE_LOCK xvfb TIMEOUT 120 ENVIRONMENT OMP_WAIT_POLICY=passive
  DISCOVERY_TIMEOUT 60)

# The Regime tab: its sweeps against indentlab-sweep.
add_executable(test_regime test_regime.cpp)
target_link_libraries(test_regime PRIVATE IndentLab::gui GTest::gtest)
target_compile_definitions(test_regime PRIVATE INDENTLAB_SWEEP_EXE="$<TARGET_FILE:indentlab-sweep>")
add_dependencies(test_regime indentlab-sweep)
indentlab_set_warnings(test_regime)
set_target_properties(test_regime PROPERTIES CROSSCOMPILING_EMULATOR "${_xvfb}")
gtest_discover_tests(test_regime
  PROPERTIES LABELS gui RESOURCE_LOCK xvfb TIMEOUT 120 ENVIRONMENT OMP_WAIT_POLICY=passive
  DISCOVERY_TIMEOUT 60)

# The GUI of an impact: panel, separation status, p/P plots, gauge.
add_executable(test_impact_gui test_impact_gui.cpp)
target_link_libraries(test_impact_gui PRIVATE IndentLab::gui GTest::gtest)
target_compile_definitions(test_impact_gui PRIVATE INDENTLAB_BATCH_EXE="$<TARGET_FILE:indentlab-batch>")
add_dependencies(test_impact_gui indentlab-batch)
indentlab_set_warnings(test_impact_gui)
set_target_properties(test_impact_gui PROPERTIES CROSSCOMPILING_EMULATOR "${_xvfb}")
gtest_discover_tests(test_impact_gui
  PROPERTIES LABELS "gui;render" RESOURCE_LOCK xvfb TIMEOUT 180 ENVIRONMENT OMP_WAIT_POLICY=passive
  DISCOVERY_TIMEOUT 60)

# The GUI of an axisymmetric run: geometry switch, hoop
# stress, revolved 3-D view, Hertz and Sneddon overlays.
add_executable(test_axisym_gui test_axisym_gui.cpp)
target_link_libraries(test_axisym_gui PRIVATE IndentLab::gui GTest::gtest)
target_compile_definitions(test_axisym_gui PRIVATE INDENTLAB_BATCH_EXE="$<TARGET_FILE:indentlab-batch>")
add_dependencies(test_axisym_gui indentlab-batch)
target_include_directories(test_axisym_gui PRIVATE ${PROJECT_SOURCE_DIR}/tests) # support/image_match.hpp
indentlab_set_warnings(test_axisym_gui)
set_target_properties(test_axisym_gui PROPERTIES CROSSCOMPILING_EMULATOR "${_xvfb}")
gtest_discover_tests(test_axisym_gui
  PROPERTIES LABELS "gui;render" RESOURCE_LOCK xvfb TIMEOUT 120 ENVIRONMENT OMP_WAIT_POLICY=passive
  DISCOVERY_TIMEOUT 60)

# The plots' background cache: the cached picture is the
# picture drawn directly, rebuilt when a range, style or size changes.
add_executable(test_plot_cache test_plot_cache.cpp)
target_link_libraries(test_plot_cache PRIVATE IndentLab::gui GTest::gtest)
indentlab_set_warnings(test_plot_cache)
set_target_properties(test_plot_cache PROPERTIES CROSSCOMPILING_EMULATOR "${_xvfb}")
gtest_discover_tests(test_plot_cache
  PROPERTIES LABELS gui RESOURCE_LOCK xvfb TIMEOUT 60 DISCOVERY_TIMEOUT 60)

# The GUI under faults of the machine: full and read-only places, .partial files.
add_executable(test_gui_faults test_gui_faults.cpp)
target_link_libraries(test_gui_faults PRIVATE IndentLab::gui GTest::gtest)
indentlab_set_warnings(test_gui_faults)
set_target_properties(test_gui_faults PROPERTIES CROSSCOMPILING_EMULATOR "${_xvfb}")
gtest_discover_tests(test_gui_faults
  PROPERTIES LABELS gui RESOURCE_LOCK xvfb TIMEOUT 120 ENVIRONMENT OMP_WAIT_POLICY=passive
  DISCOVERY_TIMEOUT 60)

# What the window shows: one field state, the plots' ranges, zoom
# and pan, the colour range's clipping, the status readouts, receivers.
add_executable(test_view test_view_main.cpp test_field_state.cpp test_plot_view.cpp test_worker_passes.cpp
                         test_colour_clip.cpp test_small_items.cpp)
target_link_libraries(test_view PRIVATE IndentLab::gui GTest::gtest)
indentlab_set_warnings(test_view)
set_target_properties(test_view PROPERTIES CROSSCOMPILING_EMULATOR "${_xvfb}")
gtest_discover_tests(test_view
  PROPERTIES LABELS gui RESOURCE_LOCK xvfb TIMEOUT 120 ENVIRONMENT OMP_WAIT_POLICY=passive
  DISCOVERY_TIMEOUT 60)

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

# Layouts that hold: the window at three sizes and in presenter mode, every
# drawn text checked for overlap and clipping. Its own screen of 1920 x 1080
# (presenter mode is full screen at that size).
add_executable(test_layout test_layout.cpp)
target_link_libraries(test_layout PRIVATE IndentLab::gui GTest::gtest)
target_compile_definitions(test_layout PRIVATE INDENTLAB_SWEEP_EXE="$<TARGET_FILE:indentlab-sweep>"
                                               INDENTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_layout indentlab-sweep)
indentlab_set_warnings(test_layout)
set_target_properties(test_layout PROPERTIES CROSSCOMPILING_EMULATOR
                      "${INDENTLAB_XVFB_RUN};-a;-s;-screen 0 1920x1080x24")
gtest_discover_tests(test_layout
  PROPERTIES LABELS gui RESOURCE_LOCK xvfb TIMEOUT 300 ENVIRONMENT OMP_WAIT_POLICY=passive
  DISCOVERY_TIMEOUT 60)

# The window's keys (a field being edited takes Space and the arrows) and
# the PNG export at a size asked.
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(test_window_keys test_window_keys.cpp)
target_link_libraries(test_window_keys PRIVATE IndentLab::gui GTest::gtest Qt6::Test)
indentlab_set_warnings(test_window_keys)
set_target_properties(test_window_keys PROPERTIES CROSSCOMPILING_EMULATOR "${_xvfb}")
gtest_discover_tests(test_window_keys
  PROPERTIES LABELS gui RESOURCE_LOCK xvfb TIMEOUT 120 ENVIRONMENT OMP_WAIT_POLICY=passive
  DISCOVERY_TIMEOUT 60)

# The field view's EGL context against its GLX one: the
# same picture within the render tests' thresholds.
add_executable(test_field_view_gl test_field_view_gl.cpp)
target_link_libraries(test_field_view_gl PRIVATE IndentLab::gui GTest::gtest)
target_include_directories(test_field_view_gl PRIVATE ${PROJECT_SOURCE_DIR}/tests) # support/image_match.hpp
indentlab_set_warnings(test_field_view_gl)
set_target_properties(test_field_view_gl PROPERTIES CROSSCOMPILING_EMULATOR "${_xvfb}")
gtest_discover_tests(test_field_view_gl
  PROPERTIES LABELS "gui;render" RESOURCE_LOCK xvfb TIMEOUT 120 DISCOVERY_TIMEOUT 60)

# The GUI tests draw their field views as the application does: on
# surfaceless EGL where it works.
foreach(t test_gui test_view test_teach test_layout test_window_keys test_regime test_impact_gui test_axisym_gui test_gui_faults test_field_view_gl)
  indentlab_use_egl_view(${t})
endforeach()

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
add_executable(test_scene_panel_units test_scene_panel_units.cpp)
target_link_libraries(test_scene_panel_units PRIVATE IndentLab::gui GTest::gtest)
indentlab_set_warnings(test_scene_panel_units)
indentlab_use_egl_view(test_scene_panel_units)
set_target_properties(test_scene_panel_units PROPERTIES CROSSCOMPILING_EMULATOR "${_xvfb}")
gtest_discover_tests(test_scene_panel_units
  PROPERTIES LABELS gui RESOURCE_LOCK xvfb TIMEOUT 120 ENVIRONMENT OMP_WAIT_POLICY=passive
  DISCOVERY_TIMEOUT 60)

# The Scene panel's sliding speed: set, cleared, and refused with the scene's range.
add_executable(test_scene_panel_slide test_scene_panel_slide.cpp)
target_link_libraries(test_scene_panel_slide PRIVATE IndentLab::gui GTest::gtest)
indentlab_set_warnings(test_scene_panel_slide)
set_target_properties(test_scene_panel_slide PROPERTIES CROSSCOMPILING_EMULATOR "${_xvfb}")
gtest_discover_tests(test_scene_panel_slide
  PROPERTIES LABELS "gui;quick" RESOURCE_LOCK xvfb TIMEOUT 60 DISCOVERY_TIMEOUT 60)

# Friction in the GUI: the contact bar by node state, the surface shear plot
# and their replay, against indentlab-batch's run file of the same scene.
add_executable(test_friction_gui test_friction_gui.cpp)
target_link_libraries(test_friction_gui PRIVATE IndentLab::gui GTest::gtest)
target_compile_definitions(test_friction_gui PRIVATE INDENTLAB_BATCH_EXE="$<TARGET_FILE:indentlab-batch>")
add_dependencies(test_friction_gui indentlab-batch)
indentlab_set_warnings(test_friction_gui)
indentlab_use_egl_view(test_friction_gui)
set_target_properties(test_friction_gui PROPERTIES CROSSCOMPILING_EMULATOR "${_xvfb}")
gtest_discover_tests(test_friction_gui
  PROPERTIES LABELS "gui;render" RESOURCE_LOCK xvfb TIMEOUT 180 ENVIRONMENT OMP_WAIT_POLICY=passive
  DISCOVERY_TIMEOUT 60)

# The field view of a sliding punch: the painted Mach lines against asin(c/U).
add_executable(test_slide_view test_slide_view.cpp)
target_link_libraries(test_slide_view PRIVATE IndentLab::gui GTest::gtest)
target_include_directories(test_slide_view PRIVATE ${PROJECT_SOURCE_DIR}/tests) # support/line_fit.hpp
indentlab_set_warnings(test_slide_view)
set_target_properties(test_slide_view PROPERTIES CROSSCOMPILING_EMULATOR "${_xvfb}")
gtest_discover_tests(test_slide_view
  PROPERTIES LABELS gui RESOURCE_LOCK xvfb TIMEOUT 120 DISCOVERY_TIMEOUT 60)
