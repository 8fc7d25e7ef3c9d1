# 2D pattern pieces: outlines of lines and NURBS curves, seam allowances, seams, and their
# JSON. Clipper 6 (Debian's libpolyclipping) takes the union of the allowance's bands; its
# header is included as <polyclipping/clipper.hpp>, so the target is linked for its library
# only and the other sources' compile lines stay as they are. pattern_json.hpp returns an
# nlohmann::json, hence the public link.
pkg_check_modules(Polyclipping REQUIRED IMPORTED_TARGET GLOBAL polyclipping)
target_sources(sartor_geom PRIVATE
  src/pattern/drafting/bodice_block.cpp
  src/pattern/drafting/drafting.cpp
  src/pattern/drafting/drafting_support.cpp
  src/pattern/drafting/skirt_block.cpp
  src/pattern/drafting/sleeve_block.cpp
  src/pattern/drafting/trouser_block.cpp
  src/pattern/edge.cpp
  src/pattern/markings.cpp
  src/pattern/pattern.cpp
  src/pattern/pattern_json.cpp
  src/pattern/piece.cpp
  src/pattern/piece_edit.cpp
  src/pattern/grading.cpp
  src/pattern/polygon.cpp
  src/pattern/seam.cpp
  src/pattern/seam_allowance.cpp
  src/pattern/segment.cpp)
target_link_libraries(sartor_geom
  PRIVATE $<LINK_ONLY:PkgConfig::Polyclipping>
  PUBLIC nlohmann_json::nlohmann_json)
# Export for cutting rooms: DXF-AAMA/ASTM and its RUL grade rules, HP-GL, and SVG and PDF
# drawn with Cairo (Debian's libcairo2-dev). Cairo's headers are included as
# <cairo/cairo.h>, so, like Clipper, it is linked for its library only.
pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET GLOBAL cairo)
target_sources(sartor_geom PRIVATE
  src/pattern/export/cairo_drawing.cpp
  src/pattern/export/dxf_reader.cpp
  src/pattern/export/dxf_writer.cpp
  src/pattern/export/graded_pattern.cpp
  src/pattern/export/pdf.cpp
  src/pattern/export/piece_outline.cpp
  src/pattern/export/plt.cpp
  src/pattern/export/rul.cpp
  src/pattern/export/sheet_layout.cpp
  src/pattern/export/svg.cpp)
target_link_libraries(sartor_geom PRIVATE $<LINK_ONLY:PkgConfig::Cairo>)
