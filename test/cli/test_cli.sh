#!/usr/bin/env bash
# Contract tests of the host CLI lvec-sim: output format, precision switch,
# --csv, and the bad-scenario contract (exit 2, one line on stderr naming
# the key, no CSV output). Prints "N passed, N failed".
set -u
SIM=${1:-build/host/lvec-sim}
DEMO=sim_host/scenarios/demo.scn
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0; fail=0
ok() { pass=$((pass+1)); }
ko() { fail=$((fail+1)); echo "  FAIL cli: $*"; }

# --- good runs ---------------------------------------------------------------
if "$SIM" "$DEMO" >"$tmp/d.csv" 2>"$tmp/d.err"; then ok; else ko "demo run exit $?"; fi
[ "$(head -1 "$tmp/d.csv" | cut -d, -f1-5)" = "t,nu,lx,ly,lz" ] && ok || ko "header: $(head -1 "$tmp/d.csv")"
rows=$(($(wc -l <"$tmp/d.csv") - 1))
[ "$rows" -eq 1827 ] && ok || ko "rows $rows != 1827 (t_end/dt + 1)"
awk -F, 'NR>1 { n = sqrt($3*$3+$4*$4+$5*$5); if (n < 1-1e-12 || n > 1+1e-12) bad++ } END { exit bad>0 }' "$tmp/d.csv" && ok || ko "l not unit"
awk -F, 'NR>2 && $2 <= prev { bad++ } { prev = $2 } END { exit bad>0 }' "$tmp/d.csv" && ok || ko "nu not increasing"
awk -F, 'NR>1 && ($1 - (NR-2)*172800) != 0 { bad++ } END { exit bad>0 }' "$tmp/d.csv" && ok || ko "t grid"
# the module's validity class and error bound, the last two columns (docs/validity.md)
[ "$(head -1 "$tmp/d.csv" | cut -d, -f11-)" = "rev,validity,err_bound" ] && ok || ko "validity columns: $(head -1 "$tmp/d.csv")"
awk -F, 'NR>1 { if ($12 != 0 && $12 != 1 && $12 != 2) bad++; if (!($13 > 0)) bad++; if (NR>2 && $13 < prev) bad++; prev = $13 } END { exit bad>0 }' "$tmp/d.csv" && ok || ko "validity not 0/1/2, or err_bound not positive and growing from the anchor"
tail -1 "$tmp/d.err" | grep -q '^lvec-sim: 1827 rows, .*; validity \(VALID\|DEGRADED\|INVALID\) reasons=0x[0-9a-f]* (.*); err_bound = .* eps_torque=.* eps_nut=.* sep_margin=' && ok || ko "validity summary missing on stderr: $(cat "$tmp/d.err")"
"$SIM" --model averaged --precision float "$DEMO" >"$tmp/f.csv" 2>/dev/null && ok || ko "float run"
paste -d, "$tmp/d.csv" "$tmp/f.csv" | awk -F, -v n=13 'NR>1 { d = 0; for (i = 3; i <= 5; i++) d += ($i - $(i+n))^2; if (sqrt(d) > 1e-4) bad++ } END { exit bad>0 }' && ok || ko "float vs double > 1e-4"
cmp -s "$tmp/d.csv" "$tmp/f.csv" && ko "float output identical to double (not the float build?)" || ok
"$SIM" --csv "$tmp/out.csv" "$DEMO" >"$tmp/stdout" 2>/dev/null && ok || ko "--csv run"
[ ! -s "$tmp/stdout" ] && cmp -s "$tmp/out.csv" "$tmp/d.csv" && ok || ko "--csv output differs from stdout run"

# --- full and compare models ---------------------------------------------------
SHORT=test/cli/short.scn
"$SIM" --model full "$SHORT" >"$tmp/full.csv" 2>/dev/null && ok || ko "full run"
[ "$(head -1 "$tmp/full.csv")" = "$(head -1 "$tmp/d.csv")" ] && ok || ko "full header differs from averaged"
[ "$(($(wc -l <"$tmp/full.csv") - 1))" -eq 21 ] && ok || ko "full rows != 21"
awk -F, 'NR>1 && ($12 != "nan" || $13 != "nan") { bad++ } END { exit bad>0 }' "$tmp/full.csv" && ok || ko "full: validity, err_bound not nan (not the module)"
awk -F, 'NR>1 { n = sqrt($3*$3+$4*$4+$5*$5); if (n < 1-1e-12 || n > 1+1e-12) bad++ } END { exit bad>0 }' "$tmp/full.csv" && ok || ko "full: l not unit"
"$SIM" --model compare "$SHORT" >"$tmp/cmp.csv" 2>"$tmp/cmp.err" && ok || ko "compare run"
head -1 "$tmp/cmp.csv" | grep -q '^t,nu,lx,ly,lz,.*,rev,lx_full,.*,angle,eps_torque,eps_orbit,validity,err_bound$' && ok || ko "compare header: $(head -1 "$tmp/cmp.csv")"
grep -q 'compare: max angle' "$tmp/cmp.err" && ok || ko "compare summary missing on stderr"
awk -F, -v OFS=, 'NR==1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { if ($(c["angle"]) > 1e-3 || $(c["eps_torque"]) <= 0 || $(c["eps_orbit"]) <= 0) bad++ } END { exit bad>0 }' "$tmp/cmp.csv" && ok || ko "compare: angle > 1e-3 or eps not positive"
paste -d, "$tmp/full.csv" "$tmp/cmp.csv" | awk -F, 'NR>1 { d = ($3-$(13+12))^2 + ($4-$(13+13))^2 + ($5-$(13+14))^2; if (d > 1e-24) bad++ } END { exit bad>0 }' && ok || ko "compare full columns differ from --model full"

# --- the a1 term, against the averaged ODE (--model avgode shares no code with fsw/) ---
sed -e 's/^a1 .*/a1 = 4.6e-5/' "$DEMO" >"$tmp/a1.scn"
"$SIM" "$tmp/a1.scn" >"$tmp/a1.csv" 2>/dev/null && ok || ko "a1 scenario rejected"
"$SIM" --precision float "$tmp/a1.scn" >"$tmp/a1f.csv" 2>/dev/null && ok || ko "a1 float run"
"$SIM" --model avgode "$tmp/a1.scn" >"$tmp/ode.csv" 2>/dev/null && ok || ko "avgode run"
"$SIM" --model avgode "$DEMO" >"$tmp/ode0.csv" 2>/dev/null && ok || ko "avgode run, a1 = 0"
# |l - l'| of each row of two CSVs (l in columns 3-5 of both)
rowdiff() { paste -d, "$1" "$2" | awk -F, -v n=$(head -1 "$1" | awk -F, '{ print NF }') 'NR>1 { d = 0; for (i = 3; i <= 5; i++) d += ($i - $(i+n))^2; printf "%.17g\n", sqrt(d) }'; }
colmax() { awk '{ x = ($1 < 0) ? -$1 : $1; if (x > m) m = x } END { printf "%.3g", m + 0 }'; }
d_ode=$(rowdiff "$tmp/a1.csv" "$tmp/ode.csv" | colmax)
d_ode_f=$(rowdiff "$tmp/a1f.csv" "$tmp/ode.csv" | colmax)
# the effect of the term, |l(a1) - l(a1 = 0)| row by row, of the module and of the ODE
eff_ode=$(rowdiff "$tmp/ode.csv" "$tmp/ode0.csv" | colmax)
d_eff=$(paste -d' ' <(rowdiff "$tmp/a1.csv" "$tmp/d.csv") <(rowdiff "$tmp/ode.csv" "$tmp/ode0.csv") | awk '{ print $1 - $2 }' | colmax)
echo "  measured: a1 = 4.6e-5 on the demo: its effect on l up to $eff_ode (ODE); module - ODE: l $d_ode (double), $d_ode_f (float), the effect $d_eff"
awk -v d="$eff_ode" 'BEGIN { exit !(d >= 0.1) }' && ok || ko "a1: the ODE's a1 effect $eff_ode < 0.1: the checks below cannot see the term"
awk -v d="$d_ode" 'BEGIN { exit !(d <= 1e-9) }' && ok || ko "a1: averaged (double) vs avgode $d_ode > 1e-9"
awk -v d="$d_ode_f" 'BEGIN { exit !(d <= 1e-4) }' && ok || ko "a1: averaged (float) vs avgode $d_ode_f > 1e-4"
awk -v d="$d_eff" 'BEGIN { exit !(d <= 2e-9) }' && ok || ko "a1: the module's a1 effect differs from the ODE's by $d_eff > 2e-9"

