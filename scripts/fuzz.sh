#!/usr/bin/env bash
# Runs each libFuzzer harness NAME (build-fuzz/fuzz_NAME) for FUZZ_SECONDS from a seed corpus of
# real files made by the tools in $BIN, and prints one line per harness: executions, corpus size
# and findings (crash-*, leak-*, timeout-*, oom-* files kept in build-fuzz/findings/NAME/).
set -u
BIN=$(cd "${BIN:?}" && pwd) FUZZ_BUILD=${FUZZ_BUILD:-build-fuzz} FUZZ_SECONDS=${FUZZ_SECONDS:-120}
root=$(cd "$(dirname "$0")/.." && pwd)
seeds=$FUZZ_BUILD/seeds
mkdir -p "$seeds"
# Seed files: the lattice and a small deposit through the chain, and the text formats.
(
  cd "$seeds" || exit 1
  "$BIN/convert" "$root/data/sample/fcc_lattice.xyzr" -o fcc.h5 2> /dev/null
  "$BIN/tessellate" fcc.h5 -o fcc_tess.h5 --top-clip 8.485281374238571e-05 2> /dev/null
  "$BIN/localstats" fcc.h5 fcc_tess.h5 -o fcc_local.h5 --margin 0 --profiles fcc_profiles.csv 2> /dev/null
  "$BIN/deposit" --n 40 --footprint 6 --ad 2.4 --r0 2e-6 --feed-fraction 0.4 --insertion-gap 2 --gravity 1000 \
    --max-steps 20000 --bulk-margin 0 -q -o dep.h5 2> /dev/null
  for f in csv xyzr dump xyz; do "$BIN/convert" fcc.h5 --length-unit um -o "fcc_um.$f" 2> /dev/null; done
) || { echo "fuzz: cannot make the seed files"; exit 1; }
declare -A corpus_of=([packing]="fcc.h5 dep.h5" [tess]="fcc_tess.h5" [local]="fcc_local.h5" [csv]="fcc_profiles.csv fcc_um.csv fcc_um.xyzr fcc_um.dump fcc_um.xyz")
status=0
for name in "$@"; do
  corpus=$FUZZ_BUILD/corpus/$name findings=$FUZZ_BUILD/findings/$name
  rm -rf "$findings"; mkdir -p "$corpus" "$findings"
  for s in ${corpus_of[$name]:-}; do
    if [ "$name" = csv ]; then
      # The first byte picks the text reader (0 xyzr, 1 csv, 2 dump, 3 extxyz; 4: with --box).
      case $s in *.xyzr) b='\x00';; *.dump) b='\x02';; *.xyz) b='\x03';; *) b='\x01';; esac
      { printf "$b"; cat "$seeds/$s"; } > "$corpus/seed_$s"
    else
      cp "$seeds/$s" "$corpus/seed_$s"
    fi
  done
  # Past findings (fixed) stay in the corpus: fuzz/regressions/NAME_*.
  for r in "$root"/fuzz/regressions/"${name}"_*; do [ -f "$r" ] && cp "$r" "$corpus/"; done
  log=$FUZZ_BUILD/fuzz_$name.log
  # Leak reports are off for the HDF5 readers: every one seen came from inside libhdf5 on a corrupt
  # image (its error paths; the stack ends in libhdf5's malloc), not from sizetopo's handles.
  leaks=1; [ "$name" = csv ] || leaks=0
  ASAN_OPTIONS=detect_leaks=$leaks "$FUZZ_BUILD/fuzz_$name" "$corpus" -max_total_time="$FUZZ_SECONDS" -timeout=10 -rss_limit_mb=2048 -detect_leaks=$leaks \
    -artifact_prefix="$findings/" -print_final_stats=1 > "$log" 2>&1
  rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  n_findings=$(find "$findings" -type f | wc -l)
  printf 'fuzz %-8s %10s executions in %ss, corpus %4d files, %d finding(s)%s\n' "$name" "${runs:-?}" "$FUZZ_SECONDS" \
    "$(find "$corpus" -type f | wc -l)" "$n_findings" "$([ "$n_findings" -gt 0 ] && echo " in $findings (log $log)")"
  [ "$rc" -ne 0 ] || [ "$n_findings" -gt 0 ] && status=1
done
exit $status
