#pragma once
/// @file painter_revolved.hpp
/// The revolved 3-D view of the painter fallback: where
/// the field view has no OpenGL context of its own, the revolved scene
/// (ui::RevolvedScene, the exporter's) is rendered offscreen through OSMesa
/// (ui::OffscreenRenderer) into an image that the painter draws.

#include <memory>
#include <string>

#include <QImage>
#include <QSize>

#include "indentlab/frame.hpp"
#include "indentlab/ui/field_scene.hpp"
#include "indentlab/ui/offscreen.hpp"
#include "indentlab/ui/revolved_scene.hpp"

namespace indentlab::gui::detail {

class PainterRevolved {
public:
  /// An OSMesa renderer of the revolved scene; nullptr (and `why` set) where
  /// none can be made.
  static std::unique_ptr<PainterRevolved> make(std::string& why);
  ui::RevolvedScene& scene() { return scene_; }
  /// A new image size (update the scene after it: its fonts follow the size).
  void resize(QSize size);
  /// The scene as of its last update(), in Format_RGB32.
  QImage render();

private:
  explicit PainterRevolved(std::unique_ptr<ui::OffscreenRenderer> r);
  std::unique_ptr<ui::OffscreenRenderer> renderer_;
  ui::RevolvedScene scene_;
};

} // namespace indentlab::gui::detail
