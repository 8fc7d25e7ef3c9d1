// A pattern as JSON (resources/pattern.schema.json): pieces with their outline edges and
// segments, markings and cutting instructions, the seams, and the pattern's metadata.
#include "sartor/geom/pattern/pattern_json.hpp"

#include <nlohmann/json.hpp>
#include <string>

#include "sartor/geom/error.hpp"

namespace sartor::geom::pattern {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "sartor-pattern";
constexpr const char* kSchemaVersion = "1.0";

// ---- writing

json pointJson(const Eigen::Vector2d& p) {
  return json::array({p.x(), p.y()});
}

json segmentJson(const Segment& s) {
  if (s.isLine()) return {{"type", "line"}, {"start", pointJson(s.start())}, {"end", pointJson(s.end())}};
  const nurbs::Curve& c = *s.nurbs();
  json points = json::array();
  for (int i = 0; i < c.nControlPoints(); ++i) {
    points.push_back(json::array({c.controlPoints()(i, 0), c.controlPoints()(i, 1)}));
  }
  json weights = json::array();
  for (int i = 0; i < c.nControlPoints(); ++i) weights.push_back(c.weights()(i));
  return {{"type", "nurbs"}, {"degree", c.degree()}, {"knots", c.knots()}, {"points", points}, {"weights", weights}};
}

json segmentsJson(const std::vector<Segment>& segments) {
  json list = json::array();
  for (const Segment& s : segments) list.push_back(segmentJson(s));
  return list;
}

json pieceJson(const Piece& piece) {
  json edges = json::array();
  for (const Edge& e : piece.edges()) {
    edges.push_back({{"name", e.name},
                     {"allowance_mm", e.allowanceMm},
                     {"corner", std::string(toString(e.endCorner))},
                     {"on_fold", e.onFold},
                     {"segments", segmentsJson(e.segments)}});
  }
  json notches = json::array();
  for (const Notch& n : piece.notches) {
    notches.push_back({{"edge", n.edge}, {"position_mm", n.positionMm}, {"kind", std::string(toString(n.kind))}});
  }
  json darts = json::array();
  for (const Dart& d : piece.darts) {
    darts.push_back(
        {{"first_leg", pointJson(d.firstLeg)}, {"second_leg", pointJson(d.secondLeg)}, {"apex", pointJson(d.apex)}});
  }
  json holes = json::array();
  for (const DrillHole& h : piece.drillHoles) {
    holes.push_back({{"position", pointJson(h.position)}, {"diameter_mm", h.diameterMm}});
  }
  json lines = json::array();
  for (const InternalLine& l : piece.internalLines) {
    lines.push_back({{"name", l.name}, {"segments", segmentsJson(l.segments)}});
  }
  json labels = json::array();
  for (const Label& l : piece.labels) {
    labels.push_back({{"text", l.text}, {"position", pointJson(l.position)}, {"rotation_deg", l.rotationDeg}});
  }
  json j = {{"id", piece.id()},
            {"name", piece.name},
            {"quantity", piece.quantity},
            {"mirrored", piece.mirrored},
            {"edges", edges},
            {"notches", notches},
            {"darts", darts},
            {"drill_holes", holes},
            {"internal_lines", lines},
            {"labels", labels}};
  if (piece.grainline) {
    j["grainline"] = {{"start", pointJson(piece.grainline->start)}, {"end", pointJson(piece.grainline->end)}};
  }
  return j;
}

json sideJson(const SeamSide& side) {
  return {{"piece", side.piece}, {"edge", side.edge}, {"reversed", side.reversed}};
}

// ---- reading

// An object of the document, read with its place named in any error.
class Fields {
 public:
  Fields(const json& object, std::string where) : object_(object), where_(std::move(where)) {
    if (!object.is_object()) fail("is not an object");
  }
  [[noreturn]] void fail(const std::string& what) const { throw InvalidInput("pattern JSON: " + where_ + " " + what); }
  const std::string& where() const { return where_; }
  bool has(const char* key) const { return object_.contains(key) && !object_.at(key).is_null(); }
  const json& at(const char* key) const {
    const auto it = object_.find(key);
    if (it == object_.end()) fail("has no '" + std::string(key) + "'");
    return *it;
  }
  std::string string(const char* key) const {
    const json& v = at(key);
    if (!v.is_string()) fail("'" + std::string(key) + "' is not a string");
    return v.get<std::string>();
  }
  double number(const char* key) const {
    const json& v = at(key);
    if (!v.is_number()) fail("'" + std::string(key) + "' is not a number");
    return v.get<double>();
  }
  int integer(const char* key) const {
    const json& v = at(key);
    if (!v.is_number_integer()) fail("'" + std::string(key) + "' is not a whole number");
    const long long i = v.get<long long>();
    if (i < -1000000000LL || i > 1000000000LL) fail("'" + std::string(key) + "' is out of range");
    return static_cast<int>(i);
  }
  bool boolean(const char* key) const {
    const json& v = at(key);
    if (!v.is_boolean()) fail("'" + std::string(key) + "' is not true or false");
    return v.get<bool>();
  }
  const json& array(const char* key) const {
    const json& v = at(key);
    if (!v.is_array()) fail("'" + std::string(key) + "' is not a list");
    return v;
  }
  Eigen::Vector2d point(const char* key) const { return readPoint(at(key), "'" + std::string(key) + "'"); }
  Eigen::Vector2d readPoint(const json& v, const std::string& what) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      fail(what + " is not two numbers [x, y]");
    }
    return {v[0].get<double>(), v[1].get<double>()};
  }

 private:
  const json& object_;
  std::string where_;
};

