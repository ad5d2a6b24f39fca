#include "indentlab/gui/field_view.hpp"

#include "painter_revolved.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "indentlab/analytic.hpp"
#include "indentlab/gui/plot.hpp"
#include "indentlab/ui/field_style.hpp"
#include "indentlab/ui/offscreen.hpp"

namespace indentlab::gui {
namespace {

QColor rgb(double r, double g, double b, double a = 1.0) {
  return QColor::fromRgbF(float(r), float(g), float(b), float(a));
}

// The colours of the VTK scene (ui/render/src/field_scene.cpp).
const QColor kPunchBody = rgb(0.46, 0.50, 0.58, 0.85), kPunchFace = rgb(0.80, 0.83, 0.88),
             kSurface = rgb(0.72, 0.74, 0.78), kContact = rgb(1.00, 0.82, 0.25),
             kWaveP = rgb(0.55, 0.95, 0.85), kWaveS = rgb(0.98, 0.55, 0.85), kText = rgb(0.93, 0.94, 0.96),
             kBarText = rgb(0.85, 0.86, 0.90);

} // namespace

// The painter fallback's revolved view (painter_revolved.cpp): the scene
// rendered through OSMesa into an image, again when the state or size changed.
struct FieldView::PainterRevolved {
  std::unique_ptr<detail::PainterRevolved> r;
  QImage image;
  bool dirty = true;
};

// The VTK path: a render window on a context of our own, a surfaceless EGL
// one (egl) or Qt's with an offscreen surface (ctx, surface); VTK draws into
// its own framebuffer, read back after each render.
struct FieldView::Vtk {
  std::unique_ptr<ui::OffscreenRenderer> egl; // first: destroyed last (it finalizes the window)
  QOpenGLContext ctx;
  QOffscreenSurface surface;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkCallbackCommand> on_event;
  ui::FieldScene scene;
  std::unique_ptr<ui::RevolvedScene> revolved; // built when first shown
  QImage image;                                // the last render, top row first
  int w = 0, h = 0;
  bool dirty = true;

