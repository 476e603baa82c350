#pragma once
// UvLayout: where each body part lies in the texture atlas; shared by the mesh and the painter.
//
// Every part is a swept tube and gets one rectangle of the atlas (u right, v down, glTF's image
// convention). Inside its rectangle a part uses local coordinates: `around` in [0, 1] goes once
// round the tube starting at its back (0.5 is the front; for feet, 0.5 is the top of the shoe), and
// `along` in [0, 1] runs from the tube's first ring to its last. The painter draws each region in
// those same local coordinates, so a face painted at around 0.5 lands on the front of the head.

namespace herogen {

struct UvRect {
  float u0, v0, width, height;
};

// Rings from the crown (along 0) to the chin (along 1).
constexpr UvRect kHeadRect{0.0f, 0.0f, 0.5f, 0.5f};
// Rings from the base of the neck (along 0) down to the crotch (along 1).
constexpr UvRect kTorsoRect{0.5f, 0.0f, 0.5f, 0.5f};
// From the shoulder (along 0) to the wrist (along 1); both arms share it.
constexpr UvRect kArmRect{0.0f, 0.5f, 0.25f, 0.25f};
// From the wrist to the finger tips; thumbs and fingers share it.
constexpr UvRect kHandRect{0.25f, 0.5f, 0.125f, 0.25f};
// From the chest to the skull.
constexpr UvRect kNeckRect{0.375f, 0.5f, 0.125f, 0.25f};
// From the hip to the ankle.
constexpr UvRect kLegRect{0.5f, 0.5f, 0.25f, 0.25f};
// From the heel to the toe tip.
constexpr UvRect kFootRect{0.75f, 0.5f, 0.25f, 0.25f};
// Plain skin for small details (nose, ears).
constexpr UvRect kSkinRect{0.0f, 0.75f, 0.125f, 0.125f};

// The model-space heights the torso and head rectangles span (the painter places the belt,
// collar, eyes and mouth by height).
constexpr float kTorsoTopY = 1.50f;
constexpr float kTorsoBottomY = 0.84f;
constexpr float kHeadTopY = 1.805f;
constexpr float kHeadChinY = 1.575f;
// The head's rings span this range (its poles close the rest); along maps linearly onto it.
constexpr float kHeadRingTopY = 1.799f;
constexpr float kHeadRingBottomY = 1.587f;

}  // namespace herogen
