/// @file gui_test_main.cpp
/// The main of every GUI test program (indentlab_add_gui_test in
/// tests/gui/CMakeLists.txt): GoogleTest, then a QApplication set up as the
/// application sets up its own (app/gui_main.cpp): the field view's surface
/// format as the default, OpenGL contexts shared between windows.

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include <QApplication>
#include <QSurfaceFormat>
#include <gtest/gtest.h>

#include "indentlab/gui/field_view.hpp"
#include "support/scratch_dir.hpp"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // Listing the tests (ctest's discovery) needs neither a display nor settings.
  for (int k = 1; k < argc; ++k)
    if (std::strcmp(argv[k], "--gtest_list_tests") == 0) return RUN_ALL_TESTS();
  // The tests' settings stay out of the user's configuration: a scratch
  // directory of the program's own, removed at the end.
  const std::string program = std::filesystem::path(argv[0]).filename().string();
  const indentlab::testing::ScratchDir config("indentlab_" + program + "_config");
  setenv("XDG_CONFIG_HOME", config.path().c_str(), 1);
  QSurfaceFormat::setDefaultFormat(indentlab::gui::FieldView::surfaceFormat());
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
