// FieldScene: the VTK scene of the half-space (docs/method.md section 5). No Qt.
//
// World coordinates: x across (d), world Y = -depth (d), so the solid lies
// below the surface Y = 0 on screen and the punch above it. The field is an
// image (linear interpolation between nodes), mirrored to x < 0 by parity.

#include "indentlab/ui/field_scene.hpp"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkImageSlice.h>
#include <vtkImageSliceMapper.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "colour_legend.hpp"
#include "indentlab/analytic.hpp"
#include "indentlab/ui/contact_bar.hpp"
#include "indentlab/ui/field_style.hpp"
#include "indentlab/ui/follow_view.hpp"
#include "mach_overlay.hpp"

namespace indentlab::ui {

namespace {

using detail::style_text;

/// A polyline actor (possibly several pieces) with its own points.
struct Lines {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkPolyData> data;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;

  Lines(const std::array<double, 3>& rgb, double width, double z) : Lines(rgb[0], rgb[1], rgb[2], width, z) {}
  Lines(double r, double g, double b, double width, double z) : z_(z) {
    data->SetPoints(points);
    data->SetLines(cells);
    mapper->SetInputData(data);
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(r, g, b);
    actor->GetProperty()->SetLineWidth(static_cast<float>(width));
    actor->GetProperty()->SetLighting(false);
  }
  void clear() {
    points->Reset();
    cells->Reset();
  }
  /// Add one polyline; pieces outside the clip box are cut away.
  void add(const std::vector<std::array<double, 2>>& pts, const std::array<double, 4>& clip) {
    std::vector<vtkIdType> ids;
    auto flush = [&] {
      if (ids.size() >= 2) cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      ids.clear();
    };
    for (const auto& p : pts) {
      if (p[0] < clip[0] || p[0] > clip[1] || p[1] < clip[2] || p[1] > clip[3]) {
        flush();
        continue;
      }
      ids.push_back(points->InsertNextPoint(p[0], p[1], z_));
    }
    flush();
  }
  void done() {
    points->Modified();
    cells->Modified();
    data->Modified();
  }

private:
  double z_;
};

/// The part of a frame shown: node columns (mirrored to x < 0 or not; a
/// whole-width frame as it is, node i at x0 + i h) and rows down to the
/// view's depth, in world coordinates.
struct ShownSection {
  int nx, ny, jmax, rows, cols, i0;
  double h, x0, xmin, xmax, depth, top; ///< top: the room above the surface for the punch
  bool mirror, whole;
  std::array<double, 4> clip; ///< the data rectangle and a little
};

ShownSection shown_section(const Frame& f, const ViewOptions& o) {
  ShownSection s;
  s.nx = std::max(f.nx, 1);
  s.ny = std::max(f.ny, 1);
  s.h = f.h > 0 ? f.h : 1.0;
  s.jmax = s.ny - 1;
  if (o.view_depth > 0) s.jmax = std::clamp(static_cast<int>(std::ceil(o.view_depth / s.h)), 1, s.ny - 1);
  s.whole = f.whole_width();
  s.mirror = o.mirror && !s.whole;
  s.cols = s.mirror ? 2 * s.nx - 1 : s.nx;
  s.rows = s.jmax + 1;
  s.i0 = s.mirror ? -(s.nx - 1) : 0;
  s.x0 = s.whole ? f.x0 : 0.0;
  s.xmax = s.x0 + (s.nx - 1) * s.h;
  s.xmin = s.whole ? s.x0 : s.mirror ? -s.xmax : 0.0;
  s.depth = s.jmax * s.h;
  s.top = 0.16 * std::max(s.depth, s.xmax * 0.5);
  return s;
}

/// A whole-width frame's contact: the face from xl to xr through the nodes
/// between; a point contact (xr - xl under h) as a short mark about its centre.
template <typename FaceY>
std::vector<std::array<double, 2>> contact_line(double xl, double xr, const ShownSection& s, FaceY fy) {
  std::vector<std::array<double, 2>> line;
  if (xr - xl < s.h) {
    const double c = 0.5 * (xl + xr);
    return {{c - 0.5 * s.h, fy(c)}, {c + 0.5 * s.h, fy(c)}};
  }
  line.push_back({xl, fy(xl)});
  for (int i = 0; i < s.nx; ++i) {
    const double x = s.x0 + i * s.h;
    if (x > xl && x < xr) line.push_back({x, fy(x)});
  }
  line.push_back({xr, fy(xr)});
  return line;
}

} // namespace

struct FieldScene::Impl {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkImageData> image;
  vtkNew<vtkImageSliceMapper> image_mapper;
  vtkNew<vtkImageSlice> image_slice;
  detail::ColourLegend legend;
  vtkNew<vtkTextActor> front_p, front_s, rayleigh_label, caption;

