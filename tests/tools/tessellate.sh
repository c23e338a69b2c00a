# tessellate end to end: the FCC sample (exact cells), pipes, CSVs, XDMF, both methods, bad input.
source "$(dirname "$0")/common.bash"

$BIN/convert "$ROOT/data/sample/fcc_lattice.xyzr" -o fcc.h5 2>/dev/null
H=$(grep -o 'Lz=[^ ]*' "$ROOT/data/sample/fcc_lattice.xyzr" | cut -d= -f2)
check "tessellate the FCC sample" $BIN/tessellate fcc.h5 -o tess.h5 --top-clip "$H" --cells-csv cells.csv --faces-csv faces.csv
# FCC of touching spheres r = 10 um: cubic edge a = 2 sqrt(2) r, cell volume a^3/4, 12 faces.
check "FCC cells are a^3/4 with 12 neighbours each (all 108, clipped floor and top included)" awk -F, '
  /^#/ || /^id/ {next} { n++; v = 2 * sqrt(2) * 1e-5; e = $2 / (v^3 / 4) - 1; if (e < -1e-11 || e > 1e-11) bad++ }
  END { exit !(n == 108 && bad == 0) }' cells.csv
# Next to a clip plane the layer below is missing: the cell is the upper half of the rhombic
# dodecahedron on a square prism of height a/4 (still a^3/4), with 8 neighbours whose 4 in-plane
# faces grow to 3/2 of sqrt(2)/8 a^2 (half a rhombus plus an a/sqrt(2) x a/4 rectangle).
check "FCC faces are sqrt(2)/8 a^2, or 3/2 of it in-plane next to the clip planes" awk -F, '
  /^#/ || /^i,/ {next} { a = 2 * sqrt(2) * 1e-5; x = $3 / (sqrt(2) / 8 * a * a);
    if (x > 1 - 1e-11 && x < 1 + 1e-11) one++; else if (x > 1.5 - 1e-11 && x < 1.5 + 1e-11) big++; else bad++ }
  END { exit !(bad == 0 && big == 4 * 36 && one == 72 * 12 + 36 * 4) }' faces.csv
check "FCC neighbour counts: 12 inside, 8 next to the floor or the top" awk -F, '
  /^#/ || /^id/ {next} { if ($5 == 0 && $4 == 12) i++; else if (($5 == 2 || $5 == 4) && $4 == 8) b++; else bad++ }
  END { exit !(i == 72 && b == 36 && bad == 0) }' cells.csv
check "touching neighbours have zero gap" awk -F, '/^#/ || /^i,/ {next} { if ($4 > 1e-15 || $4 < -1e-15) bad++ } END { exit bad > 0 }' faces.csv
check "cells CSV carries provenance" grep -q '^# provenance.01.tool=tessellate' cells.csv
check "tess.h5 has the agreed datasets" bash -c 'for d in /cells/volume /cells/phi_local /cells/status /cells/neighbour_offsets /cells/neighbours /cells/image_shift /faces/area /faces/gap; do h5ls "tess.h5$d" >/dev/null || exit 1; done'
check "volume carries its unit" bash -c "h5dump -a /cells/volume/unit tess.h5 | grep -q 'm^3'"
check "parameters record method, floor and top clip" bash -c "h5dump -A -g /parameters tess.h5 | grep -q navigation && h5dump -a /parameters/floor tess.h5 | grep -q clip"
check "provenance holds the packing's SHA-256" bash -c "h5dump -a /parameters/provenance/01_tessellate/input.0.sha256 tess.h5 | grep -q \$(sha256sum fcc.h5 | cut -c1-64)"
check "xdmf sidecar is well-formed XML naming existing datasets" bash -c '
  xmllint --noout tess.xmf && grep -o "tess.h5:[^<]*" tess.xmf | cut -d: -f2 | while read ds; do h5ls "tess.h5$ds" >/dev/null || exit 1; done'
check "pipes give the same cells as files" bash -c "cat fcc.h5 | $BIN/tessellate - -o - --top-clip $H > piped.h5 && h5diff tess.h5 piped.h5 /cells/volume /cells/volume && h5diff tess.h5 piped.h5 /cells/neighbours /cells/neighbours && h5diff tess.h5 piped.h5 /faces/area /faces/area"
check "results do not depend on the thread count" bash -c "$BIN/tessellate fcc.h5 -o t1.h5 --threads 1 && $BIN/tessellate fcc.h5 -o t2.h5 --threads 2 && h5diff t1.h5 t2.h5 /cells /cells && h5diff t1.h5 t2.h5 /faces /faces"
check "free top: top cells are unbounded with NaN volume" bash -c "$BIN/tessellate fcc.h5 -o free.h5 --cells-csv free.csv && awk -F, '/^[0-9]/ && \$5 % 2 == 1 { u++; if (\$2 != \"nan\") bad++ } END { exit !(u > 0 && bad == 0) }' free.csv"
check "radical equals navigation for equal radii" bash -c "$BIN/tessellate fcc.h5 -o rad.h5 --method radical --top-clip $H --cells-csv rad.csv && diff <(grep -v '^#' cells.csv | cut -d, -f1,4,5) <(grep -v '^#' rad.csv | cut -d, -f1,4,5)"
check "floor as an object" $BIN/tessellate fcc.h5 -o obj.h5 --floor object --top-clip "$H"

printf '# Lx=1e-4 Ly=1e-4 Lz=1e-4\n5e-5 5e-5 5e-5 2e-5\n5.5e-5 5e-5 5e-5 5e-6\n' > contain.xyzr
$BIN/convert contain.xyzr -o contain.h5 2>/dev/null
expect_fail "a sphere inside another is bad data" 3 "contain.h5: sphere 0 and sphere 1: .*contains" $BIN/tessellate contain.h5 -o x.h5
printf '# Lx=1.5e-5 Ly=1e-4 Lz=1e-4\n5e-6 5e-5 5e-5 1e-5\n' > small.xyzr
$BIN/convert small.xyzr -o small.h5 2>/dev/null
expect_fail "a box too small for the periodic images is bad data" 3 "periodic edge x" $BIN/tessellate small.h5 -o x.h5
printf '# Lx=1e-4 Ly=1e-4 Lz=1e-4\n5e-5 5e-5 -1e-6 1e-5\n' > below.xyzr
$BIN/convert below.xyzr -o below.h5 2>/dev/null
expect_fail "a centre below the floor is bad data" 3 "below the floor" $BIN/tessellate below.h5 -o x.h5
expect_fail "a centre above --top-clip is bad data" 3 "above the top clip" $BIN/tessellate fcc.h5 -o x.h5 --top-clip 1e-5
expect_fail "missing input is an I/O error" 4 "nope.h5" $BIN/tessellate nope.h5 -o x.h5
expect_fail "unknown method is a usage error" 2 "method" $BIN/tessellate fcc.h5 -o x.h5 --method pomelo
expect_fail "floor object with radical is a usage error" 2 "floor object" $BIN/tessellate fcc.h5 -o x.h5 --method radical --floor object
expect_fail "negative top clip is a usage error" 2 "top-clip" $BIN/tessellate fcc.h5 -o x.h5 --top-clip -1
check "no output is left behind after an error" bash -c "! ls x.h5 x.h5.tmp.* 2>/dev/null"
