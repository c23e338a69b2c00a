#!/usr/bin/env bash
# Writes stdin to FILE only when the content differs, so Make re-runs exactly what depends on it.
# An unchanged FILE is dated to the epoch: its outputs are never older than options that did not
# change, even in a fresh clone, where git dates every file by its checkout (a committed packing.h5
# checked out before its deposit.args would otherwise be re-made).
set -euo pipefail
file=$1
mkdir -p "$(dirname "$file")"
tmp=$(mktemp "$file.XXXXXX")
cat > "$tmp"
if [ -f "$file" ] && cmp -s "$tmp" "$file"; then rm -f "$tmp"; touch -d @0 "$file"; else mv "$tmp" "$file"; fi
