// A graded sample pattern for the export tests, and small file and process functions.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sartor/geom/nurbs/curve.hpp"
#include "sartor/geom/pattern/graded_pattern.hpp"

namespace sartor::geom::pattern::test {

namespace fs = std::filesystem;

/// A bodice front with every kind of marking (a cubic armhole, a rational neckline, a fold of
/// two segments, notches of every kind, a dart, a drill hole, an internal line, a label and a
/// name outside ASCII) and a back cut in mirrored pairs, scaled by (sx, sy) about the origin.
inline Pattern bodice(double sx, double sy, const std::string& size) {
  using V = Eigen::Vector2d;
  auto p = [&](double x, double y) { return V(sx * x, sy * y); };
  Edge hem;
  hem.name = "hem";
  hem.allowanceMm = 40.0;
  hem.endCorner = CornerStyle::MirroredFirst;
  hem.segments.push_back(Segment::line(p(0, 0), p(250.1, 0)));
  Edge side;
  side.allowanceMm = 15.0;
  side.segments.push_back(Segment::line(p(250.1, 0), p(240, 300)));
  Edge armhole;
  armhole.allowanceMm = 0.1 + 0.2;
  Eigen::MatrixXd cp = (Eigen::MatrixXd(4, 2) << 240, 300, 200.0 / 3.0 + 150, 320, 180, 400, 190, 480).finished();
  cp.col(0) *= sx;
  cp.col(1) *= sy;
  armhole.segments.push_back(Segment::curve(nurbs::Curve(3, {0, 0, 0, 0, 1, 1, 1, 1}, cp)));
  Edge shoulder;
  shoulder.segments.push_back(Segment::line(p(190, 480), p(80, 520)));
  Edge neck;
  neck.allowanceMm = 6.0;
  Eigen::MatrixXd np = (Eigen::MatrixXd(3, 2) << 80, 520, 80, 450, 0, 450).finished();
  np.col(0) *= sx;
  np.col(1) *= sy;
  const Eigen::VectorXd nw = (Eigen::VectorXd(3) << 1, std::sqrt(0.5), 1).finished();
  neck.segments.push_back(Segment::curve(nurbs::Curve(2, {0, 0, 0, 1, 1, 1}, np, nw)));
  Edge centre;
  centre.onFold = true;
  centre.allowanceMm = 0.0;
  centre.segments.push_back(Segment::line(p(0, 450), p(0, 200)));
  centre.segments.push_back(Segment::line(p(0, 200), p(0, 0)));
  Piece front("front", {hem, side, armhole, shoulder, neck, centre});
  front.name = "Corsage \xC3\xA9paul\xC3\xA9";  // "Corsage épaulé"
  const double s = std::min(sx, sy);
  front.notches = {{1, 120.5 * s, NotchKind::Slit},  {2, 60.0 * s, NotchKind::DoubleSlit}, {0, 100.0 * s, NotchKind::TripleSlit},
                   {3, 50.0 * s, NotchKind::T},      {4, 30.0 * s, NotchKind::V}};
  front.grainline = Grainline{p(60, 60), p(60, 400)};
  front.darts.push_back({p(150, 0), p(180, 0), p(165, 180)});
  front.drillHoles.push_back({p(165, 170), 4.0});
  InternalLine pocket;
  pocket.name = "pocket";
  pocket.segments = {Segment::line(p(40, 100), p(120, 100)), Segment::line(p(120, 100), p(120, 160))};
  front.internalLines.push_back(pocket);
  front.labels.push_back({"FRONT cut 1 on fold", p(30, 250), 90.0});

  Piece back("back", straightOutline(std::vector<V>{p(0, 0), p(250, 0), p(250, 480), p(0, 480)}, 12.0));
  back.name = "Back";
  back.quantity = 2;
  back.mirrored = true;
  back.grainline = Grainline{p(125, 40), p(125, 440)};
  back.notches = {{1, 200.0 * s, NotchKind::Slit}};

  Pattern pattern;
  pattern.name = "bodice block";
  pattern.metadata = {{"size", size}};
  pattern.pieces = {front, back};
  pattern.seams.push_back({"side seam", {"front", 1, false}, {"back", 3, true}});
  return pattern;
}

/// Sizes 36, 38 (the base) and 40: 4 % wider and 3 % longer a size.
inline GradedPattern gradedBodice() {
  GradedPattern graded;
  graded.baseSize = "38";
  graded.sizes = {"36", "38", "40"};
  for (int k = -1; k <= 1; ++k) graded.patterns.push_back(bodice(1.0 + 0.04 * k, 1.0 + 0.03 * k, graded.sizes[static_cast<size_t>(k + 1)]));
  return graded;
}

inline fs::path exportDir() {
  const fs::path dir = fs::path(SARTOR_TEST_OUTPUT_DIR) / "pattern_export";
  fs::create_directories(dir);
  return dir;
}

inline std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

/// Runs a shell command; its standard output, and its exit status in `status`.
inline std::string run(const std::string& command, int& status) {
  std::string output;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) {
    status = -1;
    return output;
  }
  char buffer[4096];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  status = ::pclose(pipe);
  return output;
}

inline bool haveCommand(const std::string& name) {
  return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

}  // namespace sartor::geom::pattern::test
