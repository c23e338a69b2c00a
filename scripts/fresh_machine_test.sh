#!/usr/bin/env bash
# The first run on a machine without the -dev packages, for real (issue 18, item 1). It CHANGES
# THE MACHINE, so it is not part of `make test`: as root, it removes libhdf5-dev libcgal-dev
# libeigen3-dev libcli11-dev, and for each of `make sample` and `make test` on a fresh clone of
# this repository it checks that
#   - a normal user (USER_NAME, default nobody) gets exit status != 0 and the exact line
#     "  apt-get install -y ..." naming the removed packages, and nothing is compiled;
#   - root gets the packages installed by the Makefile and the target finishes (sample: the report
#     exists; test: the last line says "0 failed").
# The packages are put back whatever happens (trap). Each removal lasts only until the root run's
# first step has reinstalled them (seconds), since other builds on the machine need them.
# Usage: sudo scripts/fresh_machine_test.sh [WORKDIR]     (default /tmp/sizetopo-fresh)
#   CXX="ccache g++" to reuse a compiler cache (the timing then is not a cold build's).
# Prints one "PASS ..." or "FAIL ..." line per check and the wall time of each root run; exits 1
# if any check failed.
set -uo pipefail
[ "$(id -u)" = 0 ] || { echo "fresh_machine_test.sh: must run as root (it removes and reinstalls packages)" >&2; exit 2; }
repo=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-/tmp/sizetopo-fresh}
user=${USER_NAME:-nobody}
pkgs="libhdf5-dev libcgal-dev libeigen3-dev libcli11-dev"
export DEBIAN_FRONTEND=noninteractive
fails=0
pass() { echo "PASS $*"; }
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
restore() { apt-get install -y -qq $pkgs >/dev/null 2>&1 || echo "fresh_machine_test.sh: could not reinstall $pkgs; run: apt-get install -y $pkgs" >&2; }
trap restore EXIT
names_all() { for p in $pkgs; do printf '%s\n' "$1" | grep -qw -- "$p" || return 1; done; }
remove() { apt-get remove -y -qq $pkgs >/dev/null 2>&1 || { echo "FAIL could not remove $pkgs" >&2; exit 1; }; }

rm -rf "$work" && mkdir -p "$work"
git clone -q "$repo" "$work/src" || { echo "FAIL git clone $repo" >&2; exit 1; }
# An uncommitted tree is tested as it is: copy the working files over the clone.
(cd "$repo" && git ls-files -z --cached --others --exclude-standard | tar --null -T - -cf -) | tar -xf - -C "$work/src"

for target in sample test; do
  remove
  # A normal user: stops at once with the exact apt-get line; nothing built.
  rm -rf "$work/user" && cp -a "$work/src" "$work/user" && chown -R "$user" "$work/user"
  out=$(cd "$work/user" && runuser -u "$user" -- env HOME="$work/user" make "$target" 2>&1); rc=$?
  line=$(printf '%s\n' "$out" | grep -E '^  apt-get install -y ' | head -1)
  if [ "$rc" -ne 0 ] && [ -n "$line" ] && [ ! -e "$work/user/build/obj" ] && names_all "$line"; then
    pass "normal user, make $target: exit $rc, '$line'"
  else
    fail "normal user, make $target: exit $rc; output: $(printf '%s' "$out" | tail -3 | tr '\n' '|')"
  fi
  # root: one command installs and goes on.
  rm -rf "$work/root" && cp -a "$work/src" "$work/root"
  start=$(date +%s)
  (cd "$work/root" && make "$target" ${CXX:+CXX="$CXX"}) > "$work/root-$target.log" 2>&1; rc=$?
  secs=$(( $(date +%s) - start ))
  case $target in
    sample) ok=$([ "$rc" = 0 ] && [ -s "$work/root/out/sample/report.md" ] && echo y) ;;
    test) ok=$([ "$rc" = 0 ] && tail -1 "$work/root-$target.log" | grep -q ' 0 failed' && echo y) ;;
  esac
  if [ "$ok" = y ]; then pass "root, make $target: exit 0 in $secs s ($(tail -1 "$work/root-$target.log"))"
  else fail "root, make $target: exit $rc in $secs s; log $work/root-$target.log"; fi
done
echo "load at the end: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
[ "$fails" = 0 ]
