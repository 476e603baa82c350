#include "tools/pipeline/skeleton_writer.h"

namespace pipeline {

namespace {

void WriteTransform(ByteWriter& out, const engine::BoneTransform& t) {
  out.Vec(t.translation);
  out.Vec(t.rotation);
  out.Vec(t.scale);
}

}  // namespace

void SkeletonWriter::Write(ByteWriter& out, const engine::AnimatedModelData& skeleton) {
  out.U32(uint32_t(skeleton.BoneCount()));
  for (size_t i = 0; i < skeleton.BoneCount(); ++i) {
    out.String(skeleton.BoneNames()[i]);
    out.I32(skeleton.BonesParent()[i]);
    out.U8(i < skeleton.BonesIsJoint().size() ? skeleton.BonesIsJoint()[i] : 0);
    WriteTransform(out, skeleton.BonesBindPose()[i]);
    for (int c = 0; c < 4; ++c) out.Vec(skeleton.BonesInverseBindPose()[i][c]);
  }
}

}  // namespace pipeline
