#!/usr/bin/env bash
# Regenerates the stored results of the regression tests (ctest -L regression):
# runs the fixed experiment config/regression.yaml once per minimiser and
# writes, for each, into data/regression/<minimizer>/
#   hurst_table.csv saturation.csv crossover.csv   compared by ctest
#   runs.csv                                       per-task energies and
#                                                  iterations (not compared)
#   PROVENANCE.yaml                                how they were made
#
#   bash scripts/regenerate_regression.sh [BUILD_DIR]     (default: build)
#   MINIMIZERS=paper_lbfgs bash scripts/regenerate_regression.sh
#
# Build gelnet first (cmake --build BUILD_DIR --target gelnet). Run it on a
# clean checkout: the commit recorded in PROVENANCE.yaml is `git rev-parse
# HEAD`, and `dirty: true` says the tree had uncommitted changes, so the
# results may not be reproducible from that commit. Regenerate only when a
# change of the stored results is intended (a new network recipe, a changed
# minimiser or analysis) and say why in the commit that stores them.
#
# The ctest tests (tests/CMakeLists.txt, regression.<minimizer>) run exactly
# the command below; keep the two in step.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-${repo}/build}" && pwd)"
gelnet="${build}/gelnet"
config="config/regression.yaml"
# MINIMIZERS="a b" regenerates only those.
read -ra minimizers <<< "${MINIMIZERS:-lbfgs preconditioned_lbfgs paper_lbfgs}"

if [[ ! -x "${gelnet}" ]]; then
  echo "no gelnet at ${gelnet}: cmake --build ${build} --target gelnet" >&2
  exit 1
fi

cd "${repo}"
commit="$(git rev-parse HEAD)"
# The tree of src/: equal for commits that differ only outside the code.
src_tree="$(git rev-parse HEAD:src)"
# Dirty before anything is written (the stored files themselves change below).
if [[ -n "$(git status --porcelain --untracked-files=no)" ]]; then
  dirty=true
else
  dirty=false
fi
cache_value() {  # a CMakeCache.txt entry of the build (may be empty)
  sed -n "s/^$1:[A-Z]*=//p" "${build}/CMakeCache.txt" 2>/dev/null || true
}
build_type="$(cache_value CMAKE_BUILD_TYPE)"
build_type="${build_type:-unknown}"
build_type_upper="$(echo "${build_type}" | tr '[:lower:]' '[:upper:]')"
cxx_flags="$(cache_value CMAKE_CXX_FLAGS) $(cache_value "CMAKE_CXX_FLAGS_${build_type_upper}")"
cxx_flags="${cxx_flags# }"
compiler="$("$(cache_value CMAKE_CXX_COMPILER)" --version 2>/dev/null | head -n 1)"
# gelnet has no --version; the first line of --help names the program.
version_line="$("${gelnet}" --help | head -n 1)"

scratch="$(mktemp -d)"
trap 'rm -rf "${scratch}"' EXIT

quote() {  # a YAML double-quoted scalar
  local s="${1//\\/\\\\}"
  printf '"%s"' "${s//\"/\\\"}"
}

for minimizer in "${minimizers[@]}"; do
  out="${scratch}/${minimizer}"
  stored="data/regression/${minimizer}"
  echo "== ${minimizer}: ${gelnet} run ${config} --set relax.minimizer=${minimizer}"
  start="$(date +%s.%N)"
  "${gelnet}" run "${config}" --set "relax.minimizer=${minimizer}" \
      --out "${out}" -q > "${scratch}/${minimizer}.log"
  end="$(date +%s.%N)"
  tail -n 1 "${scratch}/${minimizer}.log"
  mkdir -p "${stored}"
  for table in hurst_table.csv saturation.csv crossover.csv runs.csv; do
    cp "${out}/${table}" "${stored}/${table}"
  done
  seed="$(/usr/bin/python3 -c '
import sys, yaml
with open(sys.argv[1]) as f:
    print(yaml.load(f, Loader=yaml.BaseLoader)["seed"])' "${out}/config.yaml")"
  {
    echo "# How the tables in this directory were made"
    echo "# (scripts/regenerate_regression.sh; checked by ctest -L regression)."
    echo "config_file: ${config}"
    echo "command: $(quote "gelnet run ${config} --set relax.minimizer=${minimizer} --out OUT -q")"
    echo "minimizer: ${minimizer}"
    echo "seed: ${seed}"
    echo "git_commit: ${commit}"
    echo "git_dirty: ${dirty}"
    echo "git_src_tree: ${src_tree}"
    echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
    echo "host: $(quote "$(uname -srm)")"
    echo "build_type: ${build_type}"
    echo "cxx_flags: $(quote "${cxx_flags}")"
    echo "compiler: $(quote "${compiler}")"
    echo "gelnet_version_line: $(quote "${version_line}")"
    awk -v a="${start}" -v b="${end}" 'BEGIN { printf "wall_seconds: %.2f\n", b - a }'
    echo "# The config.yaml the run wrote (every key resolved):"
    echo "resolved_config:"
    sed 's/^/  /' "${out}/config.yaml"
  } > "${stored}/PROVENANCE.yaml"
  echo "   wrote ${stored}/{hurst_table,saturation,crossover,runs}.csv, PROVENANCE.yaml"
done
