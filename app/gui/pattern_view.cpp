#include "pattern_view.hpp"

#include <QGraphicsEllipseItem>
#include <QGraphicsPathItem>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QMouseEvent>
#include <QScrollBar>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <set>

#include "sartor/geom/pattern/piece_edit.hpp"
#include "sartor/geom/pattern/seam.hpp"
#include "sartor/geom/pattern/seam_allowance.hpp"
#include "sartor/geom/pattern/sheet_layout.hpp"

namespace sartor::gui {
namespace {

constexpr double kGapMm = 40.0;        // between pieces
constexpr double kHandlePx = 7.0;      // a handle's size on the screen
constexpr double kDifferenceMm = 0.5;  // a seam's sides differing by less are the same

QPainterPath polygonPath(const std::vector<QPointF>& points, bool closed) {
  QPainterPath path;
  if (points.empty()) return path;
  path.moveTo(points.front());
  for (size_t i = 1; i < points.size(); ++i) path.lineTo(points[i]);
  if (closed) path.closeSubpath();
  return path;
}

}  // namespace

PatternView::PatternView(QWidget* parent) : QGraphicsView(parent) {
  setScene(new QGraphicsScene(this));
  setRenderHint(QPainter::Antialiasing);
  setBackgroundBrush(QColor(250, 249, 245));
  setDragMode(QGraphicsView::NoDrag);
  setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
  setMinimumSize(200, 200);
}

QPointF PatternView::toScene(int piece, const Eigen::Vector2d& p) const { return {p.x() + offsets_[static_cast<size_t>(piece)], -p.y()}; }

Eigen::Vector2d PatternView::fromScene(int piece, const QPointF& p) const { return {p.x() - offsets_[static_cast<size_t>(piece)], -p.y()}; }

void PatternView::showGraded(std::shared_ptr<const geom::pattern::GradedPattern> graded) {
  graded_ = std::move(graded);
  pattern_ = graded_ ? std::make_shared<const geom::pattern::Pattern>(graded_->base()) : nullptr;
  dragging_.reset();
  fitted_ = true;
  rebuild();
  fitAll();
}

void PatternView::showPattern(std::shared_ptr<const geom::pattern::Pattern> pattern, bool keepView) {
  graded_.reset();
  pattern_ = std::move(pattern);
  dragging_.reset();
  rebuild();
  if (!keepView) fitted_ = true;
  if (fitted_) fitAll();
}

void PatternView::fitAll() {
  if (pattern_) fitInView(scene()->itemsBoundingRect().adjusted(-20, -20, 20, 20), Qt::KeepAspectRatio);
}

void PatternView::resizeEvent(QResizeEvent* event) {
  QGraphicsView::resizeEvent(event);
  if (fitted_) fitAll();
}

void PatternView::rebuild() {
  scene()->clear();
  handles_.clear();
  offsets_.clear();
  differences_.clear();
  legend_ = nullptr;
  if (!pattern_) return;
  const geom::pattern::Pattern& pattern = *pattern_;
  // The edges of seams whose sides differ, by piece.
  std::set<std::pair<std::string, int>> unequal;
  for (const geom::pattern::Seam& seam : pattern.seams) {
    try {
      const geom::pattern::SeamReport r = geom::pattern::seamReport(pattern, seam);
      if (std::abs(r.easeMm) < kDifferenceMm) continue;
      differences_ << tr("%1: %2 and %3 mm (%4%5)")
                          .arg(QString::fromStdString(seam.name.empty() ? seam.first.piece + " / " + seam.second.piece : seam.name))
                          .arg(r.firstLengthMm, 0, 'f', 1)
                          .arg(r.secondLengthMm, 0, 'f', 1)
                          .arg(r.easeMm > 0 ? QStringLiteral("+") : QString())
                          .arg(r.easeMm, 0, 'f', 1);
      unequal.insert({seam.first.piece, seam.first.edge});
      unequal.insert({seam.second.piece, seam.second.edge});
    } catch (const std::exception&) {
      // a seam of edges the pattern lacks is the check's to report
    }
  }
  QPen cutting(QColor(30, 30, 30), 0), seamLine(QColor(40, 90, 160), 0, Qt::DashLine), mismatch(QColor(230, 120, 0), 0), marks(QColor(120, 40, 40), 0);
  mismatch.setWidthF(2.0), mismatch.setCosmetic(true);
  double x = 0.0;
  for (size_t k = 0; k < pattern.pieces.size(); ++k) {
    const geom::pattern::Piece& piece = pattern.pieces[k];
    const std::vector<Eigen::Vector2d> cut = geom::pattern::cuttingLine(piece, {.mitreLimit = 2.0, .toleranceMm = 0.1});
    double lo = 1e300, hi = -1e300;
    for (const auto& p : cut) lo = std::min(lo, p.x()), hi = std::max(hi, p.x());
    // A size run: every size of the piece nested at its place, each its own colour.
    std::vector<std::pair<size_t, std::vector<Eigen::Vector2d>>> sizes;
    if (graded_) {
      for (size_t s = 0; s < graded_->sizes.size(); ++s) {
        if (static_cast<int>(s) == graded_->baseIndex()) continue;
        for (const geom::pattern::Piece& other : graded_->patterns[s].pieces) {
          if (other.id() != piece.id()) continue;
          // Stacked on the sample size at their fold (geom::pattern::nestAnchor).
          const Eigen::Vector2d shift = geom::pattern::nestAnchor(piece) - geom::pattern::nestAnchor(other);
          sizes.emplace_back(s, geom::pattern::cuttingLine(other, {.mitreLimit = 2.0, .toleranceMm = 0.1}));
          for (auto& p : sizes.back().second) p += shift, lo = std::min(lo, p.x()), hi = std::max(hi, p.x());
        }
      }
    }
    offsets_.push_back(x - lo);
    x += (hi - lo) + kGapMm;
    const int i = static_cast<int>(k);
    for (const auto& [s, line] : sizes) {
      std::vector<QPointF> points;
      for (const auto& p : line) points.push_back(toScene(i, p));
      QPen pen(QColor::fromHsv(static_cast<int>(300 * s / std::max<size_t>(1, graded_->sizes.size())), 200, 180), 0);
      auto* item = scene()->addPath(polygonPath(points, true), pen);
      item->setZValue(0.5);  // over the sample size's white, so that the smaller sizes show
      item->setToolTip(tr("%1, size %2").arg(QString::fromStdString(piece.id()), QString::fromStdString(graded_->sizes[s])));
    }
    std::vector<QPointF> points;
    for (const auto& p : cut) points.push_back(toScene(i, p));
    scene()->addPath(polygonPath(points, true), cutting, QBrush(QColor(255, 255, 255)));
    for (int e = 0; e < piece.nEdges(); ++e) {
      std::vector<QPointF> line;
      for (const geom::pattern::Segment& s : piece.edge(e).segments) {
        for (const auto& p : s.sample(0.1)) line.push_back(toScene(i, p));
      }
      const bool differs = unequal.count({piece.id(), e}) > 0;
      auto* item = scene()->addPath(polygonPath(line, false), differs ? mismatch : seamLine);
      item->setToolTip(tr("%1, edge %2%3: %4 mm")
                           .arg(QString::fromStdString(piece.id()))
                           .arg(e)
                           .arg(piece.edge(e).name.empty() ? QString() : QStringLiteral(" (") + QString::fromStdString(piece.edge(e).name) + QStringLiteral(")"))
                           .arg(piece.edgeLength(e), 0, 'f', 1));
    }
    if (piece.grainline) {
      const QPointF a = toScene(i, piece.grainline->start), b = toScene(i, piece.grainline->end);
      scene()->addLine(QLineF(a, b), marks);
      const QLineF d(b, a);
      const QLineF left = QLineF::fromPolar(12.0, d.angle() + 25.0).translated(b), right = QLineF::fromPolar(12.0, d.angle() - 25.0).translated(b);
      scene()->addLine(left, marks), scene()->addLine(right, marks);
    }
    for (const geom::pattern::Dart& d : piece.darts) {
      scene()->addPath(polygonPath({toScene(i, d.firstLeg), toScene(i, d.apex), toScene(i, d.secondLeg)}, false), marks);
    }
    for (const geom::pattern::InternalLine& l : piece.internalLines) {
      std::vector<QPointF> line;
      for (const auto& s : l.segments) {
        for (const auto& p : s.sample(0.1)) line.push_back(toScene(i, p));
      }
      scene()->addPath(polygonPath(line, false), marks);
    }
    for (const geom::pattern::DrillHole& h : piece.drillHoles) {
      const QPointF c = toScene(i, h.position);
      scene()->addEllipse(c.x() - h.diameterMm / 2, c.y() - h.diameterMm / 2, h.diameterMm, h.diameterMm, marks);
    }
    for (const geom::pattern::Label& l : piece.labels) {
      auto* t = scene()->addSimpleText(QString::fromStdString(l.text));
      t->setPos(toScene(i, l.position));
      t->setRotation(-l.rotationDeg);
      t->setScale(0.6);
    }
    auto* name = scene()->addSimpleText(tr("%1 — cut %2%3").arg(QString::fromStdString(piece.name.empty() ? piece.id() : piece.name)).arg(piece.quantity).arg(piece.isCutOnFold() ? tr(" on the fold") : QString()));
    name->setPos(toScene(i, {lo + 5.0, 0.0}) + QPointF(0, 20));
    name->setScale(0.8);
    // The handles: corners (squares) and notches (discs); none on a size run.
    if (graded_) continue;
    for (int c = 0; c < piece.nEdges(); ++c) {
      const QPointF p = toScene(i, piece.edge(c).start());
      auto* h = scene()->addRect(-kHandlePx / 2, -kHandlePx / 2, kHandlePx, kHandlePx, QPen(QColor(40, 90, 160), 0), QBrush(QColor(40, 90, 160, 160)));
      h->setPos(p);
      h->setZValue(2);
      h->setFlag(QGraphicsItem::ItemIgnoresTransformations);
      h->setToolTip(tr("Corner %1 of %2: drag to move it").arg(c).arg(QString::fromStdString(piece.id())));
      handles_.push_back({h, i, c, -1, -1, -1, -1});
    }
    for (int e = 0; e < piece.nEdges(); ++e) {
      const auto& segments = piece.edge(e).segments;
      for (size_t g = 0; g < segments.size(); ++g) {
        if (segments[g].isLine()) continue;
        const Eigen::MatrixXd& points = segments[g].nurbs()->controlPoints();
        std::vector<QPointF> polygon;
        for (Eigen::Index k = 0; k < points.rows(); ++k) polygon.push_back(toScene(i, points.row(k).head<2>().transpose()));
        QPen hull(QColor(120, 120, 120, 140), 0, Qt::DotLine);
        scene()->addPath(polygonPath(polygon, false), hull)->setZValue(1);
        for (Eigen::Index k = 1; k + 1 < points.rows(); ++k) {
          auto* h = scene()->addEllipse(-kHandlePx / 2, -kHandlePx / 2, kHandlePx, kHandlePx, QPen(QColor(40, 90, 160), 0), QBrush(Qt::NoBrush));
          h->setPos(polygon[static_cast<size_t>(k)]);
          h->setZValue(2);
          h->setFlag(QGraphicsItem::ItemIgnoresTransformations);
          h->setToolTip(tr("A control point of edge %1 of %2: drag it to reshape the curve").arg(e).arg(QString::fromStdString(piece.id())));
          handles_.push_back({h, i, -1, -1, e, static_cast<int>(g), static_cast<int>(k)});
        }
      }
    }
    for (size_t n = 0; n < piece.notches.size(); ++n) {
      const geom::pattern::Notch& notch = piece.notches[n];
      const QPointF p = toScene(i, piece.pointOnEdge(notch.edge, notch.positionMm));
      auto* h = scene()->addEllipse(-kHandlePx / 2, -kHandlePx / 2, kHandlePx, kHandlePx, QPen(QColor(150, 30, 30), 0), QBrush(QColor(200, 60, 60, 180)));
      h->setPos(p);
      h->setZValue(3);
      h->setFlag(QGraphicsItem::ItemIgnoresTransformations);
      h->setToolTip(tr("Notch %1 of %2 at %3 mm along edge %4: drag it along the edge").arg(n).arg(QString::fromStdString(piece.id())).arg(notch.positionMm, 0, 'f', 1).arg(notch.edge));
      handles_.push_back({h, i, -1, static_cast<int>(n), -1, -1, -1});
    }
  }
  if (graded_) {
    QStringList sizes;
    for (const std::string& s : graded_->sizes) sizes << QString::fromStdString(s);
    auto* run = scene()->addSimpleText(tr("Sizes %1 nested; the sample size %2 drawn in full").arg(sizes.join(QStringLiteral(", ")), QString::fromStdString(graded_->baseSize)));
    const QRectF r = scene()->itemsBoundingRect();
    run->setPos(r.left(), r.top() - 30);
  }
  if (!differences_.isEmpty()) {
    legend_ = scene()->addSimpleText(tr("Seams whose sides differ:\n%1").arg(differences_.join(QLatin1Char('\n'))));
    legend_->setBrush(QColor(180, 90, 0));
    const QRectF r = scene()->itemsBoundingRect();
    legend_->setPos(r.left(), r.bottom() + 20);
  }
}

std::optional<QPoint> PatternView::widgetPositionOfCorner(const QString& piece, int corner) const {
  for (const Handle& h : handles_) {
    if (h.corner == corner && QString::fromStdString(pattern_->pieces[static_cast<size_t>(h.piece)].id()) == piece) return mapFromScene(h.item->pos());
  }
  return std::nullopt;
}

std::optional<QPoint> PatternView::widgetPositionOfNotch(const QString& piece, int notch) const {
  for (const Handle& h : handles_) {
    if (h.notch == notch && QString::fromStdString(pattern_->pieces[static_cast<size_t>(h.piece)].id()) == piece) return mapFromScene(h.item->pos());
  }
  return std::nullopt;
}

std::optional<QPoint> PatternView::widgetPositionOfControlPoint(const QString& piece, int edge, int segment, int point) const {
  for (const Handle& h : handles_) {
    if (h.edge == edge && h.segment == segment && h.point == point && QString::fromStdString(pattern_->pieces[static_cast<size_t>(h.piece)].id()) == piece) {
      return mapFromScene(h.item->pos());
    }
  }
  return std::nullopt;
}

const PatternView::Handle* PatternView::handleAt(const QPoint& widget) const {
  const Handle* best = nullptr;
  double nearest = kHandlePx;
  for (const Handle& h : handles_) {
    const QPoint d = mapFromScene(h.item->pos()) - widget;
    const double distance = std::hypot(d.x(), d.y());
    // (A notch before the corner it may sit on: it is the smaller target.)
    if (distance < nearest || (best && distance <= nearest && h.notch >= 0 && best->notch < 0)) nearest = distance, best = &h;
  }
  return best;
}

void PatternView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::MiddleButton) {
    panning_ = true, panFrom_ = event->pos(), fitted_ = false;
    return;
  }
  if (event->button() == Qt::LeftButton && pattern_) {
    if (const Handle* h = handleAt(event->pos())) {
      dragging_ = *h;
      return;
    }
  }
  QGraphicsView::mousePressEvent(event);
}