  // VTK asks to make its context current, or whether it is.
  static void event(vtkObject*, unsigned long id, void* client, void* call_data) {
    auto* v = static_cast<Vtk*>(client);
    if (id == vtkCommand::WindowMakeCurrentEvent) {
      if (QOpenGLContext::currentContext() != &v->ctx) v->ctx.makeCurrent(&v->surface);
    } else if (id == vtkCommand::WindowIsCurrentEvent) {
      *static_cast<bool*>(call_data) = QOpenGLContext::currentContext() == &v->ctx;
    }
  }
};

QSurfaceFormat FieldView::surfaceFormat() {
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(3, 2);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  f.setRedBufferSize(8);
  f.setGreenBufferSize(8);
  f.setBlueBufferSize(8);
  f.setAlphaBufferSize(8);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(0);
  f.setSamples(0);
  return f;
}

// EGL_PLATFORM_SURFACELESS_MESA: no X drawable behind the context; where
// Qt's GLX context cannot be made, or with INDENTLAB_FIELD_GL=egl. Under
// llvmpipe a render costs the same CPU time as on GLX (bench_gui --contexts,
// docs/gui.md). Needs the GL shims in the executable (indentlab_use_egl_view
// in CMake); without them OffscreenRenderer refuses.
bool FieldView::init_egl() {
  auto v = std::make_unique<Vtk>();
  try {
    v->egl = std::make_unique<ui::OffscreenRenderer>(std::max(1, width()), std::max(1, height()), "egl");
  } catch (const std::exception&) {
    return false;
  }
  v->window = vtkGenericOpenGLRenderWindow::SafeDownCast(v->egl->window());
  if (!v->window) return false;
  v->window->SetForceMaximumHardwareLineWidth(1); // as on the GLX path
  v->w = v->egl->width();
  v->h = v->egl->height();
  v->scene.attach(v->window);
  {
    // "OpenGL renderer string:  llvmpipe (...)" among VTK's report lines.
    const std::string report = v->window->ReportCapabilities();
    const std::string key = "OpenGL renderer string:";
    const size_t at = report.find(key);
    if (at != std::string::npos) {
      const size_t end = report.find('\n', at);
      gl_renderer_ = QString::fromStdString(report.substr(at + key.size(), end - at - key.size())).trimmed();
    }
  }
  v->egl->release_context();
  vtk_ = std::move(v);
  return true;
}

bool FieldView::init_vtk() {
  auto v = std::make_unique<Vtk>();
  v->ctx.setFormat(surfaceFormat());
  if (!v->ctx.create()) return false;
  const QSurfaceFormat fmt = v->ctx.format();
  if (fmt.majorVersion() * 10 + fmt.minorVersion() < 32) return false;
  v->surface.setFormat(fmt);
  v->surface.create();
  if (!v->surface.isValid() || !v->ctx.makeCurrent(&v->surface)) return false;
  v->window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  v->on_event->SetCallback(&Vtk::event);
  v->on_event->SetClientData(v.get());
  v->window->AddObserver(vtkCommand::WindowMakeCurrentEvent, v->on_event);
  v->window->AddObserver(vtkCommand::WindowIsCurrentEvent, v->on_event);
  v->window->SetOwnContext(false);
  v->window->SetReadyForRendering(false);
  v->window->SetFrameBlitModeToNoBlit();
  v->window->SetMultiSamples(0);
  // No Frame() copy: with buffer swapping on, every Render() ends by blitting
  // the render framebuffer's colour and depth into the display framebuffer
  // (under llvmpipe a full-viewport copy of each); the pixels are read from
  // the render framebuffer itself (render_vtk).
  v->window->SetSwapBuffers(false);
  v->window->SetForceMaximumHardwareLineWidth(1);
  v->window->OpenGLInitContext();
  if (const auto* r = v->ctx.functions()->glGetString(GL_RENDERER))
    gl_renderer_ = QString::fromLatin1(reinterpret_cast<const char*>(r));
  v->w = std::max(1, width());
  v->h = std::max(1, height());
  v->window->SetSize(v->w, v->h);
  v->scene.attach(v->window);
  v->ctx.doneCurrent();
  vtk_ = std::move(v);
  return true;
}

void FieldView::render_vtk() {
  Vtk& v = *vtk_;
  if (!v.egl) v.ctx.makeCurrent(&v.surface);
  const int w = std::max(1, width()), h = std::max(1, height());
  if (w != v.w || h != v.h) {
    v.w = w;
    v.h = h;
    if (v.egl)
      v.egl->resize(w, h);
    else
      v.window->SetSize(w, h);
    if (has_frame_) { // fonts and camera follow the size
      if (revolved_)
        v.revolved->update(frame_, options_, sphere_radius_);
      else if (!paint_section_)
        v.scene.update(frame_, options_);
    }
  }
  if (v.egl) {
    // 0xffRRGGBB words: QPainter copies them into the window's backing store
    // as they are (RGBA bytes it converted first, in a thread pool).
    if (v.image.width() != w || v.image.height() != h || v.image.format() != QImage::Format_RGB32)
      v.image = QImage(w, h, QImage::Format_RGB32);
    v.egl->render_into(v.image.bits(), ui::OffscreenRenderer::PixelOrder::BgraOpaque); // top row first
    v.egl->release_context(); // as the GLX path's doneCurrent(): another view may use GLX
    v.dirty = false;
    return;
  }
  v.window->SetReadyForRendering(true);
  v.window->Render();
  v.window->SetReadyForRendering(false);
  // 0xffRRGGBB words (BGRA bytes): QPainter copies them into the window's
  // backing store as they are (RGBA bytes it converted first, in a thread pool).
  if (v.image.width() != w || v.image.height() != h || v.image.format() != QImage::Format_RGB32)
    v.image = QImage(w, h, QImage::Format_RGB32);
  QOpenGLExtraFunctions* f = v.ctx.extraFunctions();
  vtkOpenGLFramebufferObject* fbo = v.window->GetRenderFramebuffer();
  fbo->Bind(GL_READ_FRAMEBUFFER);
  f->glReadBuffer(GL_COLOR_ATTACHMENT0);
  f->glPixelStorei(GL_PACK_ALIGNMENT, 4);
  f->glReadPixels(0, 0, w, h, GL_BGRA, GL_UNSIGNED_BYTE, v.image.bits());
  fbo->UnBind(GL_READ_FRAMEBUFFER);
  v.ctx.doneCurrent();
  for (int y = 0; y < h; ++y) { // opaque: the background is cleared with alpha 0
    auto* row = reinterpret_cast<QRgb*>(v.image.scanLine(y));
    for (int x = 0; x < w; ++x)
      row[x] |= 0xff000000u;
  }
  v.image.mirror(false, true); // GL rows are bottom-up
  v.dirty = false;
}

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
  // 1500 x 950 against VTK's 15-25 ms under llvmpipe, docs/gui.md), VTK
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
  const bool geometry_changed = mirror_ != o.mirror || xmax_ != (nx - 1) * h || depth_shown_ != jmax * h;
  mirror_ = o.mirror;
  xmax_ = (nx - 1) * h;
  depth_shown_ = jmax * h;
  const double top = 0.16 * std::max(depth_shown_, xmax_ * 0.5);
  rect_ = {mirror_ ? -xmax_ : 0.0, xmax_, -depth_shown_, top};

