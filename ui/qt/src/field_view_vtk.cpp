// The field view's VTK path (field_view.hpp): the GL context (surfaceless
// EGL or Qt's GLX on an offscreen surface), the render window on it, and a
// render read back into the image the widget draws.

#include <algorithm>
#include <memory>
#include <string>

#include <QOpenGLExtraFunctions>

#include <vtkOpenGLFramebufferObject.h>

#include "field_view_backends.hpp"
#include "indentlab/gui/field_view.hpp"

namespace indentlab::gui {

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
// docs/engineering/redraw_rate.md). Needs the GL shims in the executable (indentlab_use_egl_view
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
        v.revolved->update(frame_, scene_options_, sphere_radius_);
      else if (!paint_section_)
        v.scene.update(frame_, scene_options_);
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

} // namespace indentlab::gui
