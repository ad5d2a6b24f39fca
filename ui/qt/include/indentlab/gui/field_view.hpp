#pragma once
/// @file field_view.hpp
/// The field view: a VtkWidget drawing an indentlab::ui::FieldScene (the
/// shared VTK scene of ui/render), with mouse zoom (wheel) and pan (drag);
/// a double click resets the camera.

#include <QImage>
#include <QPoint>

#include "indentlab/frame.hpp"
#include "indentlab/gui/vtk_widget.hpp"
#include "indentlab/ui/field_scene.hpp"

namespace indentlab::gui {

class FieldView : public VtkWidget {
  Q_OBJECT
public:
  explicit FieldView(QWidget* parent = nullptr);
  ~FieldView() override;

  /// Rebuild the VTK data from a frame and redraw (GUI thread, no lock held).
  void showFrame(const Frame& frame);
  ui::ViewOptions& options() { return options_; }
  /// Apply changed options to the frame shown.
  void refresh();
  void resetCamera();
  /// Colour range of the last update.
  std::array<double, 2> colourRange() const { return scene_.colour_range(); }
  bool hasFrame() const { return has_frame_; }
  const Frame& frame() const { return frame_; }
  /// Render now and read the widget's pixels (PNG export, tests).
  QImage grabView() { return grabFramebuffer(); }

signals:
  void colourRangeChanged(double lo, double hi);

protected:
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

private:
  ui::FieldScene scene_;
  ui::ViewOptions options_;
  Frame frame_;
  bool has_frame_ = false;
  bool dragging_ = false;
  QPoint last_;
};

} // namespace indentlab::gui
