#!/usr/bin/env bash
# A plugin's domain integration in a built-in app: the EFG cantilever with the plugin's Gauss rule
# of gauss_points + 1 = 4 per direction prints the built-in 4-point run's status line, bit for
# bit, and its summary.json names the plugin's rule. Prints SAME only then.
# usage: domain_integration.sh XEFG PLUGIN SCENE OUT
set -euo pipefail
xefg=$1 plugin=$2 scene=$3 out=$4
status_of() { grep '^status' | sed 's/ *total_s.*//'; }
a=$("$xefg" --plugin "$plugin" run "$scene" --out "$out/plugin" --force \
  --set method.integration=plugin-gauss-plus-one --set method.gauss_points=3 | status_of)
b=$("$xefg" run "$scene" --out "$out/builtin" --force --set method.gauss_points=4 | status_of)
grep -q '"integration": "plugin-gauss-plus-one"' "$out/plugin/summary.json"
echo "plugin:  $a"
echo "builtin: $b"
if [[ -n "$a" && "$a" == "$b" ]]; then echo SAME; fi