  // Punch body: a triangle strip between its face and the top of the view.
  vtkNew<vtkPoints> punch_points;
  vtkNew<vtkCellArray> punch_strip;
  vtkNew<vtkPolyData> punch_data;
  vtkNew<vtkPolyDataMapper> punch_mapper;
  vtkNew<vtkActor> punch_actor;
  Lines punch_face{0.80, 0.83, 0.88, 2.0, 0.3};
  Lines surface{0.72, 0.74, 0.78, 1.5, 0.2};
  Lines contact{1.00, 0.82, 0.25, 5.0, 0.4};
  // A friction run's bar by node state (contact_bar.hpp), over its outline.
  Lines contact_outline{kContactBarOutline, kContactBarOutlineWidth, 0.39};
  Lines contact_stick{contact_state_colour(NodeContact::Stick), kContactBarWidth, 0.41};
  Lines contact_slip{contact_state_colour(NodeContact::Slip), kContactBarWidth, 0.41};
  Lines wave_p{0.55, 0.95, 0.85, 1.5, 0.25};
  Lines wave_s{0.98, 0.55, 0.85, 1.5, 0.25};
  Lines rayleigh{1.0, 1.0, 1.0, 3.0, 0.45};
  detail::MachOverlay mach;

  std::array<double, 2> range{-1, 1};
  // Geometry that fixes the camera: the data rectangle (world) and a key.
  std::array<double, 4> rect{-1, 1, -1, 0.1}; // xmin, xmax, ymin, ymax
  std::string geometry_key;
  double followed_x = 0; // the punch's axis the camera was last placed for (a follow view)
  bool attached_once = false;
  bool room_bar = true, room_label = true; // room kept for the colour bar and the time label

  Impl() {
    renderer->SetBackground(0.10, 0.11, 0.13);
    image_mapper->SetInputData(image);
    image_mapper->SliceAtFocalPointOff();
    image_mapper->SliceFacesCameraOff();
    image_slice->SetMapper(image_mapper);
    auto* ip = image_slice->GetProperty();
    ip->SetInterpolationTypeToLinear();
    ip->SetUseLookupTableScalarRange(true);
    ip->SetLookupTable(legend.diverging);
    renderer->AddViewProp(image_slice);

    punch_data->SetPoints(punch_points);
    punch_data->SetStrips(punch_strip);
    punch_mapper->SetInputData(punch_data);
    punch_actor->SetMapper(punch_mapper);
    // Opaque: the colour of (0.46, 0.50, 0.58) at opacity 0.85 over the
    // background, blended in update(). A translucent prop makes VTK 9.1 run
    // its order-independent translucency pass (extra full-viewport passes) on
    // every render: under llvmpipe about half the cost of the whole view.
    punch_actor->GetProperty()->SetOpacity(1.0);
    punch_actor->GetProperty()->SetLighting(false);
    renderer->AddActor(punch_actor);
    for (Lines* l : {&surface, &wave_p, &wave_s, &punch_face, &contact, &contact_outline, &contact_stick,
                     &contact_slip, &rayleigh})
      renderer->AddActor(l->actor);

    mach.add_to(renderer);
    legend.add_to(renderer);
    caption->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    caption->SetPosition(0.84, 0.935);
    caption->SetVisibility(false);
    renderer->AddActor2D(caption);

    for (vtkTextActor* a : {front_p.Get(), front_s.Get(), rayleigh_label.Get()}) {
      a->GetPositionCoordinate()->SetCoordinateSystemToWorld();
      renderer->AddActor2D(a);
    }
    apply_font_sizes(720);
  }

