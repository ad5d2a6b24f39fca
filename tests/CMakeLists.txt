# Tests: GoogleTest, registered per test case with labels.
#   quick   - unit tests, seconds in all (ctest -L quick while you work)
#   slow    - validation at fine grids and long runs
#   render  - offscreen rendering (OSMesa/EGL)
#   gui     - the Qt GUI under Xvfb
find_package(GTest REQUIRED)
include(GoogleTest)
# Every test's TMPDIR its own, and the check that passed tests leave it empty.
include(${PROJECT_SOURCE_DIR}/cmake/TestTmp.cmake)
indentlab_isolate_test_tmp()
indentlab_add_test_tmp_check()

# Each test's TIMEOUT: without one ctest waits 1e7 s, so a deadlock (a tile
# of a blocked pass waiting for a wave its neighbour never publishes, or for
# a neighbour held at the probes' team barrier) would hold the suite instead
# of failing its test. A quick test takes seconds (the longest 42 s under
# ASan in its last run here): 300 s; the sanitizer builds and the slow tests
# 1800 s, the --timeout of scripts/sanitize.sh.
if(INDENTLAB_SANITIZE_ADDRESS OR INDENTLAB_SANITIZE_THREAD)
  set(indentlab_quick_timeout 1800)
else()
  set(indentlab_quick_timeout 300)
endif()

function(indentlab_add_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE IndentLab::solver GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    INDENTLAB_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    INDENTLAB_BATCH_EXE="$<TARGET_FILE:indentlab-batch>"
    INDENTLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
  target_include_directories(${name} SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  # Shared test helpers: #include "support/...".
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${HDF5_C_LIBRARIES})
  indentlab_set_warnings(${name})
  if(label STREQUAL "quick")
    set(timeout ${indentlab_quick_timeout})
  else()
    set(timeout 1800)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout} DISCOVERY_TIMEOUT 60)
endfunction()

