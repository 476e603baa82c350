// contentc plot FILE --clip NAME --bone NAME [--teach-keys N] [--axis x|y|z] [--size WxH] -o
// OUT.png
//
// One bone's rotation over a clip, as a PNG: the angle of its local rotation away from the rest
// pose, about one local axis (the one with the widest swing unless --axis names it), sampled two
// ways, the interpolating TrackSampler as a curve and the chapter's snapped ReferenceSampler as
// steps, with the keys marked. --teach-keys N thins the clip first, exactly as walker --teach-keys
// does, and then also draws the authored curve in grey. The picture is drawn on the CPU (lines,
// dots and stb_easy_font text), so it needs no GL context.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include <stb/stb_easy_font.h>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/animation/key_thinning.h"
#include "engine/animation/reference_sampler.h"
#include "engine/animation/track_sampler.h"
#include "engine/content/content_error.h"
#include "engine/content/image.h"
#include "engine/content/model_reader.h"
#include "tools/contentc/commands.h"
#include "tools/pipeline/pipeline.h"

namespace contentc {
namespace {

// Okabe-Ito colours, told apart with every common colour-vision deficiency.
const glm::vec3 kInterpolated(0.0f, 0.447f, 0.698f);  // blue
const glm::vec3 kSnapped(0.902f, 0.624f, 0.0f);       // orange
const glm::vec3 kAuthored(0.62f, 0.62f, 0.62f);
const glm::vec3 kInk(0.1f, 0.1f, 0.12f);
const glm::vec3 kGrid(0.86f, 0.87f, 0.89f);

class Canvas {
 public:
  Canvas(int width, int height) {
    image_.width = width;
    image_.height = height;
    image_.rgba.assign(size_t(width) * height * 4, 255);
  }
  const engine::Image& Image() const { return image_; }

  void Blend(int x, int y, const glm::vec3& colour, float alpha) {
    if (x < 0 || y < 0 || x >= image_.width || y >= image_.height || alpha <= 0.0f) return;
    uint8_t* p = &image_.rgba[(size_t(y) * image_.width + x) * 4];
    alpha = std::min(alpha, 1.0f);
    for (int c = 0; c < 3; ++c) {
      p[c] = uint8_t(std::lround(p[c] * (1.0f - alpha) + 255.0f * colour[c] * alpha));
    }
  }
  // An anti-aliased segment `width` pixels wide.
  void Line(glm::vec2 a, glm::vec2 b, float width, const glm::vec3& colour) {
    const float half = 0.5f * width;
    const int x0 = int(std::floor(std::min(a.x, b.x) - half - 1));
    const int x1 = int(std::ceil(std::max(a.x, b.x) + half + 1));
    const int y0 = int(std::floor(std::min(a.y, b.y) - half - 1));
    const int y1 = int(std::ceil(std::max(a.y, b.y) + half + 1));
    const glm::vec2 d = b - a;
    const float length2 = std::max(glm::dot(d, d), 1e-12f);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const glm::vec2 p(x + 0.5f, y + 0.5f);
        const float t = std::clamp(glm::dot(p - a, d) / length2, 0.0f, 1.0f);
        const float distance = glm::length(p - (a + t * d));
        Blend(x, y, colour, half + 0.5f - distance);
      }
    }
  }
  void Dot(glm::vec2 centre, float radius, const glm::vec3& colour) {
    for (int y = int(centre.y - radius - 1); y <= int(centre.y + radius + 1); ++y) {
      for (int x = int(centre.x - radius - 1); x <= int(centre.x + radius + 1); ++x) {
        const float distance = glm::length(glm::vec2(x + 0.5f, y + 0.5f) - centre);
        Blend(x, y, colour, radius + 0.5f - distance);
      }
    }
  }
  // stb_easy_font's glyphs are axis-aligned quads; each is filled, scaled by `scale`.
  void Text(float x, float y, const std::string& text, const glm::vec3& colour,
            float scale = 2.0f) {
    std::vector<char> quads(text.size() * 300 + 64);
    const int count = stb_easy_font_print(0, 0, const_cast<char*>(text.c_str()), nullptr,
                                          quads.data(), int(quads.size()));
    for (int q = 0; q < count; ++q) {
      const float* v = reinterpret_cast<const float*>(quads.data() + size_t(q) * 64);
      const float qx0 = x + v[0] * scale, qy0 = y + v[1] * scale;
      const float qx1 = x + v[8] * scale, qy1 = y + v[9] * scale;
      for (int py = int(std::lround(qy0)); py < int(std::lround(qy1)); ++py) {
        for (int px = int(std::lround(qx0)); px < int(std::lround(qx1)); ++px) {
          Blend(px, py, colour, 1.0f);
        }
      }
    }
  }
  static float TextWidth(const std::string& text, float scale = 2.0f) {
    return stb_easy_font_width(const_cast<char*>(text.c_str())) * scale;
  }

