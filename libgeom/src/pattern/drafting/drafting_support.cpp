// The checked inputs of a draft, its construction curves and its metadata.
#include "drafting_support.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

#include "sartor/geom/error.hpp"
#include "sartor/geom/nurbs/arc_length.hpp"
#include "sartor/geom/nurbs/interpolation.hpp"

namespace sartor::geom::pattern::drafting {
namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& s : items) text += (text.empty() ? "" : ", ") + s;
  return text;
}

std::string blockName(Block block) { return "the " + std::string(toString(block)) + " block"; }

// Every girth key some block takes ease on.
std::set<std::string> easeKeys() {
  std::set<std::string> keys;
  for (const Block b : {Block::Bodice, Block::Sleeve, Block::Skirt, Block::Trousers}) {
    for (const auto& [key, value] : defaultEaseMm(b)) keys.insert(key);
  }
  return keys;
}

}  // namespace

std::string number(double v) {
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, v);
  return ec == std::errc() ? std::string(text, end) : std::to_string(v);
}

std::string mmText(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", v);
  return text;
}

void impossible(Block block, const std::string& what) {
  throw InvalidInput("cannot draft " + blockName(block) + ": " + what);
}

DraftInputs::DraftInputs(Block block, const MeasurementSet& measurements, const DraftingOptions& options)
    : block_(block), measurements_(measurements), options_(options), defaults_(defaultEaseMm(block)) {
  std::vector<std::string> problems;
  std::vector<std::string> missing;
  std::vector<std::string> reasons;
  const std::vector<std::string> needed = measurementsNeeded(block);
  for (const std::string& key : needed) {
    const std::optional<double> v = measurements.valueMm(key);
    if (!v) {
      missing.push_back(key);
      if (const auto why = measurements.notMeasured.find(key); why != measurements.notMeasured.end()) {
        reasons.push_back(key + " was not measured: " + why->second);
      }
    } else if (!std::isfinite(*v) || *v <= 0.0) {
      problems.push_back(key + " is " + number(*v) + " mm; expected a positive length");
    }
  }
  if (!missing.empty()) {
    std::string text = "missing measurement" + std::string(missing.size() > 1 ? "s " : " ") + joined(missing) + " (" +
                       blockName(block) + " needs " + joined(needed);
    if (block == Block::Sleeve) text += "; it is drafted against the bodice block's armhole";
    text += ")";
    for (const std::string& r : reasons) text += "; " + r;
    problems.insert(problems.begin(), text);
  }
  const std::set<std::string> known = easeKeys();
  for (const auto& [key, value] : options.easeMm) {
    if (!known.contains(key)) {
      std::vector<std::string> names(known.begin(), known.end());
      problems.push_back("ease is given for '" + key + "', which no block uses (ease is taken on " + joined(names) + ")");
    } else if (!std::isfinite(value) || value < 0.0) {
      problems.push_back("the ease on " + key + " is " + number(value) + " mm; expected ≥ 0");
    }
  }
  for (const auto& [name, value] : {std::pair{"sleeveCapEaseMm", options.sleeveCapEaseMm},
                                    std::pair{"seamAllowanceMm", options.seamAllowanceMm},
                                    std::pair{"hemAllowanceMm", options.hemAllowanceMm}}) {
    if (!std::isfinite(value) || value < 0.0) {
      problems.push_back(std::string("the option ") + name + " is " + number(value) + " mm; expected ≥ 0");
    }
  }
  if (!problems.empty()) {
    std::string text;
    for (const std::string& p : problems) text += (text.empty() ? "" : "; ") + p;
    impossible(block, text);
  }
}

double DraftInputs::mm(const std::string& key) {
  const double v = *measurements_.valueMm(key);
  used_[key] = v;
  return v;
}

double DraftInputs::ease(const std::string& key) {
  const auto given = options_.easeMm.find(key);
  const double v = given != options_.easeMm.end() ? given->second : defaults_.at(key);
  easeUsed_[key] = v;
  return v;
}

void DraftInputs::derived(const std::string& name, double valueMm) { derived_[name] = valueMm; }

