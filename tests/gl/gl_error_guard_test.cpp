// Makes every GL test fail on any GL error: checks are switched on before the first device is
// created (so devices install the KHR_debug callback and Game::Draw checks each frame), and a
// global environment fails the run if the callback counted any error that no check reported.
// The test below proves the checks fire, on both headless backends.
#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/graphics/gl.h"
#include "engine/graphics/gl_error_check.h"
#include "engine/graphics/graphics_device.h"
#include "support/headless_device.h"

namespace {

class GlErrorGuard : public ::testing::Environment {
 public:
  void SetUp() override { engine::SetGlErrorChecks(true); }
  void TearDown() override {
    EXPECT_EQ(engine::GlDebugErrorCount(), 0u)
        << "GL errors reported through KHR_debug; the last: " << engine::LastGlDebugError();
  }
};

const ::testing::Environment* const kGuard = ::testing::AddGlobalTestEnvironment(new GlErrorGuard);

class GlErrorChecks : public ::testing::TestWithParam<engine::Backend> {};

TEST_P(GlErrorChecks, AnErrorFailsTheCheckNamingThePass) {
  ASSERT_TRUE(engine::GlErrorChecksEnabled());
  engine::DeviceSettings settings;
  settings.backend = GetParam();
  settings.headless = true;
  settings.width = 64;
  settings.height = 64;
  std::unique_ptr<engine::GraphicsDevice> device;
  try {
    device = engine::GraphicsDevice::Create(settings);
  } catch (const std::exception& e) {
    GTEST_SKIP() << "no " << engine::BackendName(GetParam()) << " context: " << e.what();
  }
  EXPECT_NO_THROW(engine::CheckGlErrors("a clean start"));
  glEnable(0x1234);  // not a capability: GL_INVALID_ENUM
  try {
    engine::CheckGlErrors("the bad pass");
    ADD_FAILURE() << "a GL error went unnoticed";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("GL error after the bad pass"), std::string::npos) << what;
    EXPECT_NE(what.find("GL_INVALID_ENUM"), std::string::npos) << what;
    if (engine::GlHasDebugOutput()) {
      EXPECT_GT(engine::GlDebugErrorCount(), 0u);
    }
  }
  EXPECT_NO_THROW(engine::CheckGlErrors("the pass after"));  // each error is reported once
  engine::ResetGlDebugErrors();  // the provoked error must not fail the run
}

INSTANTIATE_TEST_SUITE_P(Backends, GlErrorChecks, testing_support::HeadlessBackends(),
                         testing_support::BackendParamName);

}  // namespace
