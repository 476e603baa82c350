#pragma once
// GltfExport: assembles the hero (skeleton, skinned mesh, texture, clips) into a glTF 2.0 model
// and writes it as a binary .glb through tinygltf's writer.
//
// Layout of the model: nodes 0..kJointCount-1 are the joints in skeleton order (hips is the root,
// local translation per node, no matrices), node kJointCount is the skinned mesh. One buffer holds
// every array (vertex attributes, indices, inverse bind matrices, the PNG image, animation keys),
// each in its own 4-byte aligned buffer view. Every clip stores its ground speed in the
// animation's extras as {"groundSpeed": metres per second}.

#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "hero_clips.h"
#include "hero_mesh.h"

namespace herogen {

tinygltf::Model BuildGltfModel(const HeroMesh& mesh, const std::vector<uint8_t>& png,
                               const std::vector<Clip>& clips);

// Writes the model to `path` through a temporary file renamed into place, so a reader never sees
// a half-written file. On failure returns false with a message naming the file in `error`.
bool WriteGlbAtomically(const tinygltf::Model& model, const std::string& path, std::string* error);

}  // namespace herogen
