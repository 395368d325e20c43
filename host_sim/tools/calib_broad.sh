#!/bin/sh
# The BROAD magnetometer-distortion experiment of issue 16 (make calib-broad).
#   calib_broad.sh IMUQ-REPLAY BROAD_DIR
# For each trial: the robust filter's BROAD total RMSE (9D) undistorted, with the distortion
# of imuq-replay --mag-distort (hard iron (20, -35, 10) uT, soft-iron scales (1.15, 0.90, 1.05)
# under a 20 deg rotation), distorted through the online calibrator (--mag-cal auto), and the
# calibrator alone on the undistorted data; then the means and the calibrator's report.
replay=$1
dir=$2
if [ ! -d "$dir" ]; then
    echo "calib-broad: no BROAD trials in $dir (set BROAD_DIR)"
    exit 0
fi

printf '| trial | undistorted | distorted | distorted + calibrator | undistorted + calibrator | calibrator (distorted run) |\n'
printf '|---|---|---|---|---|---|\n'
sums="0 0 0 0"
n=0
for f in "$dir"/*.csv; do
    b=$(basename "$f" .csv)
    a=$("$replay" --in "$f" --out /dev/null --filter robust --score 2>&1 | sed -n 's/.*total_rmse_deg=\([0-9.]*\).*/\1/p')
    d=$("$replay" --in "$f" --out /dev/null --filter robust --score --mag-distort 2>&1 | sed -n 's/.*total_rmse_deg=\([0-9.]*\).*/\1/p')
    out=$("$replay" --in "$f" --out /dev/null --filter robust --score --mag-distort --mag-cal auto 2>&1)
    c=$(printf '%s\n' "$out" | sed -n 's/.*total_rmse_deg=\([0-9.]*\).*/\1/p')
    rep=$(printf '%s\n' "$out" | sed -n 's/^imuq-replay: mag-cal //p')
    u=$("$replay" --in "$f" --out /dev/null --filter robust --score --mag-cal auto 2>&1 | sed -n 's/.*total_rmse_deg=\([0-9.]*\).*/\1/p')
    printf '| %s | %s | %s | %s | %s | %s |\n' "$b" "$a" "$d" "$c" "$u" "$rep"
    sums=$(echo "$sums $a $d $c $u" | awk '{ printf "%f %f %f %f", $1 + $5, $2 + $6, $3 + $7, $4 + $8 }')
    n=$((n + 1))
done
echo "$sums $n" | awk '{ printf "| **mean (9D, deg)** | %.3f | %.3f | %.3f | %.3f | |\n", $1 / $5, $2 / $5, $3 / $5, $4 / $5 }'
