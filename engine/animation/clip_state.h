#pragma once
// ClipState: where one playing clip is: which clip, its time, speed, looping and pause.
//
// Advance() moves time by elapsed * speed. A looping clip wraps with fmod into [0, duration), in
// either direction, so time keeps its fractional part across the seam and the pose does not jump;
// a one-shot clip clamps to [0, duration] and then holds its end pose. Plain data, no allocation.

#include <cmath>

namespace engine {

struct ClipState {
  int clip = -1;  // index into AnimatedModelData::animations; -1 when nothing plays
  float time = 0.0f;
  float duration = 0.0f;
  float speed = 1.0f;
  bool loop = true;
  bool paused = false;

  bool Active() const { return clip >= 0; }

  // Puts `t` into the clip's range by the looping rule.
  float Wrap(float t) const {
    if (!(duration > 0.0f) || !std::isfinite(t)) return 0.0f;
    if (loop) {
      t = std::fmod(t, duration);
      if (t < 0.0f) t += duration;
      return t >= duration ? 0.0f : t;
    }
    return t < 0.0f ? 0.0f : (t > duration ? duration : t);
  }

  void Seek(float t) { time = Wrap(t); }

  void Advance(float elapsed) {
    if (!Active() || paused) return;
    time = Wrap(time + elapsed * speed);
  }

  // A one-shot clip played to its end (or its start, when playing backwards).
  bool Finished() const {
    return Active() && !loop &&
           ((speed >= 0.0f && time >= duration) || (speed < 0.0f && time <= 0));
  }
};

}  // namespace engine
