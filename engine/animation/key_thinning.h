#pragma once
// Key thinning: a copy of a clip with fewer, evenly spaced keys, for teaching. With keys a
// thirtieth of a second apart, snapped playback (the chapter's) and interpolated playback look
// the same; with a handful of keys per clip the snapped pose visibly lags and jumps.
//
// The thinned clip samples the original (with the default, interpolating sampler) at `keys`
// evenly spaced times from 0 to the clip's duration, so the first and last keys are kept and a
// looping clip still closes. Every track becomes a linear track on those times (all tracks share
// one time run), and the chapter's keyframe list is rebuilt from the same samples: one keyframe
// per animated bone per time. Nothing here is stored in content files; the game applies it at load
// (walker --teach-keys N).

#include "engine/content/animated_model_data.h"

namespace engine {

// `keys` must be at least 2. A clip with no tracks, or one of zero length, is copied unchanged.
AnimationData ThinKeys(const AnimationData& clip, const AnimatedModelData& skeleton, int keys);

}  // namespace engine
