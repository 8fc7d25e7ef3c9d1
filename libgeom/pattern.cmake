# 2D pattern pieces: outlines of lines and NURBS curves, seam allowances, seams, and their
# JSON. Clipper 6 (Debian's libpolyclipping) takes the union of the allowance's bands; its
# header is included as <polyclipping/clipper.hpp>, so the target is linked for its library
# only and the other sources' compile lines stay as they are. pattern_json.hpp returns an
# nlohmann::json, hence the public link.
pkg_check_modules(Polyclipping REQUIRED IMPORTED_TARGET GLOBAL polyclipping)
target_sources(sartor_geom PRIVATE
  src/pattern/edge.cpp
  src/pattern/markings.cpp
  src/pattern/pattern.cpp
  src/pattern/pattern_json.cpp
  src/pattern/piece.cpp
  src/pattern/polygon.cpp
  src/pattern/seam.cpp
  src/pattern/seam_allowance.cpp
  src/pattern/segment.cpp)
target_link_libraries(sartor_geom
  PRIVATE $<LINK_ONLY:PkgConfig::Polyclipping>
  PUBLIC nlohmann_json::nlohmann_json)
