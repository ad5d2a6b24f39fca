// What the field view paints with QPainter (field_view.hpp): the section of
// the field resampled at the view's pixels with the surface, the wave fronts,
// the punch, the contact and the Rayleigh point over it (where VTK does not
// draw the section); the painter fallback's revolved view; and on both paths
// the colour bar, the time label, the caption and the receivers' markers.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <QApplication>
#include <QFontMetricsF>
#include <QPainter>
#include <QPolygonF>

#include "contact_paint.hpp"
#include "field_view_backends.hpp"
#include "indentlab/analytic.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/plot.hpp"
#include "indentlab/gui/polyline_clip.hpp"
#include "indentlab/gui/section_polyline.hpp"
#include "indentlab/ui/contact_bar.hpp"
#include "indentlab/ui/field_style.hpp"
#include "mach_lines_paint.hpp"

namespace indentlab::gui {
namespace {

QColor rgb(double r, double g, double b, double a = 1.0) {
  return QColor::fromRgbF(float(r), float(g), float(b), float(a));
}

// The colours of the VTK scene (ui/render/src/field_scene.cpp).
const QColor kPunchBody = rgb(0.46, 0.50, 0.58, 0.85), kPunchFace = rgb(0.80, 0.83, 0.88),
             kSurface = rgb(0.72, 0.74, 0.78), kContact = rgb(1.00, 0.82, 0.25),
             kWaveP = rgb(0.55, 0.95, 0.85), kWaveS = rgb(0.98, 0.55, 0.85), kText = rgb(0.93, 0.94, 0.96),
             kBarText = rgb(0.85, 0.86, 0.90);

/// The view of the section: the world data rectangle (x, Y with Y = -depth)
/// and its map to widget pixels, widget = centre + (world - focus) * scale,
/// Y up on screen.
struct SectionView {
  std::array<double, 4> rect; ///< xmin, xmax, Ymin, Ymax
  bool mirror;
  double focus_x, focus_y, scale;
  double vw, vh; ///< the widget's size in pixels
  QPointF at(double x, double Y) const {
    return QPointF(0.5 * vw + (x - focus_x) * scale, 0.5 * vh - (Y - focus_y) * scale);
  }
  bool inside(double x, double Y) const {
    return x >= rect[0] && x <= rect[1] && Y >= rect[2] && Y <= rect[3];
  }
};

/// The lines over the painted field: the displaced surface, the P and S
/// fronts, the punch, the contact region and the Rayleigh point; then
/// (letters(), after the view's labels) their letters outside the clip, each
/// left out where it would cover a text drawn before it.
class SectionLines {
public:
  SectionLines(QPainter& p, const Frame& f, const ui::ViewOptions& o, const SectionView& v,
               const QFontMetricsF& fm, DrawnTextLog& log, bool straighten)
      : p_(p), log_(log), straighten_(straighten), f_(f), o_(o), v_(v), fm_(fm), h_(f.h > 0 ? f.h : 1.0),
        whole_(f.whole_width()), x0_(whole_ ? f.x0 : 0.0), nx_(f.nx), i0_(v.mirror ? -(f.nx - 1) : 0),
        rw_(v.rect[1] - v.rect[0]), have_face_(static_cast<int>(f.face.size()) == f.nx),
        clip_(v.at(v.rect[0], v.rect[3]), v.at(v.rect[1], v.rect[2])) {}

  void draw() {
    p_.setRenderHint(QPainter::Antialiasing, true);
    p_.save();
    p_.setClipRect(clip_);
    surface();
    const double X = ui::shown_edge(f_);
    std::array<double, 2> lp{0, 0}, ls{0, 0};
    if (o_.show_wavefronts && !whole_) fronts(X, lp, ls); // a sliding punch's are its Mach fronts
    if (o_.show_punch && have_face_) punch();
    if (o_.show_contact && X >= 0 && have_face_ && whole_) contact_between(f_.contact_left, f_.contact_right);
    if (o_.show_contact && X >= 0 && have_face_ && !whole_) contact(X);
    const double xr = analytic::rayleigh_speed(f_.kappa) * f_.t;
    if (o_.show_rayleigh && f_.t > 0) rayleigh(xr);
    if (o_.show_mach_lines && whole_) mach_ = ui::mach_lines(f_);
    detail::paint_mach_lines(p_, mach_, [this](double x, double Y) { return v_.at(x, Y); });
    p_.restore();
    p_.setRenderHint(QPainter::Antialiasing, false);
    lp_ = lp;
    ls_ = ls;
    xr_ = xr;
  }

