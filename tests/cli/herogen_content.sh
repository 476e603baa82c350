#!/usr/bin/env bash
# Reads the generated hero back from its bytes and checks what the project relies on: joint names
# and hierarchy, inverse bind matrices, skin weights, size and facing, the embedded texture, the
# clips (names, LINEAR keys, ground speeds, seamless loops, an upper-body wave) and, for walk and
# run, that every planted foot point moves backwards at exactly the clip's ground speed.
set -euo pipefail

if ! command -v python3 >/dev/null 2>&1; then
  echo "skipped: python3 is not installed"
  exit 77
fi
rm -rf "$WORK" && mkdir -p "$WORK"
"$BIN/herogen" -o "$WORK/hero.glb"

python3 - "$WORK/hero.glb" <<'PY'
import json, math, struct, sys

path = sys.argv[1]
data = open(path, 'rb').read()
failures = []
def check(ok, what):
    if not ok:
        failures.append(what)

magic, version, length = struct.unpack_from('<4sII', data, 0)
assert magic == b'glTF' and version == 2 and length == len(data), 'bad GLB header'
json_len, json_type = struct.unpack_from('<II', data, 12)
gltf = json.loads(data[20:20 + json_len])
bin_off = 20 + json_len
bin_len, bin_type = struct.unpack_from('<II', data, bin_off)
binary = data[bin_off + 8:bin_off + 8 + bin_len]

SIZES = {'SCALAR': 1, 'VEC2': 2, 'VEC3': 3, 'VEC4': 4, 'MAT4': 16}
FORMATS = {5126: 'f', 5123: 'H', 5125: 'I', 5121: 'B'}
def accessor(index):
    a = gltf['accessors'][index]
    view = gltf['bufferViews'][a['bufferView']]
    n = SIZES[a['type']]
    fmt = FORMATS[a['componentType']]
    start = view.get('byteOffset', 0) + a.get('byteOffset', 0)
    flat = struct.unpack_from('<%d%s' % (a['count'] * n, fmt), binary, start)
    return [flat[i * n:(i + 1) * n] for i in range(a['count'])] if n > 1 else list(flat)

# --- skeleton ---
nodes = gltf['nodes']
names = [n.get('name') for n in nodes]
required = ['hips', 'spine', 'chest', 'neck', 'head'] + [
    b + s for b in ['shoulder', 'upper_arm', 'lower_arm', 'hand', 'fingers', 'upper_leg', 'lower_leg', 'foot', 'toes']
    for s in ['_l', '_r']]
for r in required:
    check(r in names, 'missing joint ' + r)
skin = gltf['skins'][0]
joints = skin['joints']
check(len(joints) >= 22, 'fewer than 22 joints')
parent = {}
for i, n in enumerate(nodes):
    check('matrix' not in n, 'node %s uses a matrix' % n.get('name'))
    for c in n.get('children', []):
        parent[c] = i
index = {names[j]: j for j in joints}
check(index['hips'] not in parent, 'hips is not a root')
for child, par in [('spine', 'hips'), ('chest', 'spine'), ('neck', 'chest'), ('head', 'neck'),
                   ('upper_arm_l', 'shoulder_l'), ('lower_arm_l', 'upper_arm_l'), ('hand_l', 'lower_arm_l'),
                   ('lower_leg_r', 'upper_leg_r'), ('foot_r', 'lower_leg_r'), ('toes_r', 'foot_r')]:
    check(parent.get(index[child]) == index[par], '%s is not a child of %s' % (child, par))

def quat_matrix(q):
    x, y, z, w = q
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w), 0],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w), 0],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y), 0],
            [0, 0, 0, 1]]
def trs(t, q):
    m = quat_matrix(q)
    for r in range(3):
        m[r][3] = t[r]
    return m
def mul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(4)) for c in range(4)] for r in range(4)]
def apply(m, p):
    return [sum(m[r][k] * (p[k] if k < 3 else 1.0) for k in range(4)) for r in range(3)]
def world_transforms(local_t, local_q):
    world = {}
    def visit(i, m):
        world[i] = mul(m, trs(local_t[i], local_q[i]))
        for c in nodes[i].get('children', []):
            visit(c, world[i])
    ident = [[1 if r == c else 0 for c in range(4)] for r in range(4)]
    visit(index['hips'], ident)
    return world

rest_t = {i: nodes[i].get('translation', [0, 0, 0]) for i in range(len(nodes))}
rest_q = {i: nodes[i].get('rotation', [0, 0, 0, 1]) for i in range(len(nodes))}
bind = world_transforms(rest_t, rest_q)
ibms = accessor(skin['inverseBindMatrices'])
for k, j in enumerate(joints):
    ibm = [[ibms[k][c * 4 + r] for c in range(4)] for r in range(4)]  # column-major
    prod = mul(bind[j], ibm)
    err = max(abs(prod[r][c] - (1 if r == c else 0)) for r in range(4) for c in range(4))
    check(err < 1e-5, 'inverse bind matrix of %s is off by %g' % (names[j], err))

