#pragma once
/// @file offscreen.hpp
/// Offscreen rendering of FieldScene (and SurfacePlots) into RGBA pixels and
/// PNG files, without an X server. Backends:
///   - "osmesa": Mesa's software OSMesa, an OpenGL 3.2+ core context on a
///     memory buffer. Debian's VTK 9.1 is GLX-only, so this needs the GL
///     shims of gl_shims.cpp compiled into the executable, exported with
///     -rdynamic, and libOSMesa ahead of libGL in the lookup order: use the
///     CMake function indentlab_use_offscreen(<exe>). Checked at start-up.
///   - "egl": Mesa's surfaceless EGL platform (EGL_PLATFORM_SURFACELESS_MESA),
///     an OpenGL 3.2 core context without a surface; VTK draws into its own
///     framebuffer objects. Reaches a GPU where there is one.
///   - "auto": the first of osmesa, egl that works.
/// One offscreen renderer at a time per process (GLEW keeps one set of GL
/// entry points, loaded when a renderer is created).

#include <memory>
#include <string>
#include <vector>

#include "indentlab/error.hpp"

class vtkRenderWindow;

namespace indentlab::ui {

/// No usable offscreen backend, or a failed read-back / PNG write.
class RenderError : public Error {
public:
  using Error::Error;
};

/// 8-bit RGBA pixels, rows from top to bottom.
struct RgbaImage {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba; ///< width*height*4
};

/// Write/read PNG (RGBA). Throw RenderError.
void write_png(const RgbaImage& image, const std::string& path);
RgbaImage read_png(const std::string& path);

/// How two images differ: per channel (RGB) mean absolute difference (0..255)
/// and the fraction of pixels where some channel differs by more than tol.
struct ImageDifference {
  bool same_size = false;
  double mean_abs = 0;
  double differing_fraction = 0;
};
ImageDifference compare_images(const RgbaImage& a, const RgbaImage& b, int tol = 24);
/// Number of distinct RGB colours (a blank frame has one or two).
int distinct_colours(const RgbaImage& image);

/// Names of the backends compiled in ("osmesa", "egl").
std::vector<std::string> offscreen_backends();

class OffscreenRenderer {
public:
  /// width, height in pixels (> 0); backend "osmesa", "egl" or "auto".
  /// Throws InputError("backend", ...) for an unknown name, RenderError when
  /// the backend (or, for auto, every backend) cannot make a working GL
  /// 3.2 context; the message says why and what was tried.
  OffscreenRenderer(int width, int height, const std::string& backend = "auto");
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// "osmesa" or "egl".
  std::string backend_name() const;
  /// The backend with GL_VENDOR/GL_RENDERER/GL_VERSION, e.g.
  /// "osmesa (Mesa llvmpipe (LLVM 15.0.6, 256 bits), GL 4.5 (Core Profile) Mesa 22.3.6)".
  std::string backend_description() const;
  int width() const;
  int height() const;

  /// The render window to attach scenes to (FieldScene::attach). Owned.
  vtkRenderWindow* window();
  /// Render every attached renderer and read the pixels back.
  RgbaImage render();
  /// render() then write_png().
  void render_png(const std::string& path);

  /// A new frame size (1..16384 pixels each way).
  void resize(int width, int height);
  /// Byte order of render_into's pixels: R, G, B, A (alpha as rendered), or
  /// B, G, R, 255: a 32-bit 0xffRRGGBB word on a little-endian machine
  /// (QImage::Format_RGB32, which Qt paints without a conversion).
  enum class PixelOrder { Rgba, BgraOpaque };
  /// Render every attached renderer and copy the pixels into `pixels`
  /// (width() * height() * 4 bytes, rows from top to bottom) straight from
  /// VTK's render framebuffer: VTK's copy of each frame into its display
  /// framebuffer is skipped (SetSwapBuffers(false); render() turns it back
  /// on). For a host that paints the pixels itself (the GUI's field view).
  /// Throws RenderError.
  void render_into(unsigned char* pixels, PixelOrder order = PixelOrder::Rgba);
  /// Leave the renderer's context not current on this thread (the next call
  /// makes it current again). A thread with an EGL context current cannot
  /// make a GLX one current (libglvnd), so a host that may hold both kinds
  /// releases each after use.
  void release_context();

  struct Impl;

private:
  std::unique_ptr<Impl> impl_;
};

} // namespace indentlab::ui