  void letters() {
    if (o_.show_wavefronts && !whole_) {
      label(lp_, QStringLiteral("P"), kWaveP);
      label(ls_, QStringLiteral("S"), kWaveS);
    }
    if (o_.show_rayleigh) label({xr_, 0.026 * rw_}, QStringLiteral("R"), Qt::white);
    detail::paint_mach_labels(
        p_, mach_, [this](double x, double Y) { return v_.at(x, Y); },
        [this](double x, double Y) { return v_.inside(x, Y); }, fm_, log_);
  }

private:
  /// The line through `pts` (world points) with `pen`: thinned, without the
  /// inner vertices of flat runs, and without its leading and trailing
  /// segments that lie beyond a side of the clip (polyline_span): a front
  /// that has left the view is not stroked at all. The same pixels
  /// (test_section_polyline): the square caps reach 0.71 of the pen's width
  /// from an end, inside the margin (half the width and 2 px) for the
  /// section's pens of at most 5 px.
  void polyline(const std::vector<std::array<double, 2>>& pts, const QPen& pen) {
    QPolygonF poly;
    poly.reserve(static_cast<qsizetype>(pts.size()));
    for (const auto& q : pts)
      append_thinned(poly, v_.at(q[0], q[1]));
    const QPolygonF line =
        straightened(without_flat_interior(poly), straighten_ ? kStraightenTolerance : 0.0);
    const PolylineSpan s = polyline_span(line, clip_, polyline_margin(pen));
    if (s.empty()) return;
    p_.setPen(pen);
    p_.drawPolyline(line.constData() + s.first, static_cast<int>(s.last - s.first + 1));
  }

  void label(const std::array<double, 2>& at, const QString& text, const QColor& c) {
    if (!v_.inside(at[0], at[1]) || f_.t <= 0) return;
    // As the VTK text actor: its lower left corner a little right and below.
    const QPointF base = v_.at(at[0] + 0.012 * rw_, at[1] - 0.01 * rw_) - QPointF(0, fm_.descent());
    const QRectF box(base.x(), base.y() - fm_.ascent(), fm_.horizontalAdvance(text), fm_.height());
    for (const DrawnText& t : log_.items())
      if (t.box.intersects(box)) return;
    p_.setPen(c);
    log_.draw(p_, base, text);
  }

  /// The surface, displaced by v (y into the solid is world -Y).
  void surface() {
    if (nx_ <= 0) return;
    const bool have_v = static_cast<int>(f_.v.size()) == nx_;
    std::vector<std::array<double, 2>> line;
    line.reserve(static_cast<size_t>(nx_ - i0_));
    for (int i = i0_; i < nx_; ++i)
      line.push_back({x0_ + i * h_, have_v ? -f_.v[static_cast<size_t>(std::abs(i))] : 0.0});
    polyline(line, QPen(kSurface, 1.5));
  }

  /// The P and S fronts from the contact edge X; lp, ls: where their letters go.
  void fronts(double X, std::array<double, 2>& lp, std::array<double, 2>& ls) {
    const auto P = ui::front_polyline(1.0, f_.t, X, v_.mirror, &lp);
    const auto S = ui::front_polyline(std::sqrt(f_.kappa), f_.t, X, v_.mirror, &ls);
    if (!P.empty()) polyline(P, QPen(kWaveP, 1.5));
    if (!S.empty()) polyline(S, QPen(kWaveS, 1.5));
  }

  /// The punch body between its face and the top of the view, and its face.
  void punch() {
    const double top = v_.rect[3];
    QPolygonF body;
    std::vector<std::array<double, 2>> face;
    for (int i = i0_; i < nx_; ++i) {
      const double y = std::min(-f_.face[static_cast<size_t>(std::abs(i))], top);
      append_thinned(body, v_.at(x0_ + i * h_, y));
      face.push_back({x0_ + i * h_, y});
    }
    body.append(v_.at(x0_ + (nx_ - 1) * h_, top));
    body.append(v_.at(x0_ + i0_ * h_, top));
    p_.setPen(Qt::NoPen);
    p_.setBrush(kPunchBody);
    p_.drawPolygon(straighten_ ? straightened(body, kStraightenTolerance) : body); // its outline, as a line's
    p_.setBrush(Qt::NoBrush);
    polyline(face, QPen(kPunchFace, 2.0));
  }