  int viewport_height() { return detail::viewport_size(renderer)[1]; }
  int viewport_width() { return detail::viewport_size(renderer)[0]; }

  void apply_font_sizes(int vh) {
    legend.apply_font_sizes(vh);
    const int base = std::max(11, vh / 38);
    style_text(front_p->GetTextProperty(), base, 0.55, 0.95, 0.85, true);
    style_text(front_s->GetTextProperty(), base, 0.98, 0.55, 0.85, true);
    style_text(rayleigh_label->GetTextProperty(), base, 1.0, 1.0, 1.0, true);
    mach.apply_font_size(base);
    style_text(caption->GetTextProperty(), base, 1.0, 0.82, 0.25, true);
    caption->GetTextProperty()->SetJustificationToRight();
  }

  void reset_camera() {
    const int vw = viewport_width(), vh = viewport_height();
    // Room: right 16 % for the colour bar, top 9 % for the time label.
    const double ax0 = 0.02 * vw, ax1 = (room_bar ? 0.84 : 0.98) * vw;
    const double ay0 = 0.03 * vh, ay1 = (room_label ? 0.90 : 0.97) * vh;
    const double rw = rect[1] - rect[0], rh = rect[3] - rect[2];
    const double s = std::min((ax1 - ax0) / rw, (ay1 - ay0) / rh); // pixels per d
    const double cx = 0.5 * (rect[0] + rect[1]) + (0.5 * vw - 0.5 * (ax0 + ax1)) / s;
    const double cy = 0.5 * (rect[2] + rect[3]) + (0.5 * vh - 0.5 * (ay0 + ay1)) / s;
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->ParallelProjectionOn();
    cam->SetFocalPoint(cx, cy, 0);
    cam->SetPosition(cx, cy, 10);
    cam->SetViewUp(0, 1, 0);
    cam->SetParallelScale(0.5 * vh / s);
    cam->SetClippingRange(1, 20);
  }