# --- bad scenarios ---------------------------------------------------------------
bad_file() { # name, expected text on stderr, scenario path[, options]: exit 2, one line, no CSV
  local name=$1 key=$2 scn=$3; shift 3
  rm -f "$tmp/bad.csv"
  "$SIM" "$@" --csv "$tmp/bad.csv" "$scn" >"$tmp/bad.out" 2>"$tmp/bad.err"; rc=$?
  "$SIM" "$@" "$scn" >"$tmp/bad2.out" 2>/dev/null
  if [ $rc -ne 2 ]; then ko "$name: exit $rc, want 2"; return; fi
  if [ "$(wc -l <"$tmp/bad.err")" -ne 1 ]; then ko "$name: stderr not one line: $(cat "$tmp/bad.err")"; return; fi
  if ! grep -q -- "$key" "$tmp/bad.err"; then ko "$name: message does not name $key: $(cat "$tmp/bad.err")"; return; fi
  if [ -e "$tmp/bad.csv" ] || [ -s "$tmp/bad.out" ] || [ -s "$tmp/bad2.out" ]; then ko "$name: CSV output written"; return; fi
  ok
}
bad() { # name, expected key, sed expression applied to the demo[, options]
  local name=$1 key=$2 expr=$3; shift 3
  sed -e "$expr" "$DEMO" >"$tmp/$name.scn"
  bad_file "$name" "$key" "$tmp/$name.scn" "$@"
}
bad missing_mu mu '/^mu /d'
bad missing_dt dt '/^dt /d'
bad unknown_key colour '$a colour = 3'
bad malformed_a0 a0 's/^a0 .*/a0 = 2.3e-5x/'
bad malformed_inertia inertia 's/^inertia .*/inertia = 1 2/'
bad nan_e e 's/^e .*/e = nan/'
bad inf_a1 a1 's/^a1 .*/a1 = inf/'
bad ecc_1 e 's/^e .*/e = 1.0/'
bad ecc_neg e 's/^e .*/e = -0.1/'
bad p_zero p 's/^p .*/p = 0/'
bad mu_neg mu 's/^mu .*/mu = -1/'
bad r0_neg r0 's/^r0 .*/r0 = -1/'
bad triangle inertia 's/^inertia .*/inertia = 1 1 3/'
bad inertia_neg inertia 's/^inertia .*/inertia = -1 1 1/'
bad omega_zero omega 's/^omega .*/omega = 0 0 0/'
bad q_zero q_BO 's/^q_BO .*/q_BO = 0 0 0 0/'
bad dt_zero dt 's/^dt .*/dt = 0/'
bad t_end_before t_end 's/^t_end .*/t_end = -5/'
bad duplicate a0 '$a a0 = 1e-5'
bad no_equals line 's/^r0 .*/r0 1.5e11/'
# every error names its key and the real reason (the module's domain, docs/interface.md)
bad a0_double 'a0: 1e999 is beyond the range of a double' 's/^a0 .*/a0 = 1e999/'
bad a0_tiny 'a0: 1e-999 is beyond the range of a double' 's/^a0 .*/a0 = 1e-999/'
bad a1_big 'a1: 5000 is outside the module.s range |a1| <= 1000 N m' 's/^a1 .*/a1 = 5000/'
bad omega_big 'omega: 2000 is outside the module.s range |omega_i| <= 1000 rad/s' 's/^omega .*/omega = 2000 0 0/'
bad a0_float 'a0: 1e+39 overflows float' 's/^a0 .*/a0 = 1e39/' --precision float
bad a0_big 'a0: 1e+39 is outside the module.s range' 's/^a0 .*/a0 = 1e39/'
bad mu_big 'mu: 1e+30 is outside the module.s range \[1e-06, 1e+25\]' 's/^mu .*/mu = 1e30/'
bad inertia_big 'inertia: 2e+09 is outside the module.s range \[1e-06, 1e+09\] kg m^2' 's/^inertia .*/inertia = 2e9 1.5e9 1e9/'
bad L_big 'omega: .*1e+12' 's/^inertia .*/inertia = 1e9 1e9 1e9/; s/^omega .*/omega = 999 999 999/'
bad L_small 'omega: |L| = .* below the module.s 1e-09' 's/^inertia .*/inertia = 1e-6 1e-6 1e-6/; s/^omega .*/omega = 1e-4 0 0/'
bad period_short 'p: orbital period .* below the module.s 1 ms' 's/^p .*/p = 1/'
bad kappa0_big 'a0: kappa0 = .* outside the module.s range' 's/^a0 .*/a0 = 1/'
bad kappa1_big 'a1: kappa1 = .* outside the module.s range' 's/^a1 .*/a1 = 1/'
sed -e 's/^t_end .*/t_end = 3.456e5/' "$tmp/kappa1_big.scn" >"$tmp/kappa1_full.scn"
"$SIM" --model full "$tmp/kappa1_full.scn" >/dev/null 2>&1 && ok || ko "kappa1 beyond the module's range refused by --model full (only the module has the limit)"

# --- output can never be lost: a failed write, flush or close exits 2 with one line --
out_fail() { # name, expected text, command...: exit 2 and exactly one line on stderr
  local name=$1 want=$2; shift 2
  "$@" 2>"$tmp/of.err"; local rc=$?
  if [ $rc -ne 2 ]; then ko "$name: exit $rc, want 2 ($(head -1 "$tmp/of.err"))"; return; fi
  if [ "$(wc -l <"$tmp/of.err")" -ne 1 ]; then ko "$name: stderr not one line: $(cat "$tmp/of.err")"; return; fi
  grep -q -- "$want" "$tmp/of.err" && ok || ko "$name: message lacks '$want': $(cat "$tmp/of.err")"
}
for m in averaged full compare avgode; do
  out_fail "stdout /dev/full ($m)" 'stdout' sh -c '"$1" --model "$2" "$3" >/dev/full' sh "$SIM" $m "$SHORT"
  out_fail "--csv /dev/full ($m)" '/dev/full' "$SIM" --model $m --csv /dev/full "$SHORT"
done
out_fail "stdout closed" 'stdout' sh -c '"$1" "$2" >&-' sh "$SIM" "$SHORT"
out_fail "--csv missing dir" "$tmp/nodir/x.csv" "$SIM" --csv "$tmp/nodir/x.csv" "$SHORT"
out_fail "--csv missing dir (full)" "$tmp/nodir/x.csv" "$SIM" --model full --csv "$tmp/nodir/x.csv" "$SHORT"

