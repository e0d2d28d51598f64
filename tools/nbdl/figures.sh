#!/usr/bin/env bash
# The figures of docs/validation.md: run the four volunteer decks, then draw each head
# channel of the four runs over the four volunteers and their mean +- SD corridor, the
# model's geometry at t = 0 and a sheet of frames of PID 1635. From the repository root:
#   bash tools/nbdl/figures.sh            (writes into docs/images; runs into target/nbdl-runs)
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release --bin hsm --bin hsm-plot
HSM=target/release/hsm
PLOT=target/release/hsm-plot
RUNS=target/nbdl-runs
D=../shared/data/nbdl_15g_frontal
mkdir -p "$RUNS" docs/images
for p in 1635 1636 1637 1638; do
    "$HSM" run -q "decks/nbdl/nbdl_$p.hsm" -o "$RUNS/nbdl_$p" &
done
wait
runs=()
for p in 1635 1636 1637 1638; do runs+=(--run "$RUNS/nbdl_$p" --label "model $p"); done
common=(--time-scale 1000 --shift 40 --xlim 0,250 --corridor mean-sd --measured-time-unit ms
        --xlabel "NBDL data time [ms] (model time + 40 ms)")
draw() { # channel file scale cfc? ylabel title out
    local extra=()
    [ "$4" = yes ] && extra=(--cfc 60)
    "$PLOT" -q history "$1" "${runs[@]}" --measured "$D/NBDL_15gFrontal_$2.csv" --scale "$3" \
        "${common[@]}" "${extra[@]}" --ylabel "$5" --title "$6" -o "docs/images/$7"
}
draw B10.ax HeadXAccel 0.1019716 yes "head CG x acceleration [g]" \
    "Head x acceleration, lab frame, CFC 60: model (4 volunteers' T1) over NBDL" nbdl_validation_ax.png
draw B10.az HeadZAccel 0.1019716 yes "head CG z acceleration [g]" \
    "Head z acceleration, lab frame, CFC 60" nbdl_validation_az.png
draw B10.aly HeadYRotAccel 1 yes "head angular acceleration about y [rad/s^2]" \
    "Head angular acceleration about y, CFC 60" nbdl_validation_aly.png
draw B10.ry HeadYRotDisp 57.29578 no "head rotation about y, flexion + [deg]" \
    "Head rotation about y" nbdl_validation_ry.png
draw B10.dx-B8.dx HeadXDisp 1000 no "head CG x displacement [mm]" \
    "Head CG x displacement (model: relative to T1)" nbdl_validation_dx.png
draw B10.dz-B8.dz HeadZDisp 1000 no "head CG z displacement [mm]" \
    "Head CG z displacement (model: relative to T1)" nbdl_validation_dz.png
"$PLOT" -q config "$RUNS/nbdl_1635/nbdl_1635.hsp" --time 0 --views side \
    -o docs/images/nbdl_model_geometry.png
"$PLOT" -q sheet "$RUNS/nbdl_1635/nbdl_1635.hsp" --times 0,0.06,0.08,0.1,0.12,0.14 \
    --views side,front -o docs/images/nbdl_1635_sheet.png
