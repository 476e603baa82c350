#pragma once
// KeyQuantiser: the offline half of key quantisation (engine/content/key_quantisation.h documents
// the layout and decodes it). It turns one track's float values into words and ranges and reports
// the largest error that decoding them gives back, so the writer can keep floats where that error
// would show in the pose.

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "engine/content/key_quantisation.h"

namespace pipeline {

// A track's values as quantised words and ranges, and the largest error of any decoded component:
// of the values (against the normalised value for Step and Linear rotations, which the runtime
// normalises anyway) and of the tangents.
struct QuantisedTrack {
  std::vector<uint16_t> words;
  std::vector<glm::vec4> ranges;
  float valueError = 0.0f;
  float tangentError = 0.0f;
};
// `values` holds keyCount * ValuesPerKey() finite values, as AnimationData keeps them.
QuantisedTrack QuantiseTrack(engine::TrackTarget target, engine::Interpolation interpolation,
                             const glm::vec4* values, size_t keyCount);

}  // namespace pipeline
