#pragma once
// AnimationWriter: the type writer of a model file's animation section, the offline half of the
// pair whose runtime half, engine::AnimationReader (engine/content/animation_reader.h), documents
// the layout. The writer names its reader (RuntimeReader), as the chapter's ContentTypeWriter names
// its ContentTypeReader, and the section is written under that reader's tag and version.
//
// Tracks that share their key times share one stored run. Each track's keys are quantised
// (key_quantiser.h) where that keeps the pose within budget and is smaller, else kept as floats;
// the budget needs the model's size and each bone's reach, so the writer takes the whole model.

#include "engine/content/animation_reader.h"
#include "engine/content/model_data.h"
#include "tools/pipeline/byte_writer.h"

namespace pipeline {

struct AnimationWriter {
  using RuntimeReader = engine::AnimationReader;
  static void Write(ByteWriter& out, const engine::ModelData& model);
};

}  // namespace pipeline
