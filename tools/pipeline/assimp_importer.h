#pragma once
// The Assimp importer: reads DirectX .x, Autodesk .fbx and Collada .dae (and anything else Assimp
// understands) into the same RawScene the glTF importer produces.
//
// The mapping: Assimp's node tree becomes RawNodes (local matrices split into TRS); each node's
// meshes become one RawMesh with a primitive per Assimp mesh; the bones of a node's meshes become
// one RawSkin whose inverse binds are Assimp's offset matrices; each vertex keeps its 4 largest
// weights, renormalised; animation channels become separate translation, rotation and scale
// channels with their own key times, converted from ticks to seconds; materials keep their diffuse
// colour, specular colour and shininess, and their diffuse texture is decoded from the file
// (embedded) or from disk next to the model (external), with a loud warning when it is missing.
//
// Importer quirks stay here: FBX pivot helper nodes ("$AssimpFbx$") are folded into the node they
// belong to where that keeps the animation exact, and FBX centimetre units are scaled to metres on
// the root. UVs are flipped to the glTF convention (origin top-left) that the rest of the pipeline
// uses. Assimp's own validation runs on every file, and every index is checked again here, so bad
// input gives a ContentError naming the file and the problem.
//
// Guards: a text file nested deeper than kMaxNestingDepth is refused before Assimp sees it
// (nesting_guard.h), and Assimp itself runs in a child process under time and memory limits
// (isolated_import.h), which hands the RawScene back; a crash or hang there is an error here.

#include <string>

#include "tools/pipeline/isolated_import.h"
#include "tools/pipeline/raw_scene.h"

namespace pipeline {

struct AssimpImportOptions {
  // Ask Assimp to keep FBX pivots as helper nodes (they are then folded here); off by default,
  // where Assimp evaluates them itself whenever it can. Tests turn it on to exercise the folding.
  bool keepFbxPivotHelpers = false;
  // Run Assimp in a child process under `limits`; off only where in-process coverage matters
  // (the fuzz target) or for measuring what the child costs.
  bool isolate = true;
  ChildLimits limits;
};

RawScene ImportWithAssimp(const std::string& path);
RawScene ImportWithAssimp(const std::string& path, const AssimpImportOptions& options);

// Whether Assimp itself gets through the file: it is read and dropped in a child process under
// options.limits; false for a crash, hang or runaway allocation there (or a ContentError), true
// also for a file the nesting guard refuses, which Assimp never reads. For
// the fuzz target, which then imports in process only what Assimp survives, so that the
// fuzzer's findings are in the project's code.
bool AssimpSurvives(const std::string& path, const AssimpImportOptions& options);

}  // namespace pipeline