# --- --window DAYS: full and compare integrate only the first DAYS ----------------------
for m in full compare; do
  "$SIM" --model $m --window 1 "$SHORT" >"$tmp/w.csv" 2>"$tmp/w.err" && ok || ko "--window 1 ($m): $(head -1 "$tmp/w.err")"
  want=$(awk 'BEGIN { print int(86400 / 1e4) + 1 }')   # short.scn: t_start 0, dt 1e4 s
  [ "$(($(wc -l <"$tmp/w.csv") - 1))" -eq "$want" ] && ok || ko "--window 1 ($m): $(($(wc -l <"$tmp/w.csv") - 1)) rows, want $want"
  "$SIM" --model $m "$SHORT" 2>/dev/null | head -n $((want + 1)) | cmp -s - "$tmp/w.csv" && ok || ko "--window 1 ($m): rows differ from the first rows of the whole run"
  "$SIM" --model $m --window 1e6 "$SHORT" 2>/dev/null | cmp -s - <("$SIM" --model $m "$SHORT" 2>/dev/null) && ok || ko "--window beyond t_end ($m) changes the run"
done
grep -q "over $want rows" "$tmp/w.err" && ok || ko "--window 1 (compare): summary not over $want rows: $(cat "$tmp/w.err")"
# a long compare is refused at once with the way out; --window gets the first days
bad_file long_compare 't_end: .*2e+09.*--window DAYS' "$DEMO" --model compare
bad_file long_full 't_end: .*2e+09.*--window DAYS' "$DEMO" --model full
maxd=$("$SIM" --model full "$DEMO" 2>&1 | sed -n 's/.*--window DAYS with DAYS <= \([0-9.]*\).*/\1/p')
if [ -n "$maxd" ]; then
  # the largest window the message offers is accepted, a window 10 % longer is not; neither
  # is run: the CSV goes into a missing directory, which stops an accepted run at its first row
  "$SIM" --model full --window "$maxd" --csv "$tmp/nodir/w.csv" "$DEMO" >/dev/null 2>"$tmp/wl.err"
  grep -q 'cannot open for writing' "$tmp/wl.err" && ok || ko "--window $maxd (the largest offered): refused: $(head -1 "$tmp/wl.err")"
  "$SIM" --model full --window "$(awk -v d="$maxd" 'BEGIN { print d * 1.1 }')" --csv "$tmp/nodir/w.csv" "$DEMO" >/dev/null 2>"$tmp/wl.err"
  grep -q 't_end: .*--window' "$tmp/wl.err" && ok || ko "--window 1.1 x $maxd days: not refused: $(head -1 "$tmp/wl.err")"
else ko "long run message gives no largest DAYS"; fi
"$SIM" --model compare --window 4 "$DEMO" >"$tmp/wd.csv" 2>/dev/null && [ "$(($(wc -l <"$tmp/wd.csv") - 1))" -eq 3 ] && ok || ko "--window 4 on the demo: not 3 rows"
for w in 0 -1 abc nan inf; do
  "$SIM" --model full --window $w "$SHORT" >/dev/null 2>"$tmp/w.err"; rc=$?
  [ $rc -eq 2 ] && [ "$(wc -l <"$tmp/w.err")" -eq 1 ] && grep -q -- '--window' "$tmp/w.err" && ok || ko "--window $w: exit $rc: $(cat "$tmp/w.err")"
done
for m in averaged avgode; do
  "$SIM" --model $m --window 1 "$SHORT" >/dev/null 2>"$tmp/w.err"; rc=$?
  [ $rc -eq 2 ] && grep -q -- '--window' "$tmp/w.err" && ok || ko "--window with --model $m: exit $rc: $(cat "$tmp/w.err")"
done

# --- q_BO: normalised by the CLI, with one warning line when | |q| - 1 | > 1e-3 ------
qscn() { sed -e "s/^q_BO .*/q_BO = $1/" "$SHORT" >"$tmp/q.scn"; }
qscn '1 0.2 -0.1 0.3'   # |q| = sqrt(1.14)
"$SIM" "$tmp/q.scn" >"$tmp/q.csv" 2>"$tmp/q.err" && ok || ko "non-unit q_BO refused"
want=$(awk 'BEGIN { printf "%.3g", sqrt(1.14) - 1 }')
[ "$(grep -c 'q_BO: .*normalised' "$tmp/q.err")" -eq 1 ] && grep 'q_BO' "$tmp/q.err" | grep -q -- "by $want" && ok || ko "q_BO warning (want one line, 'by $want'): $(cat "$tmp/q.err")"
[ "$(wc -l <"$tmp/q.err")" -eq 2 ] && ok || ko "stderr of a normalised run: not warning + summary: $(cat "$tmp/q.err")"
# the run is the run of the normalised quaternion
qscn "$(awk 'BEGIN { n = sqrt(1.14); printf "%.17g %.17g %.17g %.17g", 1/n, 0.2/n, -0.1/n, 0.3/n }')"
"$SIM" "$tmp/q.scn" >"$tmp/qn.csv" 2>"$tmp/qn.err" && ok || ko "unit q_BO run"
grep -q 'q_BO' "$tmp/qn.err" && ko "warning for a unit q_BO: $(cat "$tmp/qn.err")" || ok
paste -d, "$tmp/q.csv" "$tmp/qn.csv" | awk -F, -v n=13 'NR>1 { d = 0; for (i = 3; i <= 5; i++) d += ($i - $(i+n))^2; if (sqrt(d) > 1e-13) bad++ } END { exit bad>0 }' && ok || ko "q_BO: normalised run differs from the unit-q run"
qscn '1.0009 0 0 0'; "$SIM" "$tmp/q.scn" >/dev/null 2>"$tmp/q.err"; grep -q 'q_BO' "$tmp/q.err" && ko "warning at | |q| - 1 | = 9e-4 <= 1e-3" || ok
qscn '0.9989 0 0 0'; "$SIM" "$tmp/q.scn" >/dev/null 2>"$tmp/q.err"; grep -q 'q_BO: .*normalised.*by -0.0011' "$tmp/q.err" && ok || ko "no warning at |q| - 1 = -1.1e-3: $(cat "$tmp/q.err")"

