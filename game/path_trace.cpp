#include "game/path_trace.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace walker {

PathTrace::~PathTrace() {
  if (!file_) return;
  std::fclose(file_);
  std::remove(temporary_.c_str());  // not closed: the run failed, so leave no trace behind
}

void PathTrace::Open(const std::string& path) {
  path_ = path;
  temporary_ = path + ".tmp";
  file_ = std::fopen(temporary_.c_str(), "w");
  if (!file_) {
    throw std::runtime_error(path + ": cannot write the trace: " + std::strerror(errno));
  }
  std::fputs("step,time,x,y,z,heading_deg,grounded\n", file_);
}

void PathTrace::Record(long long step, double time, const glm::vec3& position, float headingRadians,
                       bool grounded) {
  if (!file_) return;
  std::fprintf(file_, "%lld,%.6f,%.6f,%.6f,%.6f,%.4f,%d\n", step, time, position.x, position.y,
               position.z, headingRadians * (180.0f / 3.14159265358979f), grounded ? 1 : 0);
}

void PathTrace::Close() {
  if (!file_) return;
  const bool failed = std::ferror(file_) != 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (failed || !closed || std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    std::remove(temporary_.c_str());
    throw std::runtime_error(path_ + ": cannot write the trace: " + std::strerror(errno));
  }
}

}  // namespace walker
