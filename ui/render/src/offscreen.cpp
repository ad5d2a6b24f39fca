// OffscreenRenderer: a vtkGenericOpenGLRenderWindow driven on a context of our
// own (OSMesa or surfaceless EGL). See offscreen.hpp for the why.

#include "indentlab/ui/offscreen.hpp"

#include <vtk_glew.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>

#include "offscreen_context.hpp"

extern "C" int indentlab_gl_shims_installed() __attribute__((weak));

namespace indentlab::ui {

namespace {

std::string gl_string(GLenum what) {
  const GLubyte* s = glGetString(what);
  return s ? reinterpret_cast<const char*>(s) : "";
}

} // namespace

std::vector<std::string> offscreen_backends() {
  std::vector<std::string> b;
#ifdef INDENTLAB_HAVE_OSMESA
  b.emplace_back("osmesa");
#endif
#ifdef INDENTLAB_HAVE_EGL
  b.emplace_back("egl");
#endif
  return b;
}

struct OffscreenRenderer::Impl {
  int width = 0, height = 0;
  std::unique_ptr<detail::GlContext> context;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkCallbackCommand> make_current;
  std::string description;
  std::vector<unsigned char> scratch; // render_into's bottom-up rows

  static void on_make_current(vtkObject*, unsigned long, void* client, void*) {
    static_cast<Impl*>(client)->context->make_current();
  }
};

OffscreenRenderer::OffscreenRenderer(int width, int height, const std::string& backend)
    : impl_(std::make_unique<Impl>()) {
  INDENTLAB_VERIFY(width > 0 && height > 0 && width <= 16384 && height <= 16384, "size",
                   "frame size " << width << "x" << height << " must be 1..16384 pixels each way");
  INDENTLAB_VERIFY(backend == "auto" || backend == "osmesa" || backend == "egl", "backend",
                   "'" << backend << "' is not a backend; allowed: osmesa, egl, auto");
  if (!indentlab_gl_shims_installed)
    throw RenderError("offscreen rendering needs the GL shims in the executable (CMake: "
                      "indentlab_use_offscreen(<target>))");
  impl_->width = width;
  impl_->height = height;

  std::string tried;
  const std::vector<std::string> order =
      backend == "auto" ? std::vector<std::string>{"osmesa", "egl"} : std::vector<std::string>{backend};
  for (const auto& b : order) {
    std::string why;
    auto ctx =
        b == "osmesa" ? detail::make_osmesa_context(width, height, why) : detail::make_egl_context(why);
    if (ctx) {
      // Entry points VTK calls directly must reach this context.
      const std::string version = gl_string(GL_VERSION);
      if (version.empty()) {
        why = "glGetString(GL_VERSION) is null with the context current (GL lookup order?)";
      } else {
        impl_->context = std::move(ctx);
        impl_->description = b + " (" + gl_string(GL_RENDERER) + ", GL " + version + ")";
        break;
      }
    }
    tried += (tried.empty() ? "" : "; ") + b + ": " + why;
  }
  if (!impl_->context) throw RenderError("no offscreen OpenGL backend works: " + tried);

  auto& win = impl_->window;
  win = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  win->SetOwnContext(false);
  win->SetSize(width, height);
  win->SetMultiSamples(0);
  win->SetFrameBlitModeToNoBlit();
  win->SetIsDirect(1);
  win->SetSupportsOpenGL(1);
  win->SetIsCurrent(true);
  win->SetReadyForRendering(true);
  win->SetMapped(1);
  win->SetOffScreenRendering(1);
  impl_->make_current->SetCallback(&Impl::on_make_current);
  impl_->make_current->SetClientData(impl_.get());
  win->AddObserver(vtkCommand::WindowMakeCurrentEvent, impl_->make_current);
  win->OpenGLInit();
}

OffscreenRenderer::~OffscreenRenderer() {
  if (impl_ && impl_->window) {
    impl_->context->make_current();
    impl_->window->Finalize();
    impl_->window = nullptr;
  }
}

std::string OffscreenRenderer::backend_name() const {
  return impl_->context->name();
}
std::string OffscreenRenderer::backend_description() const {
  return impl_->description;
}
int OffscreenRenderer::width() const {
  return impl_->width;
}
int OffscreenRenderer::height() const {
  return impl_->height;
}
vtkRenderWindow* OffscreenRenderer::window() {
  return impl_->window;
}

RgbaImage OffscreenRenderer::render() {
  impl_->context->make_current();
  auto& win = impl_->window;
  win->SetSwapBuffers(true); // the pixels are read from the display framebuffer
  win->Render();
  vtkNew<vtkUnsignedCharArray> pixels;
  const int w = impl_->width, h = impl_->height;
  if (win->GetRGBACharPixelData(0, 0, w - 1, h - 1, 1, pixels, 0) == VTK_ERROR ||
      pixels->GetNumberOfTuples() != static_cast<vtkIdType>(w) * h)
    throw RenderError("reading the rendered pixels back failed");
  RgbaImage image;
  image.width = w;
  image.height = h;
  image.rgba.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
  const unsigned char* src = pixels->GetPointer(0);
  const size_t row = static_cast<size_t>(w) * 4;
  for (int y = 0; y < h; ++y) // GL rows are bottom-up
    std::memcpy(image.rgba.data() + static_cast<size_t>(y) * row, src + static_cast<size_t>(h - 1 - y) * row,
                row);
  // The frame is opaque: translucent actors leave alpha < 1 in the buffer.
  for (size_t k = 3; k < image.rgba.size(); k += 4)
    image.rgba[k] = 255;
  return image;
}

void OffscreenRenderer::render_png(const std::string& path) {
  write_png(render(), path);
}

void OffscreenRenderer::release_context() {
  impl_->context->done_current();
}

void OffscreenRenderer::resize(int width, int height) {
  INDENTLAB_VERIFY(width > 0 && height > 0 && width <= 16384 && height <= 16384, "size",
                   "frame size " << width << "x" << height << " must be 1..16384 pixels each way");
  if (width == impl_->width && height == impl_->height) return;
  impl_->width = width;
  impl_->height = height;
  impl_->context->make_current();
  impl_->window->SetSize(width, height);
}

void OffscreenRenderer::render_into(unsigned char* pixels, PixelOrder order) {
  impl_->context->make_current();
  auto& win = impl_->window;
  // No Frame() copy: with buffer swapping on, every Render() ends by blitting
  // the render framebuffer's colour and depth into the display framebuffer
  // (under llvmpipe a full-viewport copy of each); read the render
  // framebuffer itself.
  win->SetSwapBuffers(false);
  win->Render();
  const int w = impl_->width, h = impl_->height;
  const size_t row = static_cast<size_t>(w) * 4;
  impl_->scratch.resize(row * static_cast<size_t>(h));
  vtkOpenGLFramebufferObject* fbo = win->GetRenderFramebuffer();
  if (!fbo) throw RenderError("VTK has no render framebuffer to read");
  fbo->Bind(GL_READ_FRAMEBUFFER);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  const bool bgra = order == PixelOrder::BgraOpaque;
  glReadPixels(0, 0, w, h, bgra ? GL_BGRA : GL_RGBA, GL_UNSIGNED_BYTE, impl_->scratch.data());
  fbo->UnBind(GL_READ_FRAMEBUFFER);
  const unsigned char* src = impl_->scratch.data();
  for (int y = 0; y < h; ++y) { // GL rows are bottom-up
    unsigned char* dst = pixels + static_cast<size_t>(y) * row;
    std::memcpy(dst, src + static_cast<size_t>(h - 1 - y) * row, row);
    if (bgra) // opaque: the background is cleared with alpha 0
      for (size_t k = 3; k < row; k += 4)
        dst[k] = 255;
  }
}

} // namespace indentlab::ui
