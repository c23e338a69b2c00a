#!/usr/bin/env bash
# Writes stdin to FILE only when the content differs, so Make re-runs exactly what depends on it.
set -euo pipefail
file=$1
mkdir -p "$(dirname "$file")"
tmp=$(mktemp "$file.XXXXXX")
cat > "$tmp"
if [ -f "$file" ] && cmp -s "$tmp" "$file"; then rm -f "$tmp"; else mv "$tmp" "$file"; fi
