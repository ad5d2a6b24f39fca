// The field view (field_view.hpp): choosing how it draws, its state (frame,
// options, colour range, the section's geometry), the camera of the section
// and of the revolved view, and the mouse. What it paints is in
// field_view_paint.cpp, the VTK path in field_view_vtk.cpp.

#include "indentlab/gui/field_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "field_view_backends.hpp"
#include "indentlab/ui/field_style.hpp"
#include "indentlab/ui/follow_view.hpp"

namespace indentlab::gui {
FieldView::FieldView(QWidget* parent, bool painter)
    : FieldView(parent, painter ? Backend::Painter : Backend::Auto) {}

FieldView::FieldView(QWidget* parent, Backend backend) : QWidget(parent) {
  bool egl_first = backend == Backend::Egl;
  bool asked = backend == Backend::Egl || backend == Backend::Glx; // VTK draws the section
  if (backend == Backend::Auto) {
    const char* env = std::getenv("INDENTLAB_FIELD_GL");
    const std::string want = env ? env : "";
    egl_first = want == "egl";
    asked = want == "egl" || want == "glx";
    if (want == "painter") backend = Backend::Painter;
  }
  bool vtk = false;
  if (backend != Backend::Painter) {
    vtk = egl_first ? init_egl() : init_vtk();
    if (!vtk) vtk = egl_first ? init_vtk() : init_egl();
  }
  painter_ = !vtk;
  if (!vtk) gl_renderer_.clear();
  // A software rasteriser: the section with QPainter (about 2 ms of CPU at
  // 1500 x 950 against VTK's 15-25 ms under llvmpipe, docs/engineering/redraw_rate.md), VTK
  // kept for the revolved 3-D view; a GPU, or INDENTLAB_FIELD_GL=egl|glx:
  // VTK draws the section.
  paint_section_ = vtk && !asked && isSoftwareRenderer(gl_renderer_);
  options_.host_draws_labels = true; // draw_labels(), for the VTK scene too
  setAttribute(Qt::WA_OpaquePaintEvent);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(200, 150);
  setMouseTracking(false);
  setToolTip(tr("Wheel: zoom  ·  drag: pan  ·  double click: reset the view"));
}

bool FieldView::isSoftwareRenderer(const QString& gl_renderer) {
  const QString r = gl_renderer.toLower();
  for (const char* name : {"llvmpipe", "softpipe", "swrast", "software rasterizer", "swiftshader"})
    if (r.contains(QLatin1String(name))) return true;
  return false;
}

QString FieldView::backendName() const {
  return !vtk_ ? QStringLiteral("painter") : vtk_->egl ? QStringLiteral("egl") : QStringLiteral("glx");
}

FieldView::~FieldView() {
  if (!vtk_ || vtk_->egl) return; // ~OffscreenRenderer finalizes its window
  vtk_->ctx.makeCurrent(&vtk_->surface);
  vtk_->window->Finalize(); // VTK's GL resources, while its context is current
  vtk_->ctx.doneCurrent();
  vtk_->window->RemoveObserver(vtk_->on_event);
}

void FieldView::showFrame(const Frame& frame) {
  frame_ = frame;
  has_frame_ = true;
  rebuild();
  emit colourRangeChanged(range_[0], range_[1]);
  request();
}

void FieldView::refresh() {
  if (!has_frame_) {
    request();
    return;
  }
  rebuild();
  emit colourRangeChanged(range_[0], range_[1]);
  request();
}

void FieldView::request() {
  dirty_ = true;
  if (vtk_) vtk_->dirty = true;
  update();
}

void FieldView::resetCamera() {
  user_view_ = false;
  if (revolved_ && (vtk_ || painter_revolved_)) {
    revolvedScene()->reset_camera();
    if (painter_revolved_) painter_revolved_->dirty = true;
  } else if (vtk_section())
    vtk_->scene.reset_camera();
  else
    fit_view();
  request();
}

void FieldView::setCaption(const QString& caption) {
  if (caption == caption_) return;
  caption_ = caption;
  options_.caption = caption.toStdString();
  request();
}

void FieldView::setDifferenceMode(bool on) {
  difference_mode_ = on;
  options_.signed_values = on;
}

void FieldView::setAxisymmetric(bool on, double sphere_radius) {
  axisymmetric_ = on;
  sphere_radius_ = on ? sphere_radius : 0;
  if (!on && revolved_) setRevolved(false);
}

bool FieldView::setRevolved(bool on) {
  if (on == revolved_) return true;
  if (on && !axisymmetric_) return false;
  if (!vtk_) { // painter mode: the 3-D view through OSMesa, where it works
    if (on && !painter_revolved_) {
      std::string why;
      auto r = detail::PainterRevolved::make(why);
      if (!r) return false;
      painter_revolved_ = std::make_unique<PainterRevolved>();
      painter_revolved_->r = std::move(r);
    }
    revolved_ = on;
    refresh();
    return true;
  }
  Vtk& v = *vtk_;
  if (on) {
    if (!v.revolved) v.revolved = std::make_unique<ui::RevolvedScene>();
    v.window->RemoveRenderer(v.scene.renderer());
    v.revolved->attach(v.window);
  } else {
    v.revolved->detach(v.window);
    v.scene.attach(v.window);
  }
  revolved_ = on;
  refresh();
  return true;
}

ui::RevolvedScene* FieldView::revolvedScene() const {
  if (painter_revolved_) return &painter_revolved_->r->scene();
  return vtk_ ? vtk_->revolved.get() : nullptr;
}

void FieldView::setMarkers(std::vector<FieldMarker> markers) {
  markers_ = std::move(markers);
  request();
}

void FieldView::rebuild() {
  const Frame& f = frame_;
  const ui::ViewOptions& o = options_;
  const int nx = std::max(f.nx, 1), ny = std::max(f.ny, 1);
  const double h = f.h > 0 ? f.h : 1.0;
  int jmax = ny - 1;
  if (o.view_depth > 0) jmax = std::clamp(static_cast<int>(std::ceil(o.view_depth / h)), 1, ny - 1);
  const int rows = jmax + 1;
  rows_shown_ = rows;
  // A whole-width frame (a sliding punch): node i at x0 + i h, never mirrored.
  const bool mirror = o.mirror && !f.whole_width();
  const double x0 = f.whole_width() ? f.x0 : 0.0;
  // A follow view (ui::follow_window): the window about the punch, panned with it.
  const auto window = ui::follow_window(f, o);
  const double follow_width = window ? (*window)[1] - (*window)[0] : -1;
  const bool geometry_changed = mirror_ != mirror || x0_ != x0 || xmax_ != x0 + (nx - 1) * h ||
                                depth_shown_ != jmax * h || follow_width_ != follow_width;
  mirror_ = mirror;
  x0_ = x0;
  xmax_ = x0 + (nx - 1) * h;
  depth_shown_ = jmax * h;
  follow_width_ = follow_width;
  const double top = 0.16 * std::max(depth_shown_, xmax_ * 0.5);
  rect_ = {f.whole_width() ? x0 : mirror_ ? -xmax_ : 0.0, xmax_, -depth_shown_, top};
  domain_x_ = {rect_[0], rect_[1]};
  if (window) rect_[0] = (*window)[0], rect_[1] = (*window)[1];
  const double moved = window ? f.punch_x - followed_x_ : 0.0;
  followed_x_ = f.punch_x;

  // The colour range, chosen here for every path (the VTK scenes take it
  // as a fixed one): clipped away from a singular tip when it follows the data.
  const bool is_signed = field_is_signed(f.field) || difference_mode_;
  choose_colour_range(rows, is_signed);
  ui::ViewOptions& shown = scene_options_;
  shown = o;
  shown.follow_range = false;
  shown.range_min = range_[0];
  shown.range_max = range_[1];
  if (revolved_ && (vtk_ || painter_revolved_)) { // only the view shown is updated
    revolvedScene()->update(f, shown, sphere_radius_);
    range_ = revolvedScene()->colour_range();
    if (painter_revolved_) painter_revolved_->dirty = true;
    return;
  }
  if (vtk_section()) { // the VTK scene maps the field itself
    vtk_->scene.update(f, shown);
    range_ = vtk_->scene.colour_range();
    return;
  }
  // The image is resampled at paint time, for the pixels the view shows (draw()).
  ++frame_serial_;
  if (geometry_changed) user_view_ = false;
  if (!user_view_)
    fit_view();
  else
    focus_x_ += moved; // zoomed or panned, and following: the punch keeps its place
}

void FieldView::choose_colour_range(int rows, bool is_signed) {
  const Frame& f = frame_;
  const ui::ViewOptions& o = options_;
  clip_note_.clear();
  if (o.follow_range) {
    const ui::ClippedRange c = ui::clipped_colour_range(f, rows, is_signed, kClipPercentile);
    range_ = c.range;
    if (c.clipped) clip_note_ = tr("clipped at the %1th percentile").arg(kClipPercentile);
    return;
  }
  range_ = {o.range_min, o.range_max > o.range_min ? o.range_max : o.range_min + 1e-12};
  const size_t n = std::min(f.values.size(), static_cast<size_t>(std::max(f.nx, 0)) * rows);
  for (size_t k = 0; k < n; ++k)
    if (f.values[k] < range_[0] || f.values[k] > range_[1]) {
      clip_note_ = tr("clipped at the range set");
      break;
    }
}

void FieldView::fit_view() {
  // As the VTK scene: the right 16 % for the colour bar, the top 10 % for the
  // time label; the data rectangle as large as fits in the rest.
  const double vw = std::max(1, width()), vh = std::max(1, height());
  const double ax0 = 0.02 * vw, ax1 = (options_.show_colour_bar ? 0.84 : 0.98) * vw;
  const double ay0 = (options_.show_time_label ? 0.10 : 0.03) * vh, ay1 = 0.97 * vh; // from the top
  const double rw = rect_[1] - rect_[0], rh = rect_[3] - rect_[2];
  scale_ = std::min((ax1 - ax0) / rw, (ay1 - ay0) / rh);
  // The rectangle's centre at the centre of that area.
  focus_x_ = 0.5 * (rect_[0] + rect_[1]) - (0.5 * (ax0 + ax1) - 0.5 * vw) / scale_;
  focus_y_ = 0.5 * (rect_[2] + rect_[3]) + (0.5 * (ay0 + ay1) - 0.5 * vh) / scale_;
}

QPointF FieldView::widgetAt(double x, double depth) const {
  if (vtk_section()) const_cast<FieldView*>(this)->sync_view();
  return {0.5 * width() + (x - focus_x_) * scale_, 0.5 * height() - (-depth - focus_y_) * scale_};
}

std::optional<std::array<double, 2>> FieldView::worldAt(QPointF pos) const {
  if (!has_frame_ || revolved_) return std::nullopt;
  if (vtk_section()) const_cast<FieldView*>(this)->sync_view();
  const double x = focus_x_ + (pos.x() - 0.5 * width()) / scale_;
  const double depth = -(focus_y_ - (pos.y() - 0.5 * height()) / scale_);
  if (x < rect_[0] || x > rect_[1] || depth < 0 || depth > depth_shown_) return std::nullopt;
  return std::array<double, 2>{x, depth};
}

void FieldView::resizeEvent(QResizeEvent*) {
  if (!user_view_ && !vtk_section()) fit_view();
  dirty_ = true;
  if (vtk_) vtk_->dirty = true;
}

void FieldView::sync_view() {
  if (!vtk_section() || revolved_) return;
  vtkCamera* cam = vtk_->scene.renderer()->GetActiveCamera();
  double fp[3];
  cam->GetFocalPoint(fp);
  focus_x_ = fp[0];
  focus_y_ = fp[1];
  scale_ = 0.5 * std::max(1, height()) / std::max(1e-12, cam->GetParallelScale());
}

void FieldView::apply_view() {
  if (!vtk_section() || revolved_) return;
  vtkCamera* cam = vtk_->scene.renderer()->GetActiveCamera();
  cam->SetFocalPoint(focus_x_, focus_y_, 0);
  cam->SetPosition(focus_x_, focus_y_, 10);
  cam->SetParallelScale(0.5 * std::max(1, height()) / scale_);
}

// The picture: the VTK render (the section's labels drawn over it) or the
// painted one, then the markers.
void FieldView::compose(QPainter& p) {
  text_log_.clear();
  if ((revolved_ && vtk_) || vtk_section()) { // painter mode's 3-D view: draw()
    if (vtk_->dirty) render_vtk();
    p.drawImage(0, 0, vtk_->image);
    sync_view();
    if (!revolved_) draw_labels(p);
  } else {
    draw(p);
  }
  draw_markers(p);
}

void FieldView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  compose(p);
  if (dirty_) {
    dirty_ = false;
    ++renders_;
    emit rendered();
  }
}