  /// The contact region |x| <= X on the face; a short mark for a point contact.
  void contact(double X) {
    if (contact_states()) return;
    auto fy = [&](double x) { // the face between nodes, linear
      const double s = std::fabs(x) / h_;
      const int a = std::min(nx_ - 1, static_cast<int>(s));
      const int b = std::min(nx_ - 1, a + 1);
      const double w = s - a;
      return -((1 - w) * f_.face[static_cast<size_t>(a)] + w * f_.face[static_cast<size_t>(b)]);
    };
    std::vector<std::array<double, 2>> line;
    if (X < 0.5 * h_) { // a point contact: a short mark
      line = {{-0.5 * h_, fy(0)}, {0.5 * h_, fy(0)}};
    } else {
      const int ie = std::min(nx_ - 1, static_cast<int>(std::floor(X / h_)));
      if (v_.mirror) line.push_back({-X, fy(X)});
      for (int i = v_.mirror ? -ie : 0; i <= ie; ++i)
        line.push_back({i * h_, fy(i * h_)});
      line.push_back({X, fy(X)});
    }
    QPen pen(kContact, 5.0);
    pen.setCapStyle(Qt::FlatCap);
    polyline(line, pen);
  }

  /// A whole-width frame's contact [xl, xr] on the face (node i at x0 + i h);
  /// a short mark about its centre for a point contact.
  void contact_between(double xl, double xr) {
    if (contact_states()) return;
    auto fy = [&](double x) { // the face between nodes, linear
      const double s = std::clamp((x - x0_) / h_, 0.0, nx_ - 1.0);
      const int a = std::min(nx_ - 1, static_cast<int>(s));
      const int b = std::min(nx_ - 1, a + 1);
      const double w = s - a;
      return -((1 - w) * f_.face[static_cast<size_t>(a)] + w * f_.face[static_cast<size_t>(b)]);
    };
    std::vector<std::array<double, 2>> line;
    if (xr - xl < h_) {
      const double c = 0.5 * (xl + xr);
      line = {{c - 0.5 * h_, fy(c)}, {c + 0.5 * h_, fy(c)}};
    } else {
      line.push_back({xl, fy(xl)});
      for (int i = 0; i < nx_; ++i)
        if (const double x = x0_ + i * h_; x > xl && x < xr) line.push_back({x, fy(x)});
      line.push_back({xr, fy(xr)});
    }
    QPen pen(kContact, 5.0);
    pen.setCapStyle(Qt::FlatCap);
    polyline(line, pen);
  }

  /// A friction run's bar, by node state (contact_paint.hpp); false without states.
  bool contact_states() {
    if (!ui::has_contact_states(f_)) return false;
    paint_contact_states(p_, f_, v_.mirror, [this](double x, double Y) { return v_.at(x, Y); });
    return true;
  }

  /// The Rayleigh point x = cR t: a small triangle pointing at the surface.
  void rayleigh(double xr) {
    const double m = 0.018 * rw_;
    for (double sx : {1.0, -1.0}) {
      if (sx < 0 && !v_.mirror && !whole_) continue;
      const double x = sx * xr;
      if (!v_.inside(x, 0)) continue;
      polyline({{x - 0.6 * m, 1.6 * m}, {x, 0.2 * m}, {x + 0.6 * m, 1.6 * m}, {x - 0.6 * m, 1.6 * m}},
               QPen(Qt::white, 2.5));
    }
  }

