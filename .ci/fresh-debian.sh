#!/usr/bin/env bash
# The fresh-machine check: the README's two commands (Play, then Test), exactly as the README gives
# them, in a new Debian 12 root (debootstrap --variant=minbase bookworm) with no package added by
# hand, a clone of this repository and a copy of ../shared inside it. It fails when either command
# fails, when play leaves no pictures, or when any test is skipped there.
#
# Only the bootstrapped base is cached, as a tarball in WALKER_ROOT_CACHE (default
# /var/cache/walker-ci, outside the clone). Package install, build and tests run anew every time.
# Needs root, debootstrap, chroot and bind mounts; when one is missing it fails and says which.
# The clone is of the committed HEAD: uncommitted changes are not part of the check.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
suite=bookworm
mirror=${WALKER_DEBIAN_MIRROR:-http://deb.debian.org/debian}
cache=${WALKER_ROOT_CACHE:-/var/cache/walker-ci}
tarball="$cache/debian-$suite-minbase-$(uname -m).tar"

say() { echo "fresh-debian: $*"; }
fail() {
  echo "fresh-debian: FAILED: $*" >&2
  exit 1
}

# --- What the check needs on the host ----------------------------------------------------------
missing=()
[[ $(id -u) -eq 0 ]] || missing+=("root privileges (run it as root)")
for tool in debootstrap chroot mount umount findmnt tar git; do
  command -v "$tool" >/dev/null 2>&1 || missing+=("$tool")
done
((${#missing[@]} == 0)) || fail "cannot build a fresh root; missing: ${missing[*]}"
shared=$(cd "$repo/../shared" 2>/dev/null && pwd) || fail "../shared is not beside the clone ($repo)"

# The two commands, read from the README so that the check follows it.
readme_command() { # HEADING: the first line of the first code block under "## HEADING"
  awk -v heading="## $1" '
    $0 == heading { in_section = 1; next }
    in_section && /^## / { exit }
    in_section && /^```/ { if (in_block) exit; in_block = 1; next }
    in_block && NF { print; exit }' "$repo/README.md"
}
play_command=$(readme_command Play)
test_command=$(readme_command Test)
[[ -n "$play_command" ]] || fail "README.md has no command in a code block under '## Play'"
[[ -n "$test_command" ]] || fail "README.md has no command in a code block under '## Test'"

if [[ -n "$(git -C "$repo" status --porcelain 2>/dev/null)" ]]; then
  say "note: the working tree has uncommitted changes; the check uses the committed HEAD"
fi

# --- The cached base ----------------------------------------------------------------------------
mkdir -p "$cache"
if [[ ! -s "$tarball" ]]; then
  say "bootstrapping Debian $suite (minbase) into the cache; later runs reuse it"
  staging=$(mktemp -d "$cache/bootstrap.XXXXXX")
  if ! debootstrap --variant=minbase "$suite" "$staging/root" "$mirror" >"$staging/log" 2>&1; then
    tail -n 30 "$staging/log" >&2
    rm -rf "$staging"
    fail "debootstrap --variant=minbase $suite failed (mirror $mirror)"
  fi
  tar -C "$staging/root" --numeric-owner -cf "$staging/base.tar" .
  mv "$staging/base.tar" "$tarball" # a rename, so a run cut short never leaves half a tarball
  rm -rf "$staging"
fi

# --- A new root for this run, always cleaned up -------------------------------------------------
work=$(mktemp -d /var/tmp/walker-fresh.XXXXXX)
root="$work/root"
logs="$work/logs"
mkdir -p "$root" "$logs"

mounts_under_root() { findmnt -rn -o TARGET | awk -v root="$root" 'index($0, root) == 1' | sort -r; }
cleanup() {
  local rc=$?
  local target
  for target in $(mounts_under_root); do
    umount "$target" 2>/dev/null || umount -l "$target" || true
  done
  if [[ -n "$(mounts_under_root)" ]]; then
    echo "fresh-debian: mounts remain under $root; it is left in place, not deleted" >&2
    rc=1
  elif [[ -n "${WALKER_KEEP_ROOT:-}" ]]; then
    say "kept $work (WALKER_KEEP_ROOT is set)"
  else
    rm -rf "$work"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

tar -C "$root" --numeric-owner -xpf "$tarball"

# Bind mounts: the kernel's views, and the host's /dev (rslave, so nothing propagates back).
mount -t proc proc "$root/proc" || fail "cannot mount /proc in the root (mount does not work here)"
mount -t sysfs sysfs "$root/sys" || fail "cannot mount /sys in the root"
mount --rbind /dev "$root/dev" || fail "cannot bind-mount /dev into the root (bind mounts do not work here)"
mount --make-rslave "$root/dev"
chroot "$root" /bin/true || fail "chroot into the new root does not work"

# What any installed Debian 12 on this network has: name resolution, the network's own CA
# certificates (where TLS is inspected on the way out, the ca-certificates package adds them to the
# bundle when it installs) and the release's updates and security.
cp -L /etc/resolv.conf "$root/etc/resolv.conf"
if compgen -G "/usr/local/share/ca-certificates/*" >/dev/null; then
  mkdir -p "$root/usr/local/share/ca-certificates"
  cp -L /usr/local/share/ca-certificates/* "$root/usr/local/share/ca-certificates/"
fi
cat >"$root/etc/apt/sources.list" <<EOF
deb $mirror $suite main
deb $mirror $suite-updates main
deb http://deb.debian.org/debian-security $suite-security main
EOF

# The project as a user has it: a clone, with ../shared beside it.
mkdir -p "$root/work"
git clone -q --no-hardlinks "$repo" "$root/work/walker"
cp -a "$shared" "$root/work/shared"
say "root ready in $root; clone at $(git -C "$root/work/walker" rev-parse --short HEAD)"

# The network's settings pass through too (proxies, and where TLS clients find their CAs); nothing
# else of the host's environment does, and there is no DISPLAY or WAYLAND_DISPLAY.
network_env=()
for name in http_proxy https_proxy no_proxy HTTP_PROXY HTTPS_PROXY NO_PROXY \
  NODE_EXTRA_CA_CERTS SSL_CERT_FILE SSL_CERT_DIR REQUESTS_CA_BUNDLE; do
  [[ -n "${!name:-}" ]] && network_env+=("$name=${!name}")
done

in_root() { # COMMAND LOG: runs a README command in the clone, with a clean environment and no display
  chroot "$root" /usr/bin/env -i HOME=/root TERM=dumb LANG=C.UTF-8 CI="${CI:-}" "${network_env[@]}" \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    /bin/bash -c "cd /work/walker && $1" >"$2" 2>&1
}

run_step() { # NAME COMMAND
  local started=$SECONDS
  say "running '$2' in the fresh root"
  if ! in_root "$2" "$logs/$1.log"; then
    tail -n 60 "$logs/$1.log" >&2
    fail "'$2' failed in a fresh Debian $suite root (after $((SECONDS - started)) s)"
  fi
  say "'$2' passed in $((SECONDS - started)) s"
}

run_step play "$play_command"
cat "$logs/play.log"
pictures=$(grep -c '^wrote .*\.png$' "$logs/play.log" || true)
((pictures > 0)) || fail "'$play_command' wrote no pictures"
for picture in $(sed -n 's/^wrote //p' "$logs/play.log"); do
  [[ "$(head -c 8 "$root$picture" | od -An -tx1 | tr -d ' \n')" == 89504e470d0a1a0a ]] ||
    fail "'$play_command' said it wrote $picture, but that is not a PNG"
done

run_step test "$test_command"
tail -n 15 "$logs/test.log"

# No test may be skipped on a fresh machine (see .ci/skipped-tests.sh for what counts).
test_log="$root/work/walker/build/Testing/Temporary/LastTest.log"
if ! skipped=$(bash "$repo/.ci/skipped-tests.sh" "$logs/test.log" "$test_log"); then
  [[ -n "$skipped" ]] || fail "could not read the test run's logs"
  printf '%s\n' "$skipped" >&2
  fail "$(wc -l <<<"$skipped") tests were skipped in the fresh root; every test must run on a fresh machine"
fi
total=$(grep -oE 'tests passed, [0-9]+ tests failed out of [0-9]+' "$logs/test.log" | grep -oE '[0-9]+$' || true)
say "passed: play wrote $pictures pictures, and all ${total:-?} tests ran and passed, none skipped"
