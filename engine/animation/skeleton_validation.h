#pragma once
// Checks that an AnimatedModelData is safe for the runtime to index without further checks: array
// sizes agree, parents come before children, every track and keyframe names an existing bone, key
// times are finite and sorted, and each track holds as many values as its interpolation needs.
// Content readers already refuse corrupt files; this guards data built or edited in code as well.

#include <string>

#include "engine/content/model_data.h"

namespace engine {

// An empty string when the skeleton and its clips are valid, else a message naming the problem.
std::string ValidateSkeleton(const AnimatedModelData& skeleton);

// As above, plus every vertex joint index names a bone.
std::string ValidateModel(const ModelData& model);

}  // namespace engine
