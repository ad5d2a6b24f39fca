#pragma once
// Internal: the GL contexts behind OffscreenRenderer (offscreen_osmesa.cpp,
// offscreen_egl.cpp). Not installed.

#include <memory>
#include <string>

namespace indentlab::ui::detail {

/// An OpenGL 3.2+ core context that VTK can draw into (its own FBOs).
class GlContext {
public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  virtual bool is_current() const = 0;
  /// Not current on this thread any more (if it was).
  virtual void done_current() {}
  virtual const char* name() const = 0;
};

/// nullptr and why (one line) when the backend cannot be used here.
std::unique_ptr<GlContext> make_osmesa_context(int width, int height, std::string& why);
std::unique_ptr<GlContext> make_egl_context(std::string& why);

} // namespace indentlab::ui::detail
