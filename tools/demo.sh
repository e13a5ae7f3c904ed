#!/usr/bin/env bash
# make demo: run lvec-sim on the built-in scenario and show the predicted
# spin-axis (angular-momentum) track.
set -euo pipefail
SIM=${1:-build/host/lvec-sim}
SCN=sim_host/scenarios/demo.scn
OUT=build/demo.csv
mkdir -p build
echo "lvec demo: $SCN (10 years, 2-day grid), averaged model, double precision"
"$SIM" --csv "$OUT" "$SCN" 2>build/demo.log || { cat build/demo.log >&2; exit 2; }
sed "s/^lvec-sim: /  /" build/demo.log
echo "CSV: $OUT"
echo
awk -F, 'NR == 1 { next }
  { t[NR] = $1; nu[NR] = $2; rho[NR] = $6 * 57.29577951308232; sig[NR] = $7 * 57.29577951308232; eps[NR] = $9 * 57.29577951308232; n = NR }
  END {
    printf "  %8s %10s %9s %9s %9s\n", "t [d]", "nu [rev]", "rho [deg]", "sig [deg]", "epsL [deg]"
    for (i = 2; i <= n; i += 183)
      printf "  %8.0f %10.3f %9.3f %9.3f %9.3f\n", t[i] / 86400, nu[i] / 6.283185307179586, rho[i], sig[i], eps[i]
    # sky track, scaled to its extent: sigma across, rho down
    W = 72; H = 18; s0 = s1 = sig[2]; r0 = r1 = rho[2]
    for (i = 2; i <= n; i++) { if (sig[i] < s0) s0 = sig[i]; if (sig[i] > s1) s1 = sig[i]; if (rho[i] < r0) r0 = rho[i]; if (rho[i] > r1) r1 = rho[i] }
    if (s1 - s0 < 1e-9) s1 = s0 + 1; if (r1 - r0 < 1e-9) r1 = r0 + 1
    for (r = 0; r < H; r++) for (c = 0; c < W; c++) g[r, c] = " "
    for (i = 2; i <= n; i++) {
      c = int((sig[i] - s0) / (s1 - s0) * (W - 1) + 0.5); r = int((rho[i] - r0) / (r1 - r0) * (H - 1) + 0.5)
      g[r, c] = (g[r, c] == " ") ? "." : "*"
      if (i == 2) { cs = c; rs = r } ; if (i == n) { ce = c; re = r }
    }
    g[rs, cs] = "S"; g[re, ce] = "E"
    print ""
    printf "  track of l in OXYZ: sigma %.2f .. %.2f deg across (azimuth from Z towards X),\n", s0, s1
    printf "  rho %.2f .. %.2f deg down (angle from the orbit normal Y)\n", r0, r1
    for (r = 0; r < H; r++) {
      line = ""; for (c = 0; c < W; c++) line = line g[r, c]
      printf "  %7.2f |%s|\n", r0 + r * (r1 - r0) / (H - 1), line
    }
    print "  S = start, E = end; l turns on a cone about a fixed axis of the frame that turns with the Sun line"
  }' "$OUT"
# the same track as an SVG figure (lvec-plot, next to lvec-sim)
PLOT="$(dirname "$SIM")/lvec-plot"
if [ -x "$PLOT" ]; then
  "$PLOT" --title "demo: track of l over 10 years (averaged model)" "$OUT" build/demo-track.svg
  echo "  track figure: build/demo-track.svg"
fi