// Runs `make`, prefixing any InvalidInput it throws with the place.
template <class F>
auto placed(const std::string& where, F make) -> decltype(make()) {
  try {
    return make();
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    if (what.rfind("pattern JSON: ", 0) == 0) throw;
    throw InvalidInput("pattern JSON: " + where + ": " + what);
  }
}

Segment readSegment(const Fields& f) {
  const std::string type = f.string("type");
  if (type == "line") return placed(f.where(), [&] { return Segment::line(f.point("start"), f.point("end")); });
  if (type != "nurbs") f.fail("'type' is '" + type + "'; expected \"line\" or \"nurbs\"");
  const int degree = f.integer("degree");
  nurbs::Knots knots;
  for (const json& k : f.array("knots")) {
    if (!k.is_number()) f.fail("'knots' holds something that is not a number");
    knots.push_back(k.get<double>());
  }
  const json& points = f.array("points");
  Eigen::MatrixXd p(static_cast<Eigen::Index>(points.size()), 2);
  for (size_t i = 0; i < points.size(); ++i) {
    p.row(static_cast<Eigen::Index>(i)) = f.readPoint(points[i], "'points'[" + std::to_string(i) + "]").transpose();
  }
  Eigen::VectorXd w;
  if (f.has("weights")) {
    const json& weights = f.array("weights");
    w.resize(static_cast<Eigen::Index>(weights.size()));
    for (size_t i = 0; i < weights.size(); ++i) {
      if (!weights[i].is_number()) f.fail("'weights' holds something that is not a number");
      w(static_cast<Eigen::Index>(i)) = weights[i].get<double>();
    }
  }
  return placed(f.where(),
                [&] { return Segment::curve(nurbs::Curve(degree, std::move(knots), std::move(p), std::move(w))); });
}

std::vector<Segment> readSegments(const Fields& f) {
  std::vector<Segment> segments;
  const json& list = f.array("segments");
  for (size_t i = 0; i < list.size(); ++i) {
    segments.push_back(readSegment(Fields(list[i], f.where() + ".segments[" + std::to_string(i) + "]")));
  }
  return segments;
}

Edge readEdge(const Fields& f) {
  Edge e;
  e.segments = readSegments(f);
  e.allowanceMm = f.number("allowance_mm");
  const std::string corner = f.string("corner");
  const auto style = parseCornerStyle(corner);
  if (!style) f.fail("'corner' is '" + corner + "'; expected mitred, squared, mirrored_first or mirrored_second");
  e.endCorner = *style;
  if (f.has("on_fold")) e.onFold = f.boolean("on_fold");
  if (f.has("name")) e.name = f.string("name");
  return e;
}

