#pragma once
// Model framing: a camera that shows a whole model, whatever its size, so tiny and huge models
// both fill the view sensibly. The camera looks at the centre of the bounds from a fixed
// three-quarter direction, at the distance where the bounding sphere fits the vertical and the
// horizontal field of view with a margin.

#include <cstddef>

#include <glm/glm.hpp>

#include "engine/content/bounding_box.h"
#include "engine/graphics/camera.h"

namespace engine {

// The framing's name for the engine's one box type.
using Bounds = Box;

// Bounds of `count` points; an empty set gives a unit box at the origin.
Bounds BoundsOf(const glm::vec3* points, size_t count);

// Places `camera` (keeping its field of view and aspect) to frame `bounds`, looking from
// `direction` (towards the model; need not be normalised). Near and far planes follow the size.
void FrameBounds(const Bounds& bounds, const glm::vec3& direction, Camera* camera);

}  // namespace engine