QImage FieldView::grabView() {
  QImage out(size(), QImage::Format_RGB32);
  QPainter p(&out);
  compose(p);
  return out;
}

QImage FieldView::grabView(const QSize& size) {
  const QSize shown = this->size();
  if (size.isEmpty() || size == shown) return grabView();
  resize(size);
  QImage out = grabView();
  resize(shown);
  return out;
}

void FieldView::setColourBarCache(bool on) {
  if (bar_cache_ == on) return;
  bar_cache_ = on;
  bar_image_ = QImage();
  update();
}

void FieldView::setLineStraightening(bool on) {
  if (straighten_lines_ == on) return;
  straighten_lines_ = on;
  update();
}

void FieldView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0) return;
  if (revolved_) {
    revolvedScene()->zoom(std::pow(1.15, steps));
    if (painter_revolved_) painter_revolved_->dirty = true;
    request();
    event->accept();
    return;
  }
  // Zoom about the cursor: the world point under it stays.
  sync_view();
  const double factor = std::pow(1.15, steps);
  const QPointF c = event->position();
  const double wx = focus_x_ + (c.x() - 0.5 * width()) / scale_;
  const double wy = focus_y_ - (c.y() - 0.5 * height()) / scale_;
  scale_ *= factor;
  focus_x_ = wx - (c.x() - 0.5 * width()) / scale_;
  focus_y_ = wy + (c.y() - 0.5 * height()) / scale_;
  user_view_ = true;
  apply_view();
  request();
  event->accept();
}

