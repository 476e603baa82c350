#!/usr/bin/env bash
# Installs the Debian packages the project builds and tests with. Idempotent: when everything is
# present it prints nothing and exits 0. Works as root (CI) or as a normal user through sudo.
# The list is what the README's two commands need on a minimal Debian 12 (debootstrap minbase);
# .ci/fresh-debian.sh checks that in a fresh root on every CI run.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libglfw3-dev libglm-dev libtinygltf-dev
  libegl-dev libgl-dev libopengl-dev libosmesa6-dev libegl-mesa0 libgl1-mesa-dri
  libstb-dev libdeflate-dev nlohmann-json3-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  glslang-tools xvfb xauth xdotool clang-format
  clang-14 libclang-rt-14-dev
  libassimp-dev assimp-testmodels
  libimgui-dev libmeshoptimizer-dev
  python3
)
# The glTF validator test needs npm; a machine that already has one (for example Node.js from
# another source) keeps it, since Debian's npm would conflict with it.
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

if ! command -v apt-get >/dev/null 2>&1; then
  echo "setup: apt-get not found; install these packages by hand: ${missing[*]}" >&2
  exit 1
fi

sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo_cmd=(sudo)
  else
    echo "setup: not root and sudo is missing; as root, run: apt-get install ${missing[*]}" >&2
    exit 1
  fi
fi

echo "setup: installing ${missing[*]}"
log=$(mktemp)
export DEBIAN_FRONTEND=noninteractive
if ! { "${sudo_cmd[@]}" apt-get update -qq && "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"; } >"$log" 2>&1; then
  tail -n 20 "$log" >&2
  echo "setup: apt-get failed to install: ${missing[*]} (full log: $log)" >&2
  exit 1
fi
rm -f "$log"
