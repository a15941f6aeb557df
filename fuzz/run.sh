#!/usr/bin/env bash
# Run every spacewalk libFuzzer target for a bounded time. Called by `./dev fuzz S`.
#   fuzz/run.sh BUILD_DIR SECONDS [TARGET...]
# First replays the committed regression inputs (fuzz/regressions/<target>/), then fuzzes each
# target for SECONDS starting from its seed corpus (assembled by CMake from tests/ and, when
# configured, SPACEWALK_SHARED_DATA) plus what earlier runs found (BUILD_DIR/fuzz/corpus/<t>/work, kept between
# runs). Crashing inputs land in BUILD_DIR/fuzz/artifacts/<t>/; copy them to
# fuzz/regressions/<t>/ once fixed. Prints a table (executions, corpus size, findings) and
# writes it to BUILD_DIR/fuzz/summary.md. Exit status: non-zero when any target found anything.
set -uo pipefail
build="${1:?usage: fuzz/run.sh BUILD_DIR SECONDS [TARGET...]}"
secs="${2:?usage: fuzz/run.sh BUILD_DIR SECONDS [TARGET...]}"
shift 2
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
fz="$build/fuzz"
targets=("$@")
[[ ${#targets[@]} -eq 0 ]] && targets=(off gv_mesh skel vect list obj ply medit swc stl build trace pgm nrrd vtk vtk_mesh vtu msh
  tetgen)

# Limits: inputs up to 64 KiB; one input may take 10 s; no single allocation above 512 MiB
# (a reader that reserves from an unchecked header count trips this), 2 GiB RSS in total.
opts=(-max_len=65536 -timeout=10 -malloc_limit_mb=512 -rss_limit_mb=2048 -print_final_stats=1)
export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

status=0
summary="$fz/summary.md"
{
  echo "| target | seconds | executions | exec/s | corpus (seeds + found) | findings |"
  echo "|---|---|---|---|---|---|"
} >"$summary"
for t in "${targets[@]}"; do
  exe="$fz/fuzz_$t"
  [[ -x "$exe" ]] || { echo "fuzz: $exe not built" >&2; status=1; continue; }
  art="$fz/artifacts/$t"
  work="$fz/corpus/$t/work"
  seeds="$fz/corpus/$t/seeds"
  mkdir -p "$art" "$work" "$seeds"
  dict=()
  [[ -f "$here/dict/$t.dict" ]] && dict=(-dict="$here/dict/$t.dict")
  # 1. Regressions: every committed input must pass.
  regs=("$here/regressions/$t"/*)
  if [[ -e "${regs[0]}" ]]; then
    if ! "$exe" "${opts[@]}" "${regs[@]}" >"$fz/$t.regressions.log" 2>&1; then
      echo "fuzz: $t: a regression input fails again, see $fz/$t.regressions.log" >&2
      status=1
    fi
  fi
  # 2. Bounded fuzzing.
  before=$(ls "$art" | wc -l)
  "$exe" "${opts[@]}" "${dict[@]}" -max_total_time="$secs" -artifact_prefix="$art/" \
    "$work" "$seeds" >"$fz/$t.log" 2>&1
  rc=$?
  after=$(ls "$art" | wc -l)
  found=$((after - before))
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$fz/$t.log" | grep -o '[0-9]*$' | tail -1)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$fz/$t.log" | grep -o '[0-9]*$' | tail -1)
  nseed=$(ls "$seeds" | wc -l)
  nwork=$(ls "$work" | wc -l)
  if [[ $rc -ne 0 || $found -gt 0 ]]; then
    status=1
    echo "fuzz: $t: FINDING (exit $rc), inputs in $art, log $fz/$t.log" >&2
    grep -m3 -E 'ERROR|oracle|SUMMARY' "$fz/$t.log" >&2
  fi
  printf '| fuzz_%s | %s | %s | %s | %s + %s | %s |\n' "$t" "$secs" "${execs:-?}" "${rate:-?}" \
    "$nseed" "$nwork" "$found" >>"$summary"
  echo "fuzz: $t: ${execs:-?} executions in ${secs}s, corpus $nseed + $nwork, findings $found"
done
cat "$summary"
exit $status