void FieldView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton || event->button() == Qt::MiddleButton) {
    dragging_ = true;
    dragged_ = false;
    last_ = press_ = event->position().toPoint();
  }
}

void FieldView::mouseMoveEvent(QMouseEvent* event) {
  if (!dragging_) return;
  const QPoint pos = event->position().toPoint();
  if (!dragged_ && (pos - press_).manhattanLength() < 4) return;
  if (!dragged_) setCursor(Qt::ClosedHandCursor);
  dragged_ = true;
  const QPoint d = pos - last_;
  last_ = pos;
  if (revolved_) { // orbit: a drag across the view turns by about 180 degrees
    revolvedScene()->rotate(-180.0 * d.x() / std::max(1, width()), 180.0 * d.y() / std::max(1, height()));
    if (painter_revolved_) painter_revolved_->dirty = true;
    request();
    return;
  }
  sync_view();
  focus_x_ -= d.x() / scale_;
  focus_y_ += d.y() / scale_;
  user_view_ = true;
  apply_view();
  request();
}

void FieldView::mouseReleaseEvent(QMouseEvent* event) {
  const bool click = dragging_ && !dragged_ && event->button() == Qt::LeftButton;
  dragging_ = false;
  unsetCursor();
  if (click)
    if (const auto w = worldAt(event->position())) emit clicked((*w)[0], (*w)[1]);
}

void FieldView::mouseDoubleClickEvent(QMouseEvent*) {
  resetCamera();
}

} // namespace indentlab::gui
