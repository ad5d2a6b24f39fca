#include "painter_revolved.hpp"

#include <algorithm>
#include <cstring>
#include <exception>

namespace indentlab::gui::detail {

std::unique_ptr<PainterRevolved> PainterRevolved::make(std::string& why) {
  try {
    auto r = std::make_unique<ui::OffscreenRenderer>(64, 64, "osmesa");
    return std::unique_ptr<PainterRevolved>(new PainterRevolved(std::move(r)));
  } catch (const std::exception& e) {
    why = e.what();
    return nullptr;
  }
}

PainterRevolved::PainterRevolved(std::unique_ptr<ui::OffscreenRenderer> r) : renderer_(std::move(r)) {
  scene_.attach(renderer_->window());
}

void PainterRevolved::resize(QSize size) {
  const int w = std::max(1, size.width()), h = std::max(1, size.height());
  if (renderer_->width() != w || renderer_->height() != h) renderer_->resize(w, h);
}

QImage PainterRevolved::render() {
  const ui::RgbaImage im = renderer_->render();
  QImage out(im.width, im.height, QImage::Format_RGBA8888);
  for (int y = 0; y < im.height; ++y)
    std::memcpy(out.scanLine(y), &im.rgba[static_cast<size_t>(y) * im.width * 4],
                static_cast<size_t>(im.width) * 4);
  return out.convertToFormat(QImage::Format_RGB32);
}

} // namespace indentlab::gui::detail
