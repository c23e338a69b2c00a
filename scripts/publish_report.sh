#!/usr/bin/env bash
# Copies a study's report, its tables and its PNG figures into a documentation folder (the report's
# image links are relative, so they stay valid), and lists there the runs the study still lacks.
# Usage: publish_report.sh ROOT DEST [RUN_DIR_NOT_FINISHED ...]
set -euo pipefail
root=$1 dest=$2
shift 2
mkdir -p "$dest"
shopt -s nullglob
# The figures are there only where gnuplot (and POV-Ray for Fig. 1a) are installed. A figure whose
# pixels are those of the published one is not replaced: only its embedded provenance (times)
# would differ, and every copy would add its bytes to the repository's history.
same_pixels() {
  command -v python3 > /dev/null && python3 - "$1" "$2" << 'PY'
import struct, sys
def pixels(path):
    data, i, out = open(path, "rb").read(), 8, b""
    while i < len(data):
        n, = struct.unpack(">I", data[i:i + 4])
        if data[i + 4:i + 8] == b"IDAT": out += data[i + 8:i + 8 + n]
        i += 12 + n
    return out
sys.exit(0 if pixels(sys.argv[1]) == pixels(sys.argv[2]) else 1)
PY
}
# The published copies are palette-quantised where pngquant is installed (scripts/deps.sh, group
# sample): at 80-95 % quality the figures look the same at a quarter of the bytes (a 396 kB
# Fig. 7 becomes 105 kB), and each regenerated report adds that much less to the history.
shrink() {
  command -v pngquant > /dev/null && pngquant --quality 80-95 --speed 3 --force -o "$2" -- "$1" 2> /dev/null || cp "$1" "$2"
}
for old in "$dest"/*.png; do [ -e "$root/compare/$(basename "$old")" ] || rm -f "$old"; done
for png in "$root"/compare/*.png; do
  published=$dest/$(basename "$png")
  candidate=$dest/.$(basename "$png").tmp
  shrink "$png" "$candidate"
  if [ -e "$published" ] && same_pixels "$candidate" "$published"; then rm -f "$candidate"; else mv -f "$candidate" "$published"; fi
done
cp "$root"/compare/report.md "$root"/compare/claims.csv "$root"/compare/agreement.csv "$dest"/
# The SVGs (up to megabytes each: the CDFs draw every particle) stay in ROOT/compare/.
sed -i "s|, SVG beside it)|, SVG in $root/compare/ after a run)|" "$dest"/report.md
cp "$root"/fit/params.csv "$dest"/
[ ! -f "$root"/fit/laws.csv ] || cp "$root"/fit/laws.csv "$dest"/
if [ $# -gt 0 ]; then
  printf '%s\n' "$@" > "$dest"/remaining.txt
  echo "$dest: report over the finished runs; $# runs remain ($dest/remaining.txt)"
else
  rm -f "$dest"/remaining.txt
  echo "$dest: report over the whole study"
fi