  void update(const Frame& f, const ViewOptions& o);

private:
  void update_image(const Frame& f, const ShownSection& s);
  void update_camera(const Frame& f, const ViewOptions& o, ShownSection& s); // the data rectangle, s.clip
  void update_punch(const Frame& f, const ViewOptions& o, const ShownSection& s);
  void update_surface(const Frame& f, const ViewOptions& o, const ShownSection& s,
                      double X); // and the contact
  void update_fronts(const Frame& f, const ViewOptions& o, const ShownSection& s, double X);
  void update_rayleigh(const Frame& f, const ViewOptions& o, const ShownSection& s);
  /// A front's or the Rayleigh point's letter at p, shown if inside the data rectangle at t > 0.
  void place(vtkTextActor* a, const std::array<double, 2>& p, bool visible, const char* text, double t);
};

void FieldScene::Impl::update(const Frame& f, const ViewOptions& o) {
  renderer->SetBackground(o.background[0], o.background[1], o.background[2]);
  {
    constexpr double body[3] = {0.46, 0.50, 0.58}, alpha = 0.85;
    punch_actor->GetProperty()->SetColor(alpha * body[0] + (1 - alpha) * o.background[0],
                                         alpha * body[1] + (1 - alpha) * o.background[1],
                                         alpha * body[2] + (1 - alpha) * o.background[2]);
  }
  ShownSection s = shown_section(f, o);
  update_image(f, s);

  // Colour range and map; the labels unless the host draws them.
  vtkLookupTable* lut = legend.map(f, o, s.rows, &range);
  image_slice->GetProperty()->SetLookupTable(lut);
  const bool labels = !o.host_draws_labels;
  room_bar = o.show_colour_bar;
  room_label = o.show_time_label;
  legend.show_bar(f, lut, range, o.signed_values && !field_is_signed(f.field) ? "difference of " : "",
                  o.show_colour_bar && labels);
  caption->SetInput(o.caption.c_str());
  caption->SetVisibility(!o.caption.empty() && labels);

  update_camera(f, o, s);
  update_punch(f, o, s);
  const double X = shown_edge(f);
  update_surface(f, o, s, X);
  update_fronts(f, o, s, X);
  update_rayleigh(f, o, s);
  mach.update(f, o, rect);

  if (labels) legend.time_label->SetInput(time_label_text(f, o.show_punch_state).c_str());
  legend.time_label->SetVisibility(o.show_time_label && labels);
}

void FieldScene::Impl::update_image(const Frame& f, const ShownSection& s) {
  const bool have_values = f.values.size() == static_cast<size_t>(s.nx) * static_cast<size_t>(s.ny);
  image->SetDimensions(s.cols, s.rows, 1);
  image->SetSpacing(s.h, s.h, 1);
  image->SetOrigin(s.xmin, -s.depth, 0);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName(to_string(f.field));
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(s.cols) * s.rows);
  float* out = scalars->GetPointer(0);
  const float sign = mirror_sign(f);
  for (int r = 0; r < s.rows; ++r) {
    const int j = s.jmax - r;
    const float* src =
        have_values ? f.values.data() + static_cast<size_t>(j) * static_cast<size_t>(s.nx) : nullptr;
    float* dst = out + static_cast<size_t>(r) * static_cast<size_t>(s.cols);
    for (int c = 0; c < s.cols; ++c) {
      const int i = s.mirror ? c - (s.nx - 1) : c;
      dst[c] = !src ? 0.0f : i >= 0 ? src[i] : sign * src[-i];
    }
  }
  image->GetPointData()->SetScalars(scalars);
  image->Modified();
}

// A follow view (follow_view.hpp): the rectangle is the window about the
// punch, fitted when the geometry changes; later frames pan the camera by the
// punch's motion, a zoom kept. The image is cropped to the window's nodes.
void FieldScene::Impl::update_camera(const Frame& f, const ViewOptions& o, ShownSection& s) {
  const auto window = follow_window(f, o);
  rect = {window ? (*window)[0] : s.xmin, window ? (*window)[1] : s.xmax, -s.depth, s.top};
  s.clip = {rect[0] - 1e-9, rect[1] + 1e-9, rect[2] - 1e-9, rect[3] + 1e-9};
  image_mapper->SetCropping(window.has_value());
  if (window)
    image_mapper->SetCroppingRegion(
        std::max(0, static_cast<int>(std::ceil((rect[0] - s.xmin) / s.h))),
        std::min(s.cols - 1, static_cast<int>(std::floor((rect[1] - s.xmin) / s.h))), 0, s.rows - 1, 0, 0);
  char key[200];
  std::snprintf(key, sizeof key, "%d %d %.9g %d %d %d %d %.9g", s.nx, s.rows, s.h,
                int(s.mirror) + 2 * int(s.whole), viewport_width(), viewport_height(),
                int(o.show_colour_bar) * 2 + int(o.show_time_label),
                window ? (*window)[1] - (*window)[0] : -1.0);
  if (geometry_key != key) {
    geometry_key = key;
    apply_font_sizes(viewport_height());
    reset_camera();
  } else if (window && f.punch_x != followed_x) {
    vtkCamera* cam = renderer->GetActiveCamera();
    double fp[3], pos[3];
    cam->GetFocalPoint(fp);
    cam->GetPosition(pos);
    cam->SetFocalPoint(fp[0] + f.punch_x - followed_x, fp[1], fp[2]);
    cam->SetPosition(pos[0] + f.punch_x - followed_x, pos[1], pos[2]);
  }
  followed_x = f.punch_x;
}