  QPainter& p_;
  DrawnTextLog& log_;
  const bool straighten_; // the lines straightened (section_polyline.hpp)
  const Frame& f_;
  const ui::ViewOptions& o_;
  const SectionView& v_;
  const QFontMetricsF& fm_;
  const double h_;
  const bool whole_; // a whole-width frame (a sliding punch): node i at x0_ + i h_, never mirrored
  const double x0_;
  const int nx_, i0_;
  const double rw_;
  const bool have_face_;
  const QRectF clip_;                         // the data rectangle in widget pixels
  std::array<double, 2> lp_{0, 0}, ls_{0, 0}; // where the P and S letters go
  double xr_ = 0;                             // the Rayleigh point
  std::vector<ui::MachLine> mach_;            // a sliding punch's Mach lines, when shown
};

} // namespace

void FieldView::draw(QPainter& p) {
  if (revolved_ && painter_revolved_) {
    draw_painter_revolved(p);
    return;
  }
  const ui::ViewOptions& o = options_;
  p.fillRect(rect(), rgb(o.background[0], o.background[1], o.background[2]));
  if (!has_frame_) return;
  const SectionView view{rect_,
                         mirror_,
                         focus_x_,
                         focus_y_,
                         scale_,
                         static_cast<double>(width()),
                         static_cast<double>(height())};
  // The field where the grid is (a follow view's window may reach beyond it).
  draw_field_image(p, QRectF(view.at(std::max(rect_[0], domain_x_[0]), 0),
                             view.at(std::min(rect_[1], domain_x_[1]), rect_[2])));
  QFont font = p.font();
  font.setPixelSize(label_pixels(view.vh / 38, 11));
  font.setBold(true);
  p.setFont(font);
  const QFontMetricsF fm(font);
  SectionLines lines(p, frame_, o, view, fm, text_log_, straighten_lines_);
  lines.draw();
  draw_labels(p);
  p.setFont(font);
  p.setRenderHint(QPainter::Antialiasing, true);
  lines.letters();
  p.setRenderHint(QPainter::Antialiasing, false);
}

void FieldView::draw_painter_revolved(QPainter& p) {
  PainterRevolved& pr = *painter_revolved_;
  if (pr.image.size() != size()) { // fonts and camera follow the size
    pr.r->resize(size());
    if (has_frame_) revolvedScene()->update(frame_, options_, sphere_radius_);
    pr.dirty = true;
  }
  if (pr.dirty) {
    pr.image = pr.r->render();
    pr.dirty = false;
  }
  p.drawImage(0, 0, pr.image);
}

// The field at the device pixels whose centres lie in the data rectangle
// `area` (widget pixels, and in the widget), each the bilinear interpolant of
// the nodes at its centre: one colour lookup a device pixel shown, whatever
// the grid. At a device pixel ratio r (a HiDPI screen) device pixel (q, m)
// has its centre at widget ((q + 1/2) / r, (m + 1/2) / r): the image is r
// times the widget pixels across, drawn at 1/r, so the screen shows the
// field at its own resolution rather than an r-fold upscale (at r = 1 the
// same arithmetic as before, to the bit).
void FieldView::draw_field_image(QPainter& p, const QRectF& area) {
  const Frame& f = frame_;
  const double dpr = p.device() ? p.device()->devicePixelRatioF() : 1.0;
  const double vw = width(), vh = height();
  const int dw = static_cast<int>(std::ceil(vw * dpr)), dh = static_cast<int>(std::ceil(vh * dpr));
  const int q0 = std::max(0, static_cast<int>(std::ceil(area.left() * dpr - 0.5)));
  const int q1 = std::min(dw - 1, static_cast<int>(std::floor(area.right() * dpr - 0.5)));
  const int m0 = std::max(0, static_cast<int>(std::ceil(area.top() * dpr - 0.5)));
  const int m1 = std::min(dh - 1, static_cast<int>(std::floor(area.bottom() * dpr - 0.5)));
  if (q1 < q0 || m1 < m0) return;
  const std::array<double, 7> key{
      static_cast<double>(frame_serial_), scale_, focus_x_, focus_y_, vw + 1e5 * q0 + 1e10 * q1,
      vh + 1e5 * m0 + 1e10 * m1,          dpr};
  if (key != image_key_ || image_.isNull()) {
    image_key_ = key;
    if (image_.width() != q1 - q0 + 1 || image_.height() != m1 - m0 + 1)
      image_ = QImage(q1 - q0 + 1, m1 - m0 + 1, QImage::Format_RGB32);
    image_.setDevicePixelRatio(dpr);
    ui::PixelGrid g;
    g.step = 1.0 / (scale_ * dpr);
    g.x0 = focus_x_ + ((q0 + 0.5) / dpr - 0.5 * vw) / scale_;
    g.Y0 = focus_y_ - ((m0 + 0.5) / dpr - 0.5 * vh) / scale_;
    g.width = image_.width();
    g.height = image_.height();
    ui::resample_field(f, mirror_, rows_shown_, range_, field_is_signed(f.field) || difference_mode_, g,
                       reinterpret_cast<std::uint32_t*>(image_.bits()), image_.bytesPerLine() / 4);
  }
  image_at_ = QPointF(q0 / dpr, m0 / dpr);
  p.drawImage(image_at_, image_);
}

// The colour bar, its title, the time label and the caption: drawn here for
// both paths (the VTK scene leaves them to the host: VTK re-rendered their
// text through FreeType and rebuilt the bar's layout on every frame, as the
// range follows the data).
void FieldView::draw_labels(QPainter& p) {
  const ui::ViewOptions& o = options_;
  title_box_ = title_full_ = QRectF();
  title_text_.clear();
  if (!has_frame_) return;
  p.save();
  p.setRenderHint(QPainter::Antialiasing, false);
  QFont font = p.font();
  font.setPixelSize(label_pixels(height() / 38.0, 11));
  font.setBold(true);
  p.setFont(font);
  if (o.show_colour_bar) draw_colour_bar(p, font);
  if (o.show_time_label) draw_time_label(p, font);
  if (o.show_contact && !revolved_) paint_contact_legend(p, frame_, QRectF(rect()), font, text_log_);
  p.restore();
}

// Colour bar: the range in a power of ten that keeps the labels short, ticks
// at 1-2-5 multiples; its title above it. `font`: the labels' (bold), set.
void FieldView::draw_colour_bar(QPainter& p, QFont& font) {
  const Frame& f = frame_;
  const double vw = width(), vh = height();
  const QFontMetricsF fm(font);
  double scale = 1;
  QString title_text = QString::fromStdString(ui::colour_bar_title(f.field, range_, &scale, f.geometry));
  if (difference_mode_) title_text.prepend(QStringLiteral("\u0394 ")); // a difference of two runs
  TitleMeasure& measured = title_measure_;
  if (measured.font != font) {
    measured = TitleMeasure{};
    measured.font = font;
  }
  if (!clip_note_.isEmpty()) { // a short form where the whole would be cut at the view's left edge
    if (measured.note != clip_note_) {
      measured.note = clip_note_;
      measured.note_width = fm.horizontalAdvance(clip_note_);
    }
    title_text += QLatin1Char('\n') + (measured.note_width < 0.95 * vw ? clip_note_ : tr("clipped"));
  }
  // The title (two lines: name, [unit]) ends at the bar's top, 0.18 of the
  // height down; in a view too low for that (below about 160 px) its top
  // is 2 px below the view's, and the bar starts under it.
  if (measured.text != title_text || measured.view != QSizeF(vw, vh)) {
    measured.text = title_text;
    measured.view = QSizeF(vw, vh);
    measured.height =
        fm.boundingRect(QRectF(0, 0, vw, vh), Qt::AlignRight | Qt::AlignTop, title_text).height();
  }
  const double title_h = measured.height;
  const double title_bottom = std::max(0.18 * vh, 2.0 + title_h);
  // The bar starts half a line below its title: the label of its top tick,
  // centred on it, then ends at the title's bottom.
  const double bar_top = title_bottom + 0.5 * fm.height(), bar_bottom = std::max(bar_top + 8.0, 0.92 * vh);
  const QRectF bar(0.875 * vw, bar_top, std::max(8.0, 0.032 * vw), bar_bottom - bar_top);
  draw_colour_bins(p, bar);
  font.setBold(false);
  p.setFont(font);
  p.setPen(kBarText);
  const Ticks t = nice_ticks(range_[0] * scale, range_[1] * scale, 4);
  for (size_t k = 0; k < t.values.size(); ++k) {
    const double y =
        bar.bottom() - (t.values[k] / scale - range_[0]) / (range_[1] - range_[0]) * bar.height();
    p.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 4, y));
    QString s = t.labels[k];
    if (t.exponent != 0) s = QString::number(t.values[k], 'g', 3);
    text_log_.draw(p, QRectF(bar.right() + 6, y - fm.height(), vw - bar.right() - 6, 2 * fm.height()),
                   Qt::AlignLeft | Qt::AlignVCenter, s);
  }
  font.setBold(true);
  p.setFont(font);
  p.setPen(kText);
  // drawText clips to its rectangle: the old one, 0.11 of the height, cut
  // the first line off in views below about 240 px.
  const QRectF title_rect(0, title_bottom - title_h, 0.985 * vw, title_h);
  text_log_.draw(p, title_rect, Qt::AlignRight | Qt::AlignBottom, title_text, &title_full_);
  title_box_ = title_full_ & title_rect;
  title_text_ = title_text;
}

