# convert and the shared I/O layer end to end: round trips, pipes, h5dump, XDMF, bad input, signals.
source "$(dirname "$0")/common.bash"

# A packing with awkward numbers (non-terminating binary fractions) in metres.
cat > p.xyzr <<'X'
# Lx=1e-4 Ly=1e-4 Lz=3e-4
1.0000000000000001e-05 2.3333333333333333e-05 1.1e-05 1.0e-05
5.123456789012345e-05 5e-05 3.3e-05 1.2e-05
9.9e-05 1e-06 4.0000000000000003e-05 7e-06
X
check "import xyzr" $BIN/convert p.xyzr -o p.h5
check "h5dump reads our packing" h5dump -d /particles/all/radius p.h5
check "h5md version attribute present" bash -c "h5dump -a /h5md/version p.h5 | grep -q '1, 1'"
check "xdmf sidecar is well-formed XML" xmllint --noout p.xmf
check "xdmf names existing datasets with right shapes" bash -c '
  grep -o "p.h5:[^<]*" p.xmf | cut -d: -f2 | while read ds; do h5ls "p.h5$ds" >/dev/null || exit 1; done &&
  grep -q "Dimensions=\"3 3\"" p.xmf && h5ls p.h5/particles/all/position | grep -q "{3, 3}"'

values() { $BIN/convert "$1" --to csv -o - | grep -v '^#'; }
for fmt in lammps-dump extxyz csv xyzr; do
  $BIN/convert p.h5 --to $fmt -o p.$fmt 2>/dev/null
  $BIN/convert p.$fmt --from $fmt -o back.$fmt.h5 2>/dev/null
  check "bit-exact round trip through $fmt" diff <(values p.h5) <(values back.$fmt.h5)
done
check "bit-exact round trip through pipes" diff <(values p.h5) <(cat p.h5 | $BIN/convert - -o - | $BIN/convert - --to csv -o - | grep -v '^#')
check "round trip in micrometres" bash -c "$BIN/convert p.h5 --to xyzr --length-unit um -o um.xyzr && $BIN/convert um.xyzr --length-unit um -o um.h5 && h5dump -d /particles/all/radius um.h5 | grep -q '1e-05\|1.0e-05'"

cat > d.dump <<'X'
ITEM: TIMESTEP
100
ITEM: NUMBER OF ATOMS
2
ITEM: BOX BOUNDS pp pp fm
-5 5
-5 5
0 20
ITEM: ATOMS id type x y z radius
7 1 -4 0 1 1
9 1 4.5 0 1 0.5
X
check "lammps dump: box offset removed, ids kept, periodicity from header" bash -c "
  $BIN/convert d.dump --length-unit um -o d.h5 && $BIN/convert d.h5 --to csv -o - | grep -v '^#' > d.csv &&
  grep -q '^7,1e-06,5e-06,1e-06,1e-06' d.csv && grep -q '^9,9.5e-06,' d.csv &&
  h5dump -a /particles/all/box/boundary d.h5 | grep -q '\"periodic\", \"periodic\", \"none\"'"
check "provenance records tool, version, command line and input hash" bash -c "
  h5dump -g /parameters/provenance d.h5 | grep -q 'convert' && h5dump -g /parameters/provenance d.h5 | grep -q \"\$(sha256sum d.dump | cut -c1-64)\""

