// contentc build IN -o OUT: compile a glTF source into a .model file, atomically.
#include <cstdio>

#include "engine/content/content_error.h"
#include "tools/contentc/commands.h"
#include "tools/pipeline/pipeline.h"

namespace contentc {

int RunBuild(const Args& args) {
  const Command& self = Commands()[0];
  std::string input, output;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "-o" && i + 1 < args.size()) {
      output = args[++i];
    } else if (input.empty() && !args[i].empty() && args[i][0] != '-') {
      input = args[i];
    } else {
      return UsageError(self);
    }
  }
  if (input.empty() || output.empty()) return UsageError(self);
  std::vector<std::string> warnings;
  try {
    pipeline::BuildModelFile(input, output, &warnings);
  } catch (const engine::ContentError& e) {
    for (const std::string& w : warnings)
      std::fprintf(stderr, "%s: warning: %s\n", input.c_str(), w.c_str());
    return Error(e.what());
  } catch (const std::exception& e) {
    return Error(input + ": " + e.what());
  }
  for (const std::string& w : warnings)
    std::fprintf(stderr, "%s: warning: %s\n", input.c_str(), w.c_str());
  return 0;
}

}  // namespace contentc
