#!/usr/bin/env bash
# Tool tests of collide: CSV columns, known restitution and sticking speeds, usage errors.
source "$(dirname "$0")/common.bash"

# col FILE NAME ROW: the value of column NAME in data row ROW (1-based) of a CSV with # lines.
col() { grep -v '^#' "$1" | awk -F, -v name="$2" -v row="$3" 'NR==1{for(i=1;i<=NF;i++) if($i==name) c=i; next} NR==row+1{print $c}'; }
near() { awk -v a="$1" -v b="$2" -v tol="$3" 'BEGIN{d=a-b; if(d<0)d=-d; exit !(d<=tol)}'; }

check sweep_writes_csv "$BIN/collide" --r1 10e-6 --r2 10e-6 --alpha 0 --v 0.05,0.1,0.2,0.5 -o sweep.csv
check sweep_has_required_columns bash -c "grep -v '^#' sweep.csv | head -1 | grep -q '^v_impact,restitution,restitution_tangential,stuck,contact_time,max_overlap'"
check sweep_has_one_row_per_speed test "$(grep -vc '^#' sweep.csv)" -eq 5
check sweep_records_the_model grep -q 'contact_model=normal=jkr damping=marshall' sweep.csv
# Marshall's rupture rule, α = 0 (reference §5.2): e = 0, 0.736, 0.941, 0.991 at 0.05, 0.1, 0.2, 0.5 m/s.
check slow_impact_sticks test "$(col sweep.csv stuck 1)" = 1
check restitution_at_0.1 near "$(col sweep.csv restitution 2)" 0.736 0.003
check restitution_at_0.2 near "$(col sweep.csv restitution 3)" 0.941 0.003
check restitution_at_0.5 near "$(col sweep.csv restitution 4)" 0.991 0.002
# LAMMPS's rupture rule (§5.2): exact e = √(1 − (v_s/v)²) with v_s = 0.04755 m/s: 0.7339 at 0.07, 0.8797 at 0.1.
check lammps_rule "$BIN/collide" --r1 10e-6 --r2 10e-6 --alpha 0 --rupture lammps --v 0.07,0.1 --dt 1e-9 -o lammps.csv
check lammps_rule_restitution_0.07 near "$(col lammps.csv restitution 1)" 0.7339 0.004
check lammps_rule_restitution_0.1 near "$(col lammps.csv restitution 2)" 0.8797 0.002
# Sticking speed of a sphere on a rigid flat, α = 0: √(2W_s/m) = 0.0603 m/s (§3.3).
check sticking_velocity_runs "$BIN/collide" --r1 10e-6 --wall --alpha 0 --find-sticking-velocity -o stick.csv
check sticking_velocity_value near "$(col stick.csv v_impact 1)" 0.0603 0.0003
check sticking_velocity_in_metadata grep -q 'v_sticking_m_per_s=0.060' stick.csv
check oblique_spin_range "$BIN/collide" --r1 10e-6 --r2 5e-6 --v-range 0.1,2,3 --angle 30 --spin 1e4 -o oblique.csv
check oblique_has_tangential_restitution bash -c "test \"\$(grep -v '^#' oblique.csv | sed -n 3p | cut -d, -f3)\" != nan"
check stdout_by_default bash -c "'$BIN/collide' --r1 1e-5 --r2 1e-5 --v 1 | grep -q '^1,'"

expect_fail needs_target 2 'r2.*wall' "$BIN/collide" --r1 1e-5 --v 0.1
expect_fail needs_speeds 2 '\-\-v' "$BIN/collide" --r1 1e-5 --r2 1e-5
expect_fail bad_speed 2 'impact speed must be > 0' "$BIN/collide" --r1 1e-5 --r2 1e-5 --v -1
expect_fail bad_speed_list 2 '\-\-v' "$BIN/collide" --r1 1e-5 --r2 1e-5 --v 0.1,abc
expect_fail incompatible_models 2 "rolling model 'marshall'.*normal model 'hertz'" "$BIN/collide" --r1 1e-5 --r2 1e-5 --normal hertz --v 1
expect_fail unknown_model 2 "unknown damping model 'tsuji'" "$BIN/collide" --r1 1e-5 --r2 1e-5 --damping tsuji --v 1
expect_fail bad_rupture 2 "rupture must be" "$BIN/collide" --r1 1e-5 --r2 1e-5 --rupture never --v 1
expect_fail bad_angle 2 "angle" "$BIN/collide" --r1 1e-5 --r2 1e-5 --angle 95 --v 1
expect_fail bad_poisson 2 "Poisson" "$BIN/collide" --r1 1e-5 --r2 1e-5 --nu 0.7 --v 1
expect_fail unwritable_output 4 "" "$BIN/collide" --r1 1e-5 --r2 1e-5 --v 1 -o /nonexistent/dir/x.csv
# The one contact default that differs from deposit's is stated in collide --help, and both tools
# declare the same contact options (one table, lib/dem/contact_options.cpp).
check help_states_the_rolling_damping_difference bash -c "'$BIN/collide' --help | grep -q -- '--rolling-damping.*(default 0; deposit: 0.5'"
check same_contact_options_as_deposit bash -c "diff <('$BIN/collide' --help | grep -oE '^  --(normal|damping|sliding|twisting|rolling|rupture|sliding-limit|rolling-velocity|lever-arm|twisting-prefactor|mu|alpha|theta-crit|rolling-[a-z]+|synchronized-history) ' ) <('$BIN/deposit' --help | grep -oE '^  --(normal|damping|sliding|twisting|rolling|rupture|sliding-limit|rolling-velocity|lever-arm|twisting-prefactor|mu|alpha|theta-crit|rolling-[a-z]+|synchronized-history) ')"
