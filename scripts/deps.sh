#!/usr/bin/env bash
# Checks (and, as root, installs) the Debian packages sizetopo needs.
# Usage: scripts/deps.sh check|install [GROUP...]   groups: build test bench sample slurm analysis
# (analysis: the measurement scripts scripts/protocol_study.sh and scripts/model_gap.sh)
set -u
declare -A GROUP
GROUP[build]="g++ make pkg-config help2man libeigen3-dev libhdf5-dev hdf5-tools libcgal-dev libboost-dev libgmp-dev libmpfr-dev libcli11-dev libssl-dev"
GROUP[test]="libgtest-dev libgmock-dev libxml2-utils voro++ voro++-dev voronota lammps povray gnuplot-nox"
GROUP[bench]="libbenchmark-dev time"
GROUP[sample]="gnuplot-nox povray pngquant"
GROUP[slurm]="slurmctld slurmd slurm-client munge"
GROUP[analysis]="python3-h5py python3-numpy"

mode=${1:-check}; shift || true
groups=${*:-build test bench sample}
want=""
for g in $groups; do want="$want ${GROUP[$g]}"; done
missing=""
for p in $want; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
if [ "$(id -u)" = 0 ] && { [ "$mode" = install ] || [ "${SIZETOPO_NO_AUTO_INSTALL:-0}" = 0 ]; }; then
  echo "sizetopo: installing missing Debian packages:$missing" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y -qq $missing >/dev/null 2>&1 || { apt-get update -qq >/dev/null 2>&1; apt-get install -y -qq $missing >/dev/null; } || {
    echo "sizetopo: apt-get install failed for:$missing" >&2; exit 1; }
  exit 0
fi
echo "sizetopo: missing Debian packages. Run as root:" >&2
echo "  apt-get install -y$missing" >&2
exit 1
