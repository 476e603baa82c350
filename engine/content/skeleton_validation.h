#pragma once
// The one check that a skeleton and its clips are safe for the runtime to index without further
// checks: array sizes agree, parents come before children, every track and keyframe names an
// existing bone, key times are finite and sorted, and each track holds as many values as its
// interpolation needs. AnimatedModelData::Build() runs it, so it guards files and data built in
// code alike; the content readers refuse corrupt files earlier, with the byte offset.

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/content/model_data.h"
#include "engine/content/raw_animated_model.h"

namespace engine {

// An empty string when every parent index is kNoParent or smaller than its bone's index,
// otherwise a message naming the first bad bone.
std::string ValidateHierarchy(const int32_t* parents, size_t count);

// An empty string when the skeleton and its clips are valid, else a message naming the problem.
std::string ValidateSkeleton(const RawAnimatedModel& skeleton);

// An empty string when every vertex joint index names one of the (already valid) skeleton's bones.
std::string ValidateModel(const ModelData& model);

}  // namespace engine
