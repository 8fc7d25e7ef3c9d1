#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sartor/geom/measurement_set.hpp"
#include "sartor/geom/pattern/pattern.hpp"

namespace sartor::geom::pattern {

/// The basic blocks drafted from body measurements. Stored values in files: see toString();
/// don't change them.
enum class Block {
  Bodice,    ///< the close-fitting bodice block, to the waist: back and front
  Sleeve,    ///< the one-piece sleeve block, with the bodice it is drafted against
  Skirt,     ///< the straight skirt block, to the knee: back and front
  Trousers,  ///< the trouser block: back and front legs
};
/// "bodice", "sleeve", "skirt", "trousers".
[[nodiscard]] std::string_view toString(Block block);
/// The inverse of toString; empty for an unknown name.
[[nodiscard]] std::optional<Block> parseBlock(std::string_view name);

struct DraftingOptions {
  /// Ease (mm, ≥ 0) added to the full girth, by girth key; a key left out takes the block's
  /// default (defaultEaseMm()). The keys used: bodice bust_girth (100: Aldrich's half bust
  /// plus 5 cm), waist_girth (40) and neck_base_girth (0); sleeve upper_arm_girth (50) and
  /// wrist_girth (70), with the bodice's; skirt waist_girth (0) and hip_girth (30: Aldrich's
  /// half hip plus 1.5 cm); trousers waist_girth (10) and hip_girth (60). A key no block uses
  /// is refused, so that a misspelt one is not silently ignored.
  std::map<std::string, double> easeMm;
  double sleeveCapEaseMm = 30.0;  ///< the sleeve cap longer than the armhole by this (mm, ≥ 0)
  double seamAllowanceMm = 10.0;  ///< set on every sewn edge (mm, ≥ 0)
  double hemAllowanceMm = 30.0;   ///< set on hems: skirt, trouser and sleeve (mm, ≥ 0)
};

/// The ease each girth of `block` takes when DraftingOptions::easeMm does not give it (mm).
[[nodiscard]] std::map<std::string, double> defaultEaseMm(Block block);

/// The measurements a block needs (MeasurementSet keys), for messages and UIs. The sleeve's
/// include the bodice's, since it is drafted against the bodice's armhole.
[[nodiscard]] std::vector<std::string> measurementsNeeded(Block block);

/// The block drafted step by step from `measurements` after one published system, Winifred
/// Aldrich's "Metric Pattern Cutting for Women's Wear" (the close-fitting bodice block, the
/// one-piece sleeve block, the skirt block and the trouser block); each construction step is
/// named in the source where it is taken, with the size-table values and proportions it uses.
///
/// The result is a Pattern of half pieces (x to the right, y up, mm; each outline
/// counter-clockwise, edges between corners, named), with its seams (named), notches,
/// grainlines, darts (as markings: their legs on the seam line, the outline running across
/// the dart's opening) and metadata: "block", "drafting_system", "measurement.<key>" and
/// "ease.<key>" for every measurement and ease used, "derived.<name>" for the construction's
/// derived lengths, and the allowances. Widths are set so that a half pattern's front plus
/// back at a girth's level is (girth + ease) / 2.
///
/// - Bodice: "back" and "front", centre back and centre front on the fold (cut 1 each), to
///   the waist; a bust dart at the neck end of the front shoulder (its opening an edge of its
///   own, "bust dart"), a back shoulder dart, and one waist dart on each piece; seams "side
///   seam" and "shoulder seam" (the back shoulder is longer than the front by its 10 mm dart:
///   the system has no shoulder ease).
/// - Sleeve: the bodice's two pieces and a one-piece "sleeve" (cut 2, a pair) whose cap is
///   "sleeve cap, front" and "sleeve cap, back", seamed to the front and back armholes; the
///   cap height and the crown's place across the sleeve are solved so that the cap is the
///   armhole (front + back) plus sleeveCapEaseMm long, the ease shared by the two armholes in
///   proportion to their lengths (to 0.001 mm); the biceps width is upper_arm_girth plus its
///   ease, the wrist wrist_girth plus its ease, and the sleeve arm_length long, crown to wrist;
///   seam "underarm seam".
/// - Skirt: "back" and "front" from the waist to the knee (waist_height − knee_height),
///   centre lines on the fold, two back waist darts and one front waist dart; seam "side seam".
/// - Trousers: "front" and "back" legs (cut 2 each, pairs), the crease line on the grain, a
///   front waist dart and two back waist darts; seams "side seam" and "inside leg seam", the
///   back's trued to the front's lengths by moving its hem corners along the leg. Crotch
///   depth (waist line to fork): waist_height − crotch_height plus 10 mm; side seam: waist to
///   floor (waist_height). The crotch seams join each leg to its pair, which a Seam between
///   two pieces cannot name, so they are left out of the seams.
///
/// Throws sartor::InvalidInput naming every missing key and the block that needs it; for a
/// measurement that is not a positive finite number; for an impossible set (a waist with its
/// ease larger than the hip with its ease for the skirt or trousers, or than the bust for the
/// bodice; a hip level at or above the waist; widths across the back and front that do not
/// fit in the bust; a sleeve shorter than its cap); and for a negative ease or allowance or a
/// girth key that no block uses. Cost: about 0.1–0.3 ms per block.
[[nodiscard]] Pattern draftBlock(Block block, const MeasurementSet& measurements, const DraftingOptions& options = {});

}  // namespace sartor::geom::pattern
