#pragma once
// Options: walker's command line, parsed into settings. The flags are a contract that tests and
// users rely on; see README.md and docs/ARCHITECTURE.md.

#include <optional>
#include <string>

#include "engine/app/game.h"
#include "game/debug_view.h"

namespace walker {

// Where the hero starts: metres on the ground, and a heading in radians (0 faces +Z, pi/2 +X).
struct Spawn {
  float x = 0.0f, z = 0.0f, heading = 0.0f;
};

struct Options {
  engine::GameSettings game;
  std::string modelPath;           // --model FILE (.glb/.gltf or a compiled .model)
  std::string clipName;            // --clip NAME
  std::optional<double> poseTime;  // --time T
  std::string inputScript;         // --input KEY:START-END,...
  std::string statsPath;           // --stats FILE.json
  std::string idleClip;            // --idle-clip NAME (default: found by name)
  std::string walkClip;            // --walk-clip NAME
  std::string runClip;             // --run-clip NAME
  int crowd = 0;                   // --crowd N
  bool culling = true;             // --no-cull draws every prop and crowd member in every pass
  bool levelsOfDetail = true;      // --no-lod draws every crowd member with its full mesh
  DebugView debugView = DebugView::kNone;  // --view NAME (debug_view.h), as its number key
  std::string debugBone;                   // --bone NAME: the weight heatmap's bone
  std::string worldJsonPath;               // --world-json FILE: write the colliders, then exit
  std::optional<Spawn> spawn;              // --spawn X,Z[,HEADING_DEG]
  std::string tracePath;                   // --trace FILE.csv: the hero's path, one row per step
  bool modelCache = true;  // --no-cache compiles a --model source in memory every run
  std::string recordPath;
  std::string commandLine;  // the flags as given, for the record's header  // --record FILE: what
                            // the player did, for --input FILE
  int teachKeys = 0;        // --teach-keys N: thin every clip to N keys at load (0: off)
  bool footIk = true;       // --no-ik leaves the feet as animated
  std::string ikLegs;       // --ik-legs THIGH,SHIN,FOOT;THIGH,SHIN,FOOT (default: found)
  bool showHelp = false;
};

// Parses argv. On a bad flag returns std::nullopt and fills `error`.
std::optional<Options> ParseOptions(int argc, char** argv, std::string* error);
// The flags, the key names --input accepts, and the controls (as the F1 overlay shows them).
std::string UsageText();

}  // namespace walker
