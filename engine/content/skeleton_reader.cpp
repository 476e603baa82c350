#include "engine/content/skeleton_reader.h"

#include <cmath>

#include "engine/content/palette_limit.h"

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

void SkeletonReader::Read(ByteReader& in, RawAnimatedModel& skeleton) {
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

}  // namespace engine
