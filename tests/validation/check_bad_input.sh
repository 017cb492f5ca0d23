#!/usr/bin/env bash
# Runs gencase on a bad case and checks the contract for bad input: exit code 2, a message that
# names the file, the line and the element (from the case's "expect:" comment), and no output.
# Usage: check_bad_input.sh GENCASE CASE.xml WORKDIR
set -u
gencase="$1"; case_file="$2"; work="$3"
expect=$(grep -m1 -o 'expect: [^>]*' "$case_file" | sed 's/ *--$//')
line=$(sed -n 's/.*line=\([0-9]*\).*/\1/p' <<<"$expect")
text=$(sed -n 's/.*text=\(.*\)$/\1/p' <<<"$expect" | sed 's/ *$//')
rm -rf "$work"; mkdir -p "$work"
"$gencase" "$case_file" "$work/out/Case" >"$work/stdout" 2>"$work/stderr"
rc=$?
msg=$(cat "$work/stderr")
fail() { echo "FAIL: $*"; echo "--- stderr:"; echo "$msg"; exit 1; }
[ "$rc" -eq 2 ] || fail "exit code $rc, expected 2"
base=$(basename "$case_file")
grep -q "$base:$line:" <<<"$msg" || fail "message does not name $base:$line"
grep -qi -- "$text" <<<"$msg" || fail "message does not mention '$text'"
if [ -d "$work/out" ] && [ -n "$(ls -A "$work/out")" ]; then fail "output was written: $(ls "$work/out")"; fi
echo "ok: $msg"