void PatternView::mouseMoveEvent(QMouseEvent* event) {
  if (panning_) {
    const QPoint d = event->pos() - panFrom_;
    panFrom_ = event->pos();
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
    verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
    return;
  }
  if (dragging_) {
    const QPointF at = mapToScene(event->pos());
    if (dragging_->notch >= 0) {
      // A notch slides along its edge.
      const geom::pattern::Piece& piece = pattern_->pieces[static_cast<size_t>(dragging_->piece)];
      const geom::pattern::Notch& notch = piece.notches[static_cast<size_t>(dragging_->notch)];
      const double s = geom::pattern::arcLengthNearest(piece.edge(notch.edge), fromScene(dragging_->piece, at));
      dragging_->item->setPos(toScene(dragging_->piece, piece.pointOnEdge(notch.edge, s)));
    } else {
      dragging_->item->setPos(at);
    }
    return;
  }
  QGraphicsView::mouseMoveEvent(event);
}

void PatternView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::MiddleButton) {
    panning_ = false;
    return;
  }
  if (dragging_ && event->button() == Qt::LeftButton) {
    const Handle h = *dragging_;
    dragging_.reset();
    const geom::pattern::Piece& piece = pattern_->pieces[static_cast<size_t>(h.piece)];
    const QString id = QString::fromStdString(piece.id());
    const Eigen::Vector2d at = fromScene(h.piece, h.item->pos());
    if (h.notch >= 0) {
      const geom::pattern::Notch& notch = piece.notches[static_cast<size_t>(h.notch)];
      emit notchMoved(id, h.notch, geom::pattern::arcLengthNearest(piece.edge(notch.edge), at));
    } else if (h.point >= 0) {
      emit controlPointMoved(id, h.edge, h.segment, h.point, at);
    } else {
      emit cornerMoved(id, h.corner, at);
    }
    return;
  }
  QGraphicsView::mouseReleaseEvent(event);
}

void PatternView::wheelEvent(QWheelEvent* event) {
  const double factor = std::pow(1.0015, event->angleDelta().y());
  scale(factor, factor);
  fitted_ = false;
}

}  // namespace sartor::gui
