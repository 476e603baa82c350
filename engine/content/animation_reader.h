#pragma once
// AnimationReader: the type reader of a model file's animation section, the runtime half of a pair
// whose offline half is pipeline::AnimationWriter (tools/pipeline/animation_writer.h). Both name
// the section by content_format::kAnimationSection and the layout by kAnimationVersion, as the
// chapter's ContentTypeWriter names the ContentTypeReader that reads what it wrote.
//
// Layout (content_format.h): per clip its name, duration, shared key time runs and tracks. The
// runs are copied into the clip's pools and validated; the chapter's flat keyframe list is then
// derived from the tracks (keyframe_list.h). Read after the skeleton, so bone indices are checked.

#include <cstdint>

#include "engine/content/byte_reader.h"
#include "engine/content/content_format.h"
#include "engine/content/model_data.h"

namespace engine {

struct AnimationReader {
  static constexpr uint32_t kSection = content_format::kAnimationSection;
  static constexpr uint16_t kVersion = content_format::kAnimationVersion;
  // Fills into.animations; needs the bones of `into` read.
  static void Read(ByteReader& in, RawAnimatedModel& into);
};

}  // namespace engine
