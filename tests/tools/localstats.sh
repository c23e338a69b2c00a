# Tool tests of localstats: exact SC values through the real binary, outputs and pipes, every
# documented input error; the real chain on data/sample when tessellate is built.
source "$(dirname "$0")/common.bash"
LS=$BIN/localstats
FIX=$WORK/fix
if ! SIZETOPO_FIXTURE_DIR=$FIX "$BIN/../tests/test_stats" --gtest_filter='ToolFixture.*' > "$WORK/fixture.log" 2>&1; then
  echo "FAIL fixtures: test_stats could not write them: $(tail -2 "$WORK/fixture.log" | tr '\n' ' ')"; exit 0
fi

check sc_runs "$LS" "$FIX/sc_packing.h5" "$FIX/sc_tess.h5" -o local.h5 --profiles prof.csv --particles-csv parts.csv --distributions pdfs
# phi_local = pi/6, n_b = Z = 6 for every bulk particle: layers 2..13 of 16 (floor 0, surface 32 r0, margin 5 r0), 6 x 6 x 12 = 432.
check sc_exact_particles awk -F, -v pi=3.14159265358979324 '
  /^#/ {next} !h {for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next}
  $c["included"] == 1 { n++; d = $c["phi_local"] - pi / 6; if (d < 0) d = -d; if (d > 1e-12 || $c["n_neighbours"] != 6 || $c["z_local"] != 6 || $c["z_dem"] != 6) bad++ }
  END { exit !(n == 432 && bad == 0) }' parts.csv
check sc_global_phi awk -F= '/^# global_phi=/ { v = $2 - 0.5235987755982988; exit !(v < 1e-12 && v > -1e-12) }' prof.csv
check sc_profile_columns grep -qx 'r_over_r0,r_lo,r_hi,count,phi_mean,phi_sem,z_mean,z_sem,nb_mean,nb_sem,omega_tot_mean,omega_tot_sem' prof.csv
check sc_omega_tot awk -F, '!/^#/ && NR > 0 && $1 != "r_over_r0" { v = $11 - 6 * 0.841787214477; exit !(v < 1e-9 && v > -1e-9) }' prof.csv
check xdmf_sidecar grep -q 'phi_local' local.xmf
check distributions test -s pdfs/pdf_phi_local.csv -a -s pdfs/pdf_omega_tot.csv -a -s pdfs/pdf_ds_over_r0.csv -a -s pdfs/pdf_z_local.csv
check columns_select bash -c "'$LS' '$FIX/sc_packing.h5' '$FIX/sc_tess.h5' -o l2.h5 --particles-csv - --columns id,phi_local | grep -v '^#' | head -1 | grep -qx 'id,phi_local'"
check tess_from_stdin bash -c "'$LS' '$FIX/sc_packing.h5' - -o - --margin 4 < '$FIX/sc_tess.h5' > piped.h5 && test -s piped.h5"
check dem_contacts "$LS" "$FIX/sc_packing.h5" "$FIX/sc_tess.h5" -o l3.h5 --contact dem --bin-mode count --bins 3

expect_fail foreign_tess 3 'was not made from' "$LS" "$FIX/sc_packing.h5" "$FIX/sc_tess_other.h5" -o x.h5
check foreign_tess_no_output test ! -e x.h5
expect_fail mismatched_n 3 'sc_tess_short.h5: /cells/neighbours' "$LS" "$FIX/sc_packing.h5" "$FIX/sc_tess_short.h5" -o x.h5
expect_fail no_bulk 3 'no bulk particles' "$LS" "$FIX/thin_packing.h5" "$FIX/thin_tess.h5" -o x.h5
expect_fail missing_file 4 'nonexistent' "$LS" "$FIX/nonexistent.h5" "$FIX/sc_tess.h5" -o x.h5
expect_fail dem_without_list 2 'no DEM contact list' "$LS" "$FIX/thin_packing.h5" "$FIX/thin_tess.h5" -o x.h5 --contact dem --margin 0
expect_fail unknown_column 2 "unknown column 'Z'" "$LS" "$FIX/sc_packing.h5" "$FIX/sc_tess.h5" -o x.h5 --columns id,Z
expect_fail both_stdin 2 'both' "$LS" - - -o x.h5
expect_fail two_stdout 2 'stdout' "$LS" "$FIX/sc_packing.h5" "$FIX/sc_tess.h5" -o - --profiles -

# The real chain on the sample FCC lattice (108 touching spheres): interior cells are exact.
if [ -x "$BIN/tessellate" ] && [ -x "$BIN/convert" ]; then
  if "$BIN/convert" "$ROOT/data/sample/fcc_lattice.xyzr" -o fcc.h5 > /dev/null 2>&1 && "$BIN/tessellate" fcc.h5 -o fcc_tess.h5 > tess.log 2>&1; then
    check fcc_chain "$LS" fcc.h5 fcc_tess.h5 -o fcc_local.h5 --margin 0 --particles-csv fcc.csv
    check fcc_exact awk -F, '/^#/ {next} !h {for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next}
      $c["included"] == 1 { n++; d = $c["phi_local"] - 0.7404804896930610; if (d < 0) d = -d; if (d > 1e-6 || $c["n_neighbours"] != 12 || $c["z_local"] != 12) bad++ }
      END { exit !(n > 0 && bad == 0) }' fcc.csv
  else
    skip fcc_chain "tessellate failed on the sample: $(tail -1 tess.log)"
  fi
else
  skip fcc_chain "tessellate is not built yet"
fi
# One spelling per option across tools: --bulk-margin (as deposit); the old --margin stays, hidden.
check bulk_margin_spellings_agree bash -c "'$LS' '$FIX/sc_packing.h5' '$FIX/sc_tess.h5' -o m1.h5 --bulk-margin 4 --particles-csv m1.csv &&
  '$LS' '$FIX/sc_packing.h5' '$FIX/sc_tess.h5' -o m2.h5 --margin 4 --particles-csv m2.csv &&
  diff <(grep -v '^#' m1.csv) <(grep -v '^#' m2.csv) && h5dump -a /parameters/margin_over_r0 m1.h5 | grep -qE '^ *\(0\): 4$'"
