# The "From Python" example of docs/formats.md, run as written on the FCC lattice of data/sample,
# and its printed values checked (N = 108, phi_local = pi/(3 sqrt 2) = 0.7405, n_b = Z = 12; particle 0 lies on the floor,
# so its cell has 8 sphere neighbours and the floor).
source "$(dirname "$0")/common.bash"
py=
for c in python3 /usr/bin/python3; do
  if command -v "$c" >/dev/null && "$c" -c 'import h5py, numpy' 2>/dev/null; then py=$c; break; fi
done
[ -n "$py" ] || { skip "python h5py example" "no python3 with h5py (apt-get install python3-h5py)"; exit 0; }
sed -n '/<!-- python-example -->/,/<!-- end python-example -->/p' "$ROOT/docs/formats.md" | sed '1,2d;$d' | sed '$d' > example.py
check "example extracted from docs/formats.md" grep -q 'h5py.File("local.h5"' example.py
lz=$(grep -o 'Lz=[^ ]*' "$ROOT/data/sample/fcc_lattice.xyzr" | cut -d= -f2)
$BIN/convert "$ROOT/data/sample/fcc_lattice.xyzr" -o packing.h5 2>/dev/null
$BIN/tessellate packing.h5 -o tess.h5 --top-clip "$lz" 2>/dev/null
$BIN/localstats packing.h5 tess.h5 -o local.h5 --margin 0 2>/dev/null
check "the example runs" bash -c "$py example.py > py.out"
check "it prints the lattice's values" grep -qE '^N=108 <phi_local>=0\.740[45] neighbours\(0\)=8 bulk=[0-9]+ <Z>=12\.000 <n_b>=12\.000$' py.out
