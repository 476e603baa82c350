#!/usr/bin/env bash
# The installed tree is usable on its own: `cmake --install` puts walker, contentc, the compiled
# default content, the module libraries, their headers and a package config under a prefix; an
# outside project (consumer/) then configures against it with find_package(walker), builds, loads
# the installed hero and poses it; the installed contentc reads the hero and the installed walker
# finds its content without the build tree.
#   check_install.sh BUILD_DIR SOURCE_DIR WORK_DIR CXX_COMPILER [CXX_FLAGS]
set -euo pipefail
build=$1 src=$2 work=$3 compiler=$4 flags=${5:-}
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log" 2>&1 ||
  { cat "$work/install.log"; echo "FAIL: cmake --install failed"; exit 1; }

for file in bin/walker bin/contentc share/walker/content/hero.model \
            lib/cmake/walker/walkerConfig.cmake include/engine/animation/animated_model.h; do
  [[ -e $prefix/$file ]] || { echo "FAIL: the install has no $file"; exit 1; }
done
for module in core content animation input graphics app; do
  [[ -e $prefix/lib/libwalker_$module.a ]] || { echo "FAIL: no libwalker_$module.a"; exit 1; }
done
# Tests and the offline pipeline's sources stay out of the installed headers.
if [[ -e $prefix/include/tools || -e $prefix/include/game ]]; then
  echo "FAIL: tool or game headers were installed"; exit 1
fi

cmake -S "$src/tests/install/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$compiler" -DCMAKE_CXX_FLAGS="$flags" \
      -DCMAKE_EXE_LINKER_FLAGS="$flags" >"$work/consumer.log" 2>&1 &&
  cmake --build "$work/consumer" >>"$work/consumer.log" 2>&1 ||
  { cat "$work/consumer.log"; echo "FAIL: the outside project did not build"; exit 1; }
# Linking walker::animation must not pull in GL or a window.
if grep -E -q 'libEGL|libglfw|libGL' "$work/consumer/CMakeFiles/pose_model.dir/link.txt"; then
  echo "FAIL: walker::animation links GL:"; cat "$work/consumer/CMakeFiles/pose_model.dir/link.txt"
  exit 1
fi
report=$("$work/consumer/pose_model" "$prefix/share/walker/content" hero)
echo "$report"
[[ $report =~ ^bones\ [0-9]+\ clip\ .+\ moved\ [0-9.]+$ ]] || { echo "FAIL: unexpected report"; exit 1; }

"$prefix/bin/contentc" dump "$prefix/share/walker/content/hero.model" >"$work/dump.txt"
grep -q 'bones' "$work/dump.txt" || { echo "FAIL: the installed contentc did not dump the hero"; exit 1; }

(cd "$work" && "$prefix/bin/walker" --headless --frames 2 --size 64x64 --screenshot "$work/walker.png" >/dev/null)
[[ -s $work/walker.png ]] || { echo "FAIL: the installed walker wrote no screenshot"; exit 1; }
# The installed walker reads the content installed beside it, not the build's: a copy whose hero is
# broken must fail naming that file.
other=$work/other
mkdir -p "$other/bin" "$other/share/walker/content"
cp "$prefix/bin/walker" "$other/bin/"
echo "not a model" >"$other/share/walker/content/hero.model"
if message=$(cd "$work" && "$other/bin/walker" --headless --frames 2 2>&1); then
  echo "FAIL: walker ran with a broken installed hero"; exit 1
fi
[[ $message == *"$other/share/walker/content/hero.model"* ]] ||
  { echo "FAIL: walker did not read the installed content: $message"; exit 1; }
echo "installed tree builds an outside project and runs on its own"