void FieldScene::Impl::update_punch(const Frame& f, const ViewOptions& o, const ShownSection& s) {
  const bool have_face = f.face.size() == static_cast<size_t>(s.nx);
  auto face_y = [&](int i) { return std::min(-f.face[static_cast<size_t>(std::abs(i))], s.top); };
  punch_points->Reset();
  punch_strip->Reset();
  punch_face.clear();
  if (o.show_punch && have_face) {
    std::vector<vtkIdType> strip;
    std::vector<std::array<double, 2>> face;
    for (int i = s.i0; i < s.nx; ++i) {
      const double x = s.x0 + i * s.h, y = face_y(i);
      if (x < s.clip[0] || x > s.clip[1]) continue; // outside a follow view's window
      strip.push_back(punch_points->InsertNextPoint(x, y, 0.3));
      strip.push_back(punch_points->InsertNextPoint(x, s.top, 0.3));
      face.push_back({x, y});
    }
    punch_strip->InsertNextCell(static_cast<vtkIdType>(strip.size()), strip.data());
    punch_face.add(face, s.clip);
  }
  punch_points->Modified();
  punch_strip->Modified();
  punch_data->Modified();
  punch_face.done();
}

void FieldScene::Impl::update_surface(const Frame& f, const ViewOptions& o, const ShownSection& s, double X) {
  surface.clear();
  for (Lines* l : {&contact, &contact_outline, &contact_stick, &contact_slip})
    l->clear();
  const int nx = s.nx;
  const double h = s.h;
  const bool have_v = f.v.size() == static_cast<size_t>(nx);
  {
    std::vector<std::array<double, 2>> line;
    for (int i = s.i0; i < nx; ++i)
      line.push_back({s.x0 + i * h, have_v ? -f.v[static_cast<size_t>(std::abs(i))] : 0.0});
    surface.add(line, s.clip);
  }
  const bool have_face = f.face.size() == static_cast<size_t>(nx);
  auto fy = [&](double x) { // the face between nodes, linear
    const double q = s.whole ? std::clamp((x - s.x0) / h, 0.0, nx - 1.0) : std::fabs(x) / h;
    const int a = std::min(nx - 1, static_cast<int>(q));
    const int b = std::min(nx - 1, a + 1);
    const double w = q - a;
    return -((1 - w) * f.face[static_cast<size_t>(a)] + w * f.face[static_cast<size_t>(b)]);
  };
  if (o.show_contact && X >= 0 && have_face && has_contact_states(f)) {
    for (const ContactBarPiece& piece : contact_bar_pieces(f, s.mirror)) {
      contact_outline.add(piece.line, s.clip);
      (piece.state == NodeContact::Stick ? contact_stick : contact_slip).add(piece.line, s.clip);
    }
  } else if (o.show_contact && X >= 0 && have_face && s.whole) {
    contact.add(contact_line(f.contact_left, f.contact_right, s, fy), s.clip);
  } else if (o.show_contact && X >= 0 && have_face) {
    std::vector<std::array<double, 2>> line;
    const int ie = std::min(nx - 1, static_cast<int>(std::floor(X / h)));
    if (s.mirror) line.push_back({-X, fy(X)});
    for (int i = s.mirror ? -ie : 0; i <= ie; ++i)
      line.push_back({i * h, fy(i * h)});
    line.push_back({X, fy(X)});
    if (X < 0.5 * h) { // a point contact: show a short mark
      line = {{-0.5 * h, fy(0)}, {0.5 * h, fy(0)}};
    }
    contact.add(line, s.clip);
  }
  surface.done();
  for (Lines* l : {&contact, &contact_outline, &contact_stick, &contact_slip})
    l->done();
}