Piece readPiece(const Fields& f) {
  const std::string id = f.string("id");
  const std::string where = f.where() + " ('" + id + "')";
  std::vector<Edge> edges;
  for (size_t i = 0; i < f.array("edges").size(); ++i) {
    edges.push_back(readEdge(Fields(f.array("edges")[i], where + ".edges[" + std::to_string(i) + "]")));
  }
  Piece piece = placed(where, [&] { return Piece(id, std::move(edges)); });
  if (f.has("name")) piece.name = f.string("name");
  piece.quantity = f.integer("quantity");
  piece.mirrored = f.boolean("mirrored");
  if (f.has("grainline")) {
    const Fields g(f.at("grainline"), where + ".grainline");
    piece.grainline = Grainline{g.point("start"), g.point("end")};
  }
  auto list = [&](const char* key, auto read) {
    if (!f.has(key)) return;
    for (size_t i = 0; i < f.array(key).size(); ++i) {
      read(Fields(f.array(key)[i], where + "." + key + "[" + std::to_string(i) + "]"));
    }
  };
  list("notches", [&](const Fields& n) {
    const std::string kind = n.string("kind");
    const auto k = parseNotchKind(kind);
    if (!k) n.fail("'kind' is '" + kind + "'; expected slit, double_slit, triple_slit, t or v");
    piece.notches.push_back({n.integer("edge"), n.number("position_mm"), *k});
  });
  list("darts", [&](const Fields& d) {
    piece.darts.push_back({d.point("first_leg"), d.point("second_leg"), d.point("apex")});
  });
  list("drill_holes", [&](const Fields& h) {
    piece.drillHoles.push_back({h.point("position"), h.number("diameter_mm")});
  });
  list("internal_lines", [&](const Fields& l) {
    piece.internalLines.push_back({l.has("name") ? l.string("name") : std::string(), readSegments(l)});
  });
  list("labels", [&](const Fields& l) {
    piece.labels.push_back(
        {l.string("text"), l.point("position"), l.has("rotation_deg") ? l.number("rotation_deg") : 0.0});
  });
  return piece;
}

SeamSide readSide(const Fields& f) {
  return {f.string("piece"), f.integer("edge"), f.boolean("reversed")};
}

}  // namespace

json patternJson(const Pattern& pattern) {
  json pieces = json::array();
  for (const Piece& p : pattern.pieces) pieces.push_back(pieceJson(p));
  json seams = json::array();
  for (const Seam& s : pattern.seams) {
    seams.push_back({{"name", s.name}, {"first", sideJson(s.first)}, {"second", sideJson(s.second)}});
  }
  json metadata = json::object();
  for (const auto& [key, value] : pattern.metadata) metadata[key] = value;
  return {{"format", kFormat},    {"schema_version", kSchemaVersion},
          {"name", pattern.name}, {"metadata", metadata},
          {"pieces", pieces},     {"seams", seams}};
}

Pattern patternFromJson(const json& document) {
  const Fields f(document, "the document");
  const std::string format = f.string("format");
  if (format != kFormat) f.fail("has format '" + format + "'; expected '" + kFormat + "'");
  const std::string version = f.string("schema_version");
  if (version.rfind("1.", 0) != 0) {
    f.fail("has schema version '" + version + "'; this program reads pattern files of version 1.x");
  }
  Pattern pattern;
  pattern.name = f.string("name");
  if (f.has("metadata")) {
    const json& metadata = f.at("metadata");
    if (!metadata.is_object()) f.fail("'metadata' is not an object");
    for (const auto& [key, value] : metadata.items()) {
      if (!value.is_string()) f.fail("'metadata' entry '" + key + "' is not a string");
      pattern.metadata[key] = value.get<std::string>();
    }
  }
  for (size_t i = 0; i < f.array("pieces").size(); ++i) {
    pattern.pieces.push_back(readPiece(Fields(f.array("pieces")[i], "pieces[" + std::to_string(i) + "]")));
  }
  for (size_t i = 0; i < f.array("seams").size(); ++i) {
    const Fields s(f.array("seams")[i], "seams[" + std::to_string(i) + "]");
    pattern.seams.push_back({s.has("name") ? s.string("name") : std::string(),
                             readSide(Fields(s.at("first"), s.where() + ".first")),
                             readSide(Fields(s.at("second"), s.where() + ".second"))});
  }
  (void)placed("the pattern", [&] { return checkPattern(pattern); });
  return pattern;
}

}  // namespace sartor::geom::pattern
