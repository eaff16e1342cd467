#!/usr/bin/env bash
# `npm test`: set-up (with the browser), then every suite in order. Every stage runs even when an
# earlier one failed, so one run shows everything that is wrong; the exit code is non-zero if any
# stage failed. The last line is `total: N passed, N failed`, counting the tests that the runners
# report (cargo test, wasm-bindgen-test, the smoke test's checks) plus one per check-only stage
# (fmt, clippy, tsc, build).
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"

bash scripts/setup.sh --with-browser || die "set-up failed (see above)"

stages=(fmt clippy cargo-test wasm-test typecheck build size e2e)
logdir="$(mktemp -d)"
trap 'rm -rf "$logdir"' EXIT
total_passed=0 total_failed=0 any_failed=0
summary=()

# Sum "N passed; M failed" (cargo / wasm-bindgen-test) or "N passed, M failed" (smoke test) lines.
count() {
  grep -aE '^(test result: [A-Za-z]+\. |[a-z0-9-]+: )?[0-9]+ passed[;,] [0-9]+ failed' "$1" |
    grep -aoE '[0-9]+ passed[;,] [0-9]+ failed' | tr -d ';,' |
    awk '{ p += $1; f += $3; n++ } END { if (n) print p, f }'
}

for stage in "${stages[@]}"; do
  script="scripts/stages/$stage.sh"
  [[ "$stage" == build ]] && script="scripts/build.sh"
  say "── $stage ──"
  start=$(date +%s.%N)
  bash "$script" 2>&1 | tee "$logdir/$stage.log"
  status=${PIPESTATUS[0]}
  seconds=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  read -r passed failed < <(count "$logdir/$stage.log" || true)
  if [[ -z "${passed:-}" ]]; then
    if (( status == 0 )); then passed=1 failed=0; else passed=0 failed=1; fi
  elif (( status != 0 && failed == 0 )); then
    failed=1 # the runner failed without a failing test (e.g. a compile error)
  fi
  (( status != 0 )) && any_failed=1
  total_passed=$(( total_passed + passed )); total_failed=$(( total_failed + failed ))
  summary+=("$(printf '%-11s %-4s %7ss  %5s passed  %3s failed' "$stage" \
    "$( (( status == 0 )) && echo ok || echo FAIL)" "$seconds" "$passed" "$failed")")
  unset passed failed
done

say "── summary ──"
printf '%s\n' "${summary[@]}"
echo "total: $total_passed passed, $total_failed failed"
exit "$any_failed"