# Grouped by the part they check (tests/README.md). Typed tests run over
# {plane, r-z} x {double, float} (support/geometry_cases.hpp).
# support/: the shared helpers' own test.
indentlab_add_test(test_convergence_order quick support/test_convergence_order.cpp)
indentlab_add_test(test_scratch_dir quick support/test_scratch_dir.cpp)
# analytic/: the closed-form references.
indentlab_add_test(test_analytic quick analytic/test_analytic.cpp)
indentlab_add_test(test_analytic_axisym quick analytic/test_analytic_axisym.cpp)
# solver/: the engine.
indentlab_add_test(test_simulation quick solver/test_simulation.cpp)
indentlab_add_test(test_axisym quick solver/test_axisym.cpp)
target_link_libraries(test_axisym PRIVATE Eigen3::Eigen)
indentlab_add_test(test_axisym_sim quick solver/test_axisym_sim.cpp)
indentlab_add_test(test_free_vibration quick solver/test_free_vibration.cpp)
indentlab_add_test(test_derived_fields quick solver/test_derived_fields.cpp)
indentlab_add_test(test_field_sweep quick solver/test_field_sweep.cpp)
indentlab_add_test(test_precision quick solver/test_precision.cpp)
indentlab_add_test(test_sweep_shortcuts quick solver/test_sweep_shortcuts.cpp)
indentlab_add_test(test_blocking quick solver/test_blocking.cpp)
indentlab_add_test(test_blocking_threads slow solver/test_blocking.cpp)
target_compile_definitions(test_blocking_threads PRIVATE INDENTLAB_BLOCKING_THREADS_LONG)
indentlab_add_test(test_pass_choice quick solver/test_pass_choice.cpp)
indentlab_add_test(test_path_selector quick solver/test_path_selector.cpp)
indentlab_add_test(test_blocking_probes quick solver/test_blocking_probes.cpp)
indentlab_add_test(test_blocking_budget quick solver/test_blocking_budget.cpp)
indentlab_add_test(test_active_cost quick solver/test_active_cost.cpp)
indentlab_add_test(test_row_kernels quick solver/test_row_kernels.cpp)
add_dependencies(test_row_kernels indentlab-batch)
# contact/: nodal contact, receding contact, impact.
indentlab_add_test(test_contact_conditions quick contact/test_contact_conditions.cpp)
indentlab_add_test(test_receding_contact quick contact/test_receding_contact.cpp)
indentlab_add_test(test_impact_balance quick contact/test_impact_balance.cpp)
indentlab_add_test(test_impact quick contact/test_impact.cpp)
indentlab_add_test(test_punch_references quick contact/test_punch_references.cpp)
indentlab_add_test(test_friction quick contact/test_friction.cpp)
indentlab_add_test(test_friction_output quick contact/test_friction_output.cpp)
indentlab_add_test(test_axisym_impact quick contact/test_axisym_impact.cpp)
indentlab_add_test(test_axisym_impact_slow slow contact/test_axisym_impact_slow.cpp)
indentlab_add_test(test_axisym_unload_slow slow contact/test_axisym_unload_slow.cpp)
# sliding/: the sliding punch (docs/sliding.md).
indentlab_add_test(test_sliding_limits quick sliding/test_sliding_limits.cpp)
indentlab_add_test(test_sliding_output quick sliding/test_sliding_output.cpp)
indentlab_add_test(test_sliding_mach quick sliding/test_sliding_mach.cpp)
indentlab_add_test(test_sliding_steady quick sliding/test_sliding_steady.cpp)
indentlab_add_test(test_sliding_speed_table quick sliding/test_sliding_speed_table.cpp)
indentlab_add_test(test_sliding_steady_slow slow sliding/test_sliding_steady_slow.cpp)
indentlab_add_test(test_sliding_stick_zone quick sliding/test_sliding_stick_zone.cpp)
indentlab_add_test(test_sliding_sweep quick sliding/test_sliding_sweep.cpp)
target_compile_definitions(test_sliding_sweep PRIVATE INDENTLAB_SWEEP_EXE="$<TARGET_FILE:indentlab-sweep>")
add_dependencies(test_sliding_sweep indentlab-sweep indentlab-batch)
# validation/: convergence and the analytic references (slow).
indentlab_add_test(test_validation slow validation/test_validation.cpp)
indentlab_add_test(test_axisym_validation slow validation/test_axisym_validation.cpp)
indentlab_add_test(test_friction_stick_zone slow validation/test_friction_stick_zone.cpp)
indentlab_add_test(test_fig6_crossing slow validation/test_fig6_crossing.cpp)
indentlab_add_test(test_friction_cone_stick_zone quick validation/test_friction_cone_stick_zone.cpp)
# Not yet in a folder of their part.
indentlab_add_test(test_scene quick test_scene.cpp)
indentlab_add_test(test_unit_input quick test_unit_input.cpp)
indentlab_add_test(test_output quick test_output.cpp)
indentlab_add_test(test_snapshot_writer quick test_snapshot_writer.cpp)
indentlab_add_test(test_snapshot_compressor quick test_snapshot_compressor.cpp)
# The recorder's compressor threads are internal to solver/src/run.
target_include_directories(test_snapshot_compressor PRIVATE ${PROJECT_SOURCE_DIR}/solver/src/run)
# FieldCompressor's chunks read by zlib's own inflate (zlib1g-dev), and
# libdeflate's allocator made to refuse memory.
find_package(ZLIB REQUIRED)
indentlab_add_test(test_snapshot_codec quick test_snapshot_codec.cpp)
target_link_libraries(test_snapshot_codec PRIVATE ZLIB::ZLIB PkgConfig::LIBDEFLATE)
indentlab_add_test(test_stored_planes quick test_stored_planes.cpp)
target_include_directories(test_stored_planes PRIVATE ${PROJECT_SOURCE_DIR}/solver/src/io)
target_link_libraries(test_stored_planes PRIVATE ZLIB::ZLIB PkgConfig::LIBDEFLATE)
indentlab_add_test(test_zero_run_planes quick test_zero_run_planes.cpp)
target_include_directories(test_zero_run_planes PRIVATE ${PROJECT_SOURCE_DIR}/solver/src/io)
target_link_libraries(test_zero_run_planes PRIVATE ZLIB::ZLIB PkgConfig::LIBDEFLATE)
indentlab_add_test(test_run_memory quick test_run_memory.cpp)
indentlab_add_test(test_replay quick test_replay.cpp)
# accuracy/: float or double chosen by an accuracy target.
indentlab_add_test(test_precision_choice quick accuracy/test_precision_choice.cpp)
add_dependencies(test_precision_choice indentlab-batch)
indentlab_add_test(test_precision_choice_fine slow accuracy/test_precision_choice_fine.cpp)
indentlab_add_test(test_precision_turn quick accuracy/test_precision_turn.cpp)
indentlab_add_test(test_precision_turn_sbp slow accuracy/test_precision_turn_sbp.cpp)
indentlab_add_test(test_batch quick test_batch.cpp)
add_dependencies(test_batch indentlab-batch)
# The command line the batch runner and the visualiser share (app/scene_args.hpp).
indentlab_add_test(test_command_line quick test_command_line.cpp ${PROJECT_SOURCE_DIR}/app/scene_args.cpp)
target_include_directories(test_command_line PRIVATE ${PROJECT_SOURCE_DIR}/app)
add_dependencies(test_command_line indentlab-batch)
if(TARGET indentlab)
  add_dependencies(test_command_line indentlab)
  target_compile_definitions(test_command_line PRIVATE INDENTLAB_GUI_EXE="$<TARGET_FILE:indentlab>")
