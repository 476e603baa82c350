#pragma once
// SkeletonWriter: the type writer of a model file's skeleton section, the offline half of the pair
// whose runtime half, engine::SkeletonReader (engine/content/skeleton_reader.h), documents the
// layout. The writer names its reader (RuntimeReader), as the chapter's ContentTypeWriter names its
// ContentTypeReader, and the section is written under that reader's tag and version.
//
// Writes the bones only; the clips are AnimationWriter's.

#include "engine/content/model_data.h"
#include "engine/content/skeleton_reader.h"
#include "tools/pipeline/byte_writer.h"

namespace pipeline {

struct SkeletonWriter {
  using RuntimeReader = engine::SkeletonReader;
  static void Write(ByteWriter& out, const engine::AnimatedModelData& skeleton);
};

}  // namespace pipeline
