# solver/: the numerical core (docs/method.md sections 1-4). No Qt, no VTK.
include(${PROJECT_SOURCE_DIR}/cmake/EmbedScenes.cmake)
indentlab_embed_scenes(${CMAKE_CURRENT_BINARY_DIR}/embedded_presets.cpp
                       ${PROJECT_SOURCE_DIR}/resources/scenes)

add_library(indentlab_solver STATIC
  src/scene/accuracy.cpp
  src/scene/precision_choice.cpp
  src/analytic/plane.cpp
  src/analytic/axisym.cpp
  src/analytic/sliding.cpp
  src/geometry/axisym_operator.cpp
  src/contact/edge.cpp
  src/contact/sliding_edges.cpp
  src/contact/load.cpp
  src/grid/active_region.cpp
  src/kernels/axisym_rows.cpp
  src/kernels/plane_rows.cpp
  src/kernels/version.cpp
  src/step/engine_axisym.cpp
  src/step/engine_plane.cpp
  src/step/engine_full_plane.cpp
  src/step/pass_choice.cpp
  src/step/path_selector.cpp
  src/run/diagnostics.cpp
  src/step/test_access.cpp
  src/fields/field_names.cpp
  src/io/files.cpp
  src/contact/impact.cpp
  src/io/h5_image.cpp
  src/io/hdf5.cpp
  src/io/hdf5_read.cpp
  src/io/hdf5_write.cpp
  src/io/run_reader.cpp
  src/io/run_writer.cpp
  src/io/run_writer_create.cpp
  src/io/run_writer_series.cpp
  src/io/run_writer_friction.cpp
  src/io/snapshot_codec.cpp
  src/io/stored_planes.cpp
  src/io/write_guards.cpp
  src/io/xdmf.cpp
  src/io/zlib_planes.cpp
  src/io/zero_run_block.cpp
  src/punch.cpp
  src/run/receivers.cpp
  src/run/events.cpp
  src/run/live_events.cpp
  src/run/lesson.cpp
  src/scene/units.cpp
  src/scene/unit_input.cpp
  src/xml.cpp
  src/run/frame.cpp
  src/run/idle_priority.cpp
  src/run/recorder.cpp
  src/run/run_memory.cpp
  src/run/run_scene.cpp
  src/run/summary.cpp
  src/run/summary_json.cpp
  src/run/replay.cpp
  src/scene/checks.cpp
  src/scene/claims.cpp
  src/scene/members.cpp
  src/scene/parse.cpp
  src/scene/read.cpp
  src/scene/reads.cpp
  src/scene/schema.cpp
  src/scene/set.cpp
  src/scene/text.cpp
  src/scene/validate.cpp
  src/scene/validate_boundary.cpp
  src/scene/validate_geometry.cpp
  src/scene/validate_grid.cpp
  src/scene/validate_contact.cpp
  src/scene/validate_material.cpp
  src/scene/validate_motion.cpp
  src/scene/validate_output.cpp
  src/scene/validate_punch.cpp
  src/scene/values.cpp
  src/scene/write.cpp
  src/simulation.cpp
  src/stability/axisym_bound.cpp
  src/stability/eigen_bound.cpp
  src/stability/plane_bound.cpp
  src/sweep/run.cpp
  src/sweep/spec.cpp
  src/sweep/table_csv.cpp
  src/sweep/table_h5.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_presets.cpp)
add_library(IndentLab::solver ALIAS indentlab_solver)
target_include_directories(indentlab_solver PUBLIC include PRIVATE src)
target_include_directories(indentlab_solver SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(indentlab_solver PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(indentlab_solver
  PUBLIC nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE Eigen3::Eigen ${HDF5_C_LIBRARIES} PkgConfig::LIBDEFLATE)
if(OpenMP_CXX_FOUND)
  target_link_libraries(indentlab_solver PUBLIC OpenMP::OpenMP_CXX)
endif()
# The interior kernel is built for the portable baseline and, on x86-64 with
# GCC, also for x86-64-v3 and x86-64-v4, the widest the CPU has picked at run
# time (kernels/*.cpp; INDENTLAB_ROW_KERNEL overrides): packages stay portable
# and run at the CPU's vector width.
# No FMA contraction, so every clone gives the same bits. -O3 unrolls and
# vectorises the fused loops.
target_compile_options(indentlab_solver PRIVATE $<$<CONFIG:Release>:-O3> -ffp-contract=off)
set_target_properties(indentlab_solver PROPERTIES POSITION_INDEPENDENT_CODE ON)
indentlab_set_warnings(indentlab_solver)
