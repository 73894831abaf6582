#!/usr/bin/env bash
# Builds runs.csv, the ensembles and the tables of OUT once the array is done
# (submit.sh makes it depend on the array with --dependency=afterok).
#
#   sbatch --dependency=afterok:ARRAY_JOB collect.sbatch OUT
#SBATCH --job-name=gelnet-collect
#SBATCH --cpus-per-task=1
set -euo pipefail
[ $# -eq 1 ] || { echo "collect.sbatch: usage: OUT" >&2; exit 2; }
exec "${GELNET:-gelnet}" collect "$1"