# Bad input: one line naming file and problem, the documented code, no output left behind.
printf 'x y z r\n' > bad_header.xyzr
printf '# Lx=1 Ly=1 Lz=1\n0.5 0.5 0.5 nan\n' > nan_r.xyzr
printf '# Lx=1 Ly=1 Lz=1\n0.5 0.5 0.5 -0.1\n' > neg_r.xyzr
printf '# Lx=1 Ly=1 Lz=1\n0.5 0.5 0.5 0\n' > zero_r.xyzr
printf '# Lx=1 Ly=1 Lz=1\nnan 0.5 0.5 0.1\n' > nan_x.xyzr
printf '# Lx=1 Ly=1 Lz=1\n' > empty.xyzr
printf '0.5 0.5 0.5 0.1\n' > nobox.xyzr
printf 'x,y,z\n1,2,3\n' > nocol.csv
printf 'x,y,z,r\n1,2,3,abc\n' > nonnum.csv
printf 'x,y,z,r\n1,2,3,0.1\n1,2,3\n' > ragged.csv
echo "not hdf5" > fake.h5
expect_fail "missing file" 4 "nosuch.h5: no such file" $BIN/convert nosuch.h5 -o out.h5
expect_fail "not HDF5" 3 "fake.h5: not an HDF5 file" $BIN/convert fake.h5 -o out.h5
expect_fail "NaN radius" 3 "nan_r.xyzr.*NaN radius" $BIN/convert nan_r.xyzr -o out.h5
expect_fail "negative radius" 3 "neg_r.xyzr.*non-positive radius" $BIN/convert neg_r.xyzr -o out.h5
expect_fail "zero radius" 3 "zero_r.xyzr.*non-positive radius" $BIN/convert zero_r.xyzr -o out.h5
expect_fail "NaN position" 3 "nan_x.xyzr.*not finite" $BIN/convert nan_x.xyzr -o out.h5
expect_fail "empty packing" 3 "empty.xyzr: no particles" $BIN/convert empty.xyzr -o out.h5
expect_fail "text without a box" 3 "nobox.xyzr: no box" $BIN/convert nobox.xyzr -o out.h5
expect_fail "malformed xyzr line" 3 "bad_header.xyzr: line 1" $BIN/convert bad_header.xyzr -o out.h5
expect_fail "CSV missing column" 3 "nocol.csv: missing column 'r'" $BIN/convert nocol.csv -o out.h5
expect_fail "CSV non-numeric field" 3 "nonnum.csv: line 2, column 'r': 'abc' is not a number" $BIN/convert nonnum.csv -o out.h5
expect_fail "CSV ragged row" 3 "ragged.csv: line 3: 3 fields, header has 4" $BIN/convert ragged.csv -o out.h5
expect_fail "unwritable output directory" 4 "no/such/dir/out.h5: output directory 'no/such/dir' does not exist" $BIN/convert p.h5 -o no/such/dir/out.h5
mkdir -p ro && chmod 555 ro
if [ "$(id -u)" != 0 ]; then expect_fail "read-only output directory" 4 "not writable" $BIN/convert p.h5 -o ro/out.h5; fi
expect_fail "usage error exits 2" 2 "convert: " $BIN/convert p.h5 --to nonsense -o x.h5
check "no partial output after failures" bash -c '! ls out.h5 x.h5 *.tmp.* 2>/dev/null | grep -q .'

# A write interrupted by SIGTERM leaves neither the target nor the temporary.
SIZETOPO_TEST_WRITE_DELAY_MS=3000 $BIN/convert p.h5 -o sig.h5 2>/dev/null & pid=$!
for i in $(seq 50); do ls sig.h5.tmp.* >/dev/null 2>&1 && break; sleep 0.1; done
kill -TERM $pid; wait $pid; rc=$?
check "SIGTERM during write exits 5" test "$rc" = 5
check "SIGTERM leaves no output and no temporary" bash -c '! ls sig.h5 sig.h5.tmp.* 2>/dev/null | grep -q .'
check "--help shows examples and exit codes" bash -c "$BIN/convert --help | grep -q 'Exit codes' && $BIN/convert --help | grep -q 'Examples'"
check "--version" bash -c "$BIN/convert --version | grep -q sizetopo"
printf 'output = "cfg.h5"\nlength-unit = "um"\n' > opts.toml
grep -v '^# length_unit=' p.xyzr > plain.xyzr   # p.xyzr records its unit (m) since it was rewritten by convert
check "--config reads options from a TOML file" bash -c "$BIN/convert plain.xyzr --config opts.toml && h5dump -a /parameters/import_units_per_metre cfg.h5 | grep -Eq '1e\+06|1000000'"
check "-o /dev/null writes to the device, never replaces it" bash -c "$BIN/convert p.h5 -o /dev/null && test -c /dev/null"

# --contact-precision single: the contacts' quantities as float32, positions and radii untouched.
stored=$ROOT/data/sample/deposits/gaussian_sigma0.1_ad12_seed1.h5
check "--contact-precision single stores the contacts as float32" bash -c "$BIN/convert $stored --contact-precision single -o single.h5 &&
  h5ls -v single.h5/connectivity/normal_force | grep -q 'native float' && h5ls -v single.h5/particles/all/position | grep -q 'native double' &&
  [ \$(stat -c %s single.h5) -lt \$(stat -c %s $stored) ]"
check "--contact-precision single keeps positions and radii bit for bit" bash -c "h5diff $stored single.h5 /particles/all/position && h5diff $stored single.h5 /particles/all/radius && h5diff $stored single.h5 /connectivity/contacts"
check "--contact-precision single rounds each force to within 6e-8" bash -c "h5diff -p 6e-8 $stored single.h5 /connectivity/normal_force && { h5diff -p 1e-12 $stored single.h5 /connectivity/normal_force > /dev/null; [ \$? = 1 ]; }"
check "--contact-precision: an unknown name is a usage error" bash -c "$BIN/convert $stored --contact-precision half -o bad.h5 2> err; [ \$? = 2 ] && grep -q -- '--contact-precision: half not in' err && [ ! -e bad.h5 ]"
