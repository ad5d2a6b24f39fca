#pragma once
/// @file vtk_widget.hpp
/// A QOpenGLWidget that hosts a vtkGenericOpenGLRenderWindow (issue 3, item
/// 6): Debian's VTK 9.1 Qt module is built against Qt5, so Qt6 embedding is
/// done here, modelled on VTK's QVTKRenderWindowAdapter. VTK renders into its
/// own framebuffer in the widget's context; paintGL blits it into the
/// widget's framebuffer and sets alpha to 1 (VTK leaves the background's
/// alpha at 0). Needs a 3.2 core default QSurfaceFormat (defaultFormat()).

#include <vector>

#include <QOpenGLWidget>
#include <QSurfaceFormat>

#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkObject;

namespace indentlab::gui {

class VtkWidget : public QOpenGLWidget {
  Q_OBJECT
public:
  explicit VtkWidget(QWidget* parent = nullptr);
  ~VtkWidget() override;

  /// The render window (valid from construction; renders once the widget's
  /// context exists).
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  /// Ask for a VTK render at the next paint.
  void requestRender();
  /// Number of VTK renders done (redraw-rate measurement).
  long renders() const { return renders_; }

  /// The surface format VTK needs: OpenGL 3.2 core, depth, no multisampling.
  /// Set it with QSurfaceFormat::setDefaultFormat before QApplication.
  static QSurfaceFormat defaultFormat();

signals:
  /// A paint that ran a VTK render has ended (redraw-cost measurement).
  void rendered();

protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

private:
  void on_window_event(vtkObject* caller, unsigned long event, void* call_data);
  void cleanup();

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  std::vector<unsigned long> observers_;
  bool initialized_ = false;
  bool render_pending_ = true;
  bool in_paint_ = false;
  long renders_ = 0;
};

} // namespace indentlab::gui