# --- general bodies: inertia_tensor and k_B (full model) -------------------------------
# rotated(SCN, w x y z): the scenario's body in new body axes v_B = R v_P (R from the
# quaternion): J_B = R diag(I) R^T, k_B = R z, omega_B = R omega_P, q_BO = q_PO conj(q_R)
rotated() {
  awk -v qr="$2" '
    function put(k, v) { val[k] = v; if (!(k in seen)) { order[++n] = k; seen[k] = 1 } }
    { line = $0; sub(/#.*/, "", line); if (split(line, kv, "=") != 2) next
      k = kv[1]; gsub(/[ \t]/, "", k); put(k, kv[2]) }
    END {
      split(qr, r, " "); nr = sqrt(r[1]^2 + r[2]^2 + r[3]^2 + r[4]^2); w = r[1]/nr; x = r[2]/nr; y = r[3]/nr; z = r[4]/nr
      R[1,1] = 1-2*(y*y+z*z); R[1,2] = 2*(x*y-w*z);   R[1,3] = 2*(x*z+w*y)
      R[2,1] = 2*(x*y+w*z);   R[2,2] = 1-2*(x*x+z*z); R[2,3] = 2*(y*z-w*x)
      R[3,1] = 2*(x*z-w*y);   R[3,2] = 2*(y*z+w*x);   R[3,3] = 1-2*(x*x+y*y)
      split(val["inertia"], I, " "); split(val["omega"], om, " "); split(val["q_BO"], q, " ")
      for (i = 1; i <= 3; i++) for (j = 1; j <= 3; j++) { J[i,j] = 0; for (m = 1; m <= 3; m++) J[i,j] += R[i,m] * I[m] * R[j,m] }
      for (i = 1; i <= 3; i++) { wb[i] = 0; for (m = 1; m <= 3; m++) wb[i] += R[i,m] * om[m] }
      nq = sqrt(q[1]^2 + q[2]^2 + q[3]^2 + q[4]^2); for (i = 1; i <= 4; i++) q[i] /= nq
      # q_PO (x) conj(q_R), scalar first
      a0 = q[1]; a1 = q[2]; a2 = q[3]; a3 = q[4]; b0 = w; b1 = -x; b2 = -y; b3 = -z
      qb[1] = a0*b0 - a1*b1 - a2*b2 - a3*b3; qb[2] = a0*b1 + a1*b0 + a2*b3 - a3*b2
      qb[3] = a0*b2 - a1*b3 + a2*b0 + a3*b1; qb[4] = a0*b3 + a1*b2 - a2*b1 + a3*b0
      printf "inertia_tensor = %.17g %.17g %.17g %.17g %.17g %.17g\n", J[1,1], J[2,2], J[3,3], J[1,2], J[1,3], J[2,3]
      printf "k_B = %.17g %.17g %.17g\n", R[1,3], R[2,3], R[3,3]
      printf "omega = %.17g %.17g %.17g\n", wb[1], wb[2], wb[3]
      printf "q_BO = %.17g %.17g %.17g %.17g\n", qb[1], qb[2], qb[3], qb[4]
      for (i = 1; i <= n; i++) if (order[i] != "inertia" && order[i] != "omega" && order[i] != "q_BO") print order[i], "=", val[order[i]]
    }' "$1"
}
maxdiff() { # largest |l - l'| between the l columns (3-5) of two CSVs
  paste -d, "$1" "$2" | awk -F, -v n=$(head -1 "$1" | awk -F, '{ print NF }') 'NR>1 { d = 0; for (i = 3; i <= 5; i++) d += ($i - $(i+n))^2; if (sqrt(d) > m) m = sqrt(d) } END { printf "%.3g", m + 0 }'
}
sed -e 's/^a1 .*//' "$SHORT" >"$tmp/gb.scn"; echo 'a1 = 4e-7' >>"$tmp/gb.scn"
rotated "$tmp/gb.scn" '0.8 0.3 -0.4 0.2' >"$tmp/gbr.scn"
"$SIM" --model full --rtol 1e-13 "$tmp/gb.scn" >"$tmp/gb.csv" 2>/dev/null && ok || ko "general body: diagonal run"
"$SIM" --model full --rtol 1e-13 "$tmp/gbr.scn" >"$tmp/gbr.csv" 2>"$tmp/gbr.err" && ok || ko "general body: rotated tensor run: $(head -1 "$tmp/gbr.err")"
d=$(maxdiff "$tmp/gb.csv" "$tmp/gbr.csv")
awk -v d="$d" 'BEGIN { exit !(d < 1e-9) }' && ok || ko "rotated tensor + k_B: L_O track differs from the diagonal body's by $d (> 1e-9)"
echo "  measured: rotated tensor and k_B vs diagonal body, full model, rtol 1e-13: max |dl| = $d"
# the rotation must matter: the same tensor with k_B = body z is another body
grep -v '^k_B' "$tmp/gbr.scn" >"$tmp/gbz.scn"
"$SIM" --model full --rtol 1e-13 "$tmp/gbz.scn" >"$tmp/gbz.csv" 2>/dev/null
awk -v d="$(maxdiff "$tmp/gb.csv" "$tmp/gbz.csv")" 'BEGIN { exit !(d > 1e-6) }' && ok || ko "k_B has no effect on the track"
# torque-free: L fixed in OXYZ, as well as the integrator keeps it for the diagonal body
drift() { awk -F, 'NR==2 { x = $3; y = $4; z = $5 } NR>2 { d = sqrt(($3-x)^2 + ($4-y)^2 + ($5-z)^2); if (d > m) m = d } END { printf "%.3g", (NR > 10) ? m : 1 }' "$1"; }
for b in gb gbr; do
  sed -e 's/^a0 .*/a0 = 0/; s/^a1 .*/a1 = 0/' "$tmp/$b.scn" >"$tmp/${b}f.scn"
  "$SIM" --model full --rtol 1e-13 "$tmp/${b}f.scn" >"$tmp/${b}f.csv" 2>/dev/null && ok || ko "torque-free run ($b)"
done
d0=$(drift "$tmp/gbf.csv"); d1=$(drift "$tmp/gbrf.csv")
echo "  measured: torque-free l_O drift over the run, rtol 1e-13: diagonal body $d0, rotated tensor $d1"
awk -v a="$d0" -v b="$d1" 'BEGIN { exit !(b <= 10 * a + 1e-13) }' && ok || ko "torque-free tensor body: l_O drift $d1 > 10 x the diagonal body's $d0"
# k_B = 0 0 1 given, and a diagonal inertia_tensor, are the defaults bit for bit
{ grep -v '^inertia ' "$tmp/gb.scn"; echo 'inertia_tensor = 3 2 1.5 0 0 0'; echo 'k_B = 0 0 1'; } >"$tmp/gbd.scn"
"$SIM" --model full "$tmp/gb.scn" >"$tmp/gb1.csv" 2>/dev/null; "$SIM" --model full "$tmp/gbd.scn" >"$tmp/gbd.csv" 2>/dev/null
cmp -s "$tmp/gb1.csv" "$tmp/gbd.csv" && ok || ko "diagonal inertia_tensor + k_B = 0 0 1: full model differs from inertia"
"$SIM" "$tmp/gbd.scn" >"$tmp/gbd.csv" 2>/dev/null && "$SIM" "$tmp/gb.scn" >"$tmp/gb1.csv" 2>/dev/null && cmp -s "$tmp/gb1.csv" "$tmp/gbd.csv" && ok || ko "diagonal inertia_tensor: averaged model differs from inertia"
# the averaged models take the same general body: the rotated description tracks the
# diagonal one (the flight module in both precisions, and avgode)
for m in "averaged double" "averaged float" "avgode double"; do
  set -- $m
  "$SIM" --model $1 --precision $2 "$tmp/gb.scn" >"$tmp/ga.csv" 2>/dev/null && ok || ko "general body: $m, diagonal"
  "$SIM" --model $1 --precision $2 "$tmp/gbr.scn" >"$tmp/gar.csv" 2>"$tmp/gar.err" && ok || ko "general body: $m, rotated: $(head -1 "$tmp/gar.err")"
  d=$(maxdiff "$tmp/ga.csv" "$tmp/gar.csv")
  bar=1e-9; [ "$2" = float ] && bar=2e-4
  awk -v d="$d" -v b="$bar" 'BEGIN { exit !(d < b) }' && ok || ko "general body, $m: rotated description differs by $d (> $bar)"
  echo "  measured: rotated tensor and k_B vs diagonal body, $m: max |dl| = $d"
done
# and the averaged model follows the full one for the rotated body as for the diagonal one
"$SIM" --model compare "$tmp/gbr.scn" >"$tmp/gac.csv" 2>/dev/null && ok || ko "general body: compare"
"$SIM" --model compare "$tmp/gb.scn" >"$tmp/gdc.csv" 2>/dev/null && ok || ko "general body: compare, diagonal"
ar=$(awk -F, 'NR==1 { for (i = 1; i <= NF; i++) if ($i == "angle") c = i } NR>1 && $c > m { m = $c } END { printf "%.3g", m + 0 }' "$tmp/gac.csv")
ad=$(awk -F, 'NR==1 { for (i = 1; i <= NF; i++) if ($i == "angle") c = i } NR>1 && $c > m { m = $c } END { printf "%.3g", m + 0 }' "$tmp/gdc.csv")
echo "  measured: averaged vs full, max angle: rotated tensor $ar rad, diagonal body $ad rad"
awk -v a="$ar" -v b="$ad" 'BEGIN { exit !(a > 0 && a <= 1.01 * b + 1e-9) }' && ok || ko "general body: averaged vs full $ar, diagonal body $ad"
bad both_inertia 'inertia_tensor: .*not both' '$a inertia_tensor = 2000 1500 1000 0 0 0'
bad k_B_not_unit 'k_B: .*unit' '$a k_B = 1 0 1'
bad k_B_zero 'k_B: .*unit' '$a k_B = 0 0 0'
bad tensor_short 'inertia_tensor' 's/^inertia .*/inertia_tensor = 2000 1500 1000 0 0/'
bad tensor_indefinite 'inertia_tensor: .*positive definite' 's/^inertia .*/inertia_tensor = 1000 1000 1000 2000 0 0/'
bad tensor_triangle 'inertia_tensor: .*triangle' 's/^inertia .*/inertia_tensor = 1000 1000 3000 0 0 0/'
bad tensor_range 'inertia_tensor: .*range' 's/^inertia .*/inertia_tensor = 2e9 1.5e9 1e9 0 0 0/'
sed -e 's/^k_B .*/k_B = 0 0 1.0000005/' "$tmp/gbd.scn" >"$tmp/gbk.scn"
"$SIM" --model full "$tmp/gbk.scn" >/dev/null 2>&1 && ok || ko "k_B unit within 1e-6 refused"
# the model itself: T and |L| conserved torque-free, J^-1 and the torque against a rotated diagonal body
cc_out="$tmp/test_tensor"
if ${CC:-cc} -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror -O2 -D_DEFAULT_SOURCE -Isim_host test/cli/test_tensor.c \
     "$(dirname "$SIM")/f64/libsim.a" -lm -o "$cc_out" 2>"$tmp/cc.err"; then
  "$cc_out" && ok || ko "test_tensor"
else ko "test_tensor does not build: $(head -3 "$tmp/cc.err")"; fi

# --- the scenario reader ------------------------------------------------------------
# a comment longer than any line buffer must stay a comment (a 1024-byte fgets buffer
# once split it and ran the tail 'e = 0.9' as a key)
{ printf '#%s' "$(head -c 1022 /dev/zero | tr '\0' x)"; echo 'e = 0.9'; grep -v '^e ' "$DEMO"; } >"$tmp/longc.scn"
bad_file long_comment 'e: missing key' "$tmp/longc.scn"
# long lines are read whole: values padded far past 1 kB give the demo's CSV
awk -v pad="$(head -c 5000 /dev/zero | tr '\0' ' ')" '/^a0 / { $0 = "a0" pad "= 2.3e-5" pad "# " pad } { print }' "$DEMO" >"$tmp/longv.scn"
"$SIM" "$tmp/longv.scn" >"$tmp/longv.csv" 2>/dev/null && cmp -s "$tmp/longv.csv" "$tmp/d.csv" && ok || ko "long lines: not read whole (CSV differs from the demo's)"
# a UTF-8 byte-order mark at the start is accepted
{ printf '\357\273\277'; cat "$DEMO"; } >"$tmp/bom.scn"
"$SIM" "$tmp/bom.scn" >"$tmp/bom.csv" 2>"$tmp/bom.err" && cmp -s "$tmp/bom.csv" "$tmp/d.csv" && ok || ko "UTF-8 BOM: $(head -1 "$tmp/bom.err")"
# a NUL byte would hide the rest of its line: refused by line number
{ grep -v '^a0 ' "$DEMO"; printf 'a0 = 2.3e-5\000 99\n'; } >"$tmp/nul.scn"
bad_file nul_byte "line $(wc -l <"$tmp/nul.scn"): contains a NUL byte" "$tmp/nul.scn"
mkdir -p "$tmp/dir.scn"
bad_file directory 'is a directory' "$tmp/dir.scn"
{ printf '\357\273\277'; sed -e 's/$/\r/' "$DEMO"; } >"$tmp/crlf.scn"
"$SIM" "$tmp/crlf.scn" >"$tmp/crlf.csv" 2>"$tmp/crlf.err" && cmp -s "$tmp/crlf.csv" "$tmp/d.csv" && ok || ko "CRLF line ends: $(head -1 "$tmp/crlf.err")"

# --- --fit: the estimator over a telemetry file ------------------------------------------
# telemetry of the demo's averaged track, one row every 2 days for 10 years, with 1 mrad of
# Gaussian noise (awk, seeded), sigma column; the a priori a0 30 % high
noisy() { # CSV of lvec-sim, seed, sigma -> t,lx,ly,lz,sigma
  awk -F, -v seed="$2" -v s="$3" 'BEGIN { srand(seed); print "t,lx,ly,lz,sigma" }
    function g() { return sqrt(-2 * log(1 - rand())) * cos(6.283185307179586 * rand()) }
    NR > 1 { x = $3 + s * g(); y = $4 + s * g(); z = $5 + s * g(); n = sqrt(x*x + y*y + z*z)
             printf "%s,%.17g,%.17g,%.17g,%g\n", $1, x / n, y / n, z / n, s }' "$1"
}
noisy "$tmp/d.csv" 7 1e-3 >"$tmp/tel.csv"
sed -e 's/^a0 .*/a0 = 2.99e-5/' "$DEMO" >"$tmp/prior.scn"
"$SIM" --fit "$tmp/tel.csv" "$tmp/prior.scn" >"$tmp/fit.out" 2>"$tmp/fit.err" && ok || ko "--fit run: $(head -1 "$tmp/fit.err")"
[ "$(cut -d' ' -f1 "$tmp/fit.out" | tr '\n' ' ')" = "a0 sigma_a0 rms n rejected " ] && ok || ko "--fit keys: $(tr '\n' ' ' <"$tmp/fit.out")"
grep -qvE '^[a-z0-9_]+ = [-+0-9.eE]+$' "$tmp/fit.out" && ko "--fit: a line is not 'key = number': $(cat "$tmp/fit.out")" || ok
key() { awk -v k="$1" '$1 == k { print $3 }' "$2"; }
awk -v a="$(key a0 "$tmp/fit.out")" -v s="$(key sigma_a0 "$tmp/fit.out")" 'BEGIN { exit !(s > 0 && (a - 2.3e-5)^2 <= 9 * s * s) }' && ok || ko "--fit: a0 $(key a0 "$tmp/fit.out") not within 3 sigma ($(key sigma_a0 "$tmp/fit.out")) of 2.3e-5"
[ "$(key n "$tmp/fit.out")" -eq 1827 ] && [ "$(key rejected "$tmp/fit.out")" -eq 0 ] && ok || ko "--fit: n / rejected: $(tr '\n' ' ' <"$tmp/fit.out")"
awk -v r="$(key rms "$tmp/fit.out")" 'BEGIN { exit !(r > 1.2e-3 && r < 1.6e-3) }' && ok || ko "--fit: rms $(key rms "$tmp/fit.out") is not the noise's sqrt(2) 1e-3"
echo "  measured: --fit on 10 years of 1 mrad telemetry, a priori +30 %: $(tr '\n' ' ' <"$tmp/fit.out")"
"$SIM" --fit "$tmp/tel.csv" --fit-a1 --precision float "$tmp/prior.scn" >"$tmp/fit1.out" 2>/dev/null && ok || ko "--fit --fit-a1 float run"
[ "$(cut -d' ' -f1 "$tmp/fit1.out" | tr '\n' ' ')" = "a0 sigma_a0 a1 sigma_a1 rms n rejected " ] && ok || ko "--fit-a1 keys: $(tr '\n' ' ' <"$tmp/fit1.out")"
awk -v a="$(key a1 "$tmp/fit1.out")" -v s="$(key sigma_a1 "$tmp/fit1.out")" 'BEGIN { exit !(s > 0 && a * a <= 9 * s * s) }' && ok || ko "--fit-a1: a1 $(key a1 "$tmp/fit1.out") not within 3 sigma of 0"
# the default sigma (no sigma column) and --sigma
cut -d, -f1-4 "$tmp/tel.csv" >"$tmp/tel4.csv"
"$SIM" --fit "$tmp/tel4.csv" "$tmp/prior.scn" 2>/dev/null | cmp -s - "$tmp/fit.out" && ok || ko "--fit: no sigma column is not the default 1e-3"
"$SIM" --fit "$tmp/tel4.csv" --sigma 2e-3 "$tmp/prior.scn" 2>/dev/null | awk -v s="$(key sigma_a0 "$tmp/fit.out")" '$1 == "sigma_a0" { exit !($3 > 1.5 * s) }' && ok || ko "--sigma 2e-3 does not widen sigma_a0"
# outliers: 5 rows 0.1 rad off are refused, the estimate stays within 1 sigma
awk -F, 'BEGIN { OFS = "," } NR == 100 || NR == 400 || NR == 800 || NR == 1200 || NR == 1600 { $2 = $2 + 0.06; $3 = $3 - 0.08; n = sqrt($2*$2 + $3*$3 + $4*$4); $2 /= n; $3 /= n; $4 /= n } { print }' "$tmp/tel.csv" >"$tmp/telo.csv"
"$SIM" --fit "$tmp/telo.csv" "$tmp/prior.scn" >"$tmp/fito.out" 2>/dev/null && ok || ko "--fit with outliers"
[ "$(key rejected "$tmp/fito.out")" -eq 5 ] && [ "$(key n "$tmp/fito.out")" -eq 1822 ] && ok || ko "--fit outliers: $(tr '\n' ' ' <"$tmp/fito.out")"
awk -v a="$(key a0 "$tmp/fito.out")" -v b="$(key a0 "$tmp/fit.out")" -v s="$(key sigma_a0 "$tmp/fit.out")" 'BEGIN { exit !((a - b)^2 < s * s) }' && ok || ko "--fit outliers moved a0 by more than 1 sigma"
# malformed telemetry: exit 2, the row number on stderr, nothing on stdout
bad_tel() { # name, expected text on stderr, telemetry file[, options]
  local name=$1 want=$2 tel=$3; shift 3
  "$SIM" --fit "$tel" "$@" "$tmp/prior.scn" >"$tmp/bt.out" 2>"$tmp/bt.err"; local rc=$?
  if [ $rc -ne 2 ]; then ko "$name: exit $rc, want 2"; return; fi
  if [ -s "$tmp/bt.out" ]; then ko "$name: output on stdout"; return; fi
  if [ "$(wc -l <"$tmp/bt.err")" -ne 1 ]; then ko "$name: stderr not one line: $(cat "$tmp/bt.err")"; return; fi
  grep -q -- "$want" "$tmp/bt.err" && ok || ko "$name: stderr lacks '$want': $(cat "$tmp/bt.err")"
}
bad_row() { # name, expected text, awk program on the good telemetry
  awk -F, -v OFS=, "$3" "$tmp/tel.csv" >"$tmp/$1.csv"
  bad_tel "$1" "$2" "$tmp/$1.csv"
}
bad_row time_repeat 'row 10 (line 11): time 1382400 s is not after the row before (1382400 s)' 'NR == 11 { $1 = 8 * 172800 } { print }'
bad_row time_back 'row 500 (line 501): time .* not after' 'NR == 501 { $1 = 0 } { print }'
bad_row nan 'row 3 (line 4): column 2 is not finite' 'NR == 4 { $2 = "nan" } { print }'
bad_row inf_t 'row 7 (line 8): column 1 is not finite' 'NR == 8 { $1 = "inf" } { print }'
bad_row not_unit 'row 20 (line 21): |l| = .* not unit within 0.001' 'NR == 21 { $2 = $2 * 1.01 } { print }'
bad_row word 'row 2 (line 3): column 4 is not a number' 'NR == 3 { $4 = "x" } { print }'
bad_row short 'row 5 (line 6): column 4 is not a number' 'NR == 6 { NF = 3 } { print }'
bad_row long 'row 5 (line 6): more than 5 columns' 'NR == 6 { $6 = 1 } { print }'
bad_row sigma_zero 'row 9 (line 10): sigma = 0 is outside' 'NR == 10 { $5 = 0 } { print }'
bad_row before 'row 1 (line 2): time -10 s is before the scenario' 'NR == 2 { $1 = -10 } { print }'
bad_row header 'line 1: the header must be' 'NR == 1 { $1 = "time" } { print }'
head -1 "$tmp/tel.csv" >"$tmp/empty.csv"; bad_tel no_rows 'no rows' "$tmp/empty.csv"
bad_tel missing 'cannot open' "$tmp/nonexistent.csv"
# and the options that do not go together
for o in "--model full" "--csv $tmp/x.csv" "--window 1" "--attitude" "--illum" "--init omega"; do
  "$SIM" --fit "$tmp/tel.csv" $o "$tmp/prior.scn" >"$tmp/o.out" 2>"$tmp/o.err"; rc=$?
  [ $rc -eq 2 ] && [ ! -s "$tmp/o.out" ] && grep -q -- '--fit takes none' "$tmp/o.err" && ok || ko "--fit with $o: exit $rc: $(cat "$tmp/o.err")"
done
for o in "--fit-a1" "--sigma 1e-3"; do
  "$SIM" $o "$DEMO" >/dev/null 2>"$tmp/o.err"; rc=$?
  [ $rc -eq 2 ] && grep -q 'go with --fit' "$tmp/o.err" && ok || ko "$o without --fit: exit $rc: $(cat "$tmp/o.err")"
done
"$SIM" --fit "$tmp/tel.csv" --sigma 0.5 "$tmp/prior.scn" >/dev/null 2>"$tmp/o.err"; [ $? -eq 2 ] && grep -q -- '--sigma must be in' "$tmp/o.err" && ok || ko "--sigma 0.5 accepted"
sed -e 's/^a0 .*/a0 = 0/' "$DEMO" >"$tmp/a00.scn"
"$SIM" --fit "$tmp/tel.csv" "$tmp/a00.scn" >/dev/null 2>"$tmp/o.err"; [ $? -eq 2 ] && grep -q -- '--sigma-a0' "$tmp/o.err" && ok || ko "a0 = 0 without --sigma-a0: $(cat "$tmp/o.err")"
"$SIM" --fit "$tmp/tel.csv" --sigma-a0 3e-5 "$tmp/a00.scn" >"$tmp/fit0.out" 2>/dev/null && awk -v a="$(key a0 "$tmp/fit0.out")" -v s="$(key sigma_a0 "$tmp/fit0.out")" 'BEGIN { exit !((a - 2.3e-5)^2 <= 9 * s * s) }' && ok || ko "a0 = 0 with --sigma-a0 3e-5: $(tr '\n' ' ' <"$tmp/fit0.out")"

# a general body (products of inertia, torque axis off the principal axes): telemetry of the
# averaged equations integrated numerically (--model avgode, no code shared with fsw/), daily
# for a year, noise-free; a0 from the a priori +30 % in both precisions
sed -e 's/^inertia .*/inertia_tensor = 2000 1500 1000 60 -40 25/' -e 's/^t_end .*/t_end = 3.15576e7/' \
    -e 's/^dt .*/dt = 86400/' "$DEMO" >"$tmp/tens.scn"
echo "k_B = 0.3 0 0.953939" >>"$tmp/tens.scn"
"$SIM" --model avgode "$tmp/tens.scn" 2>/dev/null | cut -d, -f1,3-5 >"$tmp/telt.csv"
sed -e 's/^a0 .*/a0 = 2.99e-5/' "$tmp/tens.scn" >"$tmp/priort.scn"
for pr in double float; do
  "$SIM" --fit "$tmp/telt.csv" --sigma 3e-4 --precision $pr "$tmp/priort.scn" >"$tmp/fitt.out" 2>/dev/null && ok || ko "--fit general body ($pr) run"
  awk -v a="$(key a0 "$tmp/fitt.out")" -v s="$(key sigma_a0 "$tmp/fitt.out")" 'BEGIN { exit !(s > 0 && (a - 2.3e-5)^2 <= 9 * s * s && (a / 2.3e-5 - 1)^2 < 1e-10) }' && ok || ko "--fit general body ($pr): $(tr '\n' ' ' <"$tmp/fitt.out")"
  echo "  measured: --fit, general body vs avgode, a year daily, a priori +30 % ($pr): $(tr '\n' ' ' <"$tmp/fitt.out")"
done

# --- --attitude and --illum: the body's attitude and the sun angle of the torque axis ------
ATT=qw,qx,qy,qz,wx,wy,wz; ILL=cos_eps_mean,cos_eps_min,cos_eps_max
base=$(head -1 "$tmp/d.csv")
# the header has the columns of each option, attitude first; every row as many fields
for m in "averaged double" "averaged float" "full double"; do
  set -- $m
  for o in "--attitude" "--illum" "--attitude --illum" "--illum --attitude"; do
    want=$base; case "$o" in *attitude*) want=$want,$ATT;; esac; case "$o" in *illum*) want=$want,$ILL;; esac
    "$SIM" --model $1 --precision $2 $o "$SHORT" >"$tmp/x.csv" 2>"$tmp/x.err" && ok || ko "$o ($m): exit $?: $(head -1 "$tmp/x.err")"
    [ "$(head -1 "$tmp/x.csv")" = "$want" ] && ok || ko "$o ($m): header $(head -1 "$tmp/x.csv"), want $want"
    awk -F, 'NR==1 { n = NF } NF != n { bad++ } END { exit !(NR == 22 && bad == 0) }' "$tmp/x.csv" && ok || ko "$o ($m): rows or fields"
  done
  # the rows' own columns are those of a run without the options (--illum's windows leave the run alone)
  "$SIM" --model $1 --precision $2 "$SHORT" >"$tmp/x0.csv" 2>/dev/null
  cut -d, -f1-13 "$tmp/x.csv" | cmp -s - "$tmp/x0.csv" && ok || ko "--attitude --illum ($m): the L columns differ from a plain run"