  if (revolved_ && (vtk_ || painter_revolved_)) { // only the view shown is updated
    revolvedScene()->update(f, o, sphere_radius_);
    range_ = revolvedScene()->colour_range();
    if (painter_revolved_) painter_revolved_->dirty = true;
    return;
  }
  if (vtk_section()) { // the VTK scene maps the field itself
    vtk_->scene.update(f, o);
    range_ = vtk_->scene.colour_range();
    return;
  }
  // Colour range; the image is resampled at paint time, for the pixels the
  // view shows (draw()).
  const bool is_signed = field_is_signed(f.field) || difference_mode_;
  if (o.follow_range)
    range_ = ui::follow_colour_range(f, rows, is_signed);
  else
    range_ = {o.range_min, o.range_max > o.range_min ? o.range_max : o.range_min + 1e-12};
  ++frame_serial_;
  if (geometry_changed) user_view_ = false;
  if (!user_view_) fit_view();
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

void FieldView::draw_markers(QPainter& p) {
  if (revolved_) return; // receivers are points of the section
  p.setRenderHint(QPainter::Antialiasing, true);
  for (const FieldMarker& mk : markers_) {
    const QPointF c = widgetAt(mk.x, mk.depth);
    p.setPen(QPen(Qt::black, 1.5));
    p.setBrush(mk.colour);
    p.drawEllipse(c, 5, 5);
    p.setBrush(Qt::NoBrush);
    if (!mk.label.isEmpty()) {
      p.setPen(mk.colour);
      p.drawText(c + QPointF(8, -6), mk.label);
    }
  }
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

void FieldView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  if ((revolved_ && vtk_) || vtk_section()) { // painter mode's 3-D view: draw()
    if (vtk_->dirty) render_vtk();
    p.drawImage(0, 0, vtk_->image);
    sync_view();
    if (!revolved_) draw_labels(p);
  } else {
    draw(p);
  }
  draw_markers(p);
  if (dirty_) {
    dirty_ = false;
    ++renders_;
    emit rendered();
  }
}

QImage FieldView::grabView() {
  QImage out(size(), QImage::Format_RGB32);
  QPainter p(&out);
  if ((revolved_ && vtk_) || vtk_section()) { // painter mode's 3-D view: draw()
    if (vtk_->dirty) render_vtk();
    p.drawImage(0, 0, vtk_->image);
    sync_view();
    if (!revolved_) draw_labels(p);
  } else {
    draw(p);
  }
  draw_markers(p);
  return out;
}

void FieldView::draw(QPainter& p) {
  if (revolved_ && painter_revolved_) {
    PainterRevolved& pr = *painter_revolved_;
    if (pr.image.size() != size()) { // fonts and camera follow the size
      pr.r->resize(size());
      if (has_frame_) revolvedScene()->update(frame_, options_, sphere_radius_);
      pr.dirty = true;
    }
    if (pr.dirty) {
      pr.image = pr.r->render();
      pr.dirty = false;
    }
    p.drawImage(0, 0, pr.image);
    return;
  }
  const ui::ViewOptions& o = options_;
  p.fillRect(rect(), rgb(o.background[0], o.background[1], o.background[2]));
  if (!has_frame_) return;
  const Frame& f = frame_;
  const double vw = width(), vh = height();
  const double h = f.h > 0 ? f.h : 1.0;
  const int nx = f.nx;
  auto W = [&](double x, double Y) {
    return QPointF(0.5 * vw + (x - focus_x_) * scale_, 0.5 * vh - (Y - focus_y_) * scale_);
  };
  const QRectF area(W(rect_[0], 0), W(rect_[1], rect_[2]));

  // The field at the pixels whose centres lie in the data rectangle (and in
  // the widget), each the bilinear interpolant of the nodes at its centre:
  // one colour lookup a pixel shown, whatever the grid.
  {
    const int q0 = std::max(0, static_cast<int>(std::ceil(area.left() - 0.5)));
    const int q1 = std::min(width() - 1, static_cast<int>(std::floor(area.right() - 0.5)));
    const int m0 = std::max(0, static_cast<int>(std::ceil(area.top() - 0.5)));
    const int m1 = std::min(height() - 1, static_cast<int>(std::floor(area.bottom() - 0.5)));
    if (q1 >= q0 && m1 >= m0) {
      const std::array<double, 6> key{
          static_cast<double>(frame_serial_), scale_, focus_x_, focus_y_, vw + 1e5 * q0 + 1e10 * q1,
          vh + 1e5 * m0 + 1e10 * m1};
      if (key != image_key_ || image_.isNull()) {
        image_key_ = key;
        if (image_.width() != q1 - q0 + 1 || image_.height() != m1 - m0 + 1)
          image_ = QImage(q1 - q0 + 1, m1 - m0 + 1, QImage::Format_RGB32);
        ui::PixelGrid g;
        g.step = 1.0 / scale_;
        g.x0 = focus_x_ + (q0 + 0.5 - 0.5 * vw) / scale_;
        g.Y0 = focus_y_ - (m0 + 0.5 - 0.5 * vh) / scale_;
        g.width = image_.width();
        g.height = image_.height();
        ui::resample_field(f, mirror_, rows_shown_, range_, field_is_signed(f.field) || difference_mode_, g,
                           reinterpret_cast<std::uint32_t*>(image_.bits()), image_.bytesPerLine() / 4);
      }
      image_at_ = QPoint(q0, m0);
      p.drawImage(image_at_, image_);
    }
  }

  const int base = std::max(11, static_cast<int>(vh / 38));
  QFont font = p.font();
  font.setPixelSize(base);
  font.setBold(true);
  p.setFont(font);
  const QFontMetricsF fm(font);
  const double rw = rect_[1] - rect_[0];
  auto inside = [&](double x, double Y) {
    return x >= rect_[0] && x <= rect_[1] && Y >= rect_[2] && Y <= rect_[3];
  };
  // A vertex less than 1 px (in x and in y) from the last one kept is left
  // out, the last one always kept: the surface and the punch face of the 4x
  // finer grid have 1601 points across ~950 px, and Qt's stroker of the
  // antialiased lines cost about 1 ms a redraw (callgrind: 9.5 M
  // instructions of the field view's 18 M).
  auto thin = [](QPolygonF& poly, QPointF q) {
    if (poly.size() < 2) {
      poly.append(q);
      return;
    }
    const QPointF d = q - poly[poly.size() - 2];
    if (std::fabs(d.x()) < 1.0 && std::fabs(d.y()) < 1.0)
      poly.back() = q; // the last point stays the newest
    else
      poly.append(q);
  };
  auto polyline = [&](const std::vector<std::array<double, 2>>& pts, const QPen& pen) {
    p.setPen(pen);
    QPolygonF poly;
    poly.reserve(static_cast<qsizetype>(pts.size()));
    for (const auto& q : pts)
      thin(poly, W(q[0], q[1]));
    p.drawPolyline(poly);
  };
  auto label = [&](const std::array<double, 2>& at, const QString& text, const QColor& c) {
    if (!inside(at[0], at[1]) || f.t <= 0) return;
    p.setPen(c);
    // As the VTK text actor: its lower left corner a little right and below.
    p.drawText(W(at[0] + 0.012 * rw, at[1] - 0.01 * rw) - QPointF(0, fm.descent()), text);
  };
  p.setRenderHint(QPainter::Antialiasing, true);
  p.save();
  p.setClipRect(QRectF(W(rect_[0], rect_[3]), W(rect_[1], rect_[2])));

  const int i0 = mirror_ ? -(nx - 1) : 0;
  const bool have_v = static_cast<int>(f.v.size()) == nx;
  const bool have_face = static_cast<int>(f.face.size()) == nx;
  // Surface (displaced by v; y into the solid is world -Y).
  if (nx > 0) {
    std::vector<std::array<double, 2>> line;
    line.reserve(static_cast<size_t>(nx - i0));
    for (int i = i0; i < nx; ++i)
      line.push_back({i * h, have_v ? -f.v[static_cast<size_t>(std::abs(i))] : 0.0});
    polyline(line, QPen(kSurface, 1.5));
  }
  // P and S fronts.
  const double X = ui::shown_edge(f);
  std::array<double, 2> lp{0, 0}, ls{0, 0};
  if (o.show_wavefronts) {
    const auto P = ui::front_polyline(1.0, f.t, X, mirror_, &lp);
    const auto S = ui::front_polyline(std::sqrt(f.kappa), f.t, X, mirror_, &ls);
    if (!P.empty()) polyline(P, QPen(kWaveP, 1.5));
    if (!S.empty()) polyline(S, QPen(kWaveS, 1.5));
  }
  // Punch body between its face and the top of the view, and its face.
  const double top = rect_[3];
  if (o.show_punch && have_face) {
    QPolygonF body;
    std::vector<std::array<double, 2>> face;
    for (int i = i0; i < nx; ++i) {
      const double y = std::min(-f.face[static_cast<size_t>(std::abs(i))], top);
      thin(body, W(i * h, y));
      face.push_back({i * h, y});
    }
    body.append(W((nx - 1) * h, top));
    body.append(W(i0 * h, top));
    p.setPen(Qt::NoPen);
    p.setBrush(kPunchBody);
    p.drawPolygon(body);
    p.setBrush(Qt::NoBrush);
    polyline(face, QPen(kPunchFace, 2.0));
  }
  // Contact region on the face.
  if (o.show_contact && X >= 0 && have_face) {
    auto fy = [&](double x) { // the face between nodes, linear
      const double s = std::fabs(x) / h;
      const int a = std::min(nx - 1, static_cast<int>(s));
      const int b = std::min(nx - 1, a + 1);
      const double w = s - a;
      return -((1 - w) * f.face[static_cast<size_t>(a)] + w * f.face[static_cast<size_t>(b)]);
    };
    std::vector<std::array<double, 2>> line;
    if (X < 0.5 * h) { // a point contact: a short mark
      line = {{-0.5 * h, fy(0)}, {0.5 * h, fy(0)}};
    } else {
      const int ie = std::min(nx - 1, static_cast<int>(std::floor(X / h)));
      if (mirror_) line.push_back({-X, fy(X)});
      for (int i = mirror_ ? -ie : 0; i <= ie; ++i)
        line.push_back({i * h, fy(i * h)});
      line.push_back({X, fy(X)});
    }
    QPen pen(kContact, 5.0);
    pen.setCapStyle(Qt::FlatCap);
    polyline(line, pen);
  }
  // Rayleigh point cR t: a small triangle pointing at the surface.
  const double xr = analytic::rayleigh_speed(f.kappa) * f.t;
  if (o.show_rayleigh && f.t > 0) {
    const double m = 0.018 * rw;
    for (double sx : {1.0, -1.0}) {
      if (sx < 0 && !mirror_) continue;
      const double x = sx * xr;
      if (!inside(x, 0)) continue;
      polyline({{x - 0.6 * m, 1.6 * m}, {x, 0.2 * m}, {x + 0.6 * m, 1.6 * m}, {x - 0.6 * m, 1.6 * m}},
               QPen(Qt::white, 2.5));
    }
  }
  p.restore();
  if (o.show_wavefronts) {
    label(lp, QStringLiteral("P"), kWaveP);
    label(ls, QStringLiteral("S"), kWaveS);
  }
  if (o.show_rayleigh) label({xr, 0.026 * rw}, QStringLiteral("R"), Qt::white);
  p.setRenderHint(QPainter::Antialiasing, false);
  draw_labels(p);
}

// The colour bar, its title, the time label and the caption: drawn here for
// both paths (the VTK scene leaves them to the host: VTK re-rendered their
// text through FreeType and rebuilt the bar's layout on every frame, as the
// range follows the data).
void FieldView::draw_labels(QPainter& p) {
  const ui::ViewOptions& o = options_;
  title_box_ = title_full_ = QRectF();
  if (!has_frame_) return;
  const Frame& f = frame_;
  const double vw = width(), vh = height();
  p.save();
  p.setRenderHint(QPainter::Antialiasing, false);
  QFont font = p.font();
  font.setPixelSize(std::max(11, static_cast<int>(vh / 38)));
  font.setBold(true);
  p.setFont(font);
  const QFontMetricsF fm(font);
  // Colour bar: the range in a power of ten that keeps the labels short,
  // ticks at 1-2-5 multiples.
  if (o.show_colour_bar) {
    double scale = 1;
    std::string title = ui::colour_bar_title(f.field, range_, &scale, f.geometry);
    if (difference_mode_) title = "\u0394 " + title; // a difference of two runs
    // The title (two lines: name, [unit]) ends at the bar's top, 0.18 of the
    // height down; in a view too low for that (below about 160 px) its top
    // is 2 px below the view's, and the bar starts under it.
    const QString title_text = QString::fromStdString(title);
    const double title_h =
        fm.boundingRect(QRectF(0, 0, vw, vh), Qt::AlignRight | Qt::AlignTop, title_text).height();
    const double title_bottom = std::max(0.18 * vh, 2.0 + title_h);
    const double bar_top = title_bottom, bar_bottom = std::max(bar_top + 8.0, 0.92 * vh);
    const QRectF bar(0.875 * vw, bar_top, std::max(8.0, 0.032 * vw), bar_bottom - bar_top);
    const auto& table = ui::colour_table(field_is_signed(f.field) || difference_mode_);
    // The 256 bins, non-antialiased rectangles (as the bar was drawn before
    // its cache): drawn into an image whose origin is the bar's corner
    // rounded down to a whole device pixel, the same pixels as drawn here.
    auto bins = [&](QPainter& q, QPointF origin) {
      for (int k = 0; k < 256; ++k) {
        const double y1 = bar.bottom() - bar.height() * k / 256.0,
                     y0 = bar.bottom() - bar.height() * (k + 1) / 256.0;
        q.fillRect(QRectF(bar.left() - origin.x(), y0 - origin.y(), bar.width(), y1 - y0 + 0.5),
                   QColor::fromRgb(table[static_cast<size_t>(k)]));
      }
    };
    if (!bar_cache_ || !p.transform().isIdentity()) {
      bins(p, QPointF(0, 0));
    } else {
      const double dpr = p.device() ? p.device()->devicePixelRatioF() : 1.0;
      const std::array<double, 5> key{bar.left(), bar.top(), bar.width(), bar.height(), dpr};
      if (bar_image_.isNull() || bar_table_ != &table || key != bar_key_) {
        bar_at_ = QPointF(std::floor(bar.left() * dpr) / dpr, std::floor(bar.top() * dpr) / dpr);
        const QSize px(static_cast<int>(std::ceil((bar.right() - bar_at_.x()) * dpr)) + 1,
                       static_cast<int>(std::ceil((bar.bottom() - bar_at_.y()) * dpr)) + 2);
        bar_image_ = QImage(px, QImage::Format_ARGB32_Premultiplied);
        bar_image_.setDevicePixelRatio(dpr);
        bar_image_.fill(Qt::transparent);
        QPainter q(&bar_image_);
        q.setRenderHint(QPainter::Antialiasing, false);
        bins(q, bar_at_);
        q.end();
        bar_table_ = &table;
        bar_key_ = key;
        ++bar_builds_;
      }
      p.drawImage(bar_at_, bar_image_);
    }
    font.setBold(false);
    p.setFont(font);
    p.setPen(kBarText);
    const Ticks t = nice_ticks(range_[0] * scale, range_[1] * scale, 4);
    for (size_t k = 0; k < t.values.size(); ++k) {
      const double y =
          bar.bottom() - (t.values[k] / scale - range_[0]) / (range_[1] - range_[0]) * bar.height();
      p.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 4, y));
      QString s = t.labels[k];
      if (t.exponent != 0) s = QString::number(t.values[k], 'g', 3);
      p.drawText(QRectF(bar.right() + 6, y - fm.height(), vw, 2 * fm.height()),
                 Qt::AlignLeft | Qt::AlignVCenter, s);
    }
    font.setBold(true);
    p.setFont(font);
    p.setPen(kText);
    // drawText clips to its rectangle: the old one, 0.11 of the height, cut
    // the first line off in views below about 240 px.
    const QRectF title_rect(0, title_bottom - title_h, 0.985 * vw, title_h);
    p.drawText(title_rect, Qt::AlignRight | Qt::AlignBottom, title_text, &title_full_);
    title_box_ = title_full_ & title_rect;
  }
  // Time label, caption.
  if (o.show_time_label) {
    const std::string text = ui::time_label_text(f, o.show_punch_state);
    QFont big = font;
    big.setPixelSize(std::max(13, static_cast<int>(vh / 28)));
    p.setFont(big);
    p.setPen(kText);
    p.drawText(QRectF(0.02 * vw, 0.012 * vh, vw, 0.06 * vh), Qt::AlignLeft | Qt::AlignVCenter,
               QString::fromStdString(text));
    if (!caption_.isEmpty()) {
      p.setPen(kContact);
      p.drawText(QRectF(0, 0.012 * vh, 0.84 * vw, 0.06 * vh), Qt::AlignRight | Qt::AlignVCenter, caption_);
    }
  }
  p.restore();
}

void FieldView::setColourBarCache(bool on) {
  if (bar_cache_ == on) return;
  bar_cache_ = on;
  bar_image_ = QImage();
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
