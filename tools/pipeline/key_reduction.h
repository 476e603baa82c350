#pragma once
// Key reduction: drops the keys of a clip that the track's own interpolation reproduces within a
// tolerance, measured at the ends of the hierarchy (after ozz-animation's optimizer), so the
// runtime samples fewer keys and a file stores fewer.
//
// Every bone has a reach: the farthest bind-pose point its motion carries, i.e. the joints below it
// and the skinned vertices of its subtree. A key's error is what dropping it does to those points:
// a translation error moves everything below by the error times the parent's scale; a rotation
// error of angle a moves a point at the reach by 2 sin(a / 2) * reach; a scale error by the
// relative error times the reach. Each track is thinned greedily: a key is dropped when the line
// (BlendKeys, track_evaluator.h, as the runtime blends) from the last kept key to the next key
// passes every dropped key within the track's budget. The errors of a chain add up, so the result
// is then checked in model space, with the runtime's sampler, at every original key time and at
// 60 Hz: where a bone's origin or its reach moves more than the tolerance, the budgets of that
// bone and of every bone above it are halved and the clip is thinned again from the original keys.
//
// Linear tracks are thinned; Step tracks keep every key where the held value changes; CubicSpline
// tracks keep every key (thinning them would need their own curve refitted). A Linear track whose
// keys all stay within its budget of the first is kept as that one key. Otherwise the first and
// last keys of a track always stay, so a looping clip still closes and cursors work as before. The
// work is bounded: a dropped run is at most 256 keys, and a clip whose check would pose more than
// four million bone samples (an hour-long clip, or a hostile file) keeps every key.

#include <cstddef>
#include <string>
#include <vector>

#include "engine/content/model_data.h"

namespace pipeline {

// The default tolerance, as a fraction of the model's size (its largest bind-pose extent).
constexpr float kDefaultKeyTolerance = 2e-5f;

struct KeyReductionCounts {
  size_t keysBefore = 0;
  size_t keysAfter = 0;
  // Clips left with every key because checking them would have passed the pipeline's bound on
  // the work of one model (key_reduction.cpp).
  std::vector<std::string> clipsKeptWhole;
};

// The model's size: the largest extent of its bind-pose bounds, or of its bind-pose joints when
// it has no vertices; at least a tiny positive number.
float ModelSize(const engine::ModelData& model);

// Per bone, the farthest bind-pose joint or skinned vertex of its subtree, in model units.
std::vector<float> BoneReach(const engine::ModelData& model);

// Thins every clip of `model` with a model-space tolerance of `tolerance` units (a tolerance of 0
// or less leaves the clips alone), rebuilds each clip's keyframe list and builds the model's
// skeleton again with the reduced clips. Returns the counts of
// track keys before and after, over all clips.
KeyReductionCounts ReduceKeys(engine::ModelData& model, float tolerance);

}  // namespace pipeline
