#pragma once
// Golden-image comparison for screenshot tests.
//
// A pixel differs when any channel differs by more than `channelThreshold` (0-255); images match
// when at most `maxDifferentFraction` of the pixels differ. On a mismatch the actual image and a
// diff image (differing pixels red over a dimmed copy of the golden) are written under
// build/test-output/. Setting WALKER_UPDATE_GOLDENS=1 rewrites the golden from the actual image.

#include <string>

#include "engine/content/image.h"

namespace testing_support {

struct Tolerance {
  int channelThreshold = 24;
  double maxDifferentFraction = 0.01;
};

struct ComparisonResult {
  bool sizesMatch = false;
  double differentFraction = 1.0;
  int maxChannelDifference = 255;
  bool Passed(const Tolerance& tolerance) const {
    return sizesMatch && differentFraction <= tolerance.maxDifferentFraction;
  }
};

ComparisonResult CompareImages(const engine::Image& actual, const engine::Image& expected,
                               const Tolerance& tolerance, engine::Image* diff = nullptr);

// Compares `actual` with tests/golden/<name>.png; returns "" on success or a description of the
// failure, having written the actual and diff images. Honours WALKER_UPDATE_GOLDENS.
std::string CheckGolden(const engine::Image& actual, const std::string& name,
                        const Tolerance& tolerance = {});

// Fraction of pixels brighter than a dark clear colour in red or green: how much of the frame a
// model covers.
double CoveredFraction(const engine::Image& image);

// Where tests write their images: build/test-output/<name>.
std::string TestOutputPath(const std::string& name);

}  // namespace testing_support
