#!/bin/bash
# The reports in a real browser (issue 18): runs a solve, an identify, a sweep, the kitchen
# pipeline, a transfer and a sparsity benchmark with the built `invoc`, opens each report.html in headless Chromium
# (Debian's `chromium`) and fails when
#   - a page is missing, or refers to anything outside itself (it must open without network),
#   - the page's self-check (report/html_report.h: every figure's panels have a non-empty
#     bounding box, axis labels and a series with data; the arm's stick figure drew; no script
#     error caught by window.onerror) does not write "ok" into <pre id="invoc-selfcheck">,
#   - the browser logs a console message of the page (--enable-logging=stderr: CONSOLE lines),
#   - a page has fewer figures than its command draws (solve 5, identify 7 — both with Ipopt's
#     convergence —, sweep 2, pipeline 4, transfer 3, sparsity 1: the growth fits), or its
#     screenshot is missing.
# The screenshots (PNG) stay in OUT_DIR, the CI artefacts; docs/images/ holds copies of some.
# Exits 77 (CTest: skipped) when chromium is absent.
#
# usage: browser_report_test.sh INVOC SOURCE_DIR OUT_DIR
set -u
invoc=$1 src=$2 out=$3
chromium=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$chromium" ]; then
  echo "SKIP: chromium not found; scripts/install-deps.sh installs Debian's chromium"
  exit 77
fi
rm -rf "$out"
mkdir -p "$out"
fail=0
browser=("$chromium" --headless --no-sandbox --disable-gpu --hide-scrollbars
         --no-first-run --disable-extensions --user-data-dir="$out/.chromium")

run() {  # NAME ARGS…: the command's exit status may be 0 or 1 (solved or not), never more
  local name=$1
  shift
  (cd "$src" && "$invoc" "$@" --out "$out/$name") >"$out/$name.log" 2>&1
  local rc=$?
  if [ $rc -gt 1 ]; then
    echo "FAIL $name: invoc $* exited with $rc"
    cat "$out/$name.log"
    fail=1
  fi
}

check() {  # NAME PAGE MIN_FIGURES
  local name=$1 page=$2 min=$3 before=$fail
  if [ ! -s "$page" ]; then
    echo "FAIL $name: no $page"
    fail=1
    return
  fi
  # url(#id) is a reference inside the page (a clip path); any other url( is not.
  if grep -Eq '(src|href)="(https?:)?//|<link |@import|url\([^#]' "$page"; then
    echo "FAIL $name: $page refers to something outside itself"
    fail=1
  fi
  local dom console="$out/$name.console.txt"
  dom=$("${browser[@]}" --enable-logging=stderr --v=0 --virtual-time-budget=3000 \
        --dump-dom "file://$page" 2>"$console")
  local verdict figures
  verdict=$(printf '%s' "$dom" | tr '\n' '\f' |
            sed -n 's/.*<pre id="invoc-selfcheck"[^>]*>\([^<]*\)<\/pre>.*/\1/p' | tr '\f' '\n')
  figures=$(printf '%s' "$dom" | sed -n 's/.*<pre id="invoc-selfcheck" data-figures="\([0-9]*\)".*/\1/p')
  if [ "$verdict" != "ok" ]; then
    echo "FAIL $name: the page's self-check says:"
    echo "${verdict:-(nothing: the check did not run)}"
    fail=1
  fi
  if [ -z "$figures" ] || [ "$figures" -lt "$min" ]; then
    echo "FAIL $name: ${figures:-no} figures, expected at least $min"
    fail=1
  fi
  if grep -E 'CONSOLE|Uncaught' "$console"; then
    echo "FAIL $name: console messages above"
    fail=1
  fi
  "${browser[@]}" --window-size=1300,3400 --virtual-time-budget=1000 \
    --screenshot="$out/$name.png" "file://$page" >/dev/null 2>&1
  if [ ! -s "$out/$name.png" ]; then
    echo "FAIL $name: no screenshot"
    fail=1
  fi
  [ $fail -eq $before ] && echo "ok $name: $figures figures, self-check ok, screenshot $out/$name.png"
}

run solve solve examples/planar-reach.yaml --quiet
run identify identify examples/identify-planar.yaml --quiet
run sweep sweep examples/identify-planar.yaml --inits 3 --seed 3 --jobs 2 --quiet
run transfer transfer examples/transfer-icub.yaml --quiet
run pipeline pipeline examples/kitchen-pipeline.yaml --threads 2 --quiet
run sparsity sparsity examples/planar-reach.yaml --vary intervals=20,40 --repeats 1 --quiet

check solve "$out/solve/report.html" 5
check identify "$out/identify/report.html" 7
check sweep "$out/sweep/report.html" 2
check transfer "$out/transfer/report.html" 3
check pipeline "$out/pipeline/report.html" 4
check pipeline-cluster0 "$out/pipeline/cluster_0/report.html" 4
check sparsity "$out/sparsity/report.html" 1
exit $fail
