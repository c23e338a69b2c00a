# The same tiny study through Slurm's srun on a one-node cluster on localhost: the outputs must
# equal those of the local run. Needs root and the Debian slurm packages (installed by .ci/run).
source "$(dirname "$0")/common.bash"
cd "$ROOT"
if [ "$(id -u)" != 0 ]; then skip "slurm sweep" "needs root to start slurmctld/slurmd"; exit 0; fi
if ! command -v slurmctld >/dev/null || ! command -v srun >/dev/null || ! command -v munged >/dev/null; then
  scripts/deps.sh install slurm >/dev/null 2>&1 || true
fi
if ! command -v slurmctld >/dev/null || ! command -v srun >/dev/null || ! command -v munged >/dev/null; then
  skip "slurm sweep" "slurmctld, slurmd and munge could not be installed"; exit 0
fi
cluster=$WORK/cluster
trap 'scripts/slurm-local.sh stop $cluster; rm -rf "$WORK"' EXIT
if ! conf=$(scripts/slurm-local.sh start $cluster 2>$WORK/slurm.err); then
  echo "FAIL slurm cluster starts: $(cat $WORK/slurm.err)"; exit 0
fi
export SLURM_CONF=$conf
check "srun runs a job on the local cluster" srun -n1 -c1 --quiet true
check "srun returns the job's exit code" bash -c "srun -n1 --quiet sh -c 'exit 3'; test \$? = 3"
check "tiny study through srun" make --no-print-directory -s -j2 tiny-study TINY_ROOT=$WORK/slurm RUN="srun -n1 -c1 --quiet"
check "tiny study locally" make --no-print-directory -s -j2 tiny-study TINY_ROOT=$WORK/local
same_csv() { diff <(grep -v '^#' "$1") <(grep -v '^#' "$2"); }
for run in gaussian/sigma0.3/ad12/seed1 gaussian/sigma0.3/ad2.4/seed1 gaussian/sigma0.3/ad0.48/seed1; do
  check "srun and local packings equal ($run)" h5diff $WORK/slurm/$run/packing.h5 $WORK/local/$run/packing.h5 /particles/all/position
  check "srun and local profiles equal ($run)" same_csv $WORK/slurm/$run/profiles.csv $WORK/local/$run/profiles.csv
done
check "srun and local fitted parameters equal" same_csv $WORK/slurm/fit/params.csv $WORK/local/fit/params.csv
check "srun and local model summaries equal" same_csv $WORK/slurm/mc/gaussian_sigma0.3_ad12.summary.csv $WORK/local/mc/gaussian_sigma0.3_ad12.summary.csv
