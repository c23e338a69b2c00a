# --distribution table:FILE through deposit and granocentric-mc: the record in /parameters and the
# provenance, r_p0 from the table, resume without the file, and the errors (docs/size-distributions.md).
source "$(dirname "$0")/common.bash"
T=$ROOT/data/sample/powder_volume.csv
sha=$(sha256sum "$T" | cut -d' ' -f1)
opts="--n 60 --ad 12 --footprint 12 --feed-fraction 0.4 --insertion-gap 2 --gravity 1000 --check-every 500 --max-steps 40000 --bulk-margin 0.5 --threads 1 --seed 3 --quiet"
check "deposit --distribution table:FILE" $BIN/deposit --distribution table:$T $opts -o full.h5
check "/parameters: distribution table, the table's SHA-256" bash -c "h5dump -a /parameters/distribution full.h5 | grep -q '\"table\"' && h5dump -a /parameters/size_table_sha256 full.h5 | grep -q $sha"
check "/parameters: r0 is the table's number-mean radius" bash -c "r0=\$(h5dump -a /parameters/r0 full.h5 | grep -o '(0): [0-9.e+-]*' | cut -d' ' -f2); t=\$(h5dump -a /parameters/size_table_r0 full.h5 | grep -o '(0): [0-9.e+-]*' | cut -d' ' -f2); test \"\$r0\" = \"\$t\""
check "/parameters: the classes (size_parameters, 22 of them)" bash -c "h5dump -a /parameters/size_parameters full.h5 | sed -n '/DATA {/,\$p' | grep -o ';' | wc -l | grep -qx 21"
check "provenance: the table is an input with its SHA-256" bash -c "h5dump -g /parameters/provenance full.h5 | grep -A12 'input.0.sha256' | grep -q $sha"
check "resume from a checkpoint gives the same bits, without the file" bash -c "
  cp $T t.csv && $BIN/deposit --distribution table:t.csv $opts -o part.h5 --stop-after-step 15000 2>/dev/null; rm t.csv
  $BIN/deposit --resume part.h5.ckpt.h5 -o part.h5 --quiet && cmp <($BIN/convert full.h5 --to csv -o - | grep -v '^#') <($BIN/convert part.h5 --to csv -o - | grep -v '^#')"
check "granocentric-mc --distribution table:FILE records the table" bash -c "$BIN/granocentric-mc --preset ad12 --distribution table:$T --cells 20000 --seed 1 --quiet --summary s.csv && grep -q 'input.0.sha256=$sha' s.csv && grep -q 'param.distribution=table' s.csv"
expect_fail "--r0 that is not the table's: exit 2" 2 "differs from the size table" $BIN/deposit --distribution table:$T $opts --r0 1e-5 -o x.h5
expect_fail "--sigma with a table: exit 2" 2 "own sigma" $BIN/deposit --distribution table:$T --sigma 0.3 $opts -o x.h5
printf 'diameter_um,volume_percent\n2,0\n3,10\n2.5,5\n' > bad.csv
expect_fail "bad table: exit 3 naming the file and the columns" 3 "bad.csv.*diameter_um.*increase" $BIN/deposit --distribution table:bad.csv $opts -o x.h5
expect_fail "missing table: exit 4" 4 "nope.csv" $BIN/granocentric-mc --distribution table:nope.csv --cells 10
