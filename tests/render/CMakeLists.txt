# Render tests: offscreen frames through OSMesa and EGL, without an
# X server. Label "render".
indentlab_isolate_test_tmp() # cmake/TestTmp.cmake
add_executable(test_render test_render.cpp)
indentlab_use_offscreen(test_render)
target_link_libraries(test_render PRIVATE IndentLab::solver GTest::gtest_main)
target_compile_definitions(test_render PRIVATE
  INDENTLAB_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines"
  INDENTLAB_RENDER_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out"
  INDENTLAB_BATCH_EXE="$<TARGET_FILE:indentlab-batch>")
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR}/tests) # support/image_match.hpp
indentlab_set_warnings(test_render)
add_dependencies(test_render indentlab-batch)
gtest_discover_tests(test_render
  PROPERTIES LABELS render ENVIRONMENT "DISPLAY=" DISCOVERY_TIMEOUT 60
  DISCOVERY_MODE PRE_TEST)

# The renderer in an executable with libGL AHEAD of libOSMesa: the osmesa
# backend must refuse with a clear message instead of drawing blank frames.
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
add_executable(test_render_glfirst test_render_glfirst.cpp $<TARGET_OBJECTS:indentlab_gl_shims>)
target_link_libraries(test_render_glfirst PRIVATE
  -Wl,--push-state,--no-as-needed OpenGL::GL -Wl,--pop-state IndentLab::render GTest::gtest_main)
set_target_properties(test_render_glfirst PROPERTIES ENABLE_EXPORTS ON)
indentlab_set_warnings(test_render_glfirst)
gtest_discover_tests(test_render_glfirst
  PROPERTIES LABELS render ENVIRONMENT "DISPLAY=" DISCOVERY_TIMEOUT 60
  DISCOVERY_MODE PRE_TEST)

# The chart module (ui/render chart.hpp): SVG parsed by python3's XML parser,
# PNG drawn offscreen and compared with the SVG's geometry.
find_package(Python3 COMPONENTS Interpreter)
add_executable(test_chart test_chart.cpp)
indentlab_use_offscreen(test_chart)
target_link_libraries(test_chart PRIVATE IndentLab::solver GTest::gtest_main)
target_compile_definitions(test_chart PRIVATE
  INDENTLAB_RENDER_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out"
  INDENTLAB_PYTHON="${Python3_EXECUTABLE}")
indentlab_set_warnings(test_chart)
gtest_discover_tests(test_chart
  PROPERTIES LABELS render ENVIRONMENT "DISPLAY=" DISCOVERY_TIMEOUT 60
  DISCOVERY_MODE PRE_TEST)

# indentlab-batch --paper-figure: the CSV against the run files (HDF5), the
# curves against (18), (P) and the exact supersonic surface.
add_executable(test_paper_figure test_paper_figure.cpp)
target_link_libraries(test_paper_figure PRIVATE IndentLab::render IndentLab::solver GTest::gtest_main)
target_compile_definitions(test_paper_figure PRIVATE
  INDENTLAB_RENDER_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out"
  INDENTLAB_BATCH_EXE="$<TARGET_FILE:indentlab-batch>")
indentlab_set_warnings(test_paper_figure)
add_dependencies(test_paper_figure indentlab-batch)
gtest_discover_tests(test_paper_figure
  PROPERTIES LABELS render ENVIRONMENT "DISPLAY=" DISCOVERY_TIMEOUT 60
  DISCOVERY_MODE PRE_TEST)

