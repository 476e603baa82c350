// Screenshot tests on skinned models in the chapter's own formats (DirectX .X, FBX), read through
// the Assimp importer from Debian's assimp-testmodels: each is compiled, posed at a fixed clip
// time, skinned by the GPU effect and compared with a committed golden on both headless backends.

#include <gtest/gtest.h>

#include <filesystem>

#include "support/headless_device.h"
#include "support/image_compare.h"
#include "support/posed_model_renderer.h"
#include "tools/pipeline/pipeline.h"

namespace {

constexpr const char* kModels = "/usr/share/assimp/models";

struct Case {
  const char* name;
  const char* file;  // under kModels
  const char* clip;
  float time;
};

const Case kCases[] = {
    {"assimp_bcn_epileptic", "X/BCN_Epileptic.X", "Epileptisch", 1.2f},
    {"assimp_wuson_run", "X/Testwuson.X", "Wuson_Run", 0.4f},
    {"assimp_fbx_skeleton", "FBX/animation_with_skeleton.fbx", "Armature|ArmatureAction", 0.5f},
    {"assimp_huesitos", "FBX/huesitos.fbx", "Armature|Action", 0.8f},
};

class AssimpScreenshot : public ::testing::TestWithParam<std::tuple<Case, engine::Backend>> {};

TEST_P(AssimpScreenshot, MatchesGolden) {
  const Case& c = std::get<0>(GetParam());
  const std::string path = std::string(kModels) + "/" + c.file;
  if (!std::filesystem::exists(path)) {
    GTEST_SKIP() << "Assimp test model " << path
                 << " not found (install assimp-testmodels, see tools/setup.sh)";
  }
  testing_support::PoseRequest request;
  request.model = std::make_shared<const engine::ModelData>(pipeline::CompileModel(path));
  request.clip = c.clip;
  request.time = c.time;
  EXPECT_EQ(testing_support::RenderPosedAndCheckGolden(request, std::get<1>(GetParam()), c.name),
            "");
}

INSTANTIATE_TEST_SUITE_P(Assimp, AssimpScreenshot,
                         ::testing::Combine(::testing::ValuesIn(kCases),
                                            testing_support::HeadlessBackends()),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param).name) + "_" +
                                  engine::BackendName(std::get<1>(info.param));
                         });

}  // namespace