 private:
  engine::Image image_;
};

// The signed angle in degrees of rotation `q`, relative to `rest`, about local axis `axis`: the
// twist part of the swing-twist split, continuous through zero.
float TwistDegrees(const glm::quat& rest, const glm::quat& q, int axis) {
  glm::quat relative = glm::inverse(rest) * q;
  if (relative.w < 0.0f) relative = -relative;
  const float along = axis == 0 ? relative.x : axis == 1 ? relative.y : relative.z;
  return glm::degrees(2.0f * std::atan2(along, relative.w));
}

glm::quat AsQuat(const glm::vec4& xyzw) {
  return glm::quat(xyzw.w, xyzw.x, xyzw.y, xyzw.z);
}

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

}  // namespace

int RunPlot(const Args& args) {
  const Command* self = nullptr;
  for (const Command& command : Commands())
    if (std::string(command.name) == "plot") self = &command;
  std::string file, clipName, boneName, output;
  int teachKeys = 0, axis = -1, width = 900, height = 400;
  for (size_t i = 0; i < args.size(); ++i) {
    const bool more = i + 1 < args.size();
    if (args[i] == "--clip" && more) {
      clipName = args[++i];
    } else if (args[i] == "--bone" && more) {
      boneName = args[++i];
    } else if (args[i] == "-o" && more) {
      output = args[++i];
    } else if (args[i] == "--teach-keys" && more) {
      teachKeys = std::atoi(args[++i].c_str());
      if (teachKeys < 2 || teachKeys > 10000) {
        return Error("--teach-keys: '" + args[i] + "' is not a key count from 2 to 10000");
      }
    } else if (args[i] == "--axis" && more) {
      const std::string name = args[++i];
      axis = name == "x" ? 0 : name == "y" ? 1 : name == "z" ? 2 : -2;
      if (axis == -2) return Error("--axis: '" + name + "' is not x, y or z");
    } else if (args[i] == "--size" && more) {
      if (std::sscanf(args[++i].c_str(), "%dx%d", &width, &height) != 2 || width < 200 ||
          height < 120 || width > 4096 || height > 4096) {
        return Error("--size: '" + args[i] + "' is not WxH from 200x120 to 4096x4096");
      }
    } else if (file.empty() && !args[i].empty() && args[i][0] != '-') {
      file = args[i];
    } else {
      return UsageError(*self);
    }
  }
  if (file.empty() || clipName.empty() || boneName.empty() || output.empty()) {
    return UsageError(*self);
  }

  try {
    const std::string extension = file.substr(file.find_last_of('.') + 1);
    const engine::ModelData model =
        extension == "model" ? engine::ReadModelFile(file) : pipeline::CompileModel(file);
    const engine::AnimatedModelData& skeleton = model.skeleton;
    const engine::AnimationData* authored = nullptr;
    for (const engine::AnimationData& clip : skeleton.Animations())
      if (clip.name == clipName) authored = &clip;
    if (!authored) return Error(file + ": no clip '" + clipName + "'");
    size_t bone = skeleton.BoneCount();
    for (size_t b = 0; b < skeleton.BoneCount(); ++b)
      if (skeleton.BoneNames()[b] == boneName) bone = b;
    if (bone == skeleton.BoneCount()) return Error(file + ": no bone '" + boneName + "'");
    const engine::AnimationTrack* rotation = nullptr;
    for (const engine::AnimationTrack& track : authored->tracks) {
      if (track.bone == bone && track.target == engine::TrackTarget::kRotation) rotation = &track;
    }
    if (!rotation) {
      return Error(file + ": clip '" + clipName + "' does not rotate bone '" + boneName + "'");
    }
    const engine::AnimationData played =
        teachKeys ? engine::ThinKeys(*authored, skeleton, teachKeys) : *authored;
    const engine::AnimationTrack* shown = nullptr;
    for (const engine::AnimationTrack& track : played.tracks) {
      if (track.bone == bone && track.target == engine::TrackTarget::kRotation) shown = &track;
    }
    const float duration = std::max(played.duration, 1e-6f);
    const glm::quat rest = skeleton.BonesBindPose()[bone].Quaternion();

    // Samples: interpolated (and authored, when thinned) from TrackSamplers; snapped from the
    // chapter's sampler, whose local matrix gives the rotation back.
    const int samples = 600;
    std::vector<engine::BoneTransform> pose(skeleton.BoneCount());
    std::vector<glm::mat4> locals(skeleton.BoneCount());
    engine::TrackSampler interpolating, authoredSampler;
    interpolating.Bind(&played);
    authoredSampler.Bind(authored);
    engine::ReferenceSampler snapping;
    std::vector<float> smooth(samples + 1), snapped(samples + 1), original(samples + 1);
    std::vector<float> angles[3];
    for (int axisIndex = 0; axisIndex < 3; ++axisIndex) angles[axisIndex].resize(samples + 1);
    for (int s = 0; s <= samples; ++s) {
      const float t = duration * float(s) / float(samples);
      pose.assign(skeleton.BonesBindPose().begin(), skeleton.BonesBindPose().end());
      interpolating.Sample(t, pose.data(), pose.size());
      for (int a = 0; a < 3; ++a) angles[a][s] = TwistDegrees(rest, AsQuat(pose[bone].rotation), a);
    }
    if (axis < 0) {
      float widest = -1.0f;
      for (int a = 0; a < 3; ++a) {
        const auto [lo, hi] = std::minmax_element(angles[a].begin(), angles[a].end());
        if (*hi - *lo > widest) widest = *hi - *lo, axis = a;
      }
    }
    for (int s = 0; s <= samples; ++s) {
      const float t = duration * float(s) / float(samples);
      smooth[s] = angles[axis][s];
      snapping.Sample(played, t, skeleton.BonesBindPose().data(), nullptr, skeleton.BoneCount(),
                      locals.data());
      const glm::mat3 basis(glm::normalize(glm::vec3(locals[bone][0])),
                            glm::normalize(glm::vec3(locals[bone][1])),
                            glm::normalize(glm::vec3(locals[bone][2])));
      snapped[s] = TwistDegrees(rest, glm::quat_cast(basis), axis);
      pose.assign(skeleton.BonesBindPose().begin(), skeleton.BonesBindPose().end());
      authoredSampler.Sample(t, pose.data(), pose.size());
      original[s] = TwistDegrees(rest, AsQuat(pose[bone].rotation), axis);
    }

    // Layout: title on top, legend under it, plot area with axis labels.
    Canvas canvas(width, height);
    const float left = 70, right = width - 20.0f, top = 90, bottom = height - 40.0f;
    float lo = *std::min_element(smooth.begin(), smooth.end());
    float hi = *std::max_element(smooth.begin(), smooth.end());
    for (float v : snapped) lo = std::min(lo, v), hi = std::max(hi, v);
    for (float v : original) lo = std::min(lo, v), hi = std::max(hi, v);
    const float margin = std::max(0.08f * (hi - lo), 0.5f);
    lo -= margin;
    hi += margin;
    auto at = [&](float t, float degrees) {
      return glm::vec2(left + (right - left) * t / duration,
                       bottom - (bottom - top) * (degrees - lo) / (hi - lo));
    };
    const float* keyTimes = played.Times(*shown);
    for (uint32_t k = 0; k < shown->keyCount; ++k) {
      canvas.Line(at(keyTimes[k], lo), at(keyTimes[k], hi), 1.0f, kGrid);
    }
    canvas.Line({left, top}, {left, bottom}, 1.5f, kInk);
    canvas.Line({left, bottom}, {right, bottom}, 1.5f, kInk);
    if (lo < 0.0f && hi > 0.0f) canvas.Line(at(0, 0), at(duration, 0), 1.0f, kGrid);
    for (float value : {lo + margin, hi - margin}) {
      const std::string label = Format("%.0f", value);
      const glm::vec2 p = at(0, value);
      canvas.Line(p - glm::vec2(5, 0), p, 1.5f, kInk);
      canvas.Text(p.x - 10 - Canvas::TextWidth(label), p.y - 6, label, kInk);
    }
    canvas.Text(left - 4, bottom + 10, "0 s", kInk);
    const std::string end = Format("%.3g s", duration);
    canvas.Text(right - Canvas::TextWidth(end), bottom + 10, end, kInk);
    canvas.Text(8, top - 20, "degrees", kInk);

    if (teachKeys) {
      for (int s = 0; s < samples; ++s) {
        canvas.Line(at(duration * s / samples, original[s]),
                    at(duration * (s + 1) / samples, original[s + 1]), 1.5f, kAuthored);
      }
    }
    for (int s = 0; s < samples; ++s) {
      const float t0 = duration * s / samples, t1 = duration * (s + 1) / samples;
      canvas.Line(at(t0, snapped[s]), at(t1, snapped[s]), 2.5f, kSnapped);
      if (snapped[s + 1] != snapped[s])
        canvas.Line(at(t1, snapped[s]), at(t1, snapped[s + 1]), 2.5f, kSnapped);
    }
    for (int s = 0; s < samples; ++s) {
      canvas.Line(at(duration * s / samples, smooth[s]),
                  at(duration * (s + 1) / samples, smooth[s + 1]), 2.5f, kInterpolated);
    }
    for (uint32_t k = 0; k < shown->keyCount; ++k) {
      pose.assign(skeleton.BonesBindPose().begin(), skeleton.BonesBindPose().end());
      interpolating.Sample(keyTimes[k], pose.data(), pose.size());
      canvas.Dot(at(keyTimes[k], TwistDegrees(rest, AsQuat(pose[bone].rotation), axis)), 4.5f,
                 kInk);
    }

    const char axisName = "xyz"[axis];
    canvas.Text(left, 10,
                boneName + ": rotation about its local " + axisName + " axis, clip " + clipName +
                    ", " + std::to_string(shown->keyCount) + " keys",
                kInk);
    float legend = left;
    auto entry = [&](const glm::vec3& colour, const std::string& label, bool dot) {
      if (dot) {
        canvas.Dot({legend + 10, 44}, 4.5f, colour);
      } else {
        canvas.Line({legend, 44}, {legend + 22, 44}, 2.5f, colour);
      }
      canvas.Text(legend + 28, 38, label, kInk);
      legend += 28 + Canvas::TextWidth(label) + 24;
    };
    entry(kInterpolated, "interpolated", false);
    entry(kSnapped, "snapped (chapter)", false);
    entry(kInk, "keys", true);
    if (teachKeys) {
      entry(kAuthored, "authored, " + std::to_string(rotation->keyCount) + " keys", false);
    }
    engine::SavePng(canvas.Image(), output);
    std::printf("%s: %s about %c, %u keys, %.1f to %.1f degrees\n", output.c_str(),
                boneName.c_str(), axisName, shown->keyCount, lo + margin, hi - margin);
    return 0;
  } catch (const engine::ContentError& e) {
    return Error(e.what());
  } catch (const std::exception& e) {
    return Error(file + ": " + e.what());
  }
}

}  // namespace contentc