// The bar's 256 bins, non-antialiased rectangles (as the bar was drawn before
// its cache): drawn into an image whose origin is the bar's corner rounded
// down to a whole device pixel, the same pixels as drawn here; the image made
// again when the table, the rectangle or the pixel ratio changed.
void FieldView::draw_colour_bins(QPainter& p, const QRectF& bar) {
  const auto& table = ui::colour_table(field_is_signed(frame_.field) || difference_mode_);
  auto bins = [&](QPainter& q, QPointF origin) {
    for (int k = 0; k < 256; ++k) {
      const double y1 = bar.bottom() - bar.height() * k / 256.0,
                   y0 = bar.bottom() - bar.height() * (k + 1) / 256.0;
      q.fillRect(QRectF(bar.left() - origin.x(), y0 - origin.y(), bar.width(), y1 - y0 + 0.5),
                 QColor::fromRgb(table[static_cast<size_t>(k)]));
    }
  };
  if (!bar_cache_ || !p.transform().isIdentity()) {
    bins(p, QPointF(0, 0));
    return;
  }
  const double dpr = p.device() ? p.device()->devicePixelRatioF() : 1.0;
  const std::array<double, 5> key{bar.left(), bar.top(), bar.width(), bar.height(), dpr};
  if (bar_image_.isNull() || bar_table_ != &table || key != bar_key_) {
    bar_at_ = QPointF(std::floor(bar.left() * dpr) / dpr, std::floor(bar.top() * dpr) / dpr);
    const QSize px(static_cast<int>(std::ceil((bar.right() - bar_at_.x()) * dpr)) + 1,
                   static_cast<int>(std::ceil((bar.bottom() - bar_at_.y()) * dpr)) + 2);
    bar_image_ = QImage(px, QImage::Format_ARGB32_Premultiplied);
    bar_image_.setDevicePixelRatio(dpr);
    bar_image_.fill(Qt::transparent);
    QPainter q(&bar_image_);
    q.setRenderHint(QPainter::Antialiasing, false);
    bins(q, bar_at_);
    q.end();
    bar_table_ = &table;
    bar_key_ = key;
    ++bar_builds_;
  }
  p.drawImage(bar_at_, bar_image_);
}