void FieldScene::Impl::place(vtkTextActor* a, const std::array<double, 2>& p, bool visible, const char* text,
                             double t) {
  const bool inside = p[0] >= rect[0] && p[0] <= rect[1] && p[1] >= rect[2] && p[1] <= rect[3];
  a->SetVisibility(visible && inside && t > 0);
  a->SetInput(text);
  a->SetPosition(p[0] + 0.012 * (rect[1] - rect[0]), p[1] - 0.01 * (rect[1] - rect[0]));
}

// The envelope of the fronts from the contact region. For an edge moving at
// alpha = X/t: a circle c t about the origin while alpha <= c; else the
// circle plus its tangents from (+-X, 0) (head waves).
void FieldScene::Impl::update_fronts(const Frame& f, const ViewOptions& o, const ShownSection& s, double X) {
  auto front = [&](Lines& lines, double c) {
    lines.clear();
    std::array<double, 2> label{0, 0};
    // The fronts of a symmetric contact's spreading edge; a sliding punch's
    // (its Mach fronts, docs/sliding.md) are not drawn.
    const auto pts = front_polyline(c, f.t, X, s.mirror, &label);
    if (!pts.empty() && !s.whole) lines.add(pts, s.clip);
    lines.done();
    return label;
  };
  const double c2 = std::sqrt(f.kappa);
  const auto lp = front(wave_p, 1.0);
  const auto ls = front(wave_s, c2);
  wave_p.actor->SetVisibility(o.show_wavefronts);
  wave_s.actor->SetVisibility(o.show_wavefronts);
  place(front_p, lp, o.show_wavefronts && !s.whole, "P", f.t);
  place(front_s, ls, o.show_wavefronts && !s.whole, "S", f.t);
}

// The Rayleigh point x = cR t: a small triangle pointing at the surface.
void FieldScene::Impl::update_rayleigh(const Frame& f, const ViewOptions& o, const ShownSection& s) {
  rayleigh.clear();
  const double xr = analytic::rayleigh_speed(f.kappa) * f.t;
  if (o.show_rayleigh && f.t > 0) {
    const double m = 0.018 * (rect[1] - rect[0]);
    for (double sx : {1.0, -1.0}) {
      if (sx < 0 && !s.mirror && !s.whole) continue;
      const double x = sx * xr;
      rayleigh.add({{x - 0.6 * m, 1.6 * m}, {x, 0.2 * m}, {x + 0.6 * m, 1.6 * m}, {x - 0.6 * m, 1.6 * m}},
                   s.clip);
    }
  }
  rayleigh.done();
  rayleigh.actor->SetVisibility(o.show_rayleigh);
  place(rayleigh_label, {xr, 0.026 * (rect[1] - rect[0])}, o.show_rayleigh, "R", f.t);
}

FieldScene::FieldScene() : impl_(std::make_unique<Impl>()) {}
FieldScene::~FieldScene() = default;

void FieldScene::attach(vtkRenderWindow* window) {
  if (window) window->AddRenderer(impl_->renderer);
  impl_->geometry_key.clear(); // the viewport size may differ now
}
vtkRenderer* FieldScene::renderer() {
  return impl_->renderer;
}
void FieldScene::update(const Frame& frame, const ViewOptions& options) {
  impl_->update(frame, options);
}
std::array<double, 2> FieldScene::colour_range() const {
  return impl_->range;
}
void FieldScene::reset_camera() {
  impl_->reset_camera();
}
std::array<double, 2> FieldScene::to_display(double x, double y) const {
  impl_->renderer->SetWorldPoint(x, y, 0, 1);
  impl_->renderer->WorldToDisplay();
  double d[3];
  impl_->renderer->GetDisplayPoint(d);
  return {d[0], d[1]};
}
void FieldScene::set_viewport(double xmin, double ymin, double xmax, double ymax) {
  impl_->renderer->SetViewport(xmin, ymin, xmax, ymax);
  impl_->geometry_key.clear();
}

} // namespace indentlab::ui
