#pragma once
/// @file flow_layout.hpp
/// A layout that places its items left to right and wraps to a new row when
/// the width runs out (as words in a line of text), so that a bar of
/// controls never sets the window's minimum width to the sum of its
/// controls: the field bar of the main window wraps on a laptop or a
/// projector of 1280 px instead of pushing the window wider than the screen.
/// Its minimum width is that of its widest item; its height follows its
/// width (hasHeightForWidth), and since splitters and box layouts size by
/// minimumSize() alone, that reports the height of the rows the last
/// geometry took (the parent is asked to lay out again when it changes).
/// Items are owned by the layout, as in every QLayout.

#include <QLayout>
#include <QList>

namespace indentlab::gui {

class FlowLayout : public QLayout {
public:
  /// @param spacing  pixels between items and between rows.
  explicit FlowLayout(QWidget* parent, int spacing = 6);
  ~FlowLayout() override;

  void addItem(QLayoutItem* item) override;
  int count() const override { return static_cast<int>(items_.size()); }
  QLayoutItem* itemAt(int index) const override;
  QLayoutItem* takeAt(int index) override;

  Qt::Orientations expandingDirections() const override { return {}; }
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int width) const override;
  QSize minimumSize() const override;
  QSize sizeHint() const override;
  void setGeometry(const QRect& rect) override;

private:
  /// Lays the items out in `rect` (moves them only if `apply`); the height used.
  int arrange(const QRect& rect, bool apply) const;

  QList<QLayoutItem*> items_;
  int gap_;
  int rows_height_ = 0; ///< height of the rows at the last setGeometry, pixels
};

} // namespace indentlab::gui