// The time label (with the punch's state if asked) at the top left, the
// caption on the line under it, both left of the colour bar's title (drawn
// before them) and shortened with an ellipsis where they would reach it.
void FieldView::draw_time_label(QPainter& p, const QFont& font) {
  const double vw = width(), vh = height();
  const std::string text = ui::time_label_text(frame_, options_.show_punch_state);
  QFont big = font;
  big.setPixelSize(label_pixels(vh / 28, 13));
  p.setFont(big);
  p.setPen(kText);
  const QFontMetricsF fb(big);
  const double left = 0.02 * vw, top = 0.012 * vh, line_h = std::max(0.06 * vh, fb.height() + 2);
  // Right of the texts: the colour bar's title where it reaches this high, else the bar.
  auto room = [&](double y0, double y1) {
    double right = options_.show_colour_bar ? 0.86 * vw : 0.985 * vw;
    if (!title_full_.isEmpty() && title_full_.top() < y1 && title_full_.bottom() > y0)
      right = std::min(right, title_full_.left() - 8);
    return std::max(0.0, right - left);
  };
  const double w = room(top, top + line_h);
  text_log_.draw(p, QRectF(left, top, w, line_h), Qt::AlignLeft | Qt::AlignVCenter,
                 fb.elidedText(QString::fromStdString(text), Qt::ElideRight, w));
  if (!caption_.isEmpty()) {
    p.setFont(font);
    const QFontMetricsF fc(font);
    const double cy = top + line_h, cw = room(cy, cy + fc.height() + 2);
    p.setPen(kContact);
    text_log_.draw(p, QRectF(left, cy, cw, fc.height() + 2), Qt::AlignLeft | Qt::AlignVCenter,
                   fc.elidedText(caption_, Qt::ElideRight, cw));
  }
}

// Label sizes follow the view's height and, in presenter mode, the window's
// larger font: `pixels` (at least `least`) times the ratio of the widget's
// font to the application's.
int FieldView::label_pixels(double pixels, int least) const {
  const double app = QApplication::font().pointSizeF(), own = font().pointSizeF();
  const double factor = app > 0 && own > 0 ? std::max(1.0, own / app) : 1.0;
  return static_cast<int>(std::max<double>(least, pixels) * factor);
}

void FieldView::draw_markers(QPainter& p) {
  if (revolved_) return; // receivers are points of the section
  p.setRenderHint(QPainter::Antialiasing, true);
  for (const FieldMarker& mk : markers_) {
    const QPointF c = widgetAt(mk.x, mk.depth);
    p.setPen(QPen(Qt::black, 1.5));
    p.setBrush(mk.colour);
    p.drawEllipse(c, 5, 5);
    p.setBrush(Qt::NoBrush);
    if (!mk.label.isEmpty()) {
      p.setPen(mk.colour);
      text_log_.draw(p, c + QPointF(8, -6), mk.label);
    }
  }
}

} // namespace indentlab::gui
