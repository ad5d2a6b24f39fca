// EGL backend of the offscreen renderer: Mesa's surfaceless platform,
// an OpenGL 3.2 core context without any surface. VTK renders into its own
// framebuffer objects, so no surface is needed.

#include "offscreen_context.hpp"

#ifdef INDENTLAB_HAVE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#endif

namespace indentlab::ui::detail {

#ifdef INDENTLAB_HAVE_EGL
namespace {

// The surfaceless display is one per process, and eglTerminate ends every
// context on it: terminated when its last context goes (the GUI may hold
// several field views at once).
int live_contexts = 0;

class EglContext final : public GlContext {
public:
  EglContext(EGLDisplay display, EGLContext ctx) : display_(display), ctx_(ctx) { ++live_contexts; }
  ~EglContext() override {
    if (eglGetCurrentContext() == ctx_)
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, ctx_);
    if (--live_contexts == 0) eglTerminate(display_);
  }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  bool bind() { return eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_) == EGL_TRUE; }
  void make_current() override {
    if (eglGetCurrentContext() != ctx_) bind();
  }
  bool is_current() const override { return eglGetCurrentContext() == ctx_; }
  void done_current() override {
    if (eglGetCurrentContext() == ctx_)
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  const char* name() const override { return "egl"; }

private:
  EGLDisplay display_;
  EGLContext ctx_;
};

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

} // namespace

std::unique_ptr<GlContext> make_egl_context(std::string& why) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_MESA_platform_surfaceless")) {
    why = "EGL has no EGL_MESA_platform_surfaceless";
    return nullptr;
  }
  auto get_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_display) {
    why = "EGL has no eglGetPlatformDisplayEXT";
    return nullptr;
  }
  EGLDisplay display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || eglInitialize(display, &major, &minor) != EGL_TRUE) {
    why = "eglInitialize failed on the surfaceless platform";
    return nullptr;
  }
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE,
                                   EGL_PBUFFER_BIT,
                                   EGL_RED_SIZE,
                                   8,
                                   EGL_GREEN_SIZE,
                                   8,
                                   EGL_BLUE_SIZE,
                                   8,
                                   EGL_ALPHA_SIZE,
                                   8,
                                   EGL_DEPTH_SIZE,
                                   24,
                                   EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_BIT,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  EGLConfig* pconfig = &config;
  if (eglChooseConfig(display, config_attribs, pconfig, 1, &count) != EGL_TRUE || count < 1) {
    // Surfaceless displays may offer no pbuffer configs: any GL config will do.
    const EGLint any_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    if (eglChooseConfig(display, any_attribs, pconfig, 1, &count) != EGL_TRUE || count < 1) pconfig = nullptr;
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    if (live_contexts == 0) eglTerminate(display);
    why = "eglBindAPI(EGL_OPENGL_API) failed";
    return nullptr;
  }
  const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                3,
                                EGL_CONTEXT_MINOR_VERSION,
                                2,
                                EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                EGL_NONE};
  EGLContext ctx =
      eglCreateContext(display, pconfig ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, ctx_attribs);
  if (ctx == EGL_NO_CONTEXT) {
    if (live_contexts == 0) eglTerminate(display);
    why = "eglCreateContext could not make an OpenGL 3.2 core context";
    return nullptr;
  }
  auto context = std::make_unique<EglContext>(display, ctx);
  if (!context->bind()) {
    why = "eglMakeCurrent without a surface failed";
    return nullptr;
  }
  return context;
}

#else

std::unique_ptr<GlContext> make_egl_context(std::string& why) {
  why = "built without EGL (libegl-dev)";
  return nullptr;
}

#endif

} // namespace indentlab::ui::detail