done
# qa CSV1 CSV2: per row the attitude angle 2 |q1 -+ q2| (either sign: q and -q are one attitude)
# and |w1 - w2| / |w2|, over the attitude columns of both (by name); prints the largest of each
qa() {
  paste -d, "$1" "$2" | awk -F, -v n="$(head -1 "$1" | awk -F, '{ print NF }')" '
    NR == 1 { for (i = 1; i <= n; i++) c[$i] = i; next }
    { dp = 0; dm = 0; dw = 0; w = 0
      for (i = 0; i < 4; i++) { a = $(c["qw"] + i); b = $(n + c["qw"] + i); dp += (a - b)^2; dm += (a + b)^2 }
      for (i = 0; i < 3; i++) { a = $(c["wx"] + i); b = $(n + c["wx"] + i); dw += (a - b)^2; w += b * b }
      d = 2 * sqrt(dp < dm ? dp : dm); if (d > ma) ma = d; r = sqrt(dw / w); if (r > mw) mw = r }
    END { printf "%.3g %.3g", ma + 0, mw + 0 }'
}
# torque-free, a scaled body (test/cli/short.scn without a0: ~1200 spin periods in 2e4 s): the
# module's Euler-Poinsot motion against the full integration at rtol 1e-14; also the same body
# described in rotated axes (inertia_tensor, k_B)
sed -e 's/^a0 .*/a0 = 0/; s/^t_end .*/t_end = 2e4/; s/^dt .*/dt = 1e3/' "$SHORT" >"$tmp/tf.scn"
rotated "$tmp/tf.scn" '0.8 0.3 -0.4 0.2' >"$tmp/tfr.scn"
for b in tf tfr; do
  "$SIM" --model full --rtol 1e-14 --attitude "$tmp/$b.scn" >"$tmp/${b}_full.csv" 2>/dev/null && ok || ko "torque-free full --attitude ($b)"
  for pr in double float; do
    "$SIM" --precision $pr --attitude "$tmp/$b.scn" >"$tmp/${b}_$pr.csv" 2>/dev/null && ok || ko "torque-free averaged --attitude ($b, $pr)"
    set -- $(qa "$tmp/${b}_$pr.csv" "$tmp/${b}_full.csv")
    bar=1e-9; [ $pr = float ] && bar=5e-3
    echo "  measured: torque-free attitude, averaged ($pr) vs full (rtol 1e-14), $b body, 21 rows over 2e4 s: max angle $1 rad, max |dw|/|w| $2 (bar $bar)"
    awk -v a="$1" -v w="$2" -v b="$bar" 'BEGIN { exit !(a <= b && w <= b) }' && ok || ko "torque-free attitude ($b, $pr): angle $1, |dw|/|w| $2 > $bar"
  done
