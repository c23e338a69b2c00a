#!/usr/bin/env bash
# code_stamp.sh BINARY: the SHA-256 of a tool's code, i.e. of its binary without the version
# section (.sizetopo.version, fixed in size: lib/core/version.hpp) and the build id, the only bytes
# a rebuild of unchanged code at another commit changes.
set -euo pipefail
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
objcopy --remove-section=.sizetopo.version --remove-section=.note.gnu.build-id "$1" "$tmp"
sha256sum < "$tmp" | cut -d' ' -f1
