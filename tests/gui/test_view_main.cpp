// The main of test_view: the field state, the plots' ranges and input, the
// colour range and the status readouts of the main window, under Xvfb.

#include <cstdlib>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QSurfaceFormat>

#include "indentlab/gui/field_view.hpp"
#include "support/scratch_dir.hpp"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int k = 1; k < argc; ++k)
    if (std::strcmp(argv[k], "--gtest_list_tests") == 0) return RUN_ALL_TESTS();
  const indentlab::testing::ScratchDir config("indentlab_test_view_config");
  setenv("XDG_CONFIG_HOME", config.path().c_str(), 1);
  QSurfaceFormat::setDefaultFormat(indentlab::gui::FieldView::surfaceFormat());
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