done
# the check can see an error: the attitude turns by far more than the bar over the run, and the
# full model's first row is the scenario's attitude and rate
head -2 "$tmp/tf_full.csv" >"$tmp/q0.csv"; sed -n '1p;$p' "$tmp/tf_full.csv" >"$tmp/q1.csv"
set -- $(qa "$tmp/q0.csv" "$tmp/q1.csv")
awk -v a="$1" 'BEGIN { exit !(a > 0.1) }' && ok || ko "torque-free: the attitude does not move ($1 rad over the run)"
awk -F, 'NR == 2 { q = sqrt(1 + 0.04 + 0.01 + 0.09); if (($14 - 1/q)^2 + ($15 - 0.2/q)^2 + ($16 + 0.1/q)^2 + ($17 - 0.3/q)^2 > 1e-28 ||
  ($18 - 0.1)^2 + ($19 - 0.05)^2 + ($20 - 0.3)^2 > 1e-28) bad = 1 } END { exit bad }' "$tmp/tf_full.csv" && ok || ko "full --attitude: row 0 is not the scenario's q_BO and omega"
# with the torque (short.scn, kappa0 ~ 0.4): the illumination, module vs the full model's windows
"$SIM" --attitude --illum "$SHORT" >"$tmp/ia.csv" 2>"$tmp/ia.err" && ok || ko "averaged --illum"
"$SIM" --model full --attitude --illum "$SHORT" >"$tmp/if.csv" 2>/dev/null && ok || ko "full --illum"
for f in ia if; do
  awk -F, 'NR > 1 { if (!($22 <= $21 && $21 <= $23 && $22 >= -1 && $23 <= 1 && $23 - $22 > 0.1)) bad++ } END { exit bad > 0 }' "$tmp/$f.csv" && ok || ko "$f: not -1 <= cos_eps_min <= cos_eps_mean <= cos_eps_max <= 1 with a range"
