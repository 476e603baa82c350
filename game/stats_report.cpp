#include "game/stats_report.h"

#include <nlohmann/json.hpp>

#include "engine/core/staged_file.h"

namespace walker {
namespace {

nlohmann::json Timing(const engine::TimingSummary& summary) {
  return {{"mean", summary.mean},
          {"median", summary.median},
          {"max", summary.max},
          {"count", summary.count}};
}

}  // namespace

std::string StatsJson(const StatsReport& report) {
  nlohmann::json clips = nlohmann::json::array();
  for (const auto& [name, weight] : report.clips)
    clips.push_back({{"name", name}, {"weight", weight}});
  nlohmann::json json = {
      {"model", report.model},
      {"position", {report.position.x, report.position.y, report.position.z}},
      {"heading_rad", report.headingRadians},
      {"heading_deg", glm::degrees(report.headingRadians)},
      {"speed", report.speed},
      {"walk_speed", report.walkSpeed},
      {"run_speed", report.runSpeed},
      {"gait", report.gait},
      {"clips", clips},
      {"frame_ms", Timing(report.frameMs)},
      {"update_ms", Timing(report.updateMs)},
      {"updates", report.updates},
      {"game_time", report.gameTime},
      {"grounded", report.grounded},
      {"max_penetration", report.maxPenetration},
      {"collected", report.collected},
      {"collectibles", report.collectibles},
      {"capsule", {{"radius", report.capsuleRadius}, {"height", report.capsuleHeight}}},
      {"renderer",
       {{"name", report.renderer},
        {"backend", report.backend},
        {"software", report.softwareRenderer},
        {"msaa_samples", report.msaaSamples}}},
      {"culling",
       {{"enabled", report.culling},
        {"props", report.propCount},
        {"props_main", report.propsDrawnMain},
        {"props_shadow", report.propsDrawnShadow},
        {"crowd_main", report.crowdDrawnMain},
        {"crowd_shadow", report.crowdDrawnShadow}}},
      {"lod",
       {{"enabled", report.levelsOfDetail},
        {"crowd_main", report.crowdMainPerLod},
        {"triangles", report.trianglesPerLod},
        {"back_face_culled_parts", report.backFaceCulledPartsPerLod}}}};
  nlohmann::json feet = nlohmann::json::array();
  for (const StatsReport::Foot& foot : report.feet) {
    feet.push_back({{"sole", {foot.sole.x, foot.sole.y, foot.sole.z}}, {"ground", foot.ground}});
  }
  json["feet"] = feet;
  json["ik"] = {{"enabled", report.footIk}, {"weight", report.footIkWeight}, {"legs", report.legs}};
  if (report.crowd > 0) {
    json["crowd"] = {{"count", report.crowd},
                     {"threads", report.crowdThreads},
                     {"update_ms", Timing(report.crowdUpdateMs)}};
  }
  return json.dump(2) + "\n";
}

void WriteStats(const StatsReport& report, const std::string& path) {
  const std::string text = StatsJson(report);
  engine::WriteFileAtomically(path, text.data(), text.size());
}

}  // namespace walker
