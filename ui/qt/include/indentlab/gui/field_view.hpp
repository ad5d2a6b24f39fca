#pragma once
/// @file field_view.hpp
/// The field view: the shared VTK scene of ui/render
/// (indentlab::ui::FieldScene, as the headless exporter draws it: the field
/// as one vtkImageData with a lookup table, punch, contact, P and S fronts,
/// Rayleigh point, colour bar, time label, overlays updated in place)
/// rendered by a vtkGenericOpenGLRenderWindow into its own framebuffer on an
/// OpenGL context of the view's own, read back and painted as an image in a
/// plain QWidget; VTK renders only when the frame, the options, the camera or
/// the size changed. The context: a QOpenGLContext on a QOffscreenSurface
/// (GLX under X11), else a surfaceless EGL one (ui::OffscreenRenderer, no X
/// drawable; the same CPU time per render under llvmpipe, docs/engineering/redraw_rate.md). Mouse: wheel
/// zoom, drag pan, double click reset, a click without a drag reports the point.
///
/// Why not a QOpenGLWidget: under Mesa's llvmpipe (laptops without a usable
/// GPU, CI) one makes Qt compose the whole window through OpenGL on every
/// repaint: a bare test window repainted 13-18 times a second with an empty
/// one against 170-260 without, and the window drew 3.7 idle redraws a second
/// with one (docs/engineering/redraw_rate.md, "No QOpenGLWidget"); a raster window
/// repaints only what changed.
///
/// Axisymmetric scenes: setRevolved(true) shows the solid
/// revolved about the axis with a quarter cut away (ui::RevolvedScene) in
/// place of the (r, z) section; its VTK pipeline is built the first time it
/// is shown, and only the view shown is updated. Drag orbits, the wheel
/// zooms, a double click resets; no receivers are placed in 3-D. The
/// painter fallback shows it too where OSMesa works: rendered offscreen
/// through OSMesa into an image (the exporter's path).
///
/// Painter (painter = true, `indentlab --painter-view`, or when no OpenGL
/// 3.2 context can be made; and the section by default where the context
/// renders in software, sectionPainted()): the same picture drawn with
/// QPainter, the field resampled at the device pixels it covers
/// (ui::resample_field: the bilinear interpolant of the nodes at each
/// device pixel centre, colour mapped through the same table; on a HiDPI
/// screen, device pixel ratio r, r x r of them a widget pixel), so that its
/// cost follows the view's size in device pixels, not the grid's.

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include <QColor>
#include <QFont>
#include <QImage>
#include <QPoint>
#include <QSizeF>
#include <QString>
#include <QSurfaceFormat>
#include <QWidget>

#include "indentlab/gui/drawn_text.hpp"

#include "indentlab/frame.hpp"
#include "indentlab/ui/field_scene.hpp"
#include "indentlab/ui/revolved_scene.hpp"

namespace indentlab::gui {

/// A point marked on the field (e.g. a receiver): world x (d, may be < 0),
/// depth y >= 0 (d).
struct FieldMarker {
  double x = 0, depth = 0;
  QString label;
  QColor colour = QColor(255, 255, 255);
};

class FieldView : public QWidget {
  Q_OBJECT
public:
  /// How the field is drawn. Auto: GLX (Qt's context), else EGL, else the
  /// painter; the environment variable INDENTLAB_FIELD_GL=egl puts EGL first,
  /// =painter picks the painter.
  enum class Backend { Auto, Egl, Glx, Painter };
  explicit FieldView(QWidget* parent = nullptr, bool painter = false);
  /// `backend` if it works, else the other OpenGL one, else the painter.
  FieldView(QWidget* parent, Backend backend);
  ~FieldView() override;
  /// The OpenGL format VTK needs (3.2 core, RGBA8, depth 24, no multisampling):
  /// the view's own context, and the application's default (set it before
  /// the QApplication exists).
  static QSurfaceFormat surfaceFormat();
  /// Drawing with QPainter (the fallback) rather than VTK.
  bool painterMode() const { return painter_; }
  /// The context the field is drawn on: "egl", "glx" or "painter".
  QString backendName() const;
  /// The OpenGL renderer of the view's context (GL_RENDERER, e.g. "llvmpipe
  /// (LLVM 15.0.6, 256 bits)"); empty in painter mode.
  QString glRenderer() const { return gl_renderer_; }
  /// The (x, depth) section is drawn with QPainter although VTK has a
  /// context: chosen when that context renders in software (Mesa's llvmpipe,
  /// softpipe, swrast) and no backend was asked for (Backend::Auto without
  /// INDENTLAB_FIELD_GL=egl|glx). Under llvmpipe VTK's render of the section
  /// costs 13-22 ms of CPU a redraw, the painter's 1.0-1.5 ms
  /// (docs/engineering/redraw_rate.md); the revolved 3-D view stays VTK's.
  bool sectionPainted() const { return painter_ || paint_section_; }
  /// Whether an OpenGL renderer string names a software rasteriser.
  static bool isSoftwareRenderer(const QString& gl_renderer);

