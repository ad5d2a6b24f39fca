// GL symbol shims for offscreen rendering with Debian's VTK 9.1.
//
// Debian builds VTK 9.1 for GLX only: it loads every GL entry point through
// GLEW, and GLEW asks glXGetProcAddressARB, which knows nothing of an OSMesa
// context. Compiled into the executable (and exported with -rdynamic), the
// two definitions below take precedence over libGLX's and libGLEW's:
//   - glXGetProcAddressARB answers from OSMesaGetProcAddress while an OSMesa
//     context is current, from eglGetProcAddress while an EGL context is
//     current, and from the real libGLX otherwise;
//   - glxewInit (the GLX half of glewInit) succeeds without an X display.
// The GUI links a build of this file exporting only these symbols
// (indentlab_use_egl_view): its field view renders on surfaceless EGL, its
// painter fallback's 3-D view on OSMesa, and while neither context is
// current (its GLX path, Qt) the real GLX answers.

#include <dlfcn.h>

#ifdef INDENTLAB_HAVE_OSMESA
#include <GL/osmesa.h>
#endif
#ifdef INDENTLAB_HAVE_EGL
#include <EGL/egl.h>
#endif

extern "C" {

using IndentlabProc = void (*)();

__attribute__((visibility("default"))) IndentlabProc glXGetProcAddressARB(const unsigned char* name) {
  const char* n = reinterpret_cast<const char*>(name);
#ifdef INDENTLAB_HAVE_OSMESA
  if (OSMesaGetCurrentContext() != nullptr) return reinterpret_cast<IndentlabProc>(OSMesaGetProcAddress(n));
#endif
#ifdef INDENTLAB_HAVE_EGL
  if (eglGetCurrentContext() != EGL_NO_CONTEXT) return reinterpret_cast<IndentlabProc>(eglGetProcAddress(n));
#endif
  using Real = IndentlabProc (*)(const unsigned char*);
  static const Real real = reinterpret_cast<Real>(dlsym(RTLD_NEXT, "glXGetProcAddressARB"));
  return real != nullptr ? real(name) : nullptr;
}

/// GLEW's GLX extension loader: nothing to load offscreen; GLEW_OK.
__attribute__((visibility("default"))) unsigned int glxewInit() {
  return 0;
}

/// Lets the offscreen renderer check that these shims are in the executable.
__attribute__((visibility("default"))) int indentlab_gl_shims_installed() {
  return 1;
}

#ifdef INDENTLAB_HAVE_OSMESA
/// ... and that they answer for an OSMesa context (without it GLEW finds no
/// GL version under OSMesa and VTK crashes).
__attribute__((visibility("default"))) int indentlab_gl_shims_osmesa() {
  return 1;
}
#endif

} // extern "C"