# --- mesh and skin weights ---
prim = gltf['meshes'][0]['primitives'][0]
attrs = prim['attributes']
check(gltf['accessors'][attrs['JOINTS_0']]['componentType'] == 5123, 'JOINTS_0 is not unsigned short')
check(gltf['accessors'][attrs['WEIGHTS_0']]['componentType'] == 5126, 'WEIGHTS_0 is not float')
positions = accessor(attrs['POSITION'])
weights = accessor(attrs['WEIGHTS_0'])
joint_ids = accessor(attrs['JOINTS_0'])
bad_sum = sum(1 for w in weights if abs(sum(w) - 1.0) > 1e-5)
check(bad_sum == 0, '%d vertices with weights not summing to 1' % bad_sum)
check(all(j < len(joints) for js in joint_ids for j in js), 'joint index out of range')
blended = sum(1 for w in weights if sorted(w)[-2] > 0.05)
check(blended > len(weights) // 10, 'only %d vertices blend two joints (skinning too rigid)' % blended)
ys = [p[1] for p in positions]
check(abs(min(ys)) < 0.005, 'the feet do not stand on y = 0 (min y %.4f)' % min(ys))
check(1.75 <= max(ys) <= 1.85, 'height %.3f m is not about 1.8 m' % max(ys))
feet = [p for p in positions if p[1] < 0.05]
check(max(p[2] for p in feet) > 0.15 and min(p[2] for p in feet) > -0.1, 'the toes do not point to +Z')
face = [p for p in positions if 1.6 < p[1] < 1.72]
front = max(face, key=lambda p: p[2])
check(abs(front[0]) < 0.02 and front[2] > 0.1, 'the nose is not at the front of the head')
check(len(positions) > 1500, 'mesh too coarse: %d vertices' % len(positions))

# --- material and texture ---
material = gltf['materials'][0]['pbrMetallicRoughness']
check('baseColorTexture' in material, 'no baseColorTexture')
check(0.3 <= material.get('roughnessFactor', 1.0) <= 1.0, 'roughness not sensible')
image = gltf['images'][0]
view = gltf['bufferViews'][image['bufferView']]
png = binary[view.get('byteOffset', 0):view.get('byteOffset', 0) + view['byteLength']]
check(image.get('mimeType') == 'image/png' and png[:8] == b'\x89PNG\r\n\x1a\n', 'texture is not an embedded PNG')

# --- clips ---
anims = {a['name']: a for a in gltf['animations']}
check(sorted(anims) == ['idle', 'jump', 'run', 'walk', 'wave'], 'clip names are %s' % sorted(anims))
speeds = {'idle': 0, 'walk': 1.4, 'run': 3.5, 'jump': 0, 'wave': 0}
for name, a in anims.items():
    check(a.get('extras', {}).get('groundSpeed') == speeds[name], '%s groundSpeed is %s' % (name, a.get('extras')))
    check(all(s['interpolation'] == 'LINEAR' for s in a['samplers']), '%s is not LINEAR' % name)
    if name in ('idle', 'walk', 'run'):
        for s in a['samplers']:
            out = accessor(s['output'])
            check(out[0] == out[-1], '%s does not loop seamlessly (first key != last key)' % name)
wave_targets = {names[c['target']['node']] for c in anims['wave']['channels']}
check(wave_targets and all(n.endswith('_r') and ('arm' in n or 'hand' in n or 'shoulder' in n or 'fingers' in n) for n in wave_targets),
      'wave animates more than the right arm: %s' % sorted(wave_targets))

def poses(anim):
    """Yields (time, world transforms) at every key of a clip that keys every joint on one timeline."""
    times = accessor(anim['samplers'][0]['input'])
    tracks = {}
    for c in anim['channels']:
        tracks[(c['target']['node'], c['target']['path'])] = accessor(anim['samplers'][c['sampler']]['output'])
    for k, t in enumerate(times):
        lt = dict(rest_t)
        lq = dict(rest_q)
        for (node, p), out in tracks.items():
            (lt if p == 'translation' else lq)[node] = out[k]
        yield t, world_transforms(lt, lq)

HEEL = [0.0, -0.08, -0.06]
for name in ('walk', 'run'):
    speed = speeds[name]
    keys = list(poses(anims[name]))
    hips_y = [w[index['hips']][1][3] for _, w in keys]
    check(max(hips_y) - min(hips_y) > 0.01, '%s has no hips bob' % name)
    for side in ('_l', '_r'):
        planted_time = 0.0
        points = []
        for t, w in keys:
            toe = apply(w[index['toes' + side]], [0, 0, 0])
            heel = apply(w[index['foot' + side]], HEEL)
            points.append((t, toe, heel))
            check(toe[1] > 0.0295 - 1e-4 and heel[1] > -1e-3, '%s: foot%s below the ground at %.3f s' % (name, side, t))
        for (t0, toe0, heel0), (t1, toe1, heel1) in zip(points, points[1:]):
            for p0, p1, ground in ((toe0, toe1, 0.03), (heel0, heel1, 0.0)):
                if abs(p0[1] - ground) < 5e-4 and abs(p1[1] - ground) < 5e-4:
                    v = (p1[2] - p0[2]) / (t1 - t0)
                    check(abs(v + speed) < 0.01 * speed and abs(p1[0] - p0[0]) < 1e-4,
                          '%s: planted foot%s slides (%.3f m/s, want %.3f) at %.3f s' % (name, side, v, -speed, t0))
                    planted_time += t1 - t0
                    break
        duration = keys[-1][0]
        check(planted_time > 0.2 * duration, '%s: foot%s planted for only %.3f s' % (name, side, planted_time))
        print('%s foot%s: planted %.0f%% of the cycle at %.2f m/s backwards' % (name, side, 100 * planted_time / duration, speed))

if failures:
    print('FAIL: %s' % path)
    for f in failures:
        print('  ' + f)
    sys.exit(1)
print('ok: %d joints, %d vertices, clips %s' % (len(joints), len(positions), ', '.join(sorted(anims))))
PY
