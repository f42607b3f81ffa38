#!/usr/bin/env bash
# A study run through tools/cluster/study-parallel (3 shards on 2 local workers) gives the same
# files as the unsharded run. Skips (exit 77) when GNU parallel is not installed.
# Usage: parallel_test.sh SASIM_BINARY
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
sasim="${1:?usage: parallel_test.sh SASIM_BINARY}"
if ! command -v parallel >/dev/null; then
  echo "SKIP: GNU parallel is not installed (Debian package parallel; tools/setup installs it)"
  exit 77
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
study="$root/tests/data/studies/tiny.toml"
"$sasim" study "$study" --jobs 2 -q --out "$tmp/whole" >/dev/null
SASIM="$sasim" "$root/tools/cluster/study-parallel" -n 3 -j 1 "$study" "$tmp/sharded" -- --jobs 2 >/dev/null
[[ ! -e "$tmp/sharded/shards" ]] || { echo "FAIL: the shard folders were not removed after the merge"; exit 1; }
[[ -f "$tmp/whole/report.md" && -f "$tmp/whole/summary.json" ]] || { echo "FAIL: the unsharded study wrote no report"; exit 1; }
if ! diff -r "$tmp/whole" "$tmp/sharded"; then
  echo "FAIL: the study run through GNU parallel differs from the unsharded run"
  exit 1
fi
echo "PASS: $(find "$tmp/whole" -type f | wc -l) files identical"