# The regime map of a sweep: figure checked against analytic.hpp, files written.
add_executable(test_regime_map test_regime_map.cpp)
indentlab_use_offscreen(test_regime_map)
target_link_libraries(test_regime_map PRIVATE IndentLab::solver GTest::gtest_main)
target_compile_definitions(test_regime_map PRIVATE INDENTLAB_RENDER_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out")
indentlab_set_warnings(test_regime_map)
gtest_discover_tests(test_regime_map
  PROPERTIES LABELS render ENVIRONMENT "DISPLAY=" DISCOVERY_TIMEOUT 60
  DISCOVERY_MODE PRE_TEST)

# Films: frames -> MP4 through ffmpeg, read back with ffprobe.
add_executable(test_film test_film.cpp)
target_link_libraries(test_film PRIVATE IndentLab::render IndentLab::solver GTest::gtest_main)
target_compile_definitions(test_film PRIVATE
  INDENTLAB_RENDER_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out"
  INDENTLAB_BATCH_EXE="$<TARGET_FILE:indentlab-batch>")
indentlab_set_warnings(test_film)
add_dependencies(test_film indentlab-batch)
gtest_discover_tests(test_film
  PROPERTIES LABELS render ENVIRONMENT "DISPLAY=" DISCOVERY_TIMEOUT 60
  DISCOVERY_MODE PRE_TEST)

# Axisymmetric views: the mirrored (r, z) section, the
# revolved solid with a quarter cut, and their headless export.
add_executable(test_axisym_render test_axisym_render.cpp)
indentlab_use_offscreen(test_axisym_render)
target_link_libraries(test_axisym_render PRIVATE IndentLab::solver GTest::gtest_main)
target_compile_definitions(test_axisym_render PRIVATE
  INDENTLAB_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines"
  INDENTLAB_RENDER_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out"
  INDENTLAB_BATCH_EXE="$<TARGET_FILE:indentlab-batch>")
target_include_directories(test_axisym_render PRIVATE ${PROJECT_SOURCE_DIR}/tests) # support/image_match.hpp
indentlab_set_warnings(test_axisym_render)
add_dependencies(test_axisym_render indentlab-batch)
gtest_discover_tests(test_axisym_render
  PROPERTIES LABELS render ENVIRONMENT "DISPLAY=" DISCOVERY_TIMEOUT 60
  DISCOVERY_MODE PRE_TEST)

# ui::resample_field, the painter's field picture at the view's pixels:
# against the analytic field at the pixel centres. No display needed.
add_executable(test_resample test_resample.cpp)
target_link_libraries(test_resample PRIVATE IndentLab::render GTest::gtest_main)
indentlab_set_warnings(test_resample)
gtest_discover_tests(test_resample PROPERTIES LABELS quick LABELS render DISCOVERY_TIMEOUT 60)

# ui::resample_field against the straightforward resampling it replaced:
# the same bytes over sizes, views, fields and special values.
add_executable(test_resample_exact test_resample_exact.cpp)
target_link_libraries(test_resample_exact PRIVATE IndentLab::render GTest::gtest_main)
indentlab_set_warnings(test_resample_exact)
gtest_discover_tests(test_resample_exact PROPERTIES LABELS quick LABELS render DISCOVERY_TIMEOUT 60)

# ui::clipped_colour_range against the sample kept one node at a time: the
# same range over field shapes, sizes and percentiles.
add_executable(test_colour_range_exact test_colour_range_exact.cpp)
target_link_libraries(test_colour_range_exact PRIVATE IndentLab::render GTest::gtest_main)
indentlab_set_warnings(test_colour_range_exact)
gtest_discover_tests(test_colour_range_exact PROPERTIES LABELS quick LABELS render DISCOVERY_TIMEOUT 60)

# A sliding punch's whole-width frame drawn where its nodes are: the stress
# peak's column against the punch's axis x_p = U t on the camera, not mirrored.
add_executable(test_sliding_render test_sliding_render.cpp)
indentlab_use_offscreen(test_sliding_render)
target_link_libraries(test_sliding_render PRIVATE IndentLab::solver GTest::gtest_main)
indentlab_set_warnings(test_sliding_render)
gtest_discover_tests(test_sliding_render
  PROPERTIES LABELS render ENVIRONMENT "DISPLAY=" DISCOVERY_TIMEOUT 60
  DISCOVERY_MODE PRE_TEST)

# A sliding punch's Mach lines: the drawn line's angle against asin(c/U), and
# the field's fronts (|div u|, |curl u|) of the same frame along depths.
add_executable(test_mach_lines test_mach_lines.cpp)
indentlab_use_offscreen(test_mach_lines)
target_link_libraries(test_mach_lines PRIVATE IndentLab::solver GTest::gtest_main)
target_include_directories(test_mach_lines PRIVATE ${PROJECT_SOURCE_DIR}/tests) # support/line_fit.hpp
indentlab_set_warnings(test_mach_lines)
gtest_discover_tests(test_mach_lines
  PROPERTIES LABELS render ENVIRONMENT "DISPLAY=" DISCOVERY_TIMEOUT 60
  DISCOVERY_MODE PRE_TEST)

# The view following a sliding punch: the punch's column across frames and
# where its field is drawn, against the frames' nodes.
add_executable(test_follow_view test_follow_view.cpp)
indentlab_use_offscreen(test_follow_view)
target_link_libraries(test_follow_view PRIVATE IndentLab::solver GTest::gtest_main)
indentlab_set_warnings(test_follow_view)
gtest_discover_tests(test_follow_view
  PROPERTIES LABELS render ENVIRONMENT "DISPLAY=" DISCOVERY_TIMEOUT 60
  DISCOVERY_MODE PRE_TEST)
