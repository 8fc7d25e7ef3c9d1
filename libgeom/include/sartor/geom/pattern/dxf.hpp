#pragma once

#include <iosfwd>

#include "sartor/geom/pattern/graded_pattern.hpp"

namespace sartor::geom::pattern {

/// The two cutting-room dialects of DXF for pattern pieces.
enum class DxfFlavour {
  /// AAMA DXF (ANSI/AAMA-292): the base size's pieces; the other sizes travel as grade rules
  /// in the companion RUL file (writeRul), numbered at the seam line's corners.
  Aama,
  /// ASTM D6673: as AAMA, and the graded nest: one block per piece and size, every size's
  /// block inserted at its piece's place; T notches on their own layer (80).
  Astm,
};

/// Writes the pattern as an AutoCAD R12 (AC1009) DXF that cutting-room CAD reads: 7-bit
/// ASCII (text outside it as \U+XXXX escapes), CRLF lines, a HEADER holding only $ACADVER,
/// LAYER and STYLE tables, one BLOCK per piece (per piece and size for Astm) inserted in
/// ENTITIES on a shelf layout, no *Model_Space or *Paper_Space block. Units are mm, said by
/// the style text "Units: METRIC" (R12 has no $INSUNITS).
///
/// Layers of ASTM D6673 / AAMA: 1 the cutting line (closed POLYLINE) and the system texts
/// ("Piece Name: <id>", "Category: <name>", "Size: <size>", "Quantity: <n>", "Mirrored: Yes"
/// for mirrored pairs; outside the blocks "Style Name:", "Sample Size:", "Grade Rule Table:",
/// "Units: METRIC") and the grade rule numbers ("# n" TEXT at each seam-line corner, rule n of
/// the RUL file); 2 turn points and 3 curve points (POINTs at the seam line's vertices, and
/// at the cutting line's: a turn point where it turns by more than 20°); 4 notches (a LINE
/// per cut, from the cutting line to the seam line; 2 or 3 parallel cuts 2 mm apart for a
/// double or triple notch; a V as one cut, its shape being the cutter's setting); 80 T notches
/// (Astm); 6 the mirror line of a piece cut on the fold (LINE);
/// 7 the grainline (LINE from start to end); 8 internal lines and darts (open POLYLINEs);
/// 13 drill holes (a POINT and a CIRCLE of the hole's diameter); 14 the seam line (closed
/// POLYLINE through its corners and curve points); 15 the piece's labels (TEXT). Curves are
/// written as polylines within 0.005 mm.
/// Throws sartor::InvalidInput for a pattern that checkGraded() refuses, sartor::FileError
/// when the stream fails.
void writeDxf(const GradedPattern& graded, std::ostream& out, DxfFlavour flavour = DxfFlavour::Aama);

/// Reads pattern pieces from a DXF: what writeDxf writes, and what other pattern CAD writes
/// as AAMA or ASTM (R12 or later): every BLOCK except *-named ones is a piece; POLYLINE,
/// LWPOLYLINE (bulges as arcs) and chains of LINEs; inch files ("Units: ENGLISH") scaled to
/// mm. The seam line is the sew line (layer 14) where there is one, else the boundary
/// (layer 1) with allowance 0; its corners are its vertices at turn points (layer 2), or
/// those not at curve points (layer 3), or all of them; each edge is the chain of straight
/// segments between two corners (a curve comes back as its curve points). An edge's seam
/// allowance is the distance to the cutting line measured in its middle (to 0.01 mm); an
/// edge along a mirror line is on the fold. A notch is where its line (layers 4, 80 T, 82 V,
/// 81 and 83 as slits) meets the seam line, two or three slits 2 mm apart one double or
/// triple notch. Blocks with the same "Piece Name:" and another
/// "Size:" are that piece's sizes; the base size is "Sample Size:" (else the first). Seams,
/// edge names, corner styles and dart shapes are not in the file: none come back, corners
/// are mitred and darts are internal lines. Unknown layers and entities are skipped.
/// Throws sartor::InvalidInput naming the line for a malformed file: truncated (no
/// ENDSEC or EOF), a BLOCK without ENDBLK, a group code that is not an integer, a value
/// that is not a number where the group code wants one; and naming the piece for what no
/// piece can be made of (no closed boundary, an outline that crosses itself).
[[nodiscard]] GradedPattern readDxf(std::istream& in);

}  // namespace sartor::geom::pattern
