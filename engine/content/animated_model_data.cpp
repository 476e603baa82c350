#include "engine/content/animated_model_data.h"

#include <utility>

#include "engine/content/content_error.h"
#include "engine/content/skeleton_validation.h"

namespace engine {

AnimatedModelData AnimatedModelData::Build(RawAnimatedModel raw, const std::string& who) {
  const std::string error = ValidateSkeleton(raw);
  if (!error.empty()) throw ContentError(who, error);
  AnimatedModelData model;
  model.raw_ = std::move(raw);
  return model;
}

}  // namespace engine