  /// Take a frame: colour map its field into the image, place the overlays,
  /// and schedule one repaint (GUI thread, no lock held).
  void showFrame(const Frame& frame);
  ui::ViewOptions& options() { return options_; }
  /// Apply changed options to the frame shown.
  void refresh();
  /// Show the whole half-space again (after zoom or pan).
  void resetCamera();
  /// Colour range of the last update. Following the data, the
  /// kClipPercentile-th percentile of |value| over the disturbed nodes
  /// (ui::clipped_colour_range): a singular tip (a cone's, a wedge's) and
  /// the strong field about the contact saturate rather than setting the
  /// range, and the waves keep their colours. For indent_cone's sigma_zz it
  /// holds at 4e-4 to 7e-4 from t = 1 to 10 while the tip grows from 0.30 to
  /// 0.49 (the 99th: 3.5e-3 to 4.8e-3; the exporter's rule, 99.5th of all
  /// nodes, 1e-5 to 1e-2 as the disturbed part grows): see docs/engineering/gui.md.
  std::array<double, 2> colourRange() const { return range_; }
  static constexpr int kClipPercentile = 95;
  /// How the range clips the field, said under the colour bar's title:
  /// "clipped at the 95th percentile", "clipped at the range set", or ""
  /// when every value shown lies inside the range.
  QString clipNote() const { return clip_note_; }
  bool hasFrame() const { return has_frame_; }
  const Frame& frame() const { return frame_; }
  /// Draw the view now into an image of the widget's size (PNG export, tests).
  QImage grabView();
  /// The view drawn at `size` pixels: laid out at that size (the fit, the
  /// labels and the colour bar follow it), drawn, and given back its own
  /// size; nothing is painted on screen in between (PNG export at 2x or
  /// 1920 x 1080).
  QImage grabView(const QSize& size);
  /// Where the last paint put the colour bar's title, widget pixels: the
  /// part of its text drawn (inside the rectangle the text is clipped to)
  /// and the text's whole bounding box; empty when none was drawn.
  QRectF colourBarTitleBox() const { return title_box_; }
  /// The colour bar's title of the last paint ("div u\n[1]"; "" when none was drawn).
  QString colourBarTitle() const { return title_text_; }
  QRectF colourBarTitleTextBox() const { return title_full_; }
  /// Every text of the last paint (time label, caption, colour bar, the
  /// fronts' letters, receivers), widget pixels, as drawn (layout tests).
  const std::vector<DrawnText>& drawnText() const { return text_log_.items(); }
  /// Repaints that drew a new state so far (redraw-rate measurement).
  long renders() const { return renders_; }
  /// The colour bar is drawn from one cached image, made again when the
  /// colour map, the bar's rectangle or the device pixel ratio change
  /// (default); false draws its 256 bins as rectangles every paint, as
  /// before the cache (tests compare the two pictures).
  void setColourBarCache(bool on);
  /// Times the colour bar's image was made so far.
  long colourBarBuilds() const { return bar_builds_; }
  /// The section's lines lose the vertices within kStraightenTolerance of
  /// the segment that replaces them (straightened(), default); false
  /// strokes them as before (tests and bench_gui compare the two).
  void setLineStraightening(bool on);

  /// The scene is axisymmetric (the 3-D view may be shown); false also
  /// leaves the 3-D view. `sphere_radius` > 0: the punch is a ball of that
  /// radius (drawn whole in 3-D).
  void setAxisymmetric(bool on, double sphere_radius = 0);
  /// Show the revolved 3-D view (true) or the section (false). False if
  /// refused: not axisymmetric, or the painter fallback without OSMesa.
  bool setRevolved(bool on);
  bool revolved() const { return revolved_; }
  /// The 3-D scene (nullptr until first shown).
  ui::RevolvedScene* revolvedScene() const;