done
ill=$(paste -d, "$tmp/ia.csv" "$tmp/if.csv" | awk -F, 'NR > 1 { for (i = 21; i <= 23; i++) { d = $i - $(i + 23); d = d < 0 ? -d : d; if (d > m[i]) m[i] = d } }
  END { printf "%.3g %.3g %.3g", m[21], m[22], m[23] }')
set -- $ill
echo "  measured: --illum on short.scn, averaged vs full (window of $(sed -n 's/^#define FULL_ILLUM_CYCLES \([0-9]*\).*/\1/p' sim_host/full_run.h) cycles): max |d| mean $1, min $2, max $3 (bar 5e-3)"
awk -v a="$1" -v b="$2" -v c="$3" 'BEGIN { exit !(a <= 5e-3 && b <= 5e-3 && c <= 5e-3) }' && ok || ko "--illum: averaged vs full differ by more than 5e-3: $ill"
# the module's mean is F (l . e_r) = F cos(eps_L), F from the summary line
F=$(sed -n 's/.* F=\([-0-9.e+]*\) .*/\1/p' "$tmp/ia.err")
awk -F, -v F="$F" 'NR > 1 { d = $21 - F * cos($9); if (d * d > 1e-16) bad++ } END { exit !(F > 0.5 && bad == 0) }' "$tmp/ia.csv" && ok || ko "averaged cos_eps_mean is not F cos(eps_L) (F = $F)"
# nan, and one line on stderr that says why: no attitude (--init lt), a1 != 0
nanrun() { # name, status wanted, scenario, options...
  local name=$1 want=$2 scn=$3; shift 3
  "$SIM" "$@" --attitude --illum "$scn" >"$tmp/n.csv" 2>"$tmp/n.err"; local rc=$?
  [ $rc -eq 0 ] && ok || ko "$name: exit $rc: $(head -1 "$tmp/n.err")"
  awk -F, 'NR > 1 { for (i = 14; i <= 20; i++) if ($i != "nan") bad++; for (i = 21; i <= 23; i++) if (!($i == $i + 0)) bad++ } END { exit !(NR == 22 && bad == 0) }' "$tmp/n.csv" && ok || ko "$name: attitude columns not nan, or illumination columns not numbers"
  [ "$(grep -c 'nan' "$tmp/n.err")" -eq 1 ] && grep -q "^lvec-sim: warning: --attitude: qw\.\.wz are nan in 21 of 21 rows: lvec_predict_attitude returned $want (.*)$" "$tmp/n.err" && ok || ko "$name: stderr does not say once why ($want): $(cat "$tmp/n.err")"
  grep -q -- '--illum' "$tmp/n.err" && ko "$name: a --illum line though its columns are numbers" || ok
}
for pr in double float; do
  nanrun "--init lt ($pr)" LVEC_E_NO_ATTITUDE "$SHORT" --init lt --precision $pr
  cut -d, -f1-13,21-23 "$tmp/n.csv" >"$tmp/nlt.csv"
  tol=1e-12; [ $pr = float ] && tol=1e-5   # the state formed in double from L and T, or in the module from omega and q
  "$SIM" --init omega --illum --precision $pr "$SHORT" 2>/dev/null | paste -d, - "$tmp/nlt.csv" | awk -F, -v tol=$tol 'NR > 1 { for (i = 3; i <= 5; i++) if (($i - $(i + 16))^2 > tol * tol) bad++
    for (i = 14; i <= 16; i++) if (($i - $(i + 16))^2 > 100 * tol * tol) bad++ } END { exit bad > 0 }' && ok || ko "--init lt ($pr): l differs from --init omega's by more than $tol, or the illumination by more than 10 x that"
  nanrun "a1 != 0 ($pr)" LVEC_E_ATT_A1 "$tmp/gb.scn" --precision $pr
