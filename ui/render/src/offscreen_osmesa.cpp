// OSMesa backend of the offscreen renderer: an OpenGL 3.2 core
// context on a memory buffer. VTK draws into its own framebuffer objects;
// the buffer is only there to make the context current.

#include <dlfcn.h>

#include <vector>

#include "offscreen_context.hpp"

#ifdef INDENTLAB_HAVE_OSMESA
#include <GL/osmesa.h>
#endif

namespace indentlab::ui::detail {

#ifdef INDENTLAB_HAVE_OSMESA
namespace {

class OsmesaContext final : public GlContext {
public:
  OsmesaContext(OSMesaContext ctx, int width, int height)
      : ctx_(ctx), width_(width), height_(height),
        buffer_(static_cast<size_t>(width) * static_cast<size_t>(height) * 4) {}
  ~OsmesaContext() override { OSMesaDestroyContext(ctx_); }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  bool bind() { return OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_) != 0; }
  void make_current() override {
    if (OSMesaGetCurrentContext() != ctx_) bind();
  }
  bool is_current() const override { return OSMesaGetCurrentContext() == ctx_; }
  const char* name() const override { return "osmesa"; }

private:
  OSMesaContext ctx_;
  int width_, height_;
  std::vector<unsigned char> buffer_;
};

} // namespace

std::unique_ptr<GlContext> make_osmesa_context(int width, int height, std::string& why) {
  // The GL entry points VTK calls directly (glGetString, glViewport, ...) must
  // resolve to libOSMesa, not to libglvnd's libGL/libOpenGL: if not, every
  // call goes to a dispatch table with no context and the frames are blank.
  void* self = dlopen(nullptr, RTLD_NOW);
  void* global = self ? dlsym(self, "glGetString") : nullptr;
  void* osmesa_lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_NOLOAD);
  if (!osmesa_lib) osmesa_lib = dlopen("libOSMesa.so", RTLD_NOW | RTLD_NOLOAD);
  void* mine = osmesa_lib ? dlsym(osmesa_lib, "glGetString") : nullptr;
  if (osmesa_lib) dlclose(osmesa_lib);
  if (self) dlclose(self);
  if (!mine || global != mine) {
    why = "libGL is ahead of libOSMesa in this executable's symbol lookup order (link it with "
          "indentlab_use_offscreen() in CMake); OSMesa frames would be blank";
    return nullptr;
  }
  // GLEW loads VTK's GL entry points through glXGetProcAddressARB: the
  // shims (gl_shims.cpp) must answer it from OSMesa, else GLEW finds no GL
  // version and VTK crashes.
  void* scope = dlopen(nullptr, RTLD_NOW);
  const bool shims = scope && dlsym(scope, "indentlab_gl_shims_osmesa") != nullptr;
  if (scope) dlclose(scope);
  if (!shims) {
    why = "this executable's GL shims do not answer for an OSMesa context (link it with "
          "indentlab_use_offscreen() or indentlab_use_egl_view() in CMake)";
    return nullptr;
  }
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         2,
                         0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) {
    why = "OSMesaCreateContextAttribs could not make an OpenGL 3.2 core context";
    return nullptr;
  }
  auto context = std::make_unique<OsmesaContext>(ctx, width, height);
  if (!context->bind()) {
    why = "OSMesaMakeCurrent failed";
    return nullptr;
  }
  return context;
}

#else

std::unique_ptr<GlContext> make_osmesa_context(int, int, std::string& why) {
  why = "built without OSMesa (libosmesa6-dev)";
  return nullptr;
}

#endif

} // namespace indentlab::ui::detail