  /// A title shown over the colour bar's (e.g. "difference: this run - reference").
  void setCaption(const QString& caption);
  QString caption() const { return caption_; }
  /// The frames are differences of two runs: signed colour map and range
  /// whatever the field (takes effect with the next showFrame).
  void setDifferenceMode(bool on);
  /// Points marked on the field (receivers).
  void setMarkers(std::vector<FieldMarker> markers);
  const std::vector<FieldMarker>& markers() const { return markers_; }
  /// The world point (x, depth), in d, under a widget position; nullopt
  /// outside the half-space shown.
  std::optional<std::array<double, 2>> worldAt(QPointF pos) const;
  /// The widget position of a world point (x, depth).
  QPointF widgetAt(double x, double depth) const;

signals:
  void colourRangeChanged(double lo, double hi);
  /// After a repaint that drew a new state.
  void rendered();
  /// A click (press and release without a drag) inside the half-space.
  void clicked(double x, double depth);

protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

private:
  struct Vtk;
  std::unique_ptr<Vtk> vtk_; // the VTK path (null in painter mode)
  struct PainterRevolved;
  std::unique_ptr<PainterRevolved> painter_revolved_; // painter mode's 3-D view (OSMesa)
  bool painter_ = false;
  bool paint_section_ = false; // VTK context, the section painted (software GL)
  QString gl_renderer_;
  bool vtk_section() const { return vtk_ && !paint_section_; }
  bool axisymmetric_ = false, revolved_ = false;
  double sphere_radius_ = 0;
  bool init_vtk();
  bool init_egl();
  void render_vtk();
  void draw_markers(QPainter& p);
  void sync_view();                                   // VTK: focus and scale from the camera
  void apply_view();                                  // VTK: focus and scale to the camera
  void rebuild();                                     // frame + options -> image, range, geometry
  void choose_colour_range(int rows, bool is_signed); // range_ and clip_note_
  void fit_view();                                    // the camera that shows the data rectangle
  void compose(QPainter& p); // the picture: VTK's or the painted one, then the markers
  void draw(QPainter& p);    // the painted picture (field_view_paint.cpp)
  void draw_painter_revolved(QPainter& p);
  void draw_field_image(QPainter& p, const QRectF& area);
  void draw_labels(QPainter& p);
  void draw_colour_bar(QPainter& p, QFont& font);
  void draw_colour_bins(QPainter& p, const QRectF& bar);
  void draw_time_label(QPainter& p, const QFont& font);
  int label_pixels(double pixels, int least) const;
  void request(); // a new state to show: repaint once

  ui::ViewOptions options_;
  ui::ViewOptions scene_options_; // options_ with the range chosen here, as the VTK scenes take them
  Frame frame_;
  bool has_frame_ = false;
  // Painter: the field resampled at the device pixels it covers
  // (ui::resample_field), its device pixel ratio the paint device's, placed
  // at image_at_ (widget pixels); redone when the frame, the view or the
  // ratio changed.
  QImage image_;
  QPointF image_at_;
  long frame_serial_ = 0;
  std::array<double, 7> image_key_{};
  std::array<double, 2> range_{-1, 1};
  QString clip_note_;
  std::array<double, 4> rect_{-1, 1, -1, 0.1}; // world data rectangle xmin, xmax, Ymin, Ymax
  std::array<double, 2> domain_x_{-1, 1};      // x of the grid drawn (the rectangle unless following)
  double follow_width_ = -1, followed_x_ = 0;  // a follow view's window width (-1: none), its punch_x
  double depth_shown_ = 1, xmax_ = 1;
  double x0_ = 0;      ///< x of the frame's node 0 as drawn: 0, or -width for a whole-width frame
  int rows_shown_ = 1; // node rows shown (depth 0 .. depth_shown_)
  bool mirror_ = true;
  // View: widget = centre + (world - focus) * scale (Y up on screen).
  double scale_ = 100, focus_x_ = 0, focus_y_ = 0;
  bool user_view_ = false; // zoomed or panned: keep it across frames
  QString caption_;
  QRectF title_box_, title_full_;
  QString title_text_;
  // The colour bar title's height and the clip note's width, measured for
  // the texts, font and view size beside them (they change with the field,
  // the range's power of ten or the size, not with every frame).
  struct TitleMeasure {
    QString text, note;
    QFont font;
    QSizeF view;
    double height = 0, note_width = 0;
  };
  TitleMeasure title_measure_;
  DrawnTextLog text_log_;
  // The colour bar's bins, drawn once into bar_image_ (at bar_at_, device
  // pixels / ratio) for the table and rectangle in bar_key_.
  bool bar_cache_ = true;
  bool straighten_lines_ = true;
  QImage bar_image_;
  QPointF bar_at_;
  const void* bar_table_ = nullptr;
  std::array<double, 5> bar_key_{};
  long bar_builds_ = 0;
  bool difference_mode_ = false;
  std::vector<FieldMarker> markers_;
  long renders_ = 0;
  bool dirty_ = false;
  bool dragging_ = false, dragged_ = false;
  QPoint last_, press_;
};

} // namespace indentlab::gui
