#!/usr/bin/env bash
# CLI cases of issue 28, point 1: the adaptive strategies, error estimators and markers are
# registries. Each is listed and described by name; an unknown name in [adaptivity] is an input
# error at its key with did-you-mean (exit 2); the residual estimator refuses EFG on the
# estimator key; a run echoes the components it used. Usage: adapt_registry.sh XEFG SRC WORK CASE.
# Prints "1 passed, 0 failed" or the reason and exits 1.
set -u
xefg=$1 src=$2 work=$3 case=$4
source "$(dirname "$0")/cli_lib.sh"
lshape="$src/apps/solid/l-shape.toml"
adaptive=(--set geometry.size=0.5 --set output.vtk=false --set adaptivity.strategy=h)

case "$case" in
  adreg_listed)
    expect 0 "error estimators:" "$xefg" list
    grep -Eq "^  residual +explicit residual" "$dir/out.txt" || fail "residual is not listed"
    grep -Eq "^markers:" "$dir/out.txt" || fail "no markers in the list"
    grep -Eq "^  maximum +maximum marking" "$dir/out.txt" || fail "maximum is not listed"
    grep -Eq "^adaptive strategies:" "$dir/out.txt" || fail "no adaptive strategies in the list"
    grep -Eq "^  r +relocate" "$dir/out.txt" || fail "r is not listed" ;;
  adreg_describe)
    expect 0 "theta \(double, default 0.3, range \(0, 1\]\)" "$xefg" describe dorfler
    expect 0 "sweeps \(int, default 200" "$xefg" describe r
    expect 0 "recovery_projection \(string, default 'consistent'" "$xefg" describe recovery ;;
  adreg_unknown_estimator)
    expect 2 "--set adaptivity.estimator=residul: key 'estimator': unknown error estimator 'residul'; known: recovery, residual; did you mean 'residual'\?" \
      "$xefg" run "$lshape" --out "$dir/o" "${adaptive[@]}" --set adaptivity.estimator=residul ;;
  adreg_unknown_marker)
    expect 2 "key 'adaptivity.marking' = 'dorfer' is not one of dorfler, maximum; did you mean 'dorfler'\?" \
      "$xefg" run "$lshape" --out "$dir/o" "${adaptive[@]}" --set adaptivity.marking=dorfer ;;
  adreg_unknown_strategy)
    expect 2 "key 'adaptivity.strategy' = 'unifrm' is not one of none, h, r, uniform; did you mean 'uniform'\?" \
      "$xefg" run "$lshape" --out "$dir/o" "${adaptive[@]}" --set adaptivity.strategy=unifrm ;;
  adreg_residual_refuses_efg)
    expect 2 "key 'adaptivity.estimator' the residual estimator is for Lagrange FE; method 'efg'" \
      "$xefg" run "$lshape" --out "$dir/o" "${adaptive[@]}" --set adaptivity.estimator=residual \
      --set method.type=efg --set bc.method=transformation ;;
  adreg_summary_names)
    expect 0 "status ok" "$xefg" run "$lshape" --out "$dir/o" "${adaptive[@]}" --set adaptivity.marking=maximum \
      --set adaptivity.theta=0.6 --set adaptivity.estimator=residual --set adaptivity.max_cycles=3
    got=$(json_get "$dir/o/summary.json" "' '.join(str(s['adaptivity'][k]) for k in ('strategy', 'estimator', 'marking', 'theta', 'cycles'))")
    [ "$got" = "h residual maximum 0.6 3" ] || fail "summary.json's adaptivity: $got" ;;
  *) fail "unknown case" ;;
esac
echo "1 passed, 0 failed"
