#pragma once
// ClipBounds: for every clip of a model, one model-space box that holds the skinned mesh at every
// moment of the clip, so a character can be culled by its clip's box without posing its mesh.
//
// Built once per model: each bone gets the bind-space box of the vertices it influences; at each
// sample of a clip (samplesPerSecond, and the clip's last moment) the bone's palette matrix moves
// that box, and the union over bones and samples is the clip's box. A skinned vertex is a weighted
// average of its bones' palette matrices applied to it, so it lies inside the union of those
// bones' moved boxes: the box is exact at the samples, and a margin (a fraction of the bind pose's
// size) covers the motion between them. Layout: one Box per clip, indexed like the clips, and the
// bind pose's box for "no clip" (-1).

#include <memory>
#include <vector>

#include "engine/content/bounding_box.h"
#include "engine/content/model_data.h"

namespace engine {

class ClipBounds {
 public:
  // Throws std::invalid_argument (from the pose pipeline) when the model's skeleton or clips are
  // inconsistent.
  explicit ClipBounds(const std::shared_ptr<const ModelData>& model, float samplesPerSecond = 30.0f,
                      float marginFraction = 0.05f);

  // The box of `clip`; any index outside the clips gives the bind pose's box.
  const Box& ForClip(int clip) const {
    return clip >= 0 && clip < static_cast<int>(clips_.size()) ? clips_[clip] : bindPose_;
  }
  // The union of every clip's box and the bind pose's: bounds for a character that blends clips.
  const Box& AllClips() const { return all_; }

 private:
  std::vector<Box> clips_;
  Box bindPose_;
  Box all_;
};

}  // namespace engine
