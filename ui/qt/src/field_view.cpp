#include "indentlab/gui/field_view.hpp"

#include <cmath>

#include <QMouseEvent>
#include <QWheelEvent>

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

namespace indentlab::gui {

FieldView::FieldView(QWidget* parent) : VtkWidget(parent) {
  scene_.attach(renderWindow());
  setToolTip(tr("Wheel: zoom  ·  drag: pan  ·  double click: reset the view"));
}

FieldView::~FieldView() = default;

void FieldView::showFrame(const Frame& frame) {
  // FieldScene::update resets the camera itself when the grid changes; pan
  // and zoom stay as the user left them otherwise.
  frame_ = frame;
  has_frame_ = true;
  scene_.update(frame_, options_);
  const auto r = scene_.colour_range();
  emit colourRangeChanged(r[0], r[1]);
  requestRender();
}

void FieldView::refresh() {
  if (!has_frame_) return;
  scene_.update(frame_, options_);
  const auto r = scene_.colour_range();
  emit colourRangeChanged(r[0], r[1]);
  requestRender();
}

void FieldView::resetCamera() {
  scene_.reset_camera();
  requestRender();
}

void FieldView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0) return;
  scene_.renderer()->GetActiveCamera()->Zoom(std::pow(1.15, steps));
  requestRender();
  event->accept();
}

void FieldView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton || event->button() == Qt::MiddleButton) {
    dragging_ = true;
    last_ = event->position().toPoint();
    setCursor(Qt::ClosedHandCursor);
  }
}

void FieldView::mouseMoveEvent(QMouseEvent* event) {
  if (!dragging_) return;
  const QPoint p = event->position().toPoint();
  const QPoint d = p - last_;
  last_ = p;
  vtkCamera* cam = scene_.renderer()->GetActiveCamera();
  // World length of one pixel at the focal plane.
  double world_height;
  if (cam->GetParallelProjection()) world_height = 2 * cam->GetParallelScale();
  else world_height = 2 * cam->GetDistance() * std::tan(cam->GetViewAngle() * M_PI / 360.0);
  const double per_pixel = world_height / std::max(1, height());
  // Move the camera against the drag, in the view plane.
  double up[3], dir[3], right[3];
  cam->GetViewUp(up);
  cam->GetDirectionOfProjection(dir);
  right[0] = dir[1] * up[2] - dir[2] * up[1];
  right[1] = dir[2] * up[0] - dir[0] * up[2];
  right[2] = dir[0] * up[1] - dir[1] * up[0];
  double shift[3];
  for (int k = 0; k < 3; ++k) shift[k] = (-d.x() * right[k] + d.y() * up[k]) * per_pixel;
  double pos[3], focal[3];
  cam->GetPosition(pos);
  cam->GetFocalPoint(focal);
  for (int k = 0; k < 3; ++k) {
    pos[k] += shift[k];
    focal[k] += shift[k];
  }
  cam->SetPosition(pos);
  cam->SetFocalPoint(focal);
  requestRender();
}

void FieldView::mouseReleaseEvent(QMouseEvent*) {
  dragging_ = false;
  unsetCursor();
}

void FieldView::mouseDoubleClickEvent(QMouseEvent*) { resetCamera(); }

} // namespace indentlab::gui