done
# the options' errors: exit 2, one line, no CSV
bad_file att_compare '--attitude and --illum go with --model averaged and full only' "$SHORT" --model compare --attitude
bad_file ill_avgode '--attitude and --illum go with --model averaged and full only' "$SHORT" --model avgode --illum
bad_file ill_compare '--attitude and --illum go with --model averaged and full only' "$SHORT" --model compare --illum
for m in full compare avgode; do bad_file "init_lt_$m" '--init lt goes with --model averaged only' "$SHORT" --model $m --init lt; done
bad_file init_bogus '--init must be omega or lt' "$SHORT" --init theta
bad_file long_full_illum 't_end: .*and the --illum windows of every row.*--window DAYS' "$DEMO" --model full --illum
for m in averaged full; do
  out_fail "stdout /dev/full ($m --attitude --illum)" 'stdout' sh -c '"$1" --model "$2" --attitude --illum "$3" >/dev/full' sh "$SIM" $m "$SHORT"
  out_fail "--csv /dev/full ($m --attitude --illum)" '/dev/full' "$SIM" --model $m --attitude --illum --csv /dev/full "$SHORT"
done
# docs/cli.md states the window of full_run.h
for k in CYCLES SAMPLES; do
  v=$(sed -n "s/^#define FULL_ILLUM_$k \([0-9]*\).*/\1/p" sim_host/full_run.h)
  [ -n "$v" ] && case $k in CYCLES) grep -q "its length W is $v tumbling cycles" docs/cli.md;; SAMPLES) grep -q "at least $v per turn" docs/cli.md;; esac && ok || ko "docs/cli.md does not state FULL_ILLUM_$k = $v"
done

# --- --help and docs/cli.md ------------------------------------------------------------
"$SIM" --help >"$tmp/help.txt" 2>"$tmp/help.err" && [ -s "$tmp/help.txt" ] && [ ! -s "$tmp/help.err" ] && ok || ko "--help: not exit 0 with the text on stdout"
"$SIM" -h | cmp -s - "$tmp/help.txt" && ok || ko "-h differs from --help"
awk '/^<!-- begin lvec-sim --help -->/ { on = 1; next } /^<!-- end lvec-sim --help -->/ { on = 0 } on' docs/cli.md | sed -e '1d' -e '$d' >"$tmp/help.md"
cmp -s "$tmp/help.txt" "$tmp/help.md" && ok || ko "docs/cli.md's option block differs from --help: $(diff "$tmp/help.txt" "$tmp/help.md" | head -5)"
# every option the parser takes is in the help text; every key the loader takes and every CSV
# column is in docs/cli.md
for o in $(grep -o 'strcmp(argv\[i\], "-[-a-z]*")' sim_host/main.c | sed 's/.*"\(.*\)")/\1/' | sort -u); do
  grep -q -- "$o" "$tmp/help.txt" && ok || ko "option $o missing from --help"
done
for k in $(sed -n '/keys\[\] = {/,/^};/p' sim_host/scenario.c | grep -o '{"[a-zA-Z_0-9]*"' | tr -d '{"'); do
  grep -q "^| \`$k\` |" docs/cli.md && ok || ko "scenario key $k missing from docs/cli.md's table"
done
for c in $(head -1 "$tmp/cmp.csv" | tr , ' ') $(echo "$ATT,$ILL" | tr , ' '); do
  grep -q "^| .*\`$c\`.* |" docs/cli.md && ok || ko "CSV column $c missing from docs/cli.md"
done
grep -q 'docs/cli.md' README.md && ok || ko "README does not link docs/cli.md"
"$SIM" --help >/dev/full 2>"$tmp/help.err"; [ $? -eq 2 ] && [ "$(wc -l <"$tmp/help.err")" -eq 1 ] && ok || ko "--help >/dev/full: not exit 2 with one line"
for o in --model --precision --rtol --window --csv --fit --sigma --sigma-a0 --sigma-a1 --init; do
  "$SIM" "$SHORT" $o >/dev/null 2>"$tmp/o.err"; [ $? -eq 2 ] && [ "$(wc -l <"$tmp/o.err")" -eq 1 ] && grep -q -- "$o needs a value" "$tmp/o.err" && ok || ko "$o without a value: $(cat "$tmp/o.err")"
done
"$SIM" --bogus "$SHORT" >/dev/null 2>"$tmp/o.err"; [ $? -eq 2 ] && [ "$(wc -l <"$tmp/o.err")" -eq 1 ] && ok || ko "unknown option: not exit 2 with one line: $(cat "$tmp/o.err")"
"$SIM" >/dev/null 2>"$tmp/o.err"; [ $? -eq 2 ] && [ "$(wc -l <"$tmp/o.err")" -eq 1 ] && ok || ko "no scenario: not exit 2 with one line"
"$SIM" --model bogus "$DEMO" >/dev/null 2>&1; [ $? -eq 2 ] && ok || ko "--model bogus"
"$SIM" --precision half "$DEMO" >/dev/null 2>&1; [ $? -eq 2 ] && ok || ko "--precision half"
"$SIM" /nonexistent.scn >/dev/null 2>&1; [ $? -eq 2 ] && ok || ko "missing file"

echo "cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
