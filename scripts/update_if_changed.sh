#!/usr/bin/env bash
# update_if_changed.sh [--keep-date] FILE: writes stdin to FILE only when the content differs, so
# Make re-runs exactly what depends on it.
# By default an unchanged FILE is dated to the epoch: its outputs are never older than options
# that did not change, even in a fresh clone, where git dates every file by its checkout (a
# committed packing.h5 checked out before its deposit.args would otherwise be re-made).
# --keep-date leaves an unchanged FILE's date alone, for files that are never committed (code
# stamps, input lists, the group stages' options): a change whose dependents were not all re-made
# (an interrupted make, or a stamp rewritten by one study's make and not yet seen by another's)
# then stays newer than them, instead of being forgotten at the next rewrite.
set -euo pipefail
keep_date=
if [ "${1:-}" = --keep-date ]; then keep_date=1; shift; fi
file=$1
mkdir -p "$(dirname "$file")"
tmp=$(mktemp "$file.XXXXXX")
cat > "$tmp"
if [ -f "$file" ] && cmp -s "$tmp" "$file"; then
  rm -f "$tmp"
  [ -n "$keep_date" ] || touch -d @0 "$file"
else
  chmod 644 "$tmp"
  mv "$tmp" "$file"
fi
