#pragma once

#include <Eigen/Core>
#include <QGraphicsView>
#include <QStringList>
#include <memory>
#include <optional>
#include <vector>

#include "sartor/geom/pattern/graded_pattern.hpp"
#include "sartor/geom/pattern/pattern.hpp"

class QGraphicsItem;
class QGraphicsSimpleTextItem;

namespace sartor::gui {

/// The 2D pattern view: a pattern's pieces side by side as they are cut — the cutting line,
/// the seam line dashed, the grainline, notches, drill holes, darts, internal lines and labels
/// — at 1 mm a scene unit (y up on the pattern, down on the screen). Each piece's corners,
/// notches and its curves' inner control points (hollow, joined to their curve's polygon) are
/// handles: dragged with the left mouse button, where they are let go is signalled
/// (the window makes it a command). Seams whose sides differ are drawn in orange and listed
/// with their difference. The wheel zooms, the middle button pans.
class PatternView : public QGraphicsView {
  Q_OBJECT

 public:
  explicit PatternView(QWidget* parent = nullptr);

  /// Shows `pattern` (kept by the view), or nothing. The view keeps its zoom when the same
  /// pattern's pieces come back changed (an edit), and fits the new one otherwise.
  void showPattern(std::shared_ptr<const geom::pattern::Pattern> pattern, bool keepView = false);
  [[nodiscard]] const geom::pattern::Pattern* pattern() const { return pattern_.get(); }
  /// Shows a size run nested: each piece once, every size's cutting line over each other in
  /// its own colour, the sample size drawn in full; nothing to drag (the sizes follow the
  /// drafting). showPattern() goes back to one size.
  void showGraded(std::shared_ptr<const geom::pattern::GradedPattern> graded);
  [[nodiscard]] const geom::pattern::GradedPattern* graded() const { return graded_.get(); }

  /// Where corner `corner` of piece `piece`, or its notch `notch`, is on the widget (for tests).
  [[nodiscard]] std::optional<QPoint> widgetPositionOfCorner(const QString& piece, int corner) const;
  [[nodiscard]] std::optional<QPoint> widgetPositionOfNotch(const QString& piece, int notch) const;
  [[nodiscard]] std::optional<QPoint> widgetPositionOfControlPoint(const QString& piece, int edge, int segment, int point) const;
  /// The seams whose two sides differ by 0.5 mm or more: "side seam: 412.0 and 398.0 mm (+14.0)".
  [[nodiscard]] const QStringList& seamDifferences() const { return differences_; }

 signals:
  void cornerMoved(const QString& piece, int corner, const Eigen::Vector2d& to);
  void notchMoved(const QString& piece, int notch, double positionMm);
  void controlPointMoved(const QString& piece, int edge, int segment, int point, const Eigen::Vector2d& to);

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  // A handle: a corner or a notch of a piece.
  struct Handle {
    QGraphicsItem* item = nullptr;
    int piece = 0;
    int corner = -1;  // or
    int notch = -1;   // or
    int edge = -1, segment = -1, point = -1;  // a curve's control point
  };
  void rebuild();
  void fitAll();
  [[nodiscard]] QPointF toScene(int piece, const Eigen::Vector2d& p) const;
  [[nodiscard]] Eigen::Vector2d fromScene(int piece, const QPointF& p) const;
  [[nodiscard]] const Handle* handleAt(const QPoint& widget) const;

  std::shared_ptr<const geom::pattern::Pattern> pattern_;
  std::shared_ptr<const geom::pattern::GradedPattern> graded_;  // the size run shown nested, if one is
  std::vector<double> offsets_;  // each piece's x offset in the scene (mm)
  std::vector<Handle> handles_;
  QStringList differences_;
  QGraphicsSimpleTextItem* legend_ = nullptr;
  std::optional<Handle> dragging_;
  QPoint panFrom_;
  bool panning_ = false;
  bool fitted_ = true;  // the whole pattern kept in view (until the user zooms or pans)
};

}  // namespace sartor::gui
