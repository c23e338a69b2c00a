# render: a packing ray-traced by POV-Ray with a colour bar; PNG content, provenance, errors.
source "$(dirname "$0")/common.bash"
command -v povray >/dev/null || { skip "render" "povray not installed (apt-get install povray)"; exit 0; }
command -v gnuplot >/dev/null || { skip "render" "gnuplot not installed (apt-get install gnuplot-nox)"; exit 0; }

# Two sizes in a 40 um box, x and y periodic: 4 spheres of r = 10 um, 4 of r = 5 um.
cat > p.xyzr <<'X'
# Lx=4e-5 Ly=4e-5 Lz=1e-4
1e-05 1e-05 1e-05 1e-05
3e-05 1e-05 1e-05 1e-05
1e-05 3e-05 1e-05 1e-05
3e-05 3e-05 1e-05 1e-05
2e-05 2e-05 2.5e-05 5e-06
1e-05 2e-05 2.5e-05 5e-06
3e-05 2e-05 3e-05 5e-06
2e-05 1e-05 3e-05 5e-06
X
$BIN/convert p.xyzr -o p.h5 2>/dev/null
png_w() { od -An -tu1 -j16 -N4 "$1" | awk '{print $1*16777216 + $2*65536 + $3*256 + $4}'; }
png_h() { od -An -tu1 -j20 -N4 "$1" | awk '{print $1*16777216 + $2*65536 + $3*256 + $4}'; }
for view in cutaway side slab; do
  check "render --view $view writes a PNG" $BIN/render p.h5 -o $view.png --view $view --width 300 --height 240 --threads 1 --quiet
  check "$view: PNG signature" bash -c "head -c 8 $view.png | od -An -c | grep -q 'P   N   G'"
  check "$view: 300 px of picture + 190 px of colour bar, 240 + 10 px high" test "$(png_w $view.png)x$(png_h $view.png)" = 490x250
done
# Not blank: a white 490x250 PNG compresses to ~2 kB; spheres, shading and the bar need far more.
check "picture has content (> 15 kB)" test "$(stat -c %s side.png)" -gt 15000
# The scenes (lengths in r_p0 = the mean radius, 7.5 um; POV-Ray's <x, z, y>): all 8 spheres in the
# side view; the cut-away drops the one centre with x > Lx/2 and y < Ly/2, (4, 1.33); a slab of
# half-width 1 keeps |y - 2.67| <= 1: the three spheres at y = 2.67.
for view in side cutaway; do $BIN/render p.h5 -o s_$view.png --view $view --width 100 --height 100 --scene $view.pov --quiet; done
$BIN/render p.h5 -o s_slab.png --view slab --slab-half-width 1 --width 100 --height 100 --scene slab.pov --quiet
check "side scene: 8 spheres at true radii (r / r_p0 = 10 / 7.5)" bash -c "test \$(grep -c '^sphere' side.pov) = 8 && grep -q '^sphere { <1.33333,1.33333,1.33333>, 1.33333 ' side.pov"
check "cut-away scene: the sphere in the camera's quarter is gone" bash -c "test \$(grep -c '^sphere' cutaway.pov) = 7 && ! grep -q '^sphere { <4,1.33333,1.33333>' cutaway.pov"
check "slab scene: only the mid-depth slab" bash -c "test \$(grep -c '^sphere' slab.pov) = 3 && test \$(grep -c '^sphere { <[0-9.]*,[0-9.]*,2.66667>' slab.pov) = 3"
check "scene: the box outline (12 edges) and an orthographic camera" bash -c "test \$(grep -c '^cylinder' side.pov) = 12 && grep -q orthographic side.pov"
sha=$(sha256sum p.h5 | cut -d' ' -f1)
check "provenance tEXt chunks: this tool, the input's SHA-256, the convert before it" bash -c "tr '\\000' '=' < side.png | grep -aq 'provenance\.1\.tool=render' && tr '\\000' '=' < side.png | grep -aq 'provenance\.0\.tool=convert' && grep -aq '$sha' side.png"
check "colour range recorded" bash -c "$BIN/render p.h5 -o c.png --colour-range 0.4,1.6 --width 200 --height 200 --quiet && grep -aq 'colour_range' c.png && grep -aq '0.4,1.6' c.png"
check "pipe: render reads stdin" bash -c "cat p.h5 | $BIN/render - -o pipe.png --width 120 --height 100 --quiet && test -s pipe.png"
# --frames: a short deposition's trajectory, one picture per frame, one framing for all.
$BIN/deposit --n 30 --footprint 8 --r0 2e-6 --ad 12 --feed-fraction 0.4 --insertion-gap 2 --gravity 1000 \
  --check-every 500 --max-steps 40000 --threads 1 --quiet -o t.h5 --trajectory traj.h5 --trajectory-every 5000 2>/dev/null
nf=$(h5ls traj.h5/particles/all/position/step | grep -o '{[0-9]*' | tr -d '{')
check "--frames: one PNG per frame, numbered from 0" bash -c "$BIN/render traj.h5 --frames -o fr --width 120 --height 100 --quiet && test \$(ls fr | wc -l) = $nf && test -s fr/frame_00000.png && test -s fr/frame_\$(printf %05d \$(($nf - 1))).png"
check "--frames: every frame the same size" bash -c "test \$(for f in fr/*.png; do od -An -tu1 -j16 -N8 \$f; done | sort -u | wc -l) = 1"
check "--frames --every 2: half the frames" bash -c "$BIN/render traj.h5 --frames -o fr2 --every 2 --width 120 --height 100 --quiet && test \$(ls fr2 | wc -l) = $(( (nf + 1) / 2 ))"
expect_fail "missing input: exit 4 naming it" 4 "nope.h5" $BIN/render nope.h5 -o x.png
expect_fail "bad view: exit 2" 2 "view" $BIN/render p.h5 -o x.png --view top
expect_fail "bad colour range: exit 2" 2 "colour-range" $BIN/render p.h5 -o x.png --colour-range 2,1
echo "not hdf5" > bad.h5
expect_fail "not a packing: exit 3 naming the file" 3 "bad.h5" $BIN/render bad.h5 -o x.png
check "no output left after a failure" test ! -e x.png
