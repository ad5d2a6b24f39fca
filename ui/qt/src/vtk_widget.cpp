#include "indentlab/gui/vtk_widget.hpp"

#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>

namespace indentlab::gui {

QSurfaceFormat VtkWidget::defaultFormat() {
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

VtkWidget::VtkWidget(QWidget* parent) : QOpenGLWidget(parent) {
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window_->SetReadyForRendering(false);
  window_->SetFrameBlitModeToNoBlit();
  window_->SetMultiSamples(0);
  for (auto event : {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent,
                     vtkCommand::WindowFrameEvent})
    observers_.push_back(window_->AddObserver(event, this, &VtkWidget::on_window_event));
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(200, 150);
}

vtkGenericOpenGLRenderWindow* VtkWidget::renderWindow() const { return window_; }

VtkWidget::~VtkWidget() {
  // The context outlives this destructor's body (QOpenGLWidget destroys it):
  // drop the aboutToBeDestroyed connection first, or its lambda would call
  // into a half-destroyed VtkWidget.
  if (context()) disconnect(context(), nullptr, this, nullptr);
  makeCurrent();
  cleanup();
  doneCurrent();
  for (auto id : observers_) window_->RemoveObserver(id);
}

void VtkWidget::cleanup() {
  if (!initialized_) return;
  window_->Finalize(); // releases VTK's GL resources while the context is current
  window_->SetReadyForRendering(false);
  initialized_ = false;
}

void VtkWidget::initializeGL() {
  // The widget's context is current here. VTK shares it (it does not own it).
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    cleanup();
    doneCurrent();
  });
  window_->SetOwnContext(false);
  window_->SetForceMaximumHardwareLineWidth(1);
  window_->OpenGLInitContext();
  const qreal dpr = devicePixelRatioF();
  window_->SetSize(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
  initialized_ = true;
  render_pending_ = true;
}

void VtkWidget::resizeGL(int w, int h) {
  const qreal dpr = devicePixelRatioF();
  window_->SetSize(static_cast<int>(w * dpr), static_cast<int>(h * dpr));
  render_pending_ = true;
}

void VtkWidget::requestRender() {
  render_pending_ = true;
  update();
}

void VtkWidget::paintGL() {
  if (!initialized_) return;
  in_paint_ = true;
  const bool rendering = render_pending_;
  if (rendering) {
    window_->SetReadyForRendering(true);
    window_->Render();
    window_->SetReadyForRendering(false);
    render_pending_ = false;
    ++renders_;
  }
  in_paint_ = false;

  // Blit VTK's framebuffer into the widget's one, then make alpha opaque.
  QOpenGLExtraFunctions* f = context()->extraFunctions();
  const qreal dpr = devicePixelRatioF();
  const int w = static_cast<int>(width() * dpr), h = static_cast<int>(height() * dpr);
  f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const GLenum buffers[1] = {GL_COLOR_ATTACHMENT0};
  f->glDrawBuffers(1, buffers);
  const GLboolean scissor = f->glIsEnabled(GL_SCISSOR_TEST);
  if (scissor) {
    window_->GetState()->vtkglDisable(GL_SCISSOR_TEST);
    f->glDisable(GL_SCISSOR_TEST);
  }
  if (auto* fbo = window_->GetRenderFramebuffer()) {
    const int* size = fbo->GetLastSize();
    window_->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, w, h, GL_COLOR_BUFFER_BIT,
                                    GL_LINEAR);
  }
  GLboolean mask[4];
  f->glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  GLfloat clear[4];
  f->glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  f->glClearColor(0, 0, 0, 1);
  f->glViewport(0, 0, w, h);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(mask[0], mask[1], mask[2], mask[3]);
  f->glClearColor(clear[0], clear[1], clear[2], clear[3]);
  if (scissor) {
    window_->GetState()->vtkglEnable(GL_SCISSOR_TEST);
    f->glEnable(GL_SCISSOR_TEST);
  }
  if (rendering) emit rendered();
}

void VtkWidget::on_window_event(vtkObject*, unsigned long event, void* call_data) {
  switch (event) {
  case vtkCommand::WindowMakeCurrentEvent: {
    // Not QOpenGLWidget::makeCurrent(): it would rebind the widget's FBO in
    // the middle of VTK's render. Only make the context current on its own
    // surface when it is not.
    QOpenGLContext* ctx = context();
    if (ctx && QOpenGLContext::currentContext() != ctx) ctx->makeCurrent(ctx->surface());
    break;
  }
  case vtkCommand::WindowIsCurrentEvent: {
    bool& current = *static_cast<bool*>(call_data);
    current = context() && QOpenGLContext::currentContext() == context();
    break;
  }
  case vtkCommand::WindowFrameEvent:
    // A render started outside paintGL (e.g. by an exporter): show it.
    if (!in_paint_) update();
    break;
  default: break;
  }
}

} // namespace indentlab::gui
