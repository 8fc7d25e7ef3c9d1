#pragma once

#include <nlohmann/json_fwd.hpp>

#include "sartor/geom/pattern/pattern.hpp"

namespace sartor::geom::pattern {

/// The pattern as a JSON document following resources/pattern.schema.json (format
/// "sartor-pattern", schema version 1.0; lengths in mm, points as [x, y]). Numbers are
/// written so that patternFromJson reads back the same doubles. The pattern is written as it
/// is; checkPattern() says whether it is consistent.
[[nodiscard]] nlohmann::json patternJson(const Pattern& pattern);

/// The pattern a JSON document describes. Throws sartor::InvalidInput naming the place
/// (e.g. "pieces[0] ('front').edges[2]") and what was expected for a missing field, a
/// value of the wrong type, an unknown corner style or notch kind, a schema version of
/// another major number, and for whatever the pieces' constructors and checkPattern()
/// refuse (an open or self-crossing outline, a seam on a missing edge, ...). Fields it does
/// not know are ignored. checkPattern() gives the warnings.
[[nodiscard]] Pattern patternFromJson(const nlohmann::json& json);

}  // namespace sartor::geom::pattern
