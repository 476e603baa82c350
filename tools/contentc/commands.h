#pragma once
// contentc's subcommands. Each is a function from its arguments (after the subcommand name) to an
// exit code; kCommands in commands.cpp lists them, so a new subcommand is one function and one row.

#include <string>
#include <vector>

namespace contentc {

using Args = std::vector<std::string>;

struct Command {
  const char* name;
  const char* usage;  // arguments, for the help text
  const char* summary;
  int (*run)(const Args& args);
};

int RunBuild(const Args& args);
int RunDump(const Args& args);
int RunPose(const Args& args);
int RunContactSheet(const Args& args);
int RunPlot(const Args& args);

const std::vector<Command>& Commands();

// Prints "contentc: error: <message>" and returns the exit code for a failed command.
int Error(const std::string& message);
int UsageError(const Command& command);

}  // namespace contentc