void DraftInputs::writeMetadata(std::map<std::string, std::string>& metadata) const {
  metadata["block"] = std::string(toString(block_));
  metadata["drafting_system"] = kDraftingSystem;
  metadata["units"] = "mm";
  for (const auto& [key, v] : used_) metadata["measurement." + key] = number(v);
  for (const auto& [key, v] : easeUsed_) metadata["ease." + key] = number(v);
  for (const auto& [key, v] : derived_) metadata["derived." + key] = number(v);
  metadata["seam_allowance_mm"] = number(options_.seamAllowanceMm);
  metadata["hem_allowance_mm"] = number(options_.hemAllowanceMm);
  if (block_ == Block::Sleeve) metadata["sleeve_cap_ease_mm"] = number(options_.sleeveCapEaseMm);
}

Segment conicArc(const V& a, const V& corner, const V& b, double weight) {
  Eigen::MatrixXd points(3, 2);
  points.row(0) = a.transpose();
  points.row(1) = corner.transpose();
  points.row(2) = b.transpose();
  Eigen::VectorXd weights(3);
  weights << 1.0, weight, 1.0;
  return Segment::curve(nurbs::Curve(2, {0.0, 0.0, 0.0, 1.0, 1.0, 1.0}, points, weights));
}

nurbs::Interpolation interpolateThrough(const std::vector<V>& points, const std::optional<V>& startDirection, const std::optional<V>& endDirection) {
  Eigen::MatrixXd q(static_cast<Eigen::Index>(points.size()), 2);
  double chord = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    q.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
    if (i > 0) chord += (points[i] - points[i - 1]).norm();
  }
  nurbs::InterpolationOptions options;
  const int conditions = static_cast<int>(points.size()) + (startDirection ? 1 : 0) + (endDirection ? 1 : 0);
  options.degree = std::min(3, conditions - 1);
  // The end derivatives dC/du on the curve's [0, 1]: the direction scaled by the polygon's
  // length, the speed of a curve that runs its chords evenly.
  if (startDirection) options.startDerivative = Eigen::VectorXd(startDirection->normalized() * chord);
  if (endDirection) options.endDerivative = Eigen::VectorXd(endDirection->normalized() * chord);
  return nurbs::interpolate(q, options);
}

CurveThrough curveThrough(const std::vector<V>& points, const std::optional<V>& startDirection,
                          const std::optional<V>& endDirection, bool lengths) {
  const nurbs::Interpolation fit = interpolateThrough(points, startDirection, endDirection);
  CurveThrough result{Segment::curve(fit.curve), {}};
  if (lengths) {
    const nurbs::ArcLength arc(fit.curve);
    for (Eigen::Index k = 0; k < fit.parameters.size(); ++k) result.lengthToPoint.push_back(arc.lengthAt(fit.parameters(k)));
  }
  return result;
}

Edge makeEdge(std::vector<Segment> segments, double allowanceMm, std::string name) {
  Edge e;
  e.segments = std::move(segments);
  e.allowanceMm = allowanceMm;
  e.name = std::move(name);
  return e;
}

Edge foldEdge(const V& a, const V& b, std::string name) {
  Edge e = makeEdge({Segment::line(a, b)}, 0.0, std::move(name));
  e.onFold = true;
  return e;
}

Dart dartAcross(const Segment& segment, double centreMm, double widthMm, double depthMm) {
  const V first = segment.pointAtLength(centreMm - widthMm / 2.0);
  const V second = segment.pointAtLength(centreMm + widthMm / 2.0);
  const V centre = segment.pointAtLength(centreMm);
  // Inside a counter-clockwise outline is on the left of travel.
  const V inward = left(direction(first, second));
  return {first, second, centre + depthMm * inward};
}

std::optional<double> xAtLevel(const Segment& segment, double y) {
  const std::vector<V> points = segment.sample(5e-3);
  for (size_t i = 1; i < points.size(); ++i) {
    const V& a = points[i - 1];
    const V& b = points[i];
    if ((a.y() - y) * (b.y() - y) <= 0.0 && a.y() != b.y()) return a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
  }
  return std::nullopt;
}

V onLevelAtDistance(Block block, const V& centre, double radius, double lineY, bool towardsPositiveX,
                    const std::string& what) {
  const double dy = lineY - centre.y();
  if (!(std::abs(dy) < radius)) {
    impossible(block, what + ": a length of " + mmText(radius) + " cannot reach a line " + mmText(std::abs(dy)) +
                          " away (check the measurements it comes from)");
  }
  const double dx = std::sqrt(radius * radius - dy * dy);
  return {centre.x() + (towardsPositiveX ? dx : -dx), lineY};
}

}  // namespace sartor::geom::pattern::drafting
