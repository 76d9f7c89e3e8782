#!/usr/bin/env bash
# End-to-end NASA check case: `kestrel run` the script, then `kestrel compare` its CSV with sims 04 and
# 06 of NASA/TM-2015-218675 inside the bands of tests/e2e/nasa/atmos_0N.tol, and for sim 06, which has
# the geodetic position that sim 04 lacks, of tests/e2e/nasa/geodetic.tol.
# usage: nasa_case.sh KESTREL_CLI SOURCE_DIR CASE_NUMBER REFERENCE_DIR
set -euo pipefail
cli=$1 src=$2 n=$3 ref=${KESTREL_REFERENCE_DIR:-$4}
cases=("" Atmos_01_DroppedSphere Atmos_02_TumblingBrickNoDamping Atmos_03_TumblingBrickDamping
       Atmos_04_DroppedSphereRoundNonRotation Atmos_05_DroppedSphereRoundRotation Atmos_06_DroppedSphereEllipsoidalNoWind)
folder="$ref/nasa-check-cases/${cases[$n]}"
if [ ! -d "$folder" ]; then
    echo "KESTREL-SKIP: reference data $folder is absent; put the public NASA TM-2015-218675 check-case" \
         "CSVs in ../shared/reference or point KESTREL_REFERENCE_DIR at them"
    exit 0
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$cli" run "$src/scripts/nasa/atmos_0$n.xml" --out "$out" >/dev/null
for sim in 04 06; do
    echo "-- against sim $sim"
    geodetic=()
    [ "$sim" = 06 ] && geodetic=(--tolerances "$src/tests/e2e/nasa/geodetic.tol")
    "$cli" compare "$out/atmos_0$n.csv" "$folder/Atmos_0${n}_sim_$sim.csv" \
        --tolerances "$src/tests/e2e/nasa/atmos_0$n.tol" "${geodetic[@]}" --only-tolerated
done
