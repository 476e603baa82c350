#include "support/image_compare.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace testing_support {

ComparisonResult CompareImages(const engine::Image& actual, const engine::Image& expected,
                               const Tolerance& tolerance, engine::Image* diff) {
  ComparisonResult result;
  result.sizesMatch = actual.width == expected.width && actual.height == expected.height &&
                      actual.rgba.size() == expected.rgba.size() && !actual.Empty();
  if (!result.sizesMatch) return result;
  if (diff) *diff = expected;
  size_t different = 0;
  int maxDifference = 0;
  const size_t pixels = static_cast<size_t>(actual.width) * actual.height;
  for (size_t i = 0; i < pixels; ++i) {
    int pixelDifference = 0;
    for (int c = 0; c < 3; ++c) {
      pixelDifference = std::max(
          pixelDifference, std::abs(int(actual.rgba[i * 4 + c]) - int(expected.rgba[i * 4 + c])));
    }
    maxDifference = std::max(maxDifference, pixelDifference);
    const bool differs = pixelDifference > tolerance.channelThreshold;
    different += differs;
    if (diff) {
      uint8_t* p = &diff->rgba[i * 4];
      if (differs) {
        p[0] = 255, p[1] = 0, p[2] = 0;
      } else {
        p[0] /= 3, p[1] /= 3, p[2] /= 3;
      }
      p[3] = 255;
    }
  }
  result.differentFraction = static_cast<double>(different) / pixels;
  result.maxChannelDifference = maxDifference;
  return result;
}

double CoveredFraction(const engine::Image& image) {
  size_t covered = 0;
  for (size_t i = 0; i < image.rgba.size(); i += 4)
    covered += image.rgba[i] > 30 || image.rgba[i + 1] > 30;
  return static_cast<double>(covered) / (image.rgba.size() / 4);
}

std::string TestOutputPath(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(WALKER_BINARY_DIR) / "test-output";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string CheckGolden(const engine::Image& actual, const std::string& name,
                        const Tolerance& tolerance) {
  const std::string goldenPath = std::string(WALKER_SOURCE_DIR) + "/tests/golden/" + name + ".png";
  const char* update = std::getenv("WALKER_UPDATE_GOLDENS");
  if (update && std::string(update) == "1") {
    engine::SavePng(actual, goldenPath);
    return "";
  }
  const std::string actualPath = TestOutputPath(name + ".actual.png");
  if (!std::filesystem::exists(goldenPath)) {
    engine::SavePng(actual, actualPath);
    return "golden " + goldenPath + " is missing; actual image written to " + actualPath +
           " (run with WALKER_UPDATE_GOLDENS=1 to create it, then look at it)";
  }
  const engine::Image golden = engine::LoadPng(goldenPath);
  engine::Image diff;
  const ComparisonResult result = CompareImages(actual, golden, tolerance, &diff);
  if (result.Passed(tolerance)) return "";
  engine::SavePng(actual, actualPath);
  std::ostringstream message;
  message << "screenshot " << name << " differs from " << goldenPath << ": ";
  if (!result.sizesMatch) {
    message << "size " << actual.width << "x" << actual.height << " vs " << golden.width << "x"
            << golden.height;
  } else {
    const std::string diffPath = TestOutputPath(name + ".diff.png");
    engine::SavePng(diff, diffPath);
    message << result.differentFraction * 100.0 << "% of pixels differ by more than "
            << tolerance.channelThreshold << " (allowed " << tolerance.maxDifferentFraction * 100.0
            << "%); diff image " << diffPath;
  }
  message << "; actual image " << actualPath;
  return message.str();
}

}  // namespace testing_support
