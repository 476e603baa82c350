#include "game/path_trace.h"

namespace walker {

void PathTrace::Open(const std::string& path) {
  file_.Open(path, "trace");
  std::fputs("step,time,x,y,z,heading_deg,grounded\n", file_.Stream());
}

void PathTrace::Record(long long step, double time, const glm::vec3& position, float headingRadians,
                       bool grounded) {
  if (!file_.IsOpen()) return;
  std::fprintf(file_.Stream(), "%lld,%.6f,%.6f,%.6f,%.6f,%.4f,%d\n", step, time, position.x,
               position.y, position.z, headingRadians * (180.0f / 3.14159265358979f),
               grounded ? 1 : 0);
}

}  // namespace walker
