# ui/qt/: the Qt6 widgets on top of the VTK scene (docs/method.md section 5): the
# run controller (worker thread), the field view (VTK rendered offscreen on a
# QOpenGLContext of its own and painted as an image; VTK's own Qt module is
# Qt5 on Debian and is never used), the plots, the parameter panels and the
# main window.
set(CMAKE_AUTOMOC ON)

add_library(indentlab_gui STATIC
  include/indentlab/gui/field_bar.hpp
  include/indentlab/gui/field_view.hpp
  include/indentlab/gui/frame_history.hpp
  include/indentlab/gui/frame_stock.hpp
  include/indentlab/gui/main_window.hpp
  include/indentlab/gui/paper_figure_action.hpp
  include/indentlab/gui/plot.hpp
  include/indentlab/gui/plots.hpp
  include/indentlab/gui/polyline_clip.hpp
  include/indentlab/gui/polyline_thin.hpp
  include/indentlab/gui/regime_tab.hpp
  include/indentlab/gui/section_polyline.hpp
  include/indentlab/gui/punch_history.hpp
  include/indentlab/gui/readouts.hpp
  include/indentlab/gui/quit_on_signals.hpp
  include/indentlab/gui/redraw_budget.hpp
  include/indentlab/gui/reference_pin.hpp
  include/indentlab/gui/run_replay.hpp
  include/indentlab/gui/run_toolbar.hpp
  include/indentlab/gui/run_controller.hpp
  include/indentlab/gui/scene_panel.hpp
  include/indentlab/gui/speed_gauge.hpp
  include/indentlab/gui/sweep_controller.hpp
  include/indentlab/gui/worker_hand_off.hpp
  include/indentlab/gui/lesson_panel.hpp
  include/indentlab/gui/teach_tools.hpp
  include/indentlab/gui/trace_plot.hpp
  include/indentlab/gui/shear_plot.hpp
  include/indentlab/gui/drawn_text.hpp
  src/drawn_text.cpp
  src/elided_label.cpp
  src/elided_label.hpp
  src/flow_layout.cpp
  src/flow_layout.hpp
  src/lesson_panel.cpp
  src/teach_tools.cpp
  src/trace_plot.cpp
  src/field_view.cpp
  src/field_view_backends.hpp
  src/field_view_paint.cpp
  src/contact_paint.cpp
  src/contact_paint.hpp
  src/field_view_vtk.cpp
  src/field_bar.cpp
  src/mach_lines_paint.cpp
  src/mach_lines_paint.hpp
  src/frame_buffer.cpp
  src/frame_stock.cpp
  src/frame_history.cpp
  src/main_window.cpp
  src/main_window_field.cpp
  src/main_window_files.cpp
  src/readouts.cpp
  src/quit_on_signals.cpp
  src/redraw_budget.cpp
  src/reference_pin.cpp
  src/run_replay.cpp
  src/run_toolbar.cpp
  src/time_readout.cpp
  src/time_readout.hpp
  src/view_export.cpp
  src/view_export.hpp
  src/window_icon.cpp
  src/window_icon.hpp
  src/window_settings.cpp
  src/window_settings.hpp
  src/paper_figure_action.cpp
  src/painter_revolved.cpp
  src/painter_revolved.hpp
  src/plot.cpp
  src/plot_input.cpp
  src/plot_layout.cpp
  src/plot_layout.hpp
  src/plot_paint.cpp
  src/plot_trail.cpp
  src/plots.cpp
  src/polyline_clip.cpp
  src/polyline_thin.cpp
  src/section_polyline.cpp
  src/shear_plot.cpp
  src/regime_tab.cpp
  src/regime_tab_files.cpp
  src/regime_tab_plot.cpp
  src/regime_tab_rows.hpp
  src/punch_history.cpp
  src/run_controller.cpp
  src/number_field.cpp
  src/scene_panel.cpp
  src/speed_gauge.cpp
  src/sweep_controller.cpp)
add_library(IndentLab::gui ALIAS indentlab_gui)
target_include_directories(indentlab_gui PUBLIC include)
target_link_libraries(indentlab_gui
  PUBLIC IndentLab::solver IndentLab::render Qt6::Widgets Qt6::OpenGL
         VTK::CommonCore VTK::RenderingCore VTK::RenderingOpenGL2)
indentlab_set_warnings(indentlab_gui)
vtk_module_autoinit(TARGETS indentlab_gui MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType
                    VTK::InteractionStyle VTK::RenderingContextOpenGL2)