endif()
indentlab_add_test(test_receivers quick test_receivers.cpp)
indentlab_add_test(test_lessons quick test_lessons.cpp)
indentlab_add_test(test_live_events quick test_live_events.cpp)
indentlab_add_test(test_lesson_claims quick test_lesson_claims.cpp)
indentlab_add_test(test_lesson_claims_rz slow test_lesson_claims.cpp)
target_compile_definitions(test_lesson_claims_rz PRIVATE INDENTLAB_LESSON_CLAIMS_RZ)
add_dependencies(test_receivers indentlab-batch)

if(INDENTLAB_HAVE_RENDER)
  add_subdirectory(render)
endif()
if(INDENTLAB_HAVE_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
add_subdirectory(fuzz)
add_subdirectory(reliability)

# Parameter sweeps: through the real indentlab-sweep binary.
indentlab_add_test(test_sweep quick test_sweep.cpp)
target_compile_definitions(test_sweep PRIVATE INDENTLAB_SWEEP_EXE="$<TARGET_FILE:indentlab-sweep>")
add_dependencies(test_sweep indentlab-sweep indentlab-batch)

# The Python module and the example notebooks (pytest, jupyter nbconvert).
if(INDENTLAB_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The documentation against the tree (label quick): every link and anchor of
# README.md and docs/ resolves, every docs page the code cites exists, the
# gallery has every preset, no user page names a work item.
add_test(NAME docs.LinksCitationsAndGallery
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.LinksCitationsAndGallery PROPERTIES LABELS quick)

# Every test ctest lists has a name of its own (label quick): a case compiled
# into two programs would run twice and share its temporary directory and its
# JUnit entry (.ci/check_skips.py).
add_test(NAME ctest.EveryTestNamedOnce
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/support/check_test_names.py ${CMAKE_CTEST_COMMAND}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(ctest.EveryTestNamedOnce PROPERTIES LABELS quick)

# The screenshots of README.md and docs/ against the commands the pages
# print (label quick): scripts/screenshots.py runs exactly those.
add_test(NAME docs.ScreenshotCommandsArePrinted
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/screenshots.py --check)
set_tests_properties(docs.ScreenshotCommandsArePrinted PROPERTIES LABELS quick)

# tests/data/alpha_rt.csv against the formulas it comes from (label quick):
# scripts/relation19_table.py recomputes every row (tests/data/README.md).
add_test(NAME analytic.AlphaTableFromFormula
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/relation19_table.py --check
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/alpha_rt.csv)
set_tests_properties(analytic.AlphaTableFromFormula PROPERTIES LABELS quick)

# tests/data/cone_stick_zone.csv against the boundary-element model it comes
# from (label quick): scripts/spence_cone_stick_zone.py runs its ring-kernel
# checks and the frictionless limits and recomputes the rows of at most 50
# annuli (tests/data/README.md); it needs scipy (python3-scipy).
add_test(NAME analytic.ConeStickZoneTable
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/spence_cone_stick_zone.py
                 --check-table ${CMAKE_CURRENT_SOURCE_DIR}/data/cone_stick_zone.csv)
set_tests_properties(analytic.ConeStickZoneTable PROPERTIES LABELS quick)

# tests/data/fig6_crossing_bie.csv and the boundary-integral model it comes
# from (label slow, about 10 s of CPU): scripts/lamb_contact_bie.py --check
# holds the model to the closed forms (relation (19), alpha0, the short-time
# impedance) and recomputes the table's coarsest row.
add_test(NAME fig6.BoundaryIntegralReference
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/lamb_contact_bie.py --check)
set_tests_properties(fig6.BoundaryIntegralReference PROPERTIES LABELS slow)

# scripts/install-deps.sh against stand-ins for dpkg-query and apt-get (label
# quick): the users' and the tests' groups, and no removal unless asked for.
add_test(NAME package.InstallDepsGroupsAndRemovals
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/test_install_deps.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(package.InstallDepsGroupsAndRemovals PROPERTIES LABELS quick)

# The Debian package (labels package, slow): cpack in this build tree,
# dpkg-deb contents and Depends, the installed documentation's links, then
# dpkg -i in a clean root (package/clean_root.sh; root and overlayfs, else
# skipped): the README's sweep command, the Python module and the notebooks
# run there.
# Not in the sanitizer builds (their binaries are not what users install).
if(NOT INDENTLAB_SANITIZE_ADDRESS AND NOT INDENTLAB_SANITIZE_THREAD)
  add_test(NAME package.DebInstallsAndRuns
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/test_package.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(package.DebInstallsAndRuns PROPERTIES LABELS "package;slow" TIMEOUT 900 RUN_SERIAL TRUE
                       SKIP_RETURN_CODE 77)
endif()

# indentlab-sweep --emit slurm against a real single-node Slurm the test starts
# (root, Debian 12 slurmctld slurmd slurm-client munge); skips with the reason otherwise.
indentlab_add_test(test_slurm slurm test_slurm.cpp)
target_compile_definitions(test_slurm PRIVATE INDENTLAB_SWEEP_EXE="$<TARGET_FILE:indentlab-sweep>")
add_dependencies(test_slurm indentlab-sweep)
