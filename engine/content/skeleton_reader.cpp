// Type reader for AnimatedModelData's bones.
#include <cmath>

#include "engine/content/content_format.h"
#include "engine/content/type_readers.h"
#include "engine/graphics/palette_limit.h"

namespace engine {

namespace cf = content_format;

namespace {

BoneTransform ReadTransform(ByteReader& in, const char* what) {
  BoneTransform t;
  t.translation = in.FiniteVec3(what);
  t.rotation = in.FiniteVec4(what);
  t.scale = in.FiniteVec3(what);
  return t;
}

}  // namespace

void ReadSkeleton(ByteReader& in, AnimatedModelData& skeleton) {
  // name length + parent + joint flag + TRS + matrix
  constexpr size_t kMinBoneBytes = 4 + 4 + 1 + 40 + 64;
  uint32_t count = in.Count("bone count", uint32_t(kMaxPaletteBones), kMinBoneBytes);
  skeleton.boneNames.resize(count);
  skeleton.bonesParent.resize(count);
  skeleton.bonesIsJoint.resize(count);
  skeleton.bonesBindPose.resize(count);
  skeleton.bonesInverseBindPose.resize(count);
  for (uint32_t i = 0; i < count; ++i) {
    skeleton.boneNames[i] = in.String("bone name");
    uint64_t parentAt = in.Offset();
    int32_t parent = in.I32("bone parent");
    // Parents before children makes local-to-model a single forward loop.
    if (parent != kNoParent && (parent < 0 || uint32_t(parent) >= i)) {
      in.FailAt(parentAt, "bone " + std::to_string(i) + " has parent " + std::to_string(parent) +
                              ", which is not an earlier bone");
    }
    skeleton.bonesParent[i] = parent;
    uint64_t flagAt = in.Offset();
    uint8_t isJoint = in.U8("bone joint flag");
    if (isJoint > 1) in.FailAt(flagAt, "bone joint flag is not 0 or 1");
    skeleton.bonesIsJoint[i] = isJoint;
    skeleton.bonesBindPose[i] = ReadTransform(in, "bone bind pose");
    glm::mat4& m = skeleton.bonesInverseBindPose[i];
    for (int c = 0; c < 4; ++c) m[c] = in.FiniteVec4("inverse bind matrix");
  }
  in.ExpectEnd("the skeleton section");
}

void ReadAnimations(ByteReader& in, AnimatedModelData& skeleton) {
  const uint32_t boneCount = uint32_t(skeleton.BoneCount());
  uint32_t clipCount = in.Count("clip count", cf::kMaxClips, 16);
  skeleton.animations.resize(clipCount);
  for (AnimationData& clip : skeleton.animations) {
    clip.name = in.String("clip name");
    uint64_t durationAt = in.Offset();
    clip.duration = in.FiniteF32("clip duration");
    if (clip.duration < 0.0f)
      in.FailAt(durationAt, "clip '" + clip.name + "' has a negative duration");

    uint32_t keyframeCount =
        in.Count("keyframe count", cf::kMaxKeyframesPerClip, cf::kKeyframeRecordSize);
    uint64_t recordsAt = in.Offset();
    const uint8_t* records = in.Take(size_t(keyframeCount) * cf::kKeyframeRecordSize, "keyframes");
    clip.keyframes.resize(keyframeCount);
    float previousTime = 0.0f;
    for (uint32_t k = 0; k < keyframeCount; ++k) {
      const uint8_t* p = records + size_t(k) * cf::kKeyframeRecordSize;
      uint64_t at = recordsAt + uint64_t(k) * cf::kKeyframeRecordSize;
      Keyframe& key = clip.keyframes[k];
      key.time = LoadF32(p);
      key.bone = LoadU32(p + 4);
      float values[10];
      for (int v = 0; v < 10; ++v) values[v] = LoadF32(p + 8 + 4 * v);
      bool finite = std::isfinite(key.time);
      for (float v : values) finite = finite && std::isfinite(v);
      if (!finite)
        in.FailAt(at,
                  "keyframe " + std::to_string(k) + " of clip '" + clip.name + "' is not finite");
      if (key.time < previousTime || key.time > clip.duration) {
        in.FailAt(at, "keyframe " + std::to_string(k) + " of clip '" + clip.name +
                          "' is out of time order or past the clip's duration");
      }
      if (key.bone >= boneCount) {
        in.FailAt(at + 4, "keyframe bone " + std::to_string(key.bone) + " is out of range");
      }
      previousTime = key.time;
      key.transform.translation = glm::vec3(values[0], values[1], values[2]);
      key.transform.rotation = glm::vec4(values[3], values[4], values[5], values[6]);
      key.transform.scale = glm::vec3(values[7], values[8], values[9]);
    }

    uint32_t trackCount = in.Count("track count", cf::kMaxTracksPerClip, 12);
    clip.tracks.resize(trackCount);
    for (AnimationTrack& track : clip.tracks) {
      uint64_t trackAt = in.Offset();
      track.bone = in.U32("track bone");
      if (track.bone >= boneCount) {
        in.FailAt(trackAt, "track bone " + std::to_string(track.bone) + " is out of range");
      }
      uint8_t target = in.U8("track target");
      uint8_t interpolation = in.U8("track interpolation");
      in.U16("track reserved field");
      if (target > uint8_t(TrackTarget::kScale)) in.FailAt(trackAt + 4, "unknown track target");
      if (interpolation > uint8_t(Interpolation::kCubicSpline)) {
        in.FailAt(trackAt + 5, "unknown track interpolation");
      }
      track.target = TrackTarget(target);
      track.interpolation = Interpolation(interpolation);
      const size_t valuesPerKey = track.ValuesPerKey();
      uint32_t keyCount = in.Count("track key count", cf::kMaxKeysPerTrack, 4 + 16 * valuesPerKey);
      if (keyCount == 0) in.FailAt(trackAt, "track has no keys");
      uint64_t timesAt = in.Offset();
      const uint8_t* times = in.Take(size_t(keyCount) * 4, "track times");
      track.times.resize(keyCount);
      for (uint32_t k = 0; k < keyCount; ++k) {
        float t = LoadF32(times + 4 * k);
        if (!std::isfinite(t) || t < 0.0f || t > clip.duration ||
            (k > 0 && t < track.times[k - 1])) {
          in.FailAt(timesAt + 4 * k, "key time " + std::to_string(k) + " of clip '" + clip.name +
                                         "' is not finite, out of order or past the duration");
        }
        track.times[k] = t;
      }
      const size_t valueCount = size_t(keyCount) * valuesPerKey;
      uint64_t valuesAt = in.Offset();
      const uint8_t* values = in.Take(valueCount * 16, "track values");
      track.values.resize(valueCount);
      for (size_t v = 0; v < valueCount; ++v) {
        glm::vec4& value = track.values[v];
        for (int c = 0; c < 4; ++c) value[c] = LoadF32(values + 16 * v + 4 * c);
        if (!std::isfinite(value.x) || !std::isfinite(value.y) || !std::isfinite(value.z) ||
            !std::isfinite(value.w)) {
          in.FailAt(valuesAt + 16 * v, "key value of clip '" + clip.name + "' is not finite");
        }
      }
    }
  }
  in.ExpectEnd("the animation section");
}

}  // namespace engine
