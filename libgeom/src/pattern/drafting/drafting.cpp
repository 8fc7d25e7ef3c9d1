// The block names, the measurements and ease each block takes, and the dispatch to the
// block's draft.
#include "sartor/geom/pattern/drafting.hpp"

#include <array>
#include <string>
#include <utility>

#include "blocks.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::geom::pattern {
namespace {

constexpr std::array<std::pair<Block, std::string_view>, 4> kNames{{
    {Block::Bodice, "bodice"},
    {Block::Sleeve, "sleeve"},
    {Block::Skirt, "skirt"},
    {Block::Trousers, "trousers"},
}};

}  // namespace

std::string_view toString(Block block) {
  for (const auto& [b, name] : kNames) {
    if (b == block) return name;
  }
  return "unknown";
}

std::optional<Block> parseBlock(std::string_view name) {
  for (const auto& [b, n] : kNames) {
    if (n == name) return b;
  }
  return std::nullopt;
}

std::map<std::string, double> defaultEaseMm(Block block) {
  switch (block) {
    case Block::Bodice:
      // Aldrich's close-fitting bodice block is half the bust plus 5 cm wide; the waist ease
      // after the waist shaping and the neck's (none: the neck width is a fifth of the neck
      // size) are Sartor's defaults.
      return {{"bust_girth", 100.0}, {"waist_girth", 40.0}, {"neck_base_girth", 0.0}};
    case Block::Sleeve: {
      std::map<std::string, double> ease = defaultEaseMm(Block::Bodice);
      // Sartor's defaults for a close-fitting one-piece sleeve: room to bend the arm at the
      // biceps, and a wrist the hand passes through without an opening.
      ease["upper_arm_girth"] = 50.0;
      ease["wrist_girth"] = 70.0;
      return ease;
    }
    case Block::Skirt:
      // Aldrich's skirt block: half the hip plus 1.5 cm; the waist fitted without ease.
      return {{"waist_girth", 0.0}, {"hip_girth", 30.0}};
    case Block::Trousers:
      // Sartor's defaults: the front is a quarter hip plus 0.5 cm as in Aldrich's trouser
      // block, the back takes the rest.
      return {{"waist_girth", 10.0}, {"hip_girth", 60.0}};
  }
  return {};
}

std::vector<std::string> measurementsNeeded(Block block) {
  switch (block) {
    case Block::Bodice:
      return {"bust_girth",         "waist_girth",       "neck_base_girth", "back_neck_to_waist",
              "across_back_width", "across_front_width", "shoulder_length"};
    case Block::Sleeve: {
      std::vector<std::string> keys = measurementsNeeded(Block::Bodice);
      for (const char* k : {"arm_length", "upper_arm_girth", "wrist_girth"}) keys.emplace_back(k);
      return keys;
    }
    case Block::Skirt:
      return {"waist_girth", "hip_girth", "waist_height", "hip_height", "knee_height"};
    case Block::Trousers:
      return {"waist_girth", "hip_girth", "waist_height", "hip_height", "crotch_height"};
  }
  return {};
}

Pattern draftBlock(Block block, const MeasurementSet& measurements, const DraftingOptions& options) {
  drafting::DraftInputs in(block, measurements, options);
  Pattern pattern;
  try {
    switch (block) {
      case Block::Bodice:
        pattern = drafting::draftBodicePattern(in);
        break;
      case Block::Sleeve:
        pattern = drafting::draftSleevePattern(in);
        break;
      case Block::Skirt:
        pattern = drafting::draftSkirtPattern(in);
        break;
      case Block::Trousers:
        pattern = drafting::draftTrouserPattern(in);
        break;
    }
  } catch (const InvalidInput& e) {
    // A piece the measurements bent out of shape (an outline crossing itself): say which
    // block and that the measurements are the cause.
    const std::string what = e.what();
    if (what.starts_with("cannot draft")) throw;
    drafting::impossible(block, "these measurements give an invalid piece: " + what);
  }
  in.writeMetadata(pattern.metadata);
  return pattern;
}

}  // namespace sartor::geom::pattern
