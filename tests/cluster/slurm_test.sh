#!/usr/bin/env bash
# tools/cluster/study-slurm submits an array of N shard tasks (--array=0-(N-1)) and a merge job
# depending on it (--dependency=afterok:<array>); run by a stand-in sbatch that executes the
# jobs here, the merged files equal the unsharded run's.
# Usage: slurm_test.sh SASIM_BINARY
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
sasim="${1:?usage: slurm_test.sh SASIM_BINARY}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/bin"
ln -s "$root/tests/cluster/fake-sbatch" "$tmp/bin/sbatch"
export FAKE_SBATCH_LOG="$tmp/submissions.log"
study="$root/tests/data/studies/tiny.toml"
"$sasim" study "$study" --jobs 2 -q --out "$tmp/whole" >/dev/null
PATH="$tmp/bin:$PATH" SASIM="$sasim" "$root/tools/cluster/study-slurm" -n 3 -j 2 "$study" "$tmp/sharded" -- --partition=test >/dev/null

fail() { echo "FAIL: $*"; cat "$FAKE_SBATCH_LOG"; exit 1; }
(($(wc -l <"$FAKE_SBATCH_LOG") == 2)) || fail "expected two submissions (array, merge)"
first="$(sed -n 1p "$FAKE_SBATCH_LOG")" second="$(sed -n 2p "$FAKE_SBATCH_LOG")"
[[ "$first" == *" --array=0-2 "* ]] || fail "the first submission is not an array of 3 tasks"
[[ "$first" == *" --cpus-per-task=2 "* && "$first" == *" --partition=test "* && "$first" == *"/shard.sbatch" ]] ||
  fail "the array submission lacks its CPUs, the extra sbatch options or the shard script"
[[ "$second" == *" --dependency=afterok:101 "* && "$second" == *"/merge.sbatch" ]] ||
  fail "the merge is not submitted after the array (afterok on job 101)"
for k in 0 1 2; do
  grep -q "index = $k" "$tmp/sharded/shards/$k/shard.toml" || fail "task $k did not write slice $k"
done
if ! diff -r -x shards "$tmp/whole" "$tmp/sharded"; then
  echo "FAIL: the study merged from the Slurm array differs from the unsharded run"
  exit 1
fi
echo "PASS: $(find "$tmp/whole" -type f | wc -l) files identical"
