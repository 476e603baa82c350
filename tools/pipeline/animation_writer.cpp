#include "tools/pipeline/animation_writer.h"

#include <map>
#include <vector>

namespace pipeline {

void AnimationWriter::Write(ByteWriter& out, const engine::AnimatedModelData& skeleton) {
  out.U32(uint32_t(skeleton.animations.size()));
  for (const engine::AnimationData& clip : skeleton.animations) {
    out.String(clip.name);
    out.F32(clip.duration);
    // Tracks that share their key times (exporters usually sample every channel of a clip at the
    // same times) share one stored array.
    std::map<std::vector<float>, uint32_t> arrayOf;
    std::vector<uint32_t> arrayOfTrack;
    for (const engine::AnimationTrack& track : clip.tracks) {
      const float* times = clip.Times(track);
      auto added = arrayOf.emplace(std::vector<float>(times, times + track.KeyCount()),
                                   uint32_t(arrayOf.size()));
      arrayOfTrack.push_back(added.first->second);
    }
    std::vector<const std::vector<float>*> arrays(arrayOf.size());
    for (const auto& [times, index] : arrayOf) arrays[index] = &times;
    out.U32(uint32_t(arrays.size()));
    for (const std::vector<float>* times : arrays) {
      out.U32(uint32_t(times->size()));
      for (float t : *times) out.F32(t);
    }
    out.U32(uint32_t(clip.tracks.size()));
    for (size_t t = 0; t < clip.tracks.size(); ++t) {
      const engine::AnimationTrack& track = clip.tracks[t];
      out.U32(track.bone);
      out.U8(uint8_t(track.target));
      out.U8(uint8_t(track.interpolation));
      out.U16(0);
      out.U32(arrayOfTrack[t]);
      const bool rotation = track.target == engine::TrackTarget::kRotation;
      const glm::vec4* values = clip.Values(track);
      for (size_t v = 0; v < track.ValueCount(); ++v) {
        if (rotation) {
          out.Vec(values[v]);
        } else {
          out.Vec(glm::vec3(values[v]));
        }
      }
    }
  }
}

}  // namespace pipeline
