#!/usr/bin/env bash
# The hostile-user reproducers that are one command each (tests/cli/hostile_table.tsv, from
# shared/hostile/cases.tsv), run by hostile_table.py in groups by the first letter of their ids.
# Usage: hostile_table.sh XEFG SRC WORK CASE.
set -u
xefg=$1 src=$2 work=$3 case=$4
source "$(dirname "$0")/cli_lib.sh"
table() { exec /usr/bin/python3 "$(dirname "$0")/hostile_table.py" "$xefg" "$src" "$dir/work" "$1"; }
case "$case" in
  hostile_table_scene_and_set) table a ;;
  hostile_table_cracks) table c ;;
  hostile_table_environment) table e ;;
  hostile_table_forging) table f ;;
  hostile_table_gmsh) table g ;;
  hostile_table_memory) table m ;;
  hostile_table_out_folder) table o ;;
  hostile_table_plugins_and_polygons) table p ;;
  hostile_table_sph_and_solid) table s ;;
  hostile_table_baselines_and_restarts) table br ;;
  *) fail "unknown case" ;;
esac
