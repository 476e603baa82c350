// contentc: the offline content compiler. Dispatches to the subcommands listed in commands.cpp.
#include <cstdio>
#include <cstring>

#include "tools/contentc/commands.h"

namespace {

void PrintHelp(FILE* out) {
  std::fprintf(out, "usage: contentc COMMAND ARGS...\n\ncommands:\n");
  for (const contentc::Command& command : contentc::Commands()) {
    std::fprintf(out, "  %s %s\n      %s\n", command.name, command.usage, command.summary);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    PrintHelp(stderr);
    return 2;
  }
  if (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "help") == 0) {
    PrintHelp(stdout);
    return 0;
  }
  for (const contentc::Command& command : contentc::Commands()) {
    if (std::strcmp(argv[1], command.name) == 0)
      return command.run(contentc::Args(argv + 2, argv + argc));
  }
  std::fprintf(stderr, "contentc: unknown command '%s'\n", argv[1]);
  PrintHelp(stderr);
  return 2;
}
