#include "tools/inspect/pose_report.h"

#include <stdexcept>

#include "engine/animation/animated_model.h"
#include "engine/animation/cpu_skinning.h"
#include "engine/content/skeleton_validation.h"

namespace inspect {

namespace {

void WriteJsonString(std::FILE* out, const std::string& text) {
  std::fputc('"', out);
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      std::fprintf(out, "\\%c", c);
    } else if (c < 0x20) {
      std::fprintf(out, "\\u%04x", c);
    } else {
      std::fputc(c, out);
    }
  }
  std::fputc('"', out);
}

}  // namespace

std::vector<PoseFrame> ComputePoseReport(const engine::ModelData& model, int clip,
                                         const std::vector<float>& times) {
  const std::string error = engine::ValidateModel(model);
  if (!error.empty()) throw std::invalid_argument(error);
  if (clip < 0 || static_cast<size_t>(clip) >= model.skeleton.Animations().size()) {
    throw std::invalid_argument("no clip " + std::to_string(clip));
  }
  // The report borrows the model: a non-owning shared_ptr keeps AnimatedModel's interface.
  engine::AnimatedModel animated(nullptr);
  animated.Load(std::shared_ptr<const engine::ModelData>(&model, [](const engine::ModelData*) {}));
  animated.Play(clip, false);

  std::vector<PoseFrame> frames;
  frames.reserve(times.size());
  for (float time : times) {
    animated.Seek(time);
    animated.UpdateAnimation();
    PoseFrame frame;
    frame.time = time;
    frame.absolute = animated.BonesAbsolute();
    frame.positions.resize(model.vertices.size());
    engine::SkinVertices(model.vertices.data(), model.vertices.size(),
                         animated.BonesAnimation().data(), animated.BoneCount(),
                         frame.positions.data(), nullptr);
    frames.push_back(std::move(frame));
  }
  return frames;
}

void WritePoseReportJson(std::FILE* out, const engine::ModelData& model, int clip,
                         const std::vector<PoseFrame>& frames,
                         const std::vector<uint8_t>* isJoint) {
  const engine::AnimatedModelData& skeleton = model.skeleton;
  const size_t boneCount = skeleton.BoneCount();
  const engine::Span<const uint8_t> joints =
      isJoint ? engine::Span<const uint8_t>(isJoint->data(), isJoint->size())
              : skeleton.BonesIsJoint();
  bool filter = joints.size() == boneCount;
  if (filter) {
    filter = false;
    for (uint8_t flag : joints) filter = filter || flag != 0;
  }
  std::fprintf(out, "{\"clip\": ");
  if (clip < 0 || size_t(clip) >= skeleton.Animations().size())
    throw std::invalid_argument("no clip " + std::to_string(clip));
  WriteJsonString(out, skeleton.Animations()[size_t(clip)].name);
  std::fprintf(out, ", \"duration\": %.9g, \"poses\": [", skeleton.Animations()[clip].duration);
  for (size_t f = 0; f < frames.size(); ++f) {
    const PoseFrame& frame = frames[f];
    std::fprintf(out, "%s\n {\"time\": %.9g, \"joints\": {", f ? "," : "", frame.time);
    bool first = true;
    for (size_t b = 0; b < boneCount && b < frame.absolute.size(); ++b) {
      if (filter && !joints[b]) continue;
      std::fprintf(out, "%s\n  ", first ? "" : ",");
      first = false;
      WriteJsonString(out, b < skeleton.BoneNames().size() ? skeleton.BoneNames()[b]
                                                           : "bone" + std::to_string(b));
      std::fprintf(out, ": [");
      const float* m = &frame.absolute[b][0][0];
      for (int k = 0; k < 16; ++k) std::fprintf(out, "%s%.9g", k ? ", " : "", m[k]);
      std::fprintf(out, "]");
    }
    std::fprintf(out, "},\n  \"vertices\": [");
    for (size_t v = 0; v < frame.positions.size(); ++v) {
      const glm::vec3& p = frame.positions[v];
      std::fprintf(out, "%s[%.9g, %.9g, %.9g]", v ? ", " : "", p.x, p.y, p.z);
    }
    std::fprintf(out, "]}");
  }
  std::fprintf(out, "\n]}\n");
}

}  // namespace inspect
