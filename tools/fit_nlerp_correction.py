#!/usr/bin/env python3
"""Fits the corrected nlerp of engine/content/track_evaluator.h (its coefficients live in
engine/content/rotation_lanes.h) and prints its coefficients and
its largest error against slerp. Plain Python (no numpy), so it runs wherever the tests do.

Between unit keys a and b (shorter arc, d = a.b >= 0, half-angle h = acos d), slerp at fraction t
is the normalised lerp at fraction s = sin(t h) / (sin(t h) + sin((1 - t) h)). The evaluator
approximates it as

    s = t + v (u - 1/4) K(x, u),   v = t - 1/2,  u = v^2,  x = 1 - d,

which is exact at t = 0, 1/2 and 1 and symmetric (s(1 - t) = 1 - s(t)) for any K. K is a
polynomial in x and u with the terms x^i u^j, 1 <= i <= 4, j < i: a Taylor expansion of the exact
K in h gives h^2 / 3 + O(h^4), the u dependence entering one power of h^2 later each time.
The coefficients minimise the largest rotation angle error, 2 |angle(nlerp(s)) - t h|, over keys
up to 170 degrees apart (h <= 85 degrees): weighted least squares, reweighted towards the worst
points (Lawson's iteration). The check afterwards uses a finer grid than the fit and the
coefficients rounded to float, as the C++ code holds them.

  tools/fit_nlerp_correction.py          # prints the C++ constants and the error figures
"""
import math
import struct

MAX_ROTATION_DEGREES = 170.0
MAX_HALF_ANGLE = math.radians(MAX_ROTATION_DEGREES) / 2
# Terms of K, as (power of x, power of u).
TERMS = [(i, j) for i in range(1, 5) for j in range(i)]
ROUNDS = 60


def exact_fraction(t, h):
    a, b = math.sin(t * h), math.sin((1 - t) * h)
    return a / (a + b)


def nlerp_angle(s, h):
    """The angle from a of the normalised lerp at fraction s, for keys h apart (half-angle)."""
    return math.atan2(s * math.sin(h), 1 - s + s * math.cos(h))


def terms(x, u):
    return [x**i * u**j for i, j in TERMS]


def corrected(c, t, h):
    x, v = 1 - math.cos(h), t - 0.5
    u = v * v
    return t + v * (u - 0.25) * sum(ci * bi for ci, bi in zip(c, terms(x, u)))


def rotation_error(c, t, h):
    """Radians between the corrected nlerp's rotation and slerp's (twice the quaternion angle)."""
    return 2 * abs(nlerp_angle(corrected(c, t, h), h) - t * h)


def least_squares(rows, rhs, weights):
    """Weighted least squares by modified Gram-Schmidt QR; rows are the terms at each point."""
    n = len(rows[0])
    columns = [[row[k] * w for row, w in zip(rows, weights)] for k in range(n)]
    y = [v * w for v, w in zip(rhs, weights)]
    q, r = [], [[0.0] * n for _ in range(n)]
    for k in range(n):
        v = columns[k][:]
        for j in range(k):
            r[j][k] = sum(a * b for a, b in zip(q[j], v))
            v = [a - r[j][k] * b for a, b in zip(v, q[j])]
        r[k][k] = math.sqrt(sum(a * a for a in v))
        q.append([a / r[k][k] for a in v])
    qy = [sum(a * b for a, b in zip(column, y)) for column in q]
    c = [0.0] * n
    for k in reversed(range(n)):
        c[k] = (qy[k] - sum(r[k][j] * c[j] for j in range(k + 1, n))) / r[k][k]
    return c


def to_float(value):
    return struct.unpack("<f", struct.pack("<f", value))[0]


def main():
    # Fit points: half-angles up to the limit, t in (0, 1/2) (the error is symmetric about 1/2).
    points = [(it / 80, MAX_HALF_ANGLE * ia / 40) for ia in range(1, 41) for it in range(1, 40)]
    rows, rhs, weights = [], [], []
    for t, h in points:
        x, v = 1 - math.cos(h), t - 0.5
        u, g, s = v * v, v * (v * v - 0.25), exact_fraction(t, h)
        rows.append(terms(x, u))
        rhs.append((s - t) / g)
        # A change of K moves the angle by |g| * d(angle)/ds per unit; weigh by it.
        step = 1e-6
        slope = (nlerp_angle(s + step, h) - nlerp_angle(s - step, h)) / (2 * step)
        weights.append(2 * abs(g) * slope)
    best = None
    for _ in range(ROUNDS):
        c = least_squares(rows, rhs, weights)
        errors = [rotation_error(c, t, h) for t, h in points]
        worst = max(errors)
        if best is None or worst < best[0]:
            best = (worst, c)
        weights = [w * (e / worst + 1e-3) ** 0.5 for w, e in zip(weights, errors)]
        mean = sum(weights) / len(weights)
        weights = [w / mean for w in weights]
    c = [to_float(v) for v in best[1]]

    worst, at = 0.0, None
    for ia in range(0, 341):
        h = MAX_HALF_ANGLE * ia / 340
        for it in range(0, 401):
            e = rotation_error(c, it / 400, h)
            if e > worst:
                worst, at = e, (it / 400, math.degrees(2 * h))
    plain = max(2 * abs(nlerp_angle(it / 400, MAX_HALF_ANGLE) - it / 400 * MAX_HALF_ANGLE)
                for it in range(401))
    print("// K(x, u) = sum of c[i][j] x^i u^j; fitted by tools/fit_nlerp_correction.py")
    for (i, j), value in zip(TERMS, c):
        print(f"constexpr float kSlerpX{i}U{j} = {value!r}f;")
    print(f"largest rotation error, keys up to {MAX_ROTATION_DEGREES:g} degrees apart: "
          f"{worst:.3g} rad (at t = {at[0]:g}, keys {at[1]:.1f} degrees apart)")
    print(f"plain nlerp at {MAX_ROTATION_DEGREES:g} degrees: {plain:.3g} rad")


if __name__ == "__main__":
    main()
