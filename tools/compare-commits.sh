#!/usr/bin/env bash
# Compares two commits on the same suite: builds `hyperdog` for each in its own git worktree,
# runs the same scenarios with the same seeds on both, then `hyperdog compare` (exit code 1:
# the candidate regressed).
#   tools/compare-commits.sh BASE [CANDIDATE]
# CANDIDATE defaults to the working tree: HEAD if it is clean, else a snapshot of the tracked
# files as they are now (staged and unstaged changes; untracked files are not included).
# Environment:
#   SEEDS      seeds per scenario, 1..SEEDS (default 5): `hyperdog suite --seeds`
#   SCENARIOS  scenario folders and files, relative to the repository root (default: scenarios);
#              each commit runs its own copy of them (and so its own model file)
#   JOBS       build jobs and runs at once (default: the number of cores)
#   OUT        the outputs: OUT/base/, OUT/candidate/ (suites), OUT/compare/ (default:
#              CACHE/out/<base>-<candidate>)
#   HYPERDOG_COMPARE_CACHE  the builds, one folder per commit's tree hash (default:
#              build/compare-commits)
# Exit codes: 0 no regression, 1 the candidate regressed (hyperdog compare's verdict),
# 2 usage, an unknown commit, a failed build or suite, a candidate without `hyperdog compare`.
set -euo pipefail

usage() {
  awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0" >&2  # the comment above
  exit "${1:-2}"
}
die() {
  echo "compare-commits: $*" >&2
  exit 2
}

case "${1:-}" in
  -h | --help) usage 0 ;;
esac
[ $# -ge 1 ] && [ $# -le 2 ] || usage
repo=$(git -C "$(dirname "$0")/.." rev-parse --show-toplevel 2>/dev/null) || die "$(dirname "$0")/..: not in a git repository"
seeds=${SEEDS:-5}
scenarios=${SCENARIOS:-scenarios}
jobs=${JOBS:-$(nproc)}
cache=${HYPERDOG_COMPARE_CACHE:-$repo/build/compare-commits}
[[ $seeds =~ ^[1-9][0-9]{0,5}$ ]] || die "SEEDS='$seeds': must be a whole number from 1 to 999999"
[[ $jobs =~ ^[1-9][0-9]*$ ]] || die "JOBS='$jobs': must be a whole number of at least 1"
read -r -a scenario_list <<<"$scenarios"
[ ${#scenario_list[@]} -gt 0 ] || die "SCENARIOS is empty"

# A commit: its full hash, or exit 2.
commit_of() {
  git -C "$repo" rev-parse --verify --quiet "$1^{commit}" || die "unknown commit: '$1'"
}

# A build is cached by the commit's tree hash: commits with the same files share it, and so do
# a snapshot of uncommitted edits and the commit made of them afterwards.
tree_of() { git -C "$repo" rev-parse "$1^{tree}"; }
base=$(commit_of "$1")
base_key=$(tree_of "$base")
if [ $# -eq 2 ]; then
  cand=$(commit_of "$2")
  cand_name=$2
elif [ -z "$(git -C "$repo" status --porcelain --untracked-files=no)" ]; then
  cand=$(commit_of HEAD)
  cand_name="HEAD (the working tree is clean)"
else
  # The dirty working tree as a commit object (git stash create: nothing in the working tree,
  # the index or the stash list changes).
  cand=$(git -C "$repo" stash create "compare-commits: the working tree")
  cand_name="the working tree (HEAD $(git -C "$repo" rev-parse --short HEAD) with its uncommitted changes)"
  untracked=$(git -C "$repo" ls-files --others --exclude-standard | head -5)
  [ -z "$untracked" ] || echo "compare-commits: untracked files are not part of the candidate (git add them to include them): $(echo $untracked)" >&2
fi
cand_key=$(tree_of "$cand")
out=${OUT:-$cache/out/${base_key:0:12}-${cand_key:0:12}}
echo "compare-commits: base $(git -C "$repo" log -1 --format='%h %s' "$base")" >&2
echo "compare-commits: candidate $cand_name" >&2

# Builds `hyperdog` of a commit in CACHE/TREE/src (a detached git worktree, built in its build/
# as the default preset would), or reuses that build. Prints the binary's path.
build() {
  local key=$1 commit=$2 dir=$cache/$1
  local src=$dir/src bin=$dir/src/build/bin/hyperdog log=$dir/build.log
  mkdir -p "$dir"
  exec {lock}>"$dir/lock"
  flock "$lock"  # one build of a commit at a time
  if [ -f "$dir/built" ] && [ -x "$bin" ]; then
    echo "compare-commits: ${key:0:12}: reusing the build in $dir" >&2
  else
    echo "compare-commits: ${key:0:12}: building hyperdog in $dir (log: $log) ..." >&2
    local t0=$SECONDS
    if [ ! -d "$src/.git" ] && [ ! -f "$src/.git" ]; then
      git -C "$repo" worktree prune
      git -C "$repo" worktree add --detach --force "$src" "$commit" >"$log" 2>&1 || die "git worktree add $src failed ($log)"
    fi
    { cmake -S "$src" -B "$src/build" -DCMAKE_BUILD_TYPE=Release -DHYPERDOG_WERROR=ON -DHYPERDOG_FIRMWARE_IMAGES=OFF &&
      cmake --build "$src/build" --target hyperdog -j "$jobs"; } >>"$log" 2>&1 ||
      { tail -20 "$log" >&2; die "building ${key:0:12} failed (log: $log)"; }
    touch "$dir/built"
    echo "compare-commits: ${key:0:12}: built in $((SECONDS - t0)) s" >&2
  fi
  exec {lock}>&-
  echo "$bin"
}

# The suite of a build on its own copy of the scenarios into OUT/NAME; its table in OUT/NAME.log.
suite() {
  local name=$1 bin=$2 src=$3 args=() s
  for s in "${scenario_list[@]}"; do
    [ -e "$src/$s" ] || die "$s: not in the $name's tree ($src)"
    args+=("$src/$s")
  done
  rm -rf "${out:?}/$name"
  echo "compare-commits: $name: hyperdog suite ${scenario_list[*]} --seeds $seeds --jobs $jobs --out $out/$name" >&2
  local rc=0
  "$bin" suite "${args[@]}" --seeds "$seeds" --jobs "$jobs" --out "$out/$name" >"$out/$name.log" 2>&1 || rc=$?
  [ -f "$out/$name/suite.json" ] || { tail -20 "$out/$name.log" >&2; die "$name: the suite wrote no suite.json (exit code $rc; log: $out/$name.log)"; }
  echo "compare-commits: $name: suite exit code $rc; $(grep -m1 -E '^[0-9]+ passed, ' "$out/$name.log" || tail -1 "$out/$name.log")" >&2
}

base_bin=$(build "$base_key" "$base")
cand_bin=$(build "$cand_key" "$cand")
mkdir -p "$out"
suite base "$base_bin" "$cache/$base_key/src"
suite candidate "$cand_bin" "$cache/$cand_key/src"

"$cand_bin" --help | grep -qE '^ +compare( |$)' ||
  die "the candidate's hyperdog has no compare command; the suites are in $out/base and $out/candidate"
# The comparison: its verdict is this script's exit code.
rc=0; "$cand_bin" compare "$out/base" "$out/candidate" --out "$out/compare" || rc=$?
exit "$rc"
