#!/usr/bin/env bash
# `tcc check --format sarif` writes valid SARIF 2.1.0, checked with Microsoft's SARIF
# Multitool (installed by scripts/setup.sh). Its exit code is 0 even for invalid logs, so the
# validation output is inspected with jq (reference/ecosystem.md 4).
set -euo pipefail
tcc=$1
root=$2
tool="$root/.tcc-tools/node_modules/@microsoft/sarif-multitool-linux/Sarif.Multitool"
[[ -x $tool ]] || { echo "SARIF Multitool missing: run scripts/setup.sh"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/proj sp"
cat > "$tmp/proj sp/workflow.yaml" <<'YAML'
tcc: 1
name: sarif
parts:
  a: {mesh: nothere.stl, fixd: true}
  b:
    features:
      f: {type: cylinder, axis: [0, 0, 1], radius: 5 mm, center: [0, 0, 0]}
tasks:
  t: {type: insert, peg: a.f, hole: bb.f}
  u: {type: insert, peg: b.g, hole: a.f, after: [t, v]}
YAML
cd "$tmp"
set +e
"$tcc" check --format sarif "proj sp/workflow.yaml" > out.sarif
code=$?
set -e
[[ $code == 1 ]] || { echo "expected exit 1, got $code"; exit 1; }
n=$(jq '[.runs[0].results[]] | length' out.sarif)
(( n >= 5 )) || { echo "expected at least 5 results, got $n"; cat out.sarif; exit 1; }
"$tool" validate out.sarif -o report.sarif >/dev/null
problems=$(jq '[.runs[].results[]?] | length' report.sarif)
if [[ $problems != 0 ]]; then
  echo "SARIF validation found $problems problem(s):"; jq '.runs[].results[].message' report.sarif; exit 1
fi
# The validator must reject a broken log, or the check above proves nothing.
jq '.runs[0].results[0].locations[0].physicalLocation.region.startLine = 0' out.sarif > broken.sarif
"$tool" validate broken.sarif -o broken-report.sarif >/dev/null || true
bad=$(jq '[.runs[].results[]?] | length' broken-report.sarif)
(( bad > 0 )) || { echo "the validator accepted a broken log"; exit 1; }
# Relative, percent-encoded artifact URIs.
jq -e '.runs[0].results | map(.locations[0].physicalLocation.artifactLocation.uri) | all(startswith("proj%20sp/"))' out.sarif >/dev/null
# Absolute inputs are written relative to the working directory as well.
"$tcc" check --format sarif "$tmp/proj sp/workflow.yaml" > abs.sarif || true
jq -e '.runs[0].results[0].locations[0].physicalLocation.artifactLocation.uri | startswith("proj%20sp/")' abs.sarif >/dev/null
# Columns count code points, as the run's columnKind says: 'fixd' is at byte 25, code point 24.
mkdir -p "$tmp/utf8"
printf 'tcc: 1\nname: utf8\nparts:\n  a: {mesh: "w\xc3\xbcr.stl", fixd: true}\n' > "$tmp/utf8/workflow.yaml"
"$tcc" check --format sarif utf8/workflow.yaml > utf8.sarif || true
jq -e '.runs[0].columnKind == "unicodeCodePoints"' utf8.sarif >/dev/null
col=$(jq '[.runs[0].results[] | select(.ruleId == "TCC0104")][0].locations[0].physicalLocation.region.startColumn' utf8.sarif)
[[ $col == 24 ]] || { echo "TCC0104 startColumn is $col, not code point 24"; exit 1; }
# A key with byte 0xFF: a located TCC0113 in a valid log, not an abort.
printf 'tcc: 1\nname: bad\nparts:\n  a\xff: {mesh: x.stl}\n' > "$tmp/utf8/bad.yaml"
set +e
"$tcc" check --format sarif utf8/bad.yaml > bad.sarif
code=$?
set -e
[[ $code == 1 ]] || { echo "invalid UTF-8: expected exit 1, got $code"; exit 1; }
jq -e '.runs[0].results[0].ruleId == "TCC0113" and .runs[0].results[0].locations[0].physicalLocation.region.startLine == 4 and .runs[0].results[0].locations[0].physicalLocation.region.startColumn == 4' bad.sarif >/dev/null ||
  { echo "invalid UTF-8: no located TCC0113"; cat bad.sarif; exit 1; }
"$tool" validate bad.sarif -o bad-report.sarif >/dev/null
problems=$(jq '[.runs[].results[]?] | length' bad-report.sarif)
[[ $problems == 0 ]] || { echo "invalid UTF-8: the log has $problems problem(s)"; exit 1; }
"$tcc" check --format json utf8/bad.yaml > bad.json || true
jq -e '.diagnostics[0].code == "TCC0113"' bad.json >/dev/null
echo "SARIF valid: $n results, validator clean; code-point columns; invalid UTF-8 reported"
