#!/usr/bin/env bash
# Copies a study's report, its tables and its PNG figures into a documentation folder (the report's
# image links are relative, so they stay valid), and lists there the runs the study still lacks.
# Usage: publish_report.sh ROOT DEST [RUN_DIR_NOT_FINISHED ...]
set -euo pipefail
root=$1 dest=$2
shift 2
mkdir -p "$dest"
shopt -s nullglob
rm -f "$dest"/*.png
# The figures are there only where gnuplot (and POV-Ray for Fig. 1a) are installed.
cp "$root"/compare/report.md "$root"/compare/claims.csv "$root"/compare/agreement.csv "$root"/compare/*.png "$dest"/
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
