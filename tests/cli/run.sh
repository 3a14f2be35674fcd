#!/bin/sh
# CLI tests: run the binary on the example vehicles and on bad input, compare
# JSON/CSV with expected values (tolerances stated), and run the man page's
# EXAMPLES. Usage: BRAKECALC=./brakecalc JGET=build/tests/jget sh tests/cli/run.sh
set -u
BC=${BRAKECALC:-./brakecalc}
JGET=${JGET:-build/tests/jget}
T=$(mktemp -d "${TMPDIR:-/tmp}/bccli.XXXXXX")
trap 'rm -rf "$T"' EXIT
pass=0
fail=0

ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
bc() { $BC "$@"; }

# near ACTUAL EXPECTED TOL: |a - e| <= tol
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a != "" && d <= t) }'; }

# jcheck NAME FILE PATH EXPECTED TOL
jcheck() {
	v=$($JGET "$2" "$3" 2>&1)
	if near "$v" "$4" "$5"; then ok; else bad "$1: $3 = '$v', expected $4 +/- $5"; fi
}

# jstr NAME FILE PATH EXPECTED
jstr() {
	v=$($JGET "$2" "$3" 2>&1)
	if [ "$v" = "$4" ]; then ok; else bad "$1: $3 = '$v', expected '$4'"; fi
}

# run_json NAME OUTFILE ARGS...: must exit 0 and print valid JSON
run_json() {
	name=$1 out=$2
	shift 2
	if bc "$@" -f json >"$out" 2>"$T/err"; then
		if $JGET "$out"; then ok; else bad "$name: invalid JSON"; fi
	else
		bad "$name: exit $? ($(cat "$T/err"))"
	fi
}

# expect_usage NAME NEEDLE ARGS...: exit 2, empty stdout, stderr 'brakecalc: ...NEEDLE...'
expect_usage() {
	name=$1 needle=$2
	shift 2
	bc "$@" >"$T/out" 2>"$T/err"
	rc=$?
	if [ $rc -ne 2 ]; then bad "$name: exit $rc, expected 2"; return; fi
	if [ -s "$T/out" ]; then bad "$name: stdout not empty"; return; fi
	if [ "$(wc -l <"$T/err")" -ne 1 ] || ! grep -q '^brakecalc: ' "$T/err"; then
		bad "$name: stderr is not one 'brakecalc:' line: $(cat "$T/err")"
		return
	fi
	if grep -qF -- "$needle" "$T/err"; then ok; else bad "$name: stderr '$(cat "$T/err")' lacks '$needle'"; fi
}

# ---- every example vehicle, every format ----
for f in vehicles/*.yaml; do
	run_json "show $f" "$T/show.json" show "$f"
	for fmt in table csv; do
		if bc show "$f" -f $fmt >"$T/o" 2>"$T/err" && [ -s "$T/o" ] && [ ! -s "$T/err" ]; then ok; else bad "show $f -f $fmt"; fi
	done
	bc show "$f" -u us >/dev/null 2>&1 && ok || bad "show $f -u us"
done

# ---- show: resolved values ----
run_json show "$T/g.json" show vehicles/gillespie-car.yaml
jcheck show-gl "$T/g.json" loads.0.weight 18122.0548605713 1e-6           # 4074 lbf in N
jcheck show-gl "$T/g.json" loads.0.b 1.4949776632302405 1e-12              # 2210*108.5/4074 in
jcheck show-gl "$T/g.json" axles.0.gain 0.000327741 1e-9                   # 20 in^3
jcheck show-gl "$T/g.json" valve.knee 1999479.6 0.1                       # 290 psi
run_json show "$T/s.json" show vehicles/surrey-fwd-car.yaml
jcheck show-surrey "$T/s.json" axles.0.gain 0.000199504 1e-9             # 0.6*pi/4*0.056^2*0.135
jcheck show-surrey "$T/s.json" axles.0.brake_factor 0.6 1e-12
jcheck show-surrey "$T/s.json" installed_front_share 0.8002 0.0001
run_json show "$T/m.json" show vehicles/mining-truck.yaml
jcheck show-mining "$T/m.json" loads.0.front_fraction 0.363 1e-12
jcheck show-mining "$T/m.json" axles.1.rise_time 1.0066 1e-12
jstr show-mining "$T/m.json" response.per_axle true
# --set is applied before validation and shows in `show`
run_json set "$T/set.json" show vehicles/gillespie-car.yaml --set loads.gvwr.cg_height=0.62m --set brakes.rear.gain=12in*lbf/psi
jcheck set "$T/set.json" loads.0.cg_height 0.62 1e-15
jcheck set "$T/set.json" axles.1.gain 0.000196645 1e-9
run_json set-index "$T/si0.json" show tests/proportion/no-valve-passes.yaml --set requirements.0.mu=0.5
jcheck set-index "$T/si0.json" requirements.0.mu 0.5 1e-15
expect_usage set-index-past "list index 9 is past the end" show tests/proportion/no-valve-passes.yaml --set requirements.9.mu=0.5
expect_usage set-range "cg_height must be > 0" show vehicles/gillespie-car.yaml --set loads.gvwr.cg_height=-1m
expect_usage set-dim "brakecalc: loads.gvwr.cg_height=3kg: cg_height: expected a length" show vehicles/gillespie-car.yaml --set loads.gvwr.cg_height=3kg

# ---- efficiency vs pressure: Gillespie's table (seeds/000; the seed rounds
# forces to 1 lb, z and mu to 0.001, efficiency to 1 %) ----
run_json eff "$T/e.json" efficiency vehicles/gillespie-car.yaml --pressure-step 100psi --pressure-max 700psi
LB=4.4482216152605
i=0
for row in "330 231 .138 97" "661 462 .276 99" "991 677 .409 94" "1321 747 .508 100" \
	"1651 816 .606 98" "1982 886 .704 98" "2312 955 .802 98"; do
	set -- $row
	jcheck eff-gl "$T/e.json" rows.$i.force_front "$(awk -v x="$1" -v l=$LB 'BEGIN{print x*l}')" "$LB"
	jcheck eff-gl "$T/e.json" rows.$i.force_rear "$(awk -v x="$2" -v l=$LB 'BEGIN{print x*l}')" "$LB"
	jcheck eff-gl "$T/e.json" rows.$i.z "$3" 0.001
	jcheck eff-gl "$T/e.json" rows.$i.efficiency "$(awk -v x="$4" 'BEGIN{print x/100}')" 0.01
	i=$((i + 1))
done
bc efficiency vehicles/gillespie-car.yaml --pressure-step 100psi --pressure-max 700psi -f csv -u us >"$T/e.csv"
if head -1 "$T/e.csv" | grep -q '^pressure_front \[psi\],pressure_rear \[psi\],force_front \[lbf\]' && [ "$(wc -l <"$T/e.csv")" -eq 8 ]; then ok; else bad "efficiency csv: $(head -1 "$T/e.csv")"; fi
# CSV and JSON carry the same numbers (psi -> Pa)
v=$(awk -F, 'NR==4 {print $2}' "$T/e.csv")
near "$v" 293 1e-9 && ok || bad "csv rear pressure at 300 psi: $v"

# ---- efficiency vs mu: Surrey A3 (seeds/001) ----
# The seed took b = 1.51 m and phi = 0.8 exactly: with those its digits match.
run_json a3 "$T/a3.json" efficiency vehicles/surrey-fwd-car.yaml --vs-mu --mu-max 1.6 \
	--set loads.laden.front_fraction=0.5490909090909091 --set brakes.rear.piston_diameter=31.019055726791848mm
jcheck a3 "$T/a3.json" rows.0.efficiency_front 0.70298 1e-5
jcheck a3 "$T/a3.json" rows.0.efficiency_rear 2.059801 1e-5
jcheck a3 "$T/a3.json" rows.9.efficiency 0.89881 1e-5
jcheck a3 "$T/a3.json" rows.13.efficiency 0.970266 1e-5
jstr a3 "$T/a3.json" rows.12.limiting_axle front
jstr a3 "$T/a3.json" rows.13.limiting_axle rear
# the file as it is (31 mm rear pistons, 55:45) within 0.2 % of A3
run_json a3-file "$T/a3f.json" efficiency vehicles/surrey-fwd-car.yaml --vs-mu --mu-max 1.4
jcheck a3-file "$T/a3f.json" rows.0.efficiency_front 0.70298 0.0014
jcheck a3-file "$T/a3f.json" rows.13.efficiency 0.970266 0.0019

# ---- ideal: Surrey unladen at 1.3 g (seeds/001: 13,180 N / 3,382 N with g = 9.8;
# with g0: 13,189 N and 3,384 N) ----
run_json ideal "$T/i.json" ideal vehicles/surrey-fwd-car.yaml --load unladen --z-max 1.3 --z-step 0.1 --mu 0.3,0.81
jcheck ideal "$T/i.json" rows.13.z 1.3 1e-12
jcheck ideal "$T/i.json" rows.13.front_force 13189.4 0.5
jcheck ideal "$T/i.json" rows.13.rear_force 3383.9 0.5
jcheck ideal "$T/i.json" rows.13.front_share 0.7958 0.00005
jcheck ideal "$T/i.json" critical_z 1.32315 0.00005    # (0.80019*2.75 - 1.5125)/0.52
jstr ideal "$T/i.json" load unladen
jcheck ideal "$T/i.json" lockup.1.mu 0.81 1e-12
run_json ideal-valve "$T/iv.json" ideal vehicles/gillespie-car.yaml
jstr ideal-valve "$T/iv.json" critical_z null                 # a valve: not a straight line
run_json ideal-all "$T/ia.json" ideal vehicles/gillespie-car.yaml --all-loads
jstr ideal-all "$T/ia.json" loads.1.load lightly_loaded

# ---- stop: Gillespie examples (seeds/000), g0 instead of 32.2 ft/s^2 ----
run_json stop1 "$T/st.json" stop vehicles/gillespie-light-truck.yaml --speed 60mph --force 2000lbf --no-aero
jcheck stop1 "$T/st.json" distance 66.6682 0.0005          # 218.73 ft
jcheck stop1 "$T/st.json" time 4.971 0.0005
jcheck stop1 "$T/st.json" z 0.55021 0.00001
jcheck stop1 "$T/st.json" power_initial 238623.96 0.01      # 2000 lbf * 88 ft/s = 320 hp
jcheck stop1 "$T/st.json" power_mean 119311.98 0.01         # 160 hp
run_json stop2 "$T/st2.json" stop vehicles/gillespie-light-truck.yaml --speed 60mph --force 2000lbf
jcheck stop2 "$T/st2.json" distance 65.4895 0.065          # 214.7 ft within 0.1 %
jcheck stop2 "$T/st2.json" time 4.908 0.005
# each mode gives the same result when it describes the same force
bc stop vehicles/gillespie-light-truck.yaml --speed 60mph --decel 0.5502063273727649g --no-aero -f json >"$T/d.json"
jcheck modes "$T/d.json" distance "$($JGET "$T/st.json" distance)" 1e-9
p=$(awk -v f=2000 'BEGIN { print f }')
bc stop vehicles/surrey-fwd-car.yaml --speed 100km/h --pressure 5MPa -f json >"$T/p.json"
F=$($JGET "$T/p.json" brake_force)
bc stop vehicles/surrey-fwd-car.yaml --speed 100km/h --force "${F}N" -f json >"$T/f.json"
jcheck modes "$T/f.json" distance "$($JGET "$T/p.json" distance)" 1e-9
# --pedal-force is --pressure at the line pressure it makes; --mu is --force at z_max W
bc stop vehicles/surrey-fwd-car.yaml --speed 100km/h --pedal-force 200N --set hydraulics.booster.ratio=2.96 -f json >"$T/pe.json"
P=$(awk 'BEGIN { printf "%.17g", 200 * 5 * 2.96 / (3.14159265358979323846 * 0.0238 * 0.0238 / 4) }')
bc stop vehicles/surrey-fwd-car.yaml --speed 100km/h --pressure "${P}Pa" -f json >"$T/pp.json"
jcheck modes-pedal "$T/pe.json" distance "$($JGET "$T/pp.json" distance)" 1e-9
bc stop vehicles/gillespie-car.yaml --speed 100km/h --mu 0.5 -f json >"$T/m5.json"
F=$($JGET "$T/m5.json" brake_force)
bc stop vehicles/gillespie-car.yaml --speed 100km/h --force "${F}N" -f json >"$T/m5f.json"
jcheck modes-mu "$T/m5f.json" distance "$($JGET "$T/m5.json" distance)" 1e-9
bc efficiency vehicles/gillespie-car.yaml --vs-mu -f json >"$T/mu.json"
jcheck modes-mu "$T/m5.json" z "$($JGET "$T/mu.json" rows.4.z_max)" 1e-12
# efficiency does not depend on the units of the file: gains and loads in SI
bc efficiency vehicles/gillespie-car.yaml --vs-mu -f json --set brakes.front.gain=0.000327741278 \
	--set brakes.rear.gain=0.0002294188946 --set loads.gvwr.weight=18122.0548605713 \
	--set loads.gvwr.front=9830.5697697257 --set loads.gvwr.cg_height=0.5207 --set wheelbase=2.7559 \
	--set tire_radius=0.307594 >"$T/musi.json"
jcheck units-eff "$T/musi.json" rows.7.efficiency "$($JGET "$T/mu.json" rows.7.efficiency)" 1e-6
# results do not depend on the units used on the command line
bc stop vehicles/gillespie-light-truck.yaml --speed 96.56064km/h --force 8896.443230521N -f json >"$T/si.json"
jcheck units "$T/si.json" distance "$($JGET "$T/st2.json" distance)" 1e-9
# ... nor in the file
sed -e 's/3635 lbf/1648.8082 kg/' -e 's/0.00935 lbf\*s^2\/ft^2/0.44767 kg\/m/' vehicles/gillespie-light-truck.yaml >"$T/si.yaml"
bc stop "$T/si.yaml" --speed 60mph --force 2000lbf -f json >"$T/si2.json"
jcheck units-file "$T/si2.json" distance "$($JGET "$T/st2.json" distance)" 1e-4
# --mu says which axle limits; response times per axle (mining truck, Table 12)
# (a supply far above the lock pressure: at its own 0.86 MPa no axle of the
# truck locks on mu 0.5, and then none limits)
run_json stop-mu "$T/mu.json" stop vehicles/mining-truck.yaml --speed 25km/h --mu 0.5 --set air_system.supply_pressure=10MPa
v=$($JGET "$T/mu.json" limiting_axle)
case $v in front|rear) ok ;; *) bad "stop --mu limiting_axle '$v'" ;; esac
run_json stop-mu-cap "$T/muc.json" stop vehicles/mining-truck.yaml --speed 25km/h --mu 0.5
jstr stop-mu-cap "$T/muc.json" limiting_axle null   # capped: no axle locks
jstr stop-mu-cap "$T/muc.json" axles.1.limited_by supply
jcheck stop-mu "$T/mu.json" response_time 1.1086 1e-12      # rear 0.0853 + 1.0066... front 0.1039+1.0047
# a grade steeper than the brakes hold is an error, not NaN
expect_usage nostop "cannot stop" stop vehicles/gillespie-light-truck.yaml --speed 60mph --force 100lbf --grade -30%
# MFDD of a constant deceleration is that deceleration
jcheck mfdd "$T/st.json" mfdd "$($JGET "$T/st.json" deceleration)" 1e-9

# ---- heavy vehicles: the mining truck ("Virtual Prototype and Experiment
# Study on Mining Truck Air Brake System") ----
MT=vehicles/mining-truck.yaml
# Table 8: five measured service stops, front and rear at nearly one pressure
# (their mean is the application pressure). Tolerances: 0.03 g on the
# deceleration (printed to 0.01 g, and 0.21-0.24 g at 0.61-0.66 MPa scatter
# more than the pressure explains) and 10 % on the distance (tests 002 and
# 004, same speed and pressure, differ by 9.9 %). With 4 rear brakes the file
# predicted 0.36 g: this is the test of the count.
while read -r n v pf pr zm sm; do
	p=$(awk -v a="$pf" -v b="$pr" 'BEGIN { printf "%.4f", (a + b) / 20 }')
	run_json "table8-$n" "$T/t8.json" stop $MT --speed "${v}km/h" --pressure "${p}MPa"
	jcheck "table8-$n z" "$T/t8.json" z "$zm" 0.03
	jcheck "table8-$n distance" "$T/t8.json" distance "$sm" "$(awk -v s="$sm" 'BEGIN { print 0.10 * s }')"
done <<'EOF8'
001 36.55 6.56 6.44 0.21 28.81
002 37.86 6.14 6.14 0.22 29.11
003 38.89 6.46 6.44 0.24 31.2
004 37.89 6.12 6.14 0.21 31.98
005 40.13 6.48 6.46 0.22 35.17
EOF8
# the paper's torque totals: 2 x gain x pressure per axle
run_json show-mt "$T/mt.json" show $MT
# (to 0.004 %: 2 x 23487 x 0.63 = 29593.6, 2 x 41264 x 0.64 = 52817.9 against 52,819)
jcheck totals-front "$T/mt.json" axles.0.gain "$(awk 'BEGIN { printf "%.17g", 29594 / (2 * 0.63e6) }')" 1e-6
jcheck totals-rear "$T/mt.json" axles.1.gain "$(awk 'BEGIN { printf "%.17g", 52819 / (2 * 0.64e6) }')" 1e-6
jcheck scam-geometry-front "$T/mt.json" axles.0.gain_from_geometry 38083.28e-6 1e-8
jcheck scam-geometry-rear "$T/mt.json" axles.1.gain_from_geometry 42145.42e-6 1e-8
jcheck scam-ratio "$T/mt.json" axles.0.gain_ratio 1.6215 1e-4
jstr scam-source "$T/mt.json" axles.0.gain_source file
jcheck emergency-torque "$T/mt.json" axles.1.emergency_torque 25580 1e-9
sed '/gain: 23487/d' $MT >"$T/geo.yaml"
bc show "$T/geo.yaml" --set brakes.front.shoes.scam_variant=lining-friction -f json >"$T/mt2.json" 2>"$T/err"
jstr scam-geometry-used "$T/mt2.json" axles.0.gain_source geometry
jcheck scam-lining-friction "$T/mt2.json" axles.0.gain 42360.98e-6 1e-8
# spring brakes, both axles: fixed torques, emergency response (Table 13)
run_json emergency "$T/em.json" stop $MT --speed 30km/h --emergency
jstr emergency-state "$T/em.json" brake_state emergency
jcheck emergency-force "$T/em.json" brake_force "$(awk 'BEGIN { printf "%.17g", 2 * (14560 + 25580) / 0.8085 }')" 1e-6
jcheck emergency-response "$T/em.json" response_time "$(awk 'BEGIN { print 0.3055 + 1.4344 }')" 1e-9
# circuit failure at a pressure: the failed axle on its spring brake
run_json fail-rear "$T/fr.json" stop $MT --speed 30km/h --circuit-failure rear --pressure 0.64MPa
jstr fail-rear "$T/fr.json" rear_brake "spring brake"
jstr fail-rear "$T/fr.json" front_brake "service brake"
jcheck fail-rear "$T/fr.json" rear_force "$(awk 'BEGIN { printf "%.17g", 2 * 25580 / 0.8085 }')" 1e-6
jcheck fail-rear "$T/fr.json" front_force "$(awk 'BEGIN { printf "%.17g", 2 * 23487 * 0.64 / 0.8085 }')" 1e-6
jstr fail-rear "$T/fr.json" shorter_than_intact false
# --mu: the intact axle at its lock limit; the truck's design is rear-limited,
# so with the front failed on mu 0.2 it stops shorter than intact (SPEC 4.8)
run_json fail-front-mu "$T/ffm.json" stop $MT --speed 30km/h --circuit-failure front --mu 0.2
jstr fail-front-mu "$T/ffm.json" shorter_than_intact true
jstr fail-front-mu "$T/ffm.json" rear_locked false
bc stop $MT --speed 30km/h --circuit-failure rear --mu 0.1 >/dev/null 2>"$T/err"
grep -q "warning: the rear spring brake would exceed the lock limit" "$T/err" && ok || bad "no lock warning: $(cat "$T/err")"
# the same pedal-force path: a hydraulic car with a spring brake given by --set
run_json fail-pedal "$T/fp.json" stop vehicles/surrey-fwd-car.yaml --speed 50km/h --pedal-force 100N \
	--set hydraulics.booster.ratio=2.96 --circuit-failure front
jcheck fail-pedal "$T/fp.json" front_force 0 0
jstr fail-pedal "$T/fp.json" front_brake nothing
expect_usage fail-axle "--circuit-failure: expected front, rear or an axle's name, got 'middle'" stop $MT --speed 30km/h --circuit-failure middle --mu 0.5
expect_usage fail-decel "a failed or emergency state takes --pressure" stop $MT --speed 30km/h --circuit-failure rear --decel 0.2g
expect_usage fail-input "say how hard the intact circuit brakes" stop $MT --speed 30km/h --circuit-failure rear
expect_usage emergency-input "--emergency takes no brake input" stop $MT --speed 30km/h --emergency --pressure 1MPa
expect_usage emergency-none "stop --emergency needs 'brakes.front.emergency'" stop vehicles/gillespie-car.yaml --speed 30km/h --emergency
expect_usage two-states "give one brake state" stop $MT --speed 30km/h --emergency --circuit-failure rear
# wet-road valve: front pressure halved (hand calculation in check_heavy.c)
run_json wet "$T/w.json" efficiency $MT --vs-mu --mu-max 0.1 --mu-step 0.1 --wet-road
jcheck wet-eff "$T/w.json" rows.0.efficiency 0.782543 2e-6
jstr wet-limit "$T/w.json" rows.0.limiting_axle rear
run_json wet-p "$T/wp.json" efficiency $MT --pressure-max 0.6MPa --pressure-step 0.6MPa --wet-road
jcheck wet-pressure "$T/wp.json" rows.0.pressure_front 0.3e6 1e-6
run_json wet-stop "$T/ws.json" stop $MT --speed 30km/h --pressure 0.6MPa --wet-road
jcheck wet-stop "$T/ws.json" brake_force "$(awk 'BEGIN { printf "%.17g", 2 * (23487 * 0.3 + 41264 * 0.6) / 0.8085 }')" 1e-6
run_json wet-ideal "$T/wi.json" ideal $MT --wet-road
run_json wet-prop "$T/wpr.json" proportion vehicles/gillespie-car.yaml --wet-road --set wet_road_valve=0.9
expect_usage wet-none "efficiency --wet-road needs 'wet_road_valve'" efficiency vehicles/gillespie-car.yaml --vs-mu --wet-road
# rear locks first at every z, valve open or shut: not the paper's simulation
for w in "" --wet-road; do
	bc efficiency $MT --vs-mu --mu-max 0.9 --mu-step 0.01 -f csv $w >"$T/wm.csv"
	n=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "limiting_axle") c = i; next } $c != "rear"' "$T/wm.csv" | wc -l)
	[ "$n" -eq 0 ] && ok || bad "mining truck $w: the front locks first somewhere"
done
# retarder: Tables 10 and 11 (the paper ignores rolling resistance; it
# rounds F_r to 3 digits before P = F_r v: power within 0.3 %)
while read -r v a f p g; do
	run_json "retarder-$v" "$T/r.json" retarder $MT --speed "${v}km/h" --decel "${a}g" --no-rolling
	jcheck "retarder-$v force" "$T/r.json" force "${f}e3" 50
	jcheck "retarder-$v power" "$T/r.json" power "${p}e3" "$(awk -v p="$p" 'BEGIN { print 3 * p }')"
	jcheck "retarder-$v grade" "$T/r.json" grade_held "$(awk -v g="$g" 'BEGIN { print g / 100 }')" 0.0005
done <<'EOF10'
38.85 0.048 22.8 246.05 4.8
37.06 0.049 23.3 239.86 4.9
38.2 0.049 23.3 247.24 4.9
34.89 0.034 16.2 157 3.4
36.99 0.031 14.7 151.04 3.1
37.33 0.032 15.2 157.62 3.2
EOF10
run_json retarder-file "$T/rf.json" retarder $MT
jstr retarder-file "$T/rf.json" rolling_resistance_included true
jcheck retarder-file "$T/rf.json" speed "$(awk 'BEGIN { printf "%.17g", 38.85 / 3.6 }')" 1e-9
run_json retarder-force "$T/rf2.json" retarder $MT --speed 30km/h --force 22.8kN --grade -9%
v=$($JGET "$T/rf2.json" acceleration)
awk -v a="$v" 'BEGIN { exit !(a > 0) }' && ok || bad "retarder on -9 %: acceleration $v"
run_json retarder-power "$T/rf3.json" retarder $MT --speed 36km/h --power 246kW
jcheck retarder-power "$T/rf3.json" force 24600 1e-6
expect_usage retarder-heavy "--force: the retarding force 500.0 kN is not below the weight" retarder $MT --speed 10km/h --force 500kN
sed 's/retarder: { deceleration: 0.048 g/retarder: { deceleration: 1.2 g/' $MT >"$T/rh.yaml"
expect_usage retarder-heavy-file "rh.yaml:$(grep -n '^retarder:' "$T/rh.yaml" | cut -d: -f1):27: retarder: the retarding force" retarder "$T/rh.yaml"
expect_usage retarder-none "or 'retarder:' in" retarder vehicles/gillespie-car.yaml --speed 30km/h
expect_usage retarder-nospeed "retarder needs --speed" retarder $MT --force 10kN
expect_usage retarder-two "give one of --decel, --force and --power" retarder $MT --speed 1km/h --force 1kN --power 1kW
for f in table csv; do bc retarder $MT -f $f >/dev/null && ok || bad "retarder -f $f"; done

# ---- booster and size: Surrey Q1 ----
run_json booster "$T/b.json" booster vehicles/surrey-fwd-car.yaml --target-decel 1g --pedal-force 290N
jcheck booster "$T/b.json" boost_ratio 2.96 0.0005
jcheck booster "$T/b.json" saturation_input_force 1251.2 0.5
jcheck booster "$T/b.json" saturation_pedal_force 250.2 0.1
jcheck booster "$T/b.json" saturation_z 0.863 0.0005
jcheck booster "$T/b.json" z_at_pedal_force 0.909 0.0005
jcheck booster "$T/b.json" pedal_force_for_target 368 0.5
jstr booster "$T/b.json" beyond_saturation true
jcheck booster "$T/b.json" rows.0.pedal_force 0 1e-12
bc booster vehicles/surrey-fwd-car.yaml --target-decel 1g --pedal-force 290N -f json 2>"$T/err" >/dev/null
grep -q '^brakecalc: warning: 290.0 N at the pedal is beyond the booster' "$T/err" && ok || bad "booster saturation warning: $(cat "$T/err")"
run_json booster-file "$T/b2.json" booster vehicles/surrey-fwd-car.yaml --set hydraulics.booster.ratio=2.96
jcheck booster-file "$T/b2.json" pressure_per_pedal_force 33267.3 0.1   # Surrey eq 22
jcheck booster-file "$T/b2.json" decel_per_pedal_force 0.0338 0.00005   # Surrey eq 21
jcheck booster-file "$T/b2.json" rows.2.pedal_travel 0.018695 0.000005   # 50 N; the seed's table says 0.018297
expect_usage booster-neg "--pedal-force must be > 0" booster vehicles/surrey-fwd-car.yaml --set hydraulics.booster.ratio=3 --pedal-force -5N
expect_usage booster-needs-ratio "booster needs 'hydraulics.booster.ratio'" booster vehicles/surrey-fwd-car.yaml
expect_usage booster-needs-hyd "needs 'hydraulics'" booster vehicles/gillespie-car.yaml
expect_usage booster-ratio-1 "ratio must be > 1" booster vehicles/surrey-fwd-car.yaml --set hydraulics.booster.ratio=1
expect_usage booster-mc-0 "master_cylinder_diameter must be > 0" booster vehicles/surrey-fwd-car.yaml --set hydraulics.master_cylinder_diameter=0mm
run_json size "$T/z.json" size vehicles/surrey-fwd-car.yaml --front-share 0.8
jcheck size "$T/z.json" rear_piston_diameter 0.03102 0.000005
run_json size-ideal "$T/z2.json" size vehicles/surrey-fwd-car.yaml --ideal-at 1.3g --standard-sizes 28mm,30mm,32mm,34mm
jcheck size-ideal "$T/z2.json" rear_piston_diameter 0.03142 0.000005
jcheck size-ideal "$T/z2.json" standard_piston_diameter 0.032 1e-12
expect_usage size-gain "size needs every axle from components" size vehicles/gillespie-car.yaml --front-share 0.7
expect_usage size-mode "exactly one of --front-share, --ideal-at and --booster-failure" size vehicles/surrey-fwd-car.yaml

# ---- proportion: performance triangles and the NLopt fit ----
bc proportion vehicles/gillespie-car.yaml -f json >"$T/pr.json"
rc=$?
[ $rc -eq 0 ] && ok || bad "proportion of the seed valve: exit $rc"
jcheck prop "$T/pr.json" valve.knee 1999479.6 0.1                 # the file's 290 psi
jstr prop "$T/pr.json" requirement_set fmvss105
jcheck prop "$T/pr.json" requirements.2.required_z 0.248648 0.000001  # 8 ft/s^2 / g0
jstr prop "$T/pr.json" pass true
bc proportion vehicles/gillespie-car.yaml --straight -f json >"$T/ps.json"
rc=$?
[ $rc -eq 1 ] && ok || bad "proportion --straight: exit $rc, expected 1 (a requirement fails)"
jstr prop-straight "$T/ps.json" pass false
jstr prop-straight "$T/ps.json" valve.knee null
jstr prop-straight "$T/ps.json" binding dry-lightly-loaded
bc proportion vehicles/gillespie-car.yaml --knee 200psi --slope 0.5 -f json >"$T/pk.json" && ok || bad "proportion --knee --slope"
jcheck prop-knee "$T/pk.json" valve.knee 1378951.46 0.01
run_json prop-opt "$T/po.json" proportion vehicles/gillespie-car.yaml --optimize
jstr prop-opt "$T/po.json" optimizer.algorithm "GN_DIRECT_L + LN_SBPLX"
jcheck prop-opt "$T/po.json" min_margin "$($JGET "$T/po.json" optimizer.objective)" 1e-12
v=$($JGET "$T/po.json" min_margin)
near "$v" 0.144 0.01 && ok || bad "prop-opt min_margin $v"
run_json prop-ff "$T/pf.json" proportion vehicles/gillespie-car.yaml --optimize --front-first
bc proportion tests/proportion/no-valve-passes.yaml --optimize -f json >"$T/pn.json" 2>"$T/err"
rc=$?
[ $rc -eq 1 ] && grep -q "no design passes every requirement; best compromise shown, 'dry-gvwr' binds" "$T/err" && ok || bad "no-valve: exit $rc $(cat "$T/err")"
jstr prop-none "$T/pn.json" requirement_set file
bc proportion tests/proportion/no-valve-passes.yaml --optimize --also-gain-ratio --gain-ratio-range 0.3,1.5 -f json >"$T/pg.json" 2>/dev/null
a=$($JGET "$T/pg.json" min_margin) b=$($JGET "$T/pn.json" min_margin)
awk -v a="$a" -v b="$b" 'BEGIN { exit !(a >= b - 1e-9) }' && ok || bad "gain ratio made it worse: $a < $b"
v=$($JGET "$T/pg.json" gain_ratio)
awk -v g="$v" 'BEGIN { exit !(g >= 0.3 && g <= 1.5) }' && ok || bad "gain ratio $v outside 0.3,1.5"
bc proportion vehicles/gillespie-car.yaml --requirements tests/requirements/wet-only.yaml -f json >"$T/pw.json" && ok || bad "--requirements FILE"
jstr prop-file "$T/pw.json" requirements.1.name wet-lightly-loaded
expect_usage prop-builtin "need a GVWR and a lightly loaded condition" proportion vehicles/gillespie-light-truck.yaml
# roles by weight for two loads, and the output says which took which
bc proportion vehicles/surrey-fwd-car.yaml -f json >"$T/pr.json"
jstr prop-roles "$T/pr.json" roles.gvwr laden
jstr prop-roles "$T/pr.json" roles.gvwr_by weight
jstr prop-roles "$T/pr.json" roles.lightly_loaded unladen
bc proportion vehicles/surrey-fwd-car.yaml --set loads.laden.role=lightly_loaded --set loads.unladen.role=gvwr -f json >"$T/pr2.json"
jstr prop-roles-key "$T/pr2.json" roles.gvwr unladen
jstr prop-roles-key "$T/pr2.json" roles.gvwr_by "role key"
expect_usage prop-conflict "--optimize chooses the knee" proportion vehicles/gillespie-car.yaml --optimize --knee 2MPa
expect_usage prop-ff "go with --optimize" proportion vehicles/gillespie-car.yaml --front-first
expect_usage prop-req-missing "cannot open" proportion vehicles/gillespie-car.yaml --requirements nosuch.yaml
expect_usage prop-req-load "no load condition named 'gvwr'" proportion vehicles/surrey-fwd-car.yaml --requirements tests/requirements/wet-only.yaml
# the design-review script: a CSV row per vehicle, exit 1 when one cannot pass
printf '#!/bin/sh\nexec %s "$@"\n' "$BC" >"$T/bcwrap"
chmod +x "$T/bcwrap"
sh scripts/design-review.sh -b "$T/bcwrap" -o "$T/review.csv" tests/proportion
rc=$?
[ $rc -eq 1 ] && ok || bad "design-review over tests/proportion: exit $rc, expected 1"
[ "$(wc -l <"$T/review.csv")" -eq 3 ] && grep -q '^"tests/proportion/valve-essential.yaml",[0-9.e+-]*,[0-9.e+-]*,0.02[0-9]*,wet-gvwr,true' "$T/review.csv" && ok || bad "review.csv: $(cat "$T/review.csv")"
mkdir "$T/pass" && cp vehicles/gillespie-car.yaml tests/proportion/valve-essential.yaml "$T/pass/"
sh scripts/design-review.sh -b "$T/bcwrap" -s none "$T/pass" >"$T/review2.csv"
rc=$?
[ $rc -eq 0 ] && [ "$(grep -c ',true,' "$T/review2.csv")" -eq 2 ] && ok || bad "design-review all pass: exit $rc $(cat "$T/review2.csv")"
cp tests/bad/nan.yaml "$T/pass/"
sh scripts/design-review.sh -b "$T/bcwrap" -s none "$T/pass" >"$T/review3.csv"
rc=$?
[ $rc -eq 2 ] && grep -q 'nan.yaml",,,,,error' "$T/review3.csv" && ok || bad "design-review with a bad file: exit $rc"
# README's example over the shipped vehicles: no error rows; the verdicts are
# the models' (exit 1: Gillespie's car fails R13-H's front-above-rear rule,
# the Surrey car cannot meet FMVSS 105's wet GVWR triangle with any valve on
# its 0.80 front share); the mining truck and the light truck are n/a for
# FMVSS 105 (one load, no roles) and pass their own standards.
sh scripts/design-review.sh -b "$T/bcwrap" -o "$T/shipped.csv" vehicles/
rc=$?
[ $rc -eq 1 ] && ! grep -q error "$T/shipped.csv" && [ "$(wc -l <"$T/shipped.csv")" -eq 10 ] && ok ||
	bad "design-review over vehicles/: exit $rc $(cat "$T/shipped.csv")"
grep -q '^"vehicles/mining-truck.yaml",,,,,"n/a: [^"]*",,,"msha-57.14101:pass"' "$T/shipped.csv" && ok || bad "review mining truck: $(cat "$T/shipped.csv")"
grep -q '^"vehicles/gillespie-car.yaml",.*,true,.*"fmvss105-gillespie:pass; ece-r13h:fail"' "$T/shipped.csv" && ok || bad "review gillespie car"
grep -q '^"vehicles/surrey-fwd-car.yaml",.*,false,.*"ece-r13h:pass; fmvss105-gillespie:fail"' "$T/shipped.csv" && ok || bad "review surrey car"
grep -q '^"vehicles/gillespie-light-truck.yaml",.*"ece-r13-n1:pass"' "$T/shipped.csv" && ok || bad "review light truck"

# ---- check: regulation compliance ----
bc check --list -f json >"$T/cl.json" && ok || bad "check --list"
for s in ece-r13h ece-r13-n1 fmvss135 fmvss105-gillespie msha-57.14101; do
	grep -q "\"name\": \"$s\"" "$T/cl.json" && ok || bad "check --list lacks $s"
done
# every shipped vehicle against every standard: the expected verdict and why
while read -r f s want why; do
	bc check "vehicles/$f" --standard "$s" -f json >"$T/ck.json" 2>"$T/err"
	rc=$?
	case $want in
	pass) [ $rc -eq 0 ] && [ "$($JGET "$T/ck.json" pass)" = true ] && [ "$($JGET "$T/ck.json" applicable)" = true ] ;;
	fail) [ $rc -eq 1 ] && [ "$($JGET "$T/ck.json" pass)" = false ] ;;
	n/a) [ $rc -eq 0 ] && [ "$($JGET "$T/ck.json" applicable)" = false ] && [ -n "$($JGET "$T/ck.json" reason)" ] ;;
	error) [ $rc -eq 2 ] && grep -q "^brakecalc: " "$T/err" ;;
	esac && ok || bad "check $f $s: exit $rc, expected $want ($why) $(cat "$T/err")"
done <<'EOFCK'
gillespie-car.yaml ece-r13h fail its valve puts the rear above the front from z = 0.24 (GVWR) and 0.15 (light)
gillespie-car.yaml ece-r13-n1 fail the same, and the corridor does not hold either
gillespie-car.yaml fmvss135 error no hydraulics: in the file
gillespie-car.yaml fmvss105-gillespie pass the book's 290 psi / 0.3 valve meets all four triangles
surrey-fwd-car.yaml ece-r13h pass a 0.80 front share keeps the front curve above the rear
surrey-fwd-car.yaml fmvss135 error hydraulics.booster.ratio is left to the booster command
surrey-fwd-car.yaml fmvss105-gillespie fail wet GVWR: 0.222 g on mu 0.3 against 0.249 g
mining-truck.yaml fmvss135 n/a one load and 48,460 kg
mining-truck.yaml fmvss105-gillespie n/a one load and 48,460 kg
mining-truck.yaml ece-r13h fail its share equals its static front fraction: the rear is above the front at every z
mining-truck.yaml msha-57.14101 pass 17.05 m against 25.55 m at 25 km/h on -9 %, capped at its 0.86 MPa supply (review: in the file)
gillespie-light-truck.yaml ece-r13-n1 pass a front-biased 0.65 share
gillespie-light-truck.yaml fmvss135 n/a one load condition
EOFCK
bc check vehicles/gillespie-car.yaml --standard msha-57.14101 --speed 20km/h >/dev/null && ok || bad "msha with --speed"
expect_usage msha-speed "needs --speed" check vehicles/gillespie-car.yaml --standard msha-57.14101
expect_usage check-unknown "unknown standard 'fmvss13' (did you mean 'fmvss135'?)" check vehicles/gillespie-car.yaml --standard fmvss13
expect_usage check-none "give --standard NAME" check tests/proportion/valve-essential.yaml
# FMVSS 135 with the Surrey booster ratio: clauses, roles and the limits 70 / 168 m
run_json fmvss135 "$T/f135.json" check vehicles/surrey-fwd-car.yaml --standard fmvss135 --set hydraulics.booster.ratio=2.96
jstr f135-clause "$T/f135.json" tests.0.clause S7.5
jstr f135-clause "$T/f135.json" tests.2.clause S7.11
jstr f135-role "$T/f135.json" tests.1.role lightly_loaded
jstr f135-load "$T/f135.json" tests.1.load unladen
jcheck f135-limit "$T/f135.json" tests.0.limit 70 1e-9
jcheck f135-limit "$T/f135.json" tests.2.limit 168 1e-9
# the prediction is `stop` at the pressure the pedal limit or the surface allows
bc stop vehicles/surrey-fwd-car.yaml --speed 100km/h --mu 0.9 -f json >"$T/s09.json"
jcheck f135-value "$T/f135.json" tests.0.value "$($JGET "$T/s09.json" distance)" 1e-6
# the FMVSS 105 triangles are proportion's verdicts
run_json f105 "$T/f105.json" check vehicles/gillespie-car.yaml --standard fmvss105-gillespie
bc proportion vehicles/gillespie-car.yaml -f json >"$T/p105.json"
for i in 0 1 2 3; do
	jcheck "f105-$i" "$T/f105.json" "tests.$i.margin" "$($JGET "$T/p105.json" "requirements.$i.margin")" 1e-12
done
# the adhesion rules name the first failing z; null when the rule holds
bc check vehicles/gillespie-car.yaml --standard ece-r13h -f json >"$T/r13.json"
jcheck r13-first "$T/r13.json" tests.0.first_failing_z 0.2425 0.001
jstr r13-null "$T/r13.json" tests.2.first_failing_z null
# the review: key runs every standard it names, in one document
bc check vehicles/gillespie-car.yaml -f json >"$T/rv.json"
[ $? -eq 1 ] && ok || bad "check with review: exit"
jstr review-0 "$T/rv.json" standards.0.standard fmvss105-gillespie
jstr review-1 "$T/rv.json" standards.1.pass false
for f in table csv; do bc check vehicles/mining-truck.yaml -f $f >/dev/null && ok || bad "check -f $f"; done
expect_usage review-unknown "review: unknown standard 'ece-r14'" check vehicles/gillespie-car.yaml --set 'review={standards: [ece-r14]}'
bc check vehicles/mining-truck.yaml --standard ece-r13h --wet-road -f json >"$T/wr.json"; [ $? -eq 1 ] && ok || bad "check --wet-road"

# ---- diagram: SVG (SPEC 4.12) ----
if command -v xmllint >/dev/null 2>&1; then XL=yes; else XL=no; echo "  (xmllint not installed: SVG well-formedness not checked)"; fi
# xattr FILE XPATH: an attribute by XPath (namespace-free names)
xattr() { xmllint --xpath "string($2)" "$1" 2>/dev/null; }
for f in vehicles/*.yaml; do
	for k in force adhesion efficiency coefficient; do
		if grep -q '^units:' "$f" && { [ $k = force ] || [ $k = adhesion ]; }; then
			# two-support diagrams say nothing of a combination (SPEC 4.15)
			expect_usage "diagram $f --kind $k refuses a combination" "not for combination vehicles" \
				diagram "$f" --kind $k
			continue
		fi
		bc diagram "$f" --kind $k >"$T/d.svg" 2>"$T/err" && ok || bad "diagram $f --kind $k: $(cat "$T/err")"
		if [ $XL = yes ]; then xmllint --noout "$T/d.svg" 2>"$T/err" && ok || bad "diagram $f $k: not well-formed XML: $(head -3 "$T/err")"; fi
		[ "$(grep -c 'class="plot-area"' "$T/d.svg")" -eq 1 ] && ok || bad "diagram $f $k: not one plot-area"
		grep -q '<svg xmlns="http://www.w3.org/2000/svg"' "$T/d.svg" && grep -q 'viewBox=' "$T/d.svg" && ok || bad "diagram $f $k: root"
		# every drawn point maps back to its data within a pixel
		awk '
			/class="plot-area"/ {
				match($0, /x="[^"]*"/); x = substr($0, RSTART + 3, RLENGTH - 4) + 0
				match($0, /y="[^"]*"/); y = substr($0, RSTART + 3, RLENGTH - 4) + 0
				match($0, /width="[^"]*"/); w = substr($0, RSTART + 7, RLENGTH - 8) + 0
				match($0, /height="[^"]*"/); h = substr($0, RSTART + 8, RLENGTH - 9) + 0
				match($0, /data-x0="[^"]*"/); x0 = substr($0, RSTART + 9, RLENGTH - 10) + 0
				match($0, /data-x1="[^"]*"/); x1 = substr($0, RSTART + 9, RLENGTH - 10) + 0
				match($0, /data-y0="[^"]*"/); y0 = substr($0, RSTART + 9, RLENGTH - 10) + 0
				match($0, /data-y1="[^"]*"/); y1 = substr($0, RSTART + 9, RLENGTH - 10) + 0
				have = 1; next
			}
			/ points="/ && /data-points="/ {
				match($0, /data-points="[^"]*"/); nd = split(substr($0, RSTART + 13, RLENGTH - 14), d, " ")
				match($0, / points="[^"]*"/); np = split(substr($0, RSTART + 9, RLENGTH - 10), q, " ")
				if (nd != np || !have) { bad++; next }
				for (i = 1; i <= nd; i++) {
					split(d[i], dv, ","); split(q[i], pv, ",")
					px = x + (dv[1] - x0) / (x1 - x0) * w; py = y + h - (dv[2] - y0) / (y1 - y0) * h
					if ((px - pv[1]) ^ 2 > 1 || (py - pv[2]) ^ 2 > 1) bad++
					n++
				}
			}
			END { if (bad || n == 0) { print "mapping: " bad " of " n " points off"; exit 1 } }' "$T/d.svg" && ok ||
			bad "diagram $f $k: pixels do not map back to the data"
	done
done
# the data read back equals the model: the ideal curve at z = 0.2 and the
# installed curve's knee (Gillespie: 290 psi; 20 and 14 in*lbf/psi, 12.11 in)
bc diagram vehicles/gillespie-car.yaml >"$T/g.svg"
bc ideal vehicles/gillespie-car.yaml --z-step 0.1 --z-max 0.2 -f json >"$T/gi.json"
pt=$(grep 'class="ideal" data-load="gvwr"' "$T/g.svg" | sed 's/.*data-points="\([^"]*\)".*/\1/' | cut -d' ' -f11)
jcheck diagram-ideal-x "$T/gi.json" rows.2.rear_force "${pt%,*}" 1e-6
jcheck diagram-ideal-y "$T/gi.json" rows.2.front_force "${pt#*,}" 1e-6
knee=$(grep 'class="knee"' "$T/g.svg" | sed 's/.*data-points="\([^"]*\)".*/\1/')
near "${knee#*,}" "$(awk 'BEGIN { printf "%.17g", 2 * 20 * 290 * 4.4482216152605 * 0.0254 / (12.11 * 0.0254) }')" 1e-6 && ok || bad "knee front force ${knee#*,}"
near "${knee%,*}" "$(awk 'BEGIN { printf "%.17g", 2 * 14 * 290 * 4.4482216152605 * 0.0254 / (12.11 * 0.0254) }')" 1e-6 && ok || bad "knee rear force ${knee%,*}"
grep 'class="installed"' "$T/g.svg" | grep -q "data-points=\"0,0 [^\"]*${knee}" && ok || bad "the knee is not a vertex of the installed curve"
# one triangle per requirement, with proportion's verdict, in order
bc proportion vehicles/surrey-fwd-car.yaml -f json >"$T/sp.json"
bc diagram vehicles/surrey-fwd-car.yaml >"$T/s.svg"
[ "$(grep -c 'class="triangle ' "$T/s.svg")" -eq 4 ] && ok || bad "surrey: not 4 triangles"
i=0
for cls in $(grep -o 'class="triangle [a-z]*"' "$T/s.svg" | sed 's/class="triangle \([a-z]*\)"/\1/'); do
	want=$($JGET "$T/sp.json" "requirements.$i.pass")
	{ [ "$cls" = pass ] && [ "$want" = true ]; } || { [ "$cls" = fail ] && [ "$want" = false ]; } && ok ||
		bad "triangle $i: $cls, proportion says $want"
	i=$((i + 1))
done
# a triangle's vertices: the z_req line on the front and rear lockup lines,
# and the ideal point at z = mu (hand check of the wet GVWR one: W = 16,034 N)
tri=$(grep 'class="triangle [a-z]*" data-load="laden" data-mu="0.3"' "$T/s.svg" | sed 's/.*data-points="\([^"]*\)".*/\1/')
c2=$(echo "$tri" | cut -d' ' -f2)
bc ideal vehicles/surrey-fwd-car.yaml --z-step 0.3 --z-max 0.3 -f json >"$T/si3.json"
jcheck triangle-apex "$T/si3.json" rows.1.front_force "${c2#*,}" 1e-6
[ "$(grep -c 'class="lockup-front"' "$T/g.svg")" -eq 2 ] && ok || bad "lockup lines for the two default mu"
bc diagram vehicles/gillespie-car.yaml --mu 0.2,0.5,0.9 >"$T/g3.svg"
[ "$(grep -c 'class="lockup-rear"' "$T/g3.svg")" -eq 3 ] && grep -q 'data-mu="0.9"' "$T/g3.svg" && ok || bad "--mu list"
bc diagram vehicles/gillespie-car.yaml -u us >"$T/gus.svg"
grep -q 'Rear axle brake force \[lbf\]' "$T/gus.svg" && ok || bad "-u us axis label"
bc diagram vehicles/gillespie-light-truck.yaml --kind adhesion --category N1 >"$T/n1.svg"
[ "$(grep -c 'class="corridor"' "$T/n1.svg")" -eq 3 ] && grep -q 'R13 N1' "$T/n1.svg" && ok || bad "N1 corridor"
# text is escaped
bc diagram vehicles/gillespie-car.yaml --set 'name=A & B <"x">' >"$T/esc.svg"
grep -q 'A &amp; B &lt;&quot;x&quot;&gt;' "$T/esc.svg" && ok || bad "escaping"
if [ $XL = yes ]; then xmllint --noout "$T/esc.svg" && ok || bad "escaped name: not well-formed"; fi
# -o: atomic; a failing run leaves no file and an existing one intact
bc diagram vehicles/gillespie-car.yaml -o "$T/out.svg" && cmp -s "$T/out.svg" "$T/g.svg" && ok || bad "-o FILE"
[ -z "$(ls "$T" | grep 'out.svg.tmp')" ] && ok || bad "-o left a temporary file"
echo old >"$T/old.svg"
bc diagram vehicles/gillespie-car.yaml -o "$T/old.svg" --requirements "$T/nosuch.yaml" 2>/dev/null
[ $? -eq 2 ] && [ "$(cat "$T/old.svg")" = old ] && ok || bad "a failing run changed the existing file"
bc diagram vehicles/gillespie-car.yaml -o "$T/nodir/x.svg" 2>/dev/null; [ $? -eq 2 ] && [ ! -e "$T/nodir" ] && ok || bad "-o into a missing folder"
# -o /dev/stdout writes through the link, never replacing it (stdout a file here)
if [ -L /dev/stdout ] || [ -c /dev/stdout ]; then
	bc diagram vehicles/gillespie-car.yaml -o /dev/stdout >"$T/dev.svg" && cmp -s "$T/dev.svg" "$T/g.svg" &&
		{ [ -L /dev/stdout ] || [ -c /dev/stdout ]; } && ok || bad "-o /dev/stdout: $(ls -la /dev/stdout)"
	bc stop vehicles/gillespie-car.yaml --speed 50km/h --decel 0.5g -f csv -o /dev/stdout >"$T/dev.csv" &&
		bc stop vehicles/gillespie-car.yaml --speed 50km/h --decel 0.5g -f csv | cmp -s - "$T/dev.csv" &&
		{ [ -L /dev/stdout ] || [ -c /dev/stdout ]; } && ok || bad "stop -f csv -o /dev/stdout"
fi
expect_usage diagram-dir "is a folder" diagram vehicles/gillespie-car.yaml -o "$T"
expect_usage diagram-kind "--kind: expected force, adhesion, efficiency or coefficient" diagram vehicles/gillespie-car.yaml --kind pie
expect_usage diagram-mu "--mu: expected a number, got 'x'" diagram vehicles/gillespie-car.yaml --mu 0.3,x
expect_usage diagram-cat "--category goes with --kind adhesion" diagram vehicles/gillespie-car.yaml --category N1
expect_usage diagram-o "option '-o' needs a value" diagram vehicles/gillespie-car.yaml -o
expect_usage stop-o "-o x: name the format by the extension" stop vehicles/gillespie-car.yaml -o x

# ---- command line ----
expect_usage unknown-cmd "unknown command 'stpo' (did you mean 'stop'?)" stpo vehicles/gillespie-car.yaml
expect_usage no-speed "stop needs --speed" stop vehicles/gillespie-car.yaml --decel 0.5g
expect_usage two-modes "give exactly one way" stop vehicles/gillespie-car.yaml --speed 50mph --decel 0.5g --mu 0.8
expect_usage no-mode "say how hard it brakes" stop vehicles/gillespie-car.yaml --speed 50mph
expect_usage no-value "option '--speed' needs a value" stop vehicles/gillespie-car.yaml --speed
expect_usage no-format-value "option '-f' needs a value" show vehicles/gillespie-car.yaml -f
expect_usage repeated "--speed: given twice" stop vehicles/gillespie-car.yaml --speed 1mph --speed 2mph --decel 1g
expect_usage unknown-opt "unknown option '--sped'" stop vehicles/gillespie-car.yaml --sped 3
expect_usage bad-format "expected auto, table, csv or json" show vehicles/gillespie-car.yaml -f xml
expect_usage bad-units "expected si or us" show vehicles/gillespie-car.yaml -u imperial
expect_usage bad-load "did you mean 'gvwr'" show vehicles/gillespie-car.yaml --load gvrw
expect_usage speed-dim "--speed: expected a speed, got a length" stop vehicles/gillespie-car.yaml --speed 100m --decel 1g
expect_usage no-vehicle "missing VEHICLE.yaml" show
expect_usage two-vehicles "unexpected argument" show vehicles/gillespie-car.yaml vehicles/gillespie-car.yaml
expect_usage pedal-needs "needs 'hydraulics'" stop vehicles/gillespie-car.yaml --speed 50mph --pedal-force 300N
expect_usage vs-mu-conflict "do not go with --vs-mu" efficiency vehicles/gillespie-car.yaml --vs-mu --pressure-max 5MPa
expect_usage too-many-rows "more than 100000 rows" ideal vehicles/gillespie-car.yaml --z-step 1e-6
expect_usage missing-file "cannot open" show tests/no-such-file.yaml
expect_usage directory "is a directory" show tests
expect_usage no-cmd "missing subcommand" -f json
bc --version | grep -q '^brakecalc [0-9]' && ok || bad "--version"
bc --help >"$T/h" && grep -q 'efficiency' "$T/h" && ok || bad "--help"
bc help stop >"$T/h" && grep -q -- '--pedal-force' "$T/h" && ok || bad "help stop"
bc stop --help >"$T/h2" && cmp -s "$T/h" "$T/h2" && ok || bad "stop --help differs from help stop"
bc -f json show vehicles/gillespie-car.yaml >/dev/null && ok || bad "global option before the subcommand"
# every subcommand of --help has a section in the man page
for c in $(awk '/^subcommands:/ {f = 1; next} f && /^  [a-z]/ {print $1} /^$/ {f = 0}' "$T/h" 2>/dev/null; bc --help | awk '/^subcommands:/ {f=1; next} f && NF == 0 {f=0} f {print $1}'); do
	grep -q "^\.SS $c\$" man/brakecalc.1 && ok || bad "man/brakecalc.1 has no '.SS $c'"
done
# every subcommand of --help is in the SYNOPSIS
for c in $(bc --help | awk '/^subcommands:/ {f=1; next} f && NF == 0 {f=0} f && $1 != "help" {print $1}'); do
	sed -n '/^\.SH SYNOPSIS/,/^\.SH DESCRIPTION/p' man/brakecalc.1 | grep -q "^\.B $c\$" && ok || bad "SYNOPSIS lacks $c"
done
# a closed stdout is an error, not a crash
bc show vehicles/gillespie-car.yaml >&- 2>"$T/err"
rc=$?
[ $rc -eq 2 ] && grep -q 'writing output failed' "$T/err" && ok || bad "closed stdout: exit $rc $(cat "$T/err")"

# ---- hostile numbers: a documented result or a clear error, never nan/inf ----
nonum() { # NAME ARGS...: exit 0/1, and no nan or inf anywhere in JSON, CSV or table
	name=$1
	shift
	for fmt in json csv table; do
		bc "$@" -f $fmt >"$T/o" 2>"$T/err"
		rc=$?
		if [ $rc -gt 1 ]; then bad "$name -f $fmt: exit $rc $(cat "$T/err")"; return; fi
		if grep -qiE '(^|[ ,:])-?(nan|inf)' "$T/o"; then bad "$name -f $fmt printed nan/inf"; return; fi
	done
	ok
}
# mu h/L = 1 on the Gillespie car (h/L = 20.5/108.5): the front lockup line is null
nonum mu-hl-1 ideal vehicles/gillespie-car.yaml --mu 5.2926829268292686
bc ideal vehicles/gillespie-car.yaml --mu 5.2926829268292686 -f json >"$T/o"
jstr mu-hl-1 "$T/o" lockup.0.front_intercept null
nonum mu-hl-big efficiency vehicles/gillespie-car.yaml --vs-mu --mu-max 10 --mu-step 0.5
# slope 0 with knee 0: the rear never brakes, the rear never locks (null), the front limits
nonum slope0-knee0 efficiency vehicles/gillespie-car.yaml --vs-mu --set 'proportioning={knee: 0 psi, slope: 0}'
bc efficiency vehicles/gillespie-car.yaml --vs-mu --set 'proportioning={knee: 0 psi, slope: 0}' -f json >"$T/o"
jstr slope0 "$T/o" rows.3.efficiency_rear null
jstr slope0 "$T/o" rows.3.limiting_axle front
nonum slope0-pressure efficiency vehicles/gillespie-car.yaml --set 'proportioning={knee: 0 psi, slope: 0}'
nonum slope0-prop proportion vehicles/gillespie-car.yaml --knee 0psi --slope 0
nonum zero-gains efficiency vehicles/gillespie-car.yaml --vs-mu --set brakes.rear.gain=0 --set brakes.front.count=0
nonum zero-speed stop vehicles/gillespie-car.yaml --speed 0 --decel 0.5g
nonum huge stop vehicles/gillespie-car.yaml --speed 1e15 --decel 1e15
nonum tiny stop vehicles/gillespie-car.yaml --speed 1e-300 --decel 1e-300
nonum tiny-mass show vehicles/gillespie-car.yaml --set 'loads.gvwr={weight: 1e-300 N, front_fraction: 0.5, cg_height: 0.5 m}'
nonum negzero stop vehicles/gillespie-car.yaml --speed -0 --decel 1g --grade -0
nonum ramp-only stop vehicles/gillespie-car.yaml --speed 1mph --decel 0.1g --rise-time 1e6s
nonum booster-sat booster vehicles/surrey-fwd-car.yaml --set hydraulics.booster.ratio=1.0000001
expect_usage neg-speed "must be >= 0" stop vehicles/gillespie-car.yaml --speed -5mph --decel 1g
expect_usage neg-rise "must be >= 0" stop vehicles/gillespie-car.yaml --speed 5mph --decel 1g --rise-time -1s
expect_usage f0-zero "cannot stop" stop vehicles/gillespie-car.yaml --speed 50mph --force 0N
expect_usage f0-zero-aero "cannot stop" stop vehicles/gillespie-light-truck.yaml --speed 50mph --force 0N
expect_usage zero-radius "tire_radius must be > 0" show vehicles/gillespie-car.yaml --set tire_radius=0m
expect_usage boost-1 "ratio must be > 1" booster vehicles/surrey-fwd-car.yaml --set hydraulics.booster.ratio=1
expect_usage hex "hexadecimal" stop vehicles/gillespie-car.yaml --speed 0x10 --decel 1g
expect_usage e400 "out of range" stop vehicles/gillespie-car.yaml --speed 1e400 --decel 1g
expect_usage denormal "out of range" stop vehicles/gillespie-car.yaml --speed 1e-310mph --decel 1g
expect_usage nan-opt "expected a number" stop vehicles/gillespie-car.yaml --speed nan --decel 1g
expect_usage inf-opt "expected a number" stop vehicles/gillespie-car.yaml --speed inf --decel 1g
expect_usage over-1e15 "magnitude over 1e15" stop vehicles/gillespie-car.yaml --speed 1e16 --decel 1g

# front brakes only and a high CG: the rear lifts off before the front locks
bc efficiency tests/fuzz/regress/vehicle/front-only-liftoff.yaml --vs-mu --mu-max 1.5 -f json >"$T/lo.json"
jstr liftoff "$T/lo.json" rows.13.rear_liftoff true
jcheck liftoff "$T/lo.json" rows.13.z_max 0.81414 0.00001    # a/h = 1.2375/1.52
jstr liftoff "$T/lo.json" rows.0.rear_liftoff false
nonum liftoff-stop stop tests/fuzz/regress/vehicle/front-only-liftoff.yaml --speed 100km/h --mu 1.4

# ---- every option without its value ----
for spec in "show:--load --set -f -u --format --units" \
	"stop:--speed --final-speed --decel --force --pressure --pedal-force --mu --grade --clearance-time --rise-time" \
	"ideal:--z-max --z-step --mu" "efficiency:--pressure-max --pressure-step --mu-max --mu-step" \
	"proportion:--knee --slope --requirements --pressure-max --gain-ratio-range" \
	"booster:--target-decel --pedal-force --pedal-force-max --pedal-force-step" \
	"size:--front-share --ideal-at --standard-sizes"; do
	cmd=${spec%%:*}
	for o in ${spec#*:}; do
		expect_usage "$cmd $o" "needs a value" $cmd vehicles/gillespie-car.yaml $o
	done
done
# a closed pipe: `| head -1` ends quietly (SIGPIPE or exit 2 with one line), never a crash
( bc efficiency vehicles/surrey-fwd-car.yaml --vs-mu --mu-step 0.0001 --mu-max 5 2>"$T/err"; echo $? >"$T/rc" ) | head -1 >/dev/null
rc=$(cat "$T/rc")
{ [ "$rc" -eq 141 ] || [ "$rc" -eq 2 ] || [ "$rc" -eq 0 ]; } && ! grep -qv 'writing output failed' "$T/err" && ok || bad "| head -1: exit $rc $(cat "$T/err")"

# ---- bad vehicle files: exit 2, one line with file:line:col ----
n=0
while IFS='|' read -r file msg; do
	case $file in '#'*|'') continue ;; esac
	n=$((n + 1))
	bc show "tests/bad/$file" >"$T/out" 2>"$T/err"
	rc=$?
	want="brakecalc: tests/bad/$file:$msg"
	if [ $rc -eq 2 ] && [ ! -s "$T/out" ] && [ "$(cat "$T/err")" = "$want" ]; then ok; else
		bad "tests/bad/$file: exit $rc, stderr '$(cat "$T/err")', expected '$want'"
	fi
done <tests/bad/EXPECT
[ $n -ge 30 ] && ok || bad "only $n bad inputs"
# generated: binary garbage, a 5 MB file, deep nesting, 100k keys
head -c 4096 /dev/urandom >"$T/garbage.yaml" 2>/dev/null || dd if=/dev/urandom of="$T/garbage.yaml" bs=4096 count=1 2>/dev/null
expect_usage garbage "garbage.yaml:" show "$T/garbage.yaml"
printf '\000\001\002brakecalc: 1\n' >"$T/nul.yaml"
expect_usage nul "nul.yaml:1:1: invalid input" show "$T/nul.yaml"
awk 'BEGIN { print "brakecalc: 1"; print "wheelbase: 3 m"; print "tire_radius: 0.3 m"; print "loads:"; for (i = 0; i < 200000; i++) printf "  k%d: { mass: 1 kg }\n", i }' >"$T/big.yaml"
[ "$(wc -c <"$T/big.yaml")" -gt 5000000 ] && ok || bad "big.yaml is not over 5 MB"
expect_usage big "big.yaml:5:3: loads: too many load conditions (at most 64)" show "$T/big.yaml"
awk 'BEGIN { for (i = 0; i < 100000; i++) printf "["; print "" }' >"$T/deep.yaml"
expect_usage deep "nesting deeper than 32 levels" show "$T/deep.yaml"
awk 'BEGIN { print "brakecalc: 1"; for (i = 0; i < 100000; i++) printf "k%d: 1\n", i }' >"$T/keys.yaml"
expect_usage keys "keys.yaml:2:1: unknown key 'k0'" show "$T/keys.yaml"
awk 'BEGIN { printf "brakecalc: 1\nname: \""; for (i = 0; i < 5000000; i++) printf "x"; print "\"" }' >"$T/long.yaml"
expect_usage long "value too long" show "$T/long.yaml"
# bounded memory and time for the hostile files (plain build only)
printf 'brakecalc: 1\na: &a ["x","x","x","x","x","x","x","x","x"]\nb: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a]\nc: [*b,*b,*b,*b,*b,*b,*b,*b,*b]\n' >"$T/laughs.yaml"
expect_usage billion-laughs "laughs.yaml:3:8: YAML aliases are not supported" show "$T/laughs.yaml"
if [ "${MEMCHECK:-no}" = yes ]; then
	for f in big deep keys long laughs garbage; do
		"$PEAKMEM" $BC show "$T/$f.yaml" >/dev/null 2>"$T/pm"
		set -- $(grep '^peakmem:' "$T/pm")
		echo "  hostile $f.yaml: peak $2 KiB, $3 ms"
		[ "$2" -lt 262144 ] && [ "$3" -lt 5000 ] && ok || bad "$f.yaml: peak $2 KiB, $3 ms"
	done
fi
printf '\357\273\277brakecalc: 1\r\nwheelbase: 2.75 m\r\ntire_radius: 0.3 m\r\nloads:\r\n  l: { mass: 1000 kg, front_fraction: 0.5, cg_height: 0.5 m }\r\nbrakes:\r\n  front: { gain: 1e-4 }\r\n  rear: { gain: 1e-4 }\r\n' >"$T/bom.yaml"
bc show "$T/bom.yaml" >/dev/null 2>&1 && ok || bad "BOM and CRLF file rejected"

# ---- shell completion is generated from the option tables: it must offer
# exactly the options that each subcommand's --help names ----
bc completion bash >"$T/comp.bash" 2>"$T/err" && ok || bad "completion bash: $(cat "$T/err")"
if command -v bash >/dev/null 2>&1; then
	bash -n "$T/comp.bash" && ok || bad "completion script does not parse in bash"
	# drive the function as bash would: words so far, the cursor on the last
	got=$(bash -c '. "$1"; COMP_WORDS=(brakecalc stop v.yaml --fin); COMP_CWORD=3; _brakecalc; echo "${COMPREPLY[*]}"' _ "$T/comp.bash")
	[ "$got" = "--final-speed" ] && ok || bad "completion of 'stop --fin': '$got'"
	got=$(bash -c '. "$1"; COMP_WORDS=(brakecalc ef); COMP_CWORD=1; _brakecalc; echo "${COMPREPLY[*]}"' _ "$T/comp.bash")
	[ "$got" = "efficiency" ] && ok || bad "completion of 'ef': '$got'"
	got=$(bash -c '. "$1"; COMP_WORDS=(brakecalc -f); COMP_CWORD=2; COMP_WORDS+=(j); _brakecalc; echo "${COMPREPLY[*]}"' _ "$T/comp.bash")
	[ "$got" = "json" ] && ok || bad "completion of '-f j': '$got'"
fi
globals=$(bc --help | sed -n '/^global options/,/^exit status/p' | grep -oE -- '--[a-z][a-z-]*' | sort -u | tr '\n' ' ')
for cmd in $(bc --help | sed -n '/^subcommands:/,/^$/p' | awk 'NR > 1 && NF { print $1 }'); do
	case $cmd in help|completion) continue ;; esac
	want=$(bc help "$cmd" | sed -n '/^usage:/,/^global options/p' | grep -oE -- '--[a-z][a-z-]*' | sort -u |
		while read -r o; do case " $globals " in *" $o "*) ;; *) echo "$o" ;; esac; done | tr '\n' ' ')
	have=$(sed -n "s/^	$cmd) opts='\(.*\)' ;;\$/\1/p" "$T/comp.bash" | tr ' ' '\n' | grep . | sort -u | tr '\n' ' ')
	[ "$want" = "$have" ] && ok || bad "completion for $cmd offers '$have', its --help names '$want'"
done
have=$(grep -oE "compgen -W '-f -u -h [^']*'" "$T/comp.bash" | head -1 | grep -oE -- '--[a-z-]+' | sort -u | tr '\n' ' ')
[ "$have" = "$globals" ] && ok || bad "completion global options '$have', --help names '$globals'"
bc --version >"$T/out" && grep -q '^brakecalc [0-9]' "$T/out" && grep -q '^libyaml [0-9]' "$T/out" &&
	grep -q '^NLopt [0-9]' "$T/out" && ok || bad "--version: $(cat "$T/out")"
expect_usage completion-shell "brakecalc completion bash" completion fish

# ---- Monte Carlo tolerance analysis (SPEC 4.11) ----
# the Monte Carlo tests below were written for Gillespie's car without its
# in-use tolerances and lockup risk (SPEC 4.18 added them to the shipped file)
G="$T/gillespie-nt.yaml"
awk '/^tolerances:/ { skip = 1; next } skip && /^  / { next } { skip = 0 } /^lockup_risk:/ { next } { print }' \
	vehicles/gillespie-car.yaml >"$G"
grep -q '^tolerances:\|^lockup_risk:' "$G" && bad "the test copy of Gillespie's car keeps its tolerances" || ok
# above the pilot's 131,072 samples, except under valgrind (50 times slower)
case $BC in *valgrind*) MCN=20000 ;; *) MCN=150000 ;; esac
# zero spreads reproduce the nominal exactly: every mean and percentile is the
# nominal value, to the last digit
run_json mc-zero "$T/mc0.json" efficiency $G --vs-mu --monte-carlo 3000 --tolerance brakes.rear.gain=sigma:0 \
	--tolerance loads.gvwr.cg_height=range:0in
for i in 0 4 9; do
	for k in efficiency_mean efficiency_p05 efficiency_p50 efficiency_p95; do
		jstr mc-zero-$i-$k "$T/mc0.json" rows.$i.$k "$($JGET "$T/mc0.json" rows.$i.efficiency)"
	done
	jstr mc-zero-$i-z "$T/mc0.json" rows.$i.z_max_p05 "$($JGET "$T/mc0.json" rows.$i.z_max)"
done
jstr mc-zero-rear "$T/mc0.json" rows.4.p_rear_first 1      # nominal: the rear locks first at mu 0.5
jstr mc-zero-front "$T/mc0.json" rows.7.p_rear_first 0
jstr mc-samples "$T/mc0.json" monte_carlo.samples 3000
jstr mc-seed "$T/mc0.json" monte_carlo.seed 1
# the same seed gives the same bytes on 1 and 2 threads (but threads, seconds)
for fmt in json csv; do
	bc efficiency $G --vs-mu --monte-carlo $MCN --seed 77 -j 1 --tolerance brakes.rear.gain=sigma:8% \
		--tolerance loads.gvwr.cg_height=sigma:0.8in -f $fmt | grep -v -e threads -e seconds -e Threads -e Seconds >"$T/j1.$fmt"
	bc efficiency $G --vs-mu --monte-carlo $MCN --seed 77 --jobs 2 --tolerance brakes.rear.gain=sigma:8% \
		--tolerance loads.gvwr.cg_height=sigma:0.8in -f $fmt | grep -v -e threads -e seconds -e Threads -e Seconds >"$T/j2.$fmt"
	cmp -s "$T/j1.$fmt" "$T/j2.$fmt" && [ -s "$T/j1.$fmt" ] && ok || bad "mc -j1 and -j2 differ ($fmt)"
done
bc efficiency $G --vs-mu --monte-carlo $MCN --seed 78 --tolerance brakes.rear.gain=sigma:8% -f json >"$T/s78.json"
bc efficiency $G --vs-mu --monte-carlo $MCN --seed 77 --tolerance brakes.rear.gain=sigma:8% -f json >"$T/s77.json"
[ "$($JGET "$T/s77.json" rows.4.efficiency_mean)" != "$($JGET "$T/s78.json" rows.4.efficiency_mean)" ] && ok ||
	bad "mc: another seed gives the same mean"
# small symmetric spreads: the mean converges to the nominal (0.1 % sigma on
# the rear gain moves the efficiency by O(1e-3) per sample, O(1e-5) on the mean)
run_json mc-small "$T/mcs.json" efficiency $G --vs-mu --monte-carlo 20000 --tolerance brakes.rear.gain=sigma:0.1%
for i in 1 7; do
	jcheck mc-small-$i "$T/mcs.json" rows.$i.efficiency_mean "$($JGET "$T/mcs.json" rows.$i.efficiency)" 2e-4
done
# percentiles in order, and --no-percentiles drops them
for i in 2 8; do
	p5=$($JGET "$T/s77.json" rows.$i.efficiency_p05) p50=$($JGET "$T/s77.json" rows.$i.efficiency_p50)
	p95=$($JGET "$T/s77.json" rows.$i.efficiency_p95)
	awk -v a="$p5" -v b="$p50" -v c="$p95" 'BEGIN { exit !(a < b && b < c && c <= 1) }' && ok ||
		bad "mc percentiles out of order at row $i: $p5 $p50 $p95"
done
bc efficiency $G --vs-mu --monte-carlo 1000 --no-percentiles --tolerance brakes.rear.gain=sigma:8% -f csv >"$T/np.csv"
head -1 "$T/np.csv" | grep -q efficiency_mean && ! grep -q p05 "$T/np.csv" && ok || bad "--no-percentiles: $(head -1 "$T/np.csv")"
# a tolerance from the file, overridden from the command line
cat >"$T/tol.yaml" <<'EOF'
brakecalc: 1
name: tolerance test
wheelbase: 108.5 in
tire_radius: 12.11 in
loads:
  gvwr: { weight: 4074 lbf, front: 2210 lbf, cg_height: 20.5 in }
  light: { weight: 3300 lbf, front_fraction: 0.58, cg_height: 19.5 in }
brakes:
  front: { count: 2, gain: 20 in*lbf/psi }
  rear: { count: 2, gain: 14 in*lbf/psi }
proportioning: { knee: 290 psi, slope: 0.3 }
tolerances:
  brakes.rear.gain: { sigma: 5 % }
  loads.light.front_fraction: { range: 0.02 }
  proportioning.knee: { sigma: 10 psi }
EOF
run_json mc-file "$T/mcf.json" efficiency "$T/tol.yaml" --vs-mu --monte-carlo 2000 --load light
jstr mc-file-n "$T/mcf.json" monte_carlo.tolerances 3
run_json mc-file-zero "$T/mcf0.json" efficiency "$T/tol.yaml" --vs-mu --monte-carlo 2000 --load light \
	--tolerance brakes.rear.gain=sigma:0 --tolerance loads.light.front_fraction=range:0 --tolerance 'proportioning.knee={sigma: 0 psi}'
jstr mc-file-zero-e "$T/mcf0.json" rows.5.efficiency_p50 "$($JGET "$T/mcf0.json" rows.5.efficiency)"
jstr mc-file-zero-n "$T/mcf0.json" monte_carlo.tolerances 3
# proportion: pass probabilities, the exit status of the nominal
run_json mc-prop "$T/mcp.json" proportion $G --monte-carlo 20000 --tolerance brakes.rear.gain=sigma:5%
jstr mc-prop-dry "$T/mcp.json" requirements.0.pass_probability 1
v=$($JGET "$T/mcp.json" requirements.1.pass_probability)
awk -v p="$v" 'BEGIN { exit !(p > 0.5 && p < 1) }' && ok || bad "mc-prop: dry-lightly-loaded P = $v"
v=$($JGET "$T/mcp.json" pass_probability_all)
awk -v p="$v" -v q="$($JGET "$T/mcp.json" requirements.1.pass_probability)" 'BEGIN { exit !(p <= q) }' && ok ||
	bad "mc-prop: all passing ($v) more likely than one"
run_json mc-prop-opt "$T/mcpo.json" proportion $G --optimize --monte-carlo 5000 --tolerance proportioning.knee=sigma:3%
jcheck mc-prop-opt-knee "$T/mcpo.json" valve.knee "$($JGET "$T/mcpo.json" valve.knee)" 0
# lockup risk: Gillespie's demand fit; a near-ideal distribution locks less
run_json risk "$T/risk.json" efficiency $G --lockup-risk --monte-carlo $MCN --road-mu uniform:0.2,0.9
jcheck risk-median "$T/risk.json" demand.median_z 0.14564 1e-4
jcheck risk-sigma "$T/risk.json" demand.sigma 0.37690 1e-4
pr=$($JGET "$T/risk.json" p_rear_first_per_application) pa=$($JGET "$T/risk.json" p_any_lock_per_application)
awk -v r="$pr" -v a="$pa" 'BEGIN { exit !(r >= 0 && r <= a && a > 0 && a < 0.5) }' && ok || bad "risk: rear $pr, any $pa"
# on mu 2 nothing an application asks (at most a few g) ... locks: zero
run_json risk-dry "$T/riskd.json" efficiency $G --lockup-risk --monte-carlo 20000 --road-mu 2 --demand lognormal:0.15g,0.3
jstr risk-dry-any "$T/riskd.json" p_any_lock_per_application 0
# the distributions from the file's lockup_risk: (the options override them)
grep -v '^#' $G | grep -v '^review' >"$T/risk.yaml"
printf 'lockup_risk: { demand: "lognormal:0.15g,0.3", road_mu: "uniform:0.2,0.9" }\n' >>"$T/risk.yaml"
run_json risk-file "$T/rf.json" efficiency "$T/risk.yaml" --lockup-risk --monte-carlo 20000
jcheck risk-file-median "$T/rf.json" demand.median_z 0.15 1e-12
jcheck risk-file-center "$T/rf.json" road_mu.center 0.55 1e-12
run_json risk-file-opt "$T/rfo.json" efficiency "$T/risk.yaml" --lockup-risk --monte-carlo 20000 --road-mu 0.5
jstr risk-file-opt-dist "$T/rfo.json" road_mu.distribution fixed
printf 'lockup_risk: { road_mu: "uniform:0.9,0.2" }\n' >"$T/r2"
grep -v '^#' $G | grep -v '^review' | cat - "$T/r2" >"$T/risk2.yaml"
expect_usage risk-file-bad "risk2.yaml:21:25: lockup_risk.road_mu: uniform:LO,HI wants LO < HI" \
	efficiency "$T/risk2.yaml" --lockup-risk --monte-carlo 10
# progress lines on a terminal (script gives the run one) for a run over a
# second, none otherwise (the man page's examples check an empty stderr)
case $BC in
*valgrind*) ;;
*) if command -v script >/dev/null 2>&1; then
	script -qc "$BC efficiency $G --vs-mu --monte-carlo 10000000 -j 1 --no-percentiles --tolerance brakes.rear.gain=sigma:5% -f json >/dev/null" \
		/dev/null >"$T/tty" 2>&1 </dev/null
	grep -q 'Monte Carlo pass 1: ' "$T/tty" && ok || bad "mc progress on a terminal: $(head -c 200 "$T/tty")"
   fi ;;
esac
# bad input
expect_usage mc-seed-alone "go with --monte-carlo" efficiency $G --vs-mu --seed 3
expect_usage mc-pressure "goes with --vs-mu or --lockup-risk" efficiency $G --monte-carlo 10
expect_usage mc-n-zero "must lie in" efficiency $G --vs-mu --monte-carlo 0
expect_usage mc-n-text "whole number" efficiency $G --vs-mu --monte-carlo 1e6
expect_usage mc-jobs "must lie in" efficiency $G --vs-mu --monte-carlo 10 -j 0
expect_usage mc-path "names no key" efficiency $G --vs-mu --monte-carlo 10 --tolerance brakes.rear.colour=sigma:1
expect_usage mc-absent "has no such key" efficiency $G --vs-mu --monte-carlo 10 --tolerance brakes.rear.pad_friction=sigma:1%
expect_usage mc-load "no load condition" efficiency $G --vs-mu --monte-carlo 10 --tolerance loads.heavy.mass=sigma:1%
expect_usage mc-dim "expected a length" efficiency $G --vs-mu --monte-carlo 10 --tolerance loads.gvwr.cg_height=sigma:3psi
expect_usage mc-neg "must be >= 0" efficiency $G --vs-mu --monte-carlo 10 --tolerance brakes.rear.gain=sigma:-5%
expect_usage mc-kind "expected sigma or range" efficiency $G --vs-mu --monte-carlo 10 --tolerance brakes.rear.gain=spread:5%
expect_usage mc-syntax "PATH=sigma:X" efficiency $G --vs-mu --monte-carlo 10 --tolerance brakes.rear.gain
expect_usage mc-rows "at most 32" efficiency $G --vs-mu --monte-carlo 10 --mu-step 0.01
expect_usage mc-impossible "cannot be evaluated" efficiency $G --vs-mu --monte-carlo 2000 --tolerance loads.gvwr.front=sigma:1500lbf
expect_usage risk-alone "needs --monte-carlo" efficiency $G --lockup-risk --road-mu 0.8
expect_usage risk-mu "needs --road-mu" efficiency $G --lockup-risk --monte-carlo 10
expect_usage risk-demand "larger demand is rarer" efficiency $G --lockup-risk --monte-carlo 10 --road-mu 0.8 --demand 0.3g:1%,0.2g:20%
expect_usage risk-roadmu "uniform:LO,HI wants" efficiency $G --lockup-risk --monte-carlo 10 --road-mu uniform:0.9,0.2
expect_usage risk-demand-alone "go with --lockup-risk" efficiency $G --vs-mu --demand 0.2g:20%,0.35g:1%
expect_usage prop-mc-absent "has no such key" proportion vehicles/surrey-fwd-car.yaml --monte-carlo 10 --tolerance proportioning.knee=sigma:1%

# ---- simulate (SPEC 4.9) ----
SC="vehicles/surrey-fwd-car.yaml --set hydraulics.booster.ratio=2.96"
# the slip-free limit is `stop --pedal-force` with the wheels' inertia as a
# rotating-mass factor 1 + (1.4 + 1.8)/(1635 * 0.3^2) = 1.021747: on mu 2 the
# slip stays near 1 %; the tolerance, 0.5 % of the distance and 1.5 % of the
# time, covers the Pacejka tyre's horizontal shift (a9 Fz + a10, about 115 N
# of traction at zero slip against 14.8 kN of braking) and the slip floor of
# 0.5 m/s in the last metres
run_json sim-limit "$T/sl.json" simulate $SC --speed 30m/s --pedal step:300N@0 --mu 2 --every 0.1
run_json sim-stop "$T/ss.json" stop $SC --speed 30m/s --pedal-force 300N --set rotating_mass_factor=1.021747 --final-speed 0.1m/s
d=$($JGET "$T/ss.json" distance) t=$($JGET "$T/ss.json" time)
jcheck sim-limit-d "$T/sl.json" summary.distance "$d" "$(awk -v d="$d" 'BEGIN { print d * 0.005 }')"
jcheck sim-limit-t "$T/sl.json" summary.time "$t" "$(awk -v t="$t" 'BEGIN { print t * 0.015 }')"
v=$($JGET "$T/sl.json" summary.peak_slip_front)
awk -v p="$v" 'BEGIN { exit !(p > 0 && p < 0.03) }' && ok || bad "sim-limit: peak slip $v"
# the report's Q2 start: 30 m/s on 0.3 m tyres is 100 rad/s
jcheck sim-w0 "$T/sl.json" rows.0.wheel_speed_front 100 1e-9
# energy balance: kinetic energy lost (body and wheels) = brakes + tyre slip +
# drag + rolling + grade, to the integrator's tolerance
for f in sl; do
	ke=$($JGET "$T/$f.json" summary.energy_kinetic_lost)
	sum=$(for k in brake slip aero rolling grade; do $JGET "$T/$f.json" summary.energy_$k; done | awk '{ s += $1 } END { printf "%.6f", s }')
	jcheck sim-energy-$f "$T/$f.json" summary.energy_kinetic_lost "$sum" "$(awk -v k="$ke" 'BEGIN { print k * 1e-6 }')"
done
# mining truck on its grade with drag-free rolling: every term present
run_json sim-truck-grade "$T/stg.json" simulate vehicles/mining-truck.yaml --speed 25km/h --pressure ramp:0.63MPa@0-0.5 \
	--mu 0.5 --grade -9% --every 0.5
ke=$($JGET "$T/stg.json" summary.energy_kinetic_lost)
sum=$(for k in brake slip aero rolling grade; do $JGET "$T/stg.json" summary.energy_$k; done | awk '{ s += $1 } END { printf "%.6f", s }')
jcheck sim-energy-grade "$T/stg.json" summary.energy_kinetic_lost "$sum" "$(awk -v k="$ke" 'BEGIN { print (k < 0 ? -k : k) * 1e-6 + 1 }')"
v=$($JGET "$T/stg.json" summary.energy_grade)
awk -v g="$v" 'BEGIN { exit !(g < 0) }' && ok || bad "sim-grade: downhill energy $v should be < 0"
# relaxation delays the slip response, as the report's Figures 11-12 show: 6 ms
# after a step the relaxed slip lags (-0.044 against -0.058), and both settle
# to the same slip. The report also finds larger fluctuations without
# relaxation; here the relaxed slip overshoots instead (to -0.105 at 20 ms:
# the tyre force lags the brake torque, so the wheel spins down further), and
# that part does not hold.
run_json sim-relax0 "$T/r0.json" simulate $SC --speed 30m/s --pedal step:300N@0 --every 0.002 --t-end 0.3
run_json sim-relax "$T/r1.json" simulate $SC --speed 30m/s --pedal step:300N@0 --every 0.002 --t-end 0.3 --relaxation-length 0.2m
a=$($JGET "$T/r0.json" rows.3.slip_front) b=$($JGET "$T/r1.json" rows.3.slip_front)
awk -v a="$a" -v b="$b" 'BEGIN { exit !(a < 0 && b < 0 && -b < -a * 0.9) }' && ok || bad "sim-relax: slip at 6 ms $b (relaxed) vs $a"
a=$($JGET "$T/r0.json" rows.150.slip_front) b=$($JGET "$T/r1.json" rows.150.slip_front)
awk -v a="$a" -v b="$b" 'BEGIN { d = a - b; exit !(d < 0.002 && d > -0.002) }' && ok || bad "sim-relax: settled slips $a, $b"
# a locked wheel stays at (about) zero and never turns backwards
run_json sim-lock "$T/lk.json" simulate $SC --speed 100km/h --pedal ramp:300N@0-0.2 --mu 0.3 --every 0.5
jstr sim-lock-f "$T/lk.json" summary.front_locked true
v=$($JGET "$T/lk.json" summary.min_wheel_speed)
awk -v w="$v" 'BEGIN { exit !(w >= 0) }' && ok || bad "sim-lock: wheel speed went to $v rad/s"
# ABS shortens the low-mu stop against locked wheels and keeps the slip bounded
run_json sim-abs "$T/abs.json" simulate $SC --speed 100km/h --pedal ramp:300N@0-0.2 --mu 0.3 --abs --every 0.5
a=$($JGET "$T/abs.json" summary.distance) b=$($JGET "$T/lk.json" summary.distance)
awk -v a="$a" -v b="$b" 'BEGIN { exit !(a < 0.85 * b) }' && ok || bad "sim-abs: $a m with ABS, $b m locked"
jstr sim-abs-unlocked "$T/abs.json" summary.front_locked false
for ax in front rear; do
	v=$($JGET "$T/abs.json" summary.peak_slip_$ax)
	awk -v p="$v" 'BEGIN { exit !(p < 0.3) }' && ok || bad "sim-abs: peak slip $ax $v"
done
v=$($JGET "$T/abs.json" summary.abs_cycles)
awk -v n="$v" 'BEGIN { exit !(n >= 10) }' && ok || bad "sim-abs: $v cycles"
jstr sim-noabs-cycles "$T/lk.json" summary.abs_cycles 0
# EBD keeps the rear of a rear-biased design from locking (the Gillespie car
# with its valve taken out and three times the rear gain, on pressure)
GR="vehicles/gillespie-car.yaml --set proportioning.slope=1 --set brakes.rear.gain=42in*lbf/psi"
run_json sim-rear "$T/rb.json" simulate $GR --speed 80km/h --pressure ramp:3MPa@0-0.3 --mu 0.8 --every 0.5
jstr sim-rear-locks "$T/rb.json" summary.rear_locked true
jstr sim-rear-front "$T/rb.json" summary.front_locked false
run_json sim-ebd "$T/ebd.json" simulate $GR --speed 80km/h --pressure ramp:3MPa@0-0.3 --mu 0.8 --ebd --every 0.1
jstr sim-ebd-front "$T/ebd.json" summary.front_locked false
jstr sim-ebd-rear "$T/ebd.json" summary.rear_locked false
jstr sim-ebd-active "$T/ebd.json" summary.ebd_active true
v=$(for i in 1 2 3 4 5 6 7 8; do $JGET "$T/ebd.json" rows.$i.ebd_flag; done | sort -u | tr '\n' ' ')
case $v in *1*|*3*) ok ;; *) bad "sim-ebd: flags $v" ;; esac
# the report's Q2 (its own constants contradict its Q1 design: pedal ratio
# 0.5 against Q1's 5, 1300 kg against 1635, a = 1.2 m and b = 1.5 m against a
# 2.65 m wheelbase; a "48 N" braking torque), so the model is driven from the
# vehicle file and what holds is qualitative. Its speed falls from 30 m/s to
# 22 m/s in 5 s with a step at 1 s (a mean 2 m/s^2 after the step): the Q1 car
# needs about 60 N of pedal for that; with 20 N it is at 27.4 m/s. The front
# vertical load rises and the rear falls at the step, as its Figures 9-10 show.
run_json sim-q2 "$T/q2.json" simulate $SC --speed 30m/s --pedal step:20N@1s --every 0.5 --t-end 5
a=$($JGET "$T/q2.json" rows.1.load_front) b=$($JGET "$T/q2.json" rows.3.load_front)
c=$($JGET "$T/q2.json" rows.1.load_rear) e=$($JGET "$T/q2.json" rows.3.load_rear)
awk -v a="$a" -v b="$b" -v c="$c" -v e="$e" 'BEGIN { exit !(b > a && e < c) }' && ok || bad "sim-q2: loads $a -> $b, $c -> $e"
jcheck sim-q2-v5 "$T/q2.json" rows.10.speed 27.35 0.05
run_json sim-q2-60 "$T/q2b.json" simulate $SC --speed 30m/s --pedal step:60N@1s --every 0.5 --t-end 5
jcheck sim-q2-60-v5 "$T/q2b.json" rows.10.speed 22 0.6
# the mining truck's Fiala tyre against the paper's Table 4 (mu 0.8 service
# stop): the ground forces and the MFDD hold to 5 %; the slips do not (0.013
# and 0.011 against 0.069 and 0.062), see vehicles/mining-truck.yaml
run_json sim-truck "$T/mt.json" simulate vehicles/mining-truck.yaml --speed 40km/h --pressure step:0.63MPa@0 --mu 0.8 --every 1
jcheck sim-truck-ff "$T/mt.json" rows.3.force_front -40520 2026
jcheck sim-truck-fr "$T/mt.json" rows.3.force_rear -68970 3449
jcheck sim-truck-mfdd "$T/mt.json" summary.mfdd 2.155 0.108
v=$($JGET "$T/mt.json" summary.peak_slip_front)
awk -v p="$v" 'BEGIN { exit !(p > 0.005 && p < 0.03) }' && ok || bad "sim-truck: front slip $v"
# the default tyre is refused for a heavy truck
grep -v '^tyre:' vehicles/mining-truck.yaml >"$T/truck-notyre.yaml"
expect_usage sim-tyre "give a 'tyre:' block" simulate "$T/truck-notyre.yaml" --speed 20km/h --pressure step:0.6MPa@0
# a pedal CSV: steps and ramps from a file
printf 'time,force\n0,0\n0.1 s,0\n0.3,300 N\n' >"$T/pedal.csv"
run_json sim-csv "$T/csv.json" simulate $SC --speed 20m/s --pedal "$T/pedal.csv" --every 0.1
jcheck sim-csv-p0 "$T/csv.json" rows.1.pressure_front 0 1e-9
v=$($JGET "$T/csv.json" rows.5.pressure_front)
awk -v p="$v" 'BEGIN { exit !(p > 8e6) }' && ok || bad "sim-csv: pressure at 0.5 s $v"
# the plot script: without gnuplot a clear message and exit 3; with it an SVG
mkdir -p "$T/nognuplot"
for tool in sh sed awk mktemp rm basename cat; do ln -sf "$(command -v $tool)" "$T/nognuplot/$tool"; done
PATH="$T/nognuplot" sh scripts/plot-simulate.sh -b "$BC" -o "$T/p.svg" vehicles/mining-truck.yaml --speed 20km/h \
	--pressure step:0.6MPa@0 >"$T/out" 2>"$T/err"
rc=$?
[ $rc -eq 3 ] && grep -q 'gnuplot is not installed' "$T/err" && ok || bad "plot-simulate without gnuplot: exit $rc $(cat "$T/err")"
if command -v gnuplot >/dev/null 2>&1; then
	sh scripts/plot-simulate.sh -b "$BC" -o "$T/p.svg" vehicles/mining-truck.yaml --speed 20km/h --pressure step:0.6MPa@0 \
		>/dev/null 2>"$T/err" && grep -q '<svg' "$T/p.svg" && ok || bad "plot-simulate: $(cat "$T/err")"
fi
# bad input
expect_usage sim-dt "--dt must lie" simulate $SC --speed 20m/s --pedal step:100N@0 --dt 0
expect_usage sim-dt-neg "--dt must lie" simulate $SC --speed 20m/s --pedal step:100N@0 --dt -1ms
expect_usage sim-neg "must be >= 0" simulate $SC --speed 20m/s --pedal step:-100N@0
expect_usage sim-speed "needs --speed" simulate $SC --pedal step:100N@0
expect_usage sim-input "one of --pedal" simulate $SC --speed 20m/s
expect_usage sim-both "one of --pedal" simulate $SC --speed 20m/s --pedal step:1N@0 --pressure step:1MPa@0
grep -v '^wheel_inertia:' vehicles/surrey-fwd-car.yaml >"$T/car-noinertia.yaml"
expect_usage sim-inertia "simulate needs 'wheel_inertia'" simulate "$T/car-noinertia.yaml" --speed 20m/s --pressure step:1MPa@0
expect_usage sim-hyd "needs 'hydraulics'" simulate vehicles/mining-truck.yaml --speed 20m/s --pedal step:100N@0
expect_usage sim-ramp "must end after" simulate $SC --speed 20m/s --pedal ramp:100N@1-0.5
expect_usage sim-spec "expected step" simulate $SC --speed 20m/s --pedal step:100N
printf 'time,force\n0,0\n0.5,100\n0.2,200\n' >"$T/back.csv"
expect_usage sim-back "back.csv:4:1: time goes back" simulate $SC --speed 20m/s --pedal "$T/back.csv"
printf 'time,force\n0,0\n0.5,-100\n' >"$T/negf.csv"
expect_usage sim-negcsv "negf.csv:3:5: value must be >= 0" simulate $SC --speed 20m/s --pedal "$T/negf.csv"
printf 'time,force\n0,0\n0.5;100\n' >"$T/semi.csv"
expect_usage sim-semi "semi.csv:3:1: expected time,value" simulate $SC --speed 20m/s --pedal "$T/semi.csv"
expect_usage sim-nofile "cannot open" simulate $SC --speed 20m/s --pedal "$T/none.csv"

# ---- SPEC 4.13: the pressure that reaches each brake ----
GC=vehicles/gillespie-car.yaml
SC=vehicles/surrey-fwd-car.yaml
# The mining truck at 25 km/h on a 9 % downhill, mu 0.9: uncapped, the rear
# locks first at 1.78 MPa (9.31 m); at the paper's 0.86 MPa supply neither
# axle locks and the stop is the constant 0.86 MPa one, 17.05 m (limit 25.55).
SUP="--set air_system.supply_pressure=0.86MPa"
run_json lim-mu-free "$T/lf.json" stop $MT --speed 25km/h --grade -9% --mu 0.9 --set air_system.supply_pressure=100MPa
jcheck lim-mu-free "$T/lf.json" distance 9.3118 0.0001
jcheck lim-mu-free "$T/lf.json" application_pressure 1776864.1 1
jstr lim-mu-free "$T/lf.json" axles.1.limited_by lock
jstr lim-mu-free "$T/lf.json" axles.0.limited_by axle
run_json lim-mu-cap "$T/lc.json" stop $MT --speed 25km/h --grade -9% --mu 0.9 $SUP
jcheck lim-mu-cap "$T/lc.json" distance 17.0488 0.0001
jcheck lim-mu-cap "$T/lc.json" application_pressure 860000 1e-6
jcheck lim-mu-cap "$T/lc.json" pressure_limit 860000 1e-6
jstr lim-mu-cap "$T/lc.json" axles.0.limited_by supply
jstr lim-mu-cap "$T/lc.json" axles.1.limited_by supply
run_json lim-p "$T/lp.json" stop $MT --speed 25km/h --grade -9% --pressure 0.86MPa
jcheck lim-p "$T/lp.json" distance 17.0488 0.0001
jstr lim-p "$T/lp.json" axles.0.limited_by none
# just above / just below the lock pressure: limited_by flips
run_json lim-above "$T/la.json" stop $MT --speed 25km/h --grade -9% --mu 0.9 --set air_system.supply_pressure=1.777MPa
jstr lim-above "$T/la.json" axles.1.limited_by lock
run_json lim-below "$T/lb.json" stop $MT --speed 25km/h --grade -9% --mu 0.9 --set air_system.supply_pressure=1.776MPa
jstr lim-below "$T/lb.json" axles.1.limited_by supply
# MSHA: the capped prediction
bc check $MT --standard msha-57.14101 $SUP -f json >"$T/msha.json"; [ $? -eq 0 ] && ok || bad "msha capped exit"
jcheck msha-cap "$T/msha.json" tests.0.value 17.0488 0.0001
jcheck msha-cap "$T/msha.json" tests.0.limit 25.55 0.01
jstr msha-cap "$T/msha.json" tests.0.axles.1.limited_by supply
bc check $MT --standard msha-57.14101 --set air_system.supply_pressure=100MPa -f json >"$T/msha2.json"
jcheck msha-free "$T/msha2.json" tests.0.value 9.3118 0.0001
# circuit failure with --mu: the intact front raised to its lock limit would
# need 3.75 MPa; the supply holds it at 0.86 MPa
run_json lim-cf "$T/cf.json" stop $MT --speed 30km/h --circuit-failure rear --mu 0.8 --set air_system.supply_pressure=100MPa
jcheck lim-cf "$T/cf.json" application_pressure 3750000 30000
jstr lim-cf "$T/cf.json" axles.0.limited_by lock
run_json lim-cf-cap "$T/cfc.json" stop $MT --speed 30km/h --circuit-failure rear --mu 0.8 $SUP
jcheck lim-cf-cap "$T/cfc.json" axles.0.pressure 860000 1e-3
jstr lim-cf-cap "$T/cfc.json" axles.0.limited_by supply
jstr lim-cf-cap "$T/cfc.json" axles.1.limited_by none
# an explicit pressure beyond the limit: an error naming it, unless allowed
expect_usage lim-over "air_system.supply_pressure" stop $MT --speed 25km/h --pressure 1MPa $SUP
bc stop $MT --speed 25km/h --pressure 1MPa $SUP --allow-over-limit >/dev/null 2>&1 && ok || bad "--allow-over-limit"
expect_usage lim-pedal "above --pedal-force-limit" stop $SC --speed 100km/h --pedal-force 300N --pedal-force-limit 200N \
	--set hydraulics.booster.ratio=2.96
run_json lim-pedal-mu "$T/lpm.json" stop $SC --speed 100km/h --mu 0.9 --pedal-force-limit 100N --set hydraulics.booster.ratio=2.96
jstr lim-pedal-mu "$T/lpm.json" axles.0.limited_by pedal
jcheck lim-pedal-mu "$T/lpm.json" application_pressure 3326733 1   # 100 N x 5 x 2.96 / (pi 23.8^2/4 mm^2)
expect_usage lim-rating "hydraulics.max_pressure" stop $SC --speed 100km/h --pressure 12MPa --set hydraulics.max_pressure=10MPa
# tables and CSV of a vehicle without a limit keep their bytes: no new lines
bc stop $GC --speed 60mph --mu 0.8 >"$T/st.txt"
grep -q "Application pressure\|Axles" "$T/st.txt" && bad "stop table gained lines without a limit" || ok
bc stop $GC --speed 60mph --mu 0.8 -f csv >"$T/st.csv"
grep -q "application_pressure\|limited_by" "$T/st.csv" && bad "stop CSV gained columns without a limit" || ok
bc stop $MT --speed 25km/h --mu 0.9 $SUP -f table >"$T/stl.txt"
grep -q "Pressure the system can make  *860.0 kPa" "$T/stl.txt" && ok || bad "stop table with a limit: $(cat "$T/stl.txt")"
# partial failure (FMVSS 105 S5.1.2.1, 150 lb): the Surrey car, laden,
# front failed: the rear alone at 13.01 MPa (150 lb through the saturated
# booster), 2.643 m/s^2 >= 2.591; rear failed: the front at its lock limit
bc check $SC --standard fmvss105-gillespie --set hydraulics.booster.ratio=2.96 -f json >"$T/pf.json"
jstr pf "$T/pf.json" tests.4.name partial-failure-front
jcheck pf "$T/pf.json" tests.4.value 2.6429 0.0001
jcheck pf "$T/pf.json" tests.4.application_pressure 13011640 10
jstr pf "$T/pf.json" tests.4.axles.1.limited_by pedal
jstr pf "$T/pf.json" tests.4.pass true
jstr pf "$T/pf.json" tests.6.axles.0.limited_by lock
jcheck pf "$T/pf.json" tests.6.value 5.8498 0.0001
# the same car on a light pedal path fails: 0.5 bar of vacuum
bc check $SC --standard fmvss105-gillespie --set hydraulics.booster.ratio=2.96 --set hydraulics.booster.vacuum=0.05bar \
	-f json >"$T/pf2.json"
jstr pf-weak "$T/pf2.json" tests.4.pass false
# Gillespie's car has no hydraulics: the rows say so, the triangles judge
bc check $GC --standard fmvss105-gillespie -f json >"$T/pfg.json"; [ $? -eq 0 ] && ok || bad "pf gillespie exit"
jstr pf-na "$T/pfg.json" tests.4.applicable false
jstr pf-na "$T/pfg.json" pass true
# load-sensing valve: each load its own knee; the fit beats the fixed valve's
LS=tests/cli/data/load-sensing-car.yaml
run_json ls-show "$T/ls.json" show $LS
jstr ls-show "$T/ls.json" valve.type load-sensing
jcheck ls-show "$T/ls.json" valve.knee_pressures.0.pressure 2413165.3 1   # 350 psi at gvwr's 1864 lbf
jcheck ls-show "$T/ls.json" valve.knee_pressures.1.pressure 1723689.3 1   # 250 psi at 1386 lbf
run_json ls-light "$T/lsl.json" efficiency $LS --load lightly_loaded --pressure-step 100psi --pressure-max 400psi
jcheck ls-light "$T/lsl.json" rows.3.pressure_rear 2033953.4 1            # 400 psi: 250 + 0.3 x 150
run_json ls-opt "$T/lso.json" proportion $LS --optimize
run_json fx-opt "$T/fxo.json" proportion $GC --optimize
a=$($JGET "$T/lso.json" min_margin); b=$($JGET "$T/fxo.json" min_margin)
awk -v a="$a" -v b="$b" 'BEGIN { exit !(a > b + 0.02) }' && ok || bad "load-sensing fit $a not above fixed $b"
jstr ls-opt "$T/lso.json" pass true
expect_usage ls-knee "its knee is sensed" proportion $LS --knee 300psi
# inertia valve: the knee is the Pa where z(Pa) = cut_in, higher when heavier
IC=tests/cli/data/inertia-car.yaml
run_json in-show "$T/in.json" show $IC
jcheck in-show "$T/in.json" valve.knee_pressures.0.pressure 1500709.0 1   # 0.3 x 18122 N / (2 x 20 + 2 x 14 in^3)/r
jcheck in-show "$T/in.json" valve.knee_pressures.1.pressure 1215596.4 1   # 0.3 x 3300 lbf: the lighter load
run_json in-sim "$T/ins.json" simulate $IC --speed 100km/h --pressure ramp:1000psi@0-2 --mu 0.9 --every 0.001 --t-end 1
ts=$($JGET "$T/ins.json" summary.valve_switch_time)
k=$(awk -v t="$ts" 'BEGIN { printf "%d", t / 0.001 + 0.5 }')
jcheck in-sim-at "$T/ins.json" "rows.$k.t" "$ts" 1e-9
za=$($JGET "$T/ins.json" "rows.$k.deceleration"); zb=$($JGET "$T/ins.json" "rows.$((k - 1)).deceleration")
awk -v a="$za" -v b="$zb" 'BEGIN { g = 0.3 * 9.80665; exit !(a >= g && b < g) }' && ok \
	|| bad "inertia switch at $ts: decel $zb then $za around 0.3 g"
# Monte Carlo on an inertia valve's cut-in: zero spread is the nominal, a
# spread moves the knee in every sample
run_json in-mc0 "$T/imc0.json" efficiency $IC --vs-mu --monte-carlo 200 --tolerance proportioning.cut_in=sigma:0 -j 1
jcheck in-mc0 "$T/imc0.json" rows.8.efficiency_mean "$($JGET "$T/imc0.json" rows.8.efficiency)" 1e-15
run_json in-mc "$T/imc.json" efficiency $IC --vs-mu --monte-carlo 20000 --tolerance proportioning.cut_in=sigma:10% -j 1
awk -v a="$($JGET "$T/imc.json" rows.8.efficiency_p05)" -v b="$($JGET "$T/imc.json" rows.8.efficiency_p95)" \
	'BEGIN { exit !(b - a > 0.01) }' && ok || bad "cut_in tolerance moves nothing"
expect_usage in-mc-ls "no such key" efficiency $LS --vs-mu --monte-carlo 20 --tolerance proportioning.cut_in=sigma:0.05g
# simulate caps, and fails a circuit
run_json sim-cap "$T/sc.json" simulate $MT --speed 30km/h --pressure step:1.5MPa@0 --mu 0.9 $SUP
jstr sim-cap "$T/sc.json" summary.pressure_limited true
run_json sim-nocap "$T/sn.json" simulate $MT --speed 30km/h --pressure step:0.86MPa@0 --mu 0.9 $SUP
jstr sim-nocap "$T/sn.json" summary.pressure_limited false
jcheck sim-cap-same "$T/sc.json" summary.distance "$($JGET "$T/sn.json" summary.distance)" 1e-9
run_json sim-cf "$T/scf.json" simulate $MT --speed 30km/h --pressure step:0.6MPa@0 --mu 0.9 --circuit-failure rear
jcheck sim-cf "$T/scf.json" rows.50.pressure_rear 0 0
jcheck sim-cf "$T/scf.json" summary.distance 22.55 1.0     # stop's quasi-static 22.55 m; slip and inertia add
run_json sim-wet "$T/sw.json" simulate $MT --speed 30km/h --pressure step:0.6MPa@0 --mu 0.9 --wet-road
jcheck sim-wet "$T/sw.json" rows.50.pressure_front 300000 1e-6
# size --booster-failure: the largest bore meets S7.11 at the limit
run_json bf "$T/bf.json" size $SC --booster-failure
jcheck bf "$T/bf.json" booster_failure.0.max_master_cylinder_diameter 0.03754 0.00002
jstr bf "$T/bf.json" binding_role gvwr
bc check $SC --standard fmvss135 --set hydraulics.booster.ratio=2.96 --set hydraulics.master_cylinder_diameter=37.5mm \
	-f json >"$T/bf1.json"
jstr bf-pass "$T/bf1.json" tests.2.pass true
bc check $SC --standard fmvss135 --set hydraulics.booster.ratio=2.96 --set hydraulics.master_cylinder_diameter=37.6mm \
	-f json >"$T/bf2.json"
jstr bf-fail "$T/bf2.json" tests.2.pass false
expect_usage bf-mode "exactly one of" size $SC --booster-failure --front-share 0.7
jstr msha-cap-lim "$T/msha.json" tests.0.limiting_axle null
jstr msha-free-lim "$T/msha2.json" tests.0.limiting_axle rear
# show: pressure_limit only where a limit exists
run_json show-nolimit "$T/snl.json" show $GC
$JGET "$T/snl.json" pressure_limit >/dev/null 2>&1 && bad "show: pressure_limit without a limit" || ok
run_json show-limit "$T/sl.json" show $MT
jcheck show-limit "$T/sl.json" pressure_limit 860000 1e-6
jstr show-limit "$T/sl.json" pressure_limit_source air_system.supply_pressure
# an inertia valve with the front circuit failed senses the deceleration the
# rear alone makes: it closes later, at the Pa where the rear's force alone is
# 0.3 W (Gillespie's car, gvwr: 0.3 x 18122 N / (2 x 14 in^3 / 12.11 in) =
# 3.217 MPa against 1.5007 MPa intact), so a 150 lb pedal reaches more rear pressure
bc stop $IC --speed 60mph --pressure 2.5MPa --circuit-failure front -f json >"$T/icf.json"
jcheck in-cf "$T/icf.json" axles.1.pressure 2500000 1e-3     # below the failed-state knee: the rear gets Pa
bc stop $IC --speed 60mph --pressure 2.5MPa -f json >"$T/icn.json"
jcheck in-intact "$T/icn.json" axles.1.pressure 1800496.3 1   # above the intact knee: 1500709 + 0.3 x 999291
# the diagram's efficiency curves use each load's own knee
bc diagram $LS --kind efficiency -o "$T/lse.svg" && ok || bad "diagram load-sensing"
bc efficiency $LS --vs-mu --load lightly_loaded --mu-step 0.1 --mu-max 1 -f json >"$T/lsm.json"
grep -q "$($JGET "$T/lsm.json" rows.4.efficiency | cut -c1-8)" "$T/lse.svg" && ok || bad "diagram: the light load's efficiency is not its own knee's"
# ---- air: the reserve over repeated full applications (SPEC 4.13) ----
# The mining truck: Vc = 4 x 135 in^3 (ASSUMED, FMVSS 121 Table V type 36) =
# 8.849 L, Vr = 120 L (ASSUMED), Vr/Vc = 13.5608. At P = supply every
# application equalises: 860 kPa q^n, q = 120/128.849 = 0.931323, so 800.937
# kPa after the first; 561.2 / 522.6 kPa after 6 / 7 (warning 550 kPa), 317.6 /
# 295.8 kPa after 14 / 15 (spring brakes 310 kPa), where the default rows end.
run_json air "$T/air.json" air $MT
jcheck air "$T/air.json" supply_pressure 860000 1e-6
jcheck air "$T/air.json" pressure 860000 1e-6
jcheck air "$T/air.json" reservoir_volume 0.12 1e-15
jcheck air "$T/air.json" chamber_volume 0.00884901456 1e-15          # 540 in^3
jcheck air "$T/air.json" volume_ratio 13.560832021 1e-8
jcheck air "$T/air.json" fmvss121_ratio_required 12 0
jstr air "$T/air.json" fmvss121_ratio_pass true
jstr air "$T/air.json" warning_application 7
jstr air "$T/air.json" spring_apply_application 15
jstr air "$T/air.json" rows.0.application 1
jcheck air "$T/air.json" rows.0.reservoir_pressure 800937.44102283 1e-6   # 860e3 x 120/128.84901456
jcheck air "$T/air.json" rows.0.application_pressure 800937.44102283 1e-6
# z = n (G_f + G_r) p / (r m g0): 2 (23487 + 41264) N*m/MPa at 800.937 kPa, r 0.8085 m, 48,460 kg
jcheck air "$T/air.json" rows.0.z "$(awk 'BEGIN { printf "%.15g", 2 * (0.023487 + 0.041264) * 800937.44102283 / (0.8085 * 48460 * 9.80665) }')" 1e-12
jcheck air "$T/air.json" rows.6.reservoir_pressure 522636.17138581 1e-5
jcheck air "$T/air.json" rows.14.reservoir_pressure 295801.66953122 1e-5
jstr air "$T/air.json" rows.14.application 15
$JGET "$T/air.json" rows.15 >/dev/null 2>&1; [ $? -eq 3 ] && ok || bad "air: more than 15 default rows"
# at 0.6 MPa: 44.245 kPa per application while the reservoir gives P (638.775
# kPa after 5); the 6th equalises, 638.775 q = 594.905 kPa; warning after 8
# (516.0 kPa), spring brakes after 16 (292.0 kPa)
run_json air-p "$T/airp.json" air $MT --pressure 0.6MPa
jcheck air-p "$T/airp.json" rows.4.application_pressure 600000 1e-6
jcheck air-p "$T/airp.json" rows.4.reservoir_pressure 638774.636 1e-6
jcheck air-p "$T/airp.json" rows.5.application_pressure 594905.25854434 1e-5
jcheck air-p "$T/airp.json" rows.5.reservoir_pressure 594905.25854434 1e-5
jstr air-p "$T/airp.json" warning_application 8
jstr air-p "$T/airp.json" spring_apply_application 16
# a fixed count: the crossings lie beyond 3 rows (null), and 20 run past the spring brakes
run_json air-n3 "$T/air3.json" air $MT --applications 3
jstr air-n3 "$T/air3.json" warning_application null
jstr air-n3 "$T/air3.json" spring_apply_application null
jstr air-n3 "$T/air3.json" rows.2.application 3
$JGET "$T/air3.json" rows.3 >/dev/null 2>&1; [ $? -eq 3 ] && ok || bad "air --applications 3: more rows"
run_json air-n20 "$T/air20.json" air $MT --applications 20
jstr air-n20 "$T/air20.json" rows.19.application 20
jstr air-n20 "$T/air20.json" spring_apply_application 15
# the table and CSV
bc air $MT -f table >"$T/air.txt" 2>"$T/err"
grep -q '^V_r / V_c  *13\.56$' "$T/air.txt" && grep -q '^Reservoir below the warning pressure after application  *7$' "$T/air.txt" &&
	grep -q '^Reservoir below the spring-apply pressure after application  *15$' "$T/air.txt" &&
	grep -q '^FMVSS 121 S5\.1\.2\.1 volume ratio met  *yes$' "$T/air.txt" &&
	grep -qE '^ +1 +800\.9 +800\.9 +0\.2700$' "$T/air.txt" && grep -qE '^ +15 +295\.8 +295\.8 +0\.0997$' "$T/air.txt" &&
	[ ! -s "$T/err" ] && ok || bad "air table: $(cat "$T/air.txt" "$T/err")"
bc air $MT -f csv >"$T/air.csv"
[ "$(head -1 "$T/air.csv" | tr -d '\r')" = "application,application_pressure [kPa],reservoir_pressure [kPa],z [g]" ] &&
	[ "$(wc -l <"$T/air.csv")" -eq 16 ] && ok || bad "air csv: $(head -2 "$T/air.csv")"
bc air $MT -u us -f table >"$T/airus.txt" && grep -q '^Chamber volume V_c (all brakes)  *540\.0 in^3$' "$T/airus.txt" && ok || bad "air -u us: $(cat "$T/airus.txt")"
# no chamber volumes: the reservoir stays at the supply for all 100 rows, no ratio, a warning
bc air $MT --set brakes.front.chamber_volume=0 --set brakes.rear.chamber_volume=0 -f json >"$T/air0.json" 2>"$T/err" && ok || bad "air Vc = 0: exit $?"
jstr air-vc0 "$T/air0.json" volume_ratio null
jcheck air-vc0 "$T/air0.json" rows.99.reservoir_pressure 860000 0
jstr air-vc0 "$T/air0.json" spring_apply_application null
$JGET "$T/air0.json" fmvss121_ratio_pass >/dev/null 2>&1; [ $? -eq 3 ] && ok || bad "air Vc = 0: fmvss121_ratio_pass present"
grep -q '^brakecalc: warning: the chamber volumes of vehicles/mining-truck.yaml add up to 0' "$T/err" && ok || bad "air Vc = 0 warning: $(cat "$T/err")"
# without warning and spring-apply pressures the rows end below 1 % of the
# supply: Vr/Vc = 10 L / 4 L, 800 kPa (10/14)^n: 10.08 kPa after 13, 7.20 after
# 14; the ratio 2.5 fails FMVSS 121's 12
printf '%s\n' 'brakecalc: 1' 'wheelbase: 4.5 m' 'tire_radius: 0.8 m' 'loads:' \
	'  full: { mass: 10000 kg, front_fraction: 0.4, cg_height: 1 m }' 'brakes:' \
	'  front: { gain: 10000 N*m/MPa, chamber_volume: 1 L }' '  rear: { gain: 10000 N*m/MPa, chamber_volume: 1 L }' \
	'air_system: { supply_pressure: 800 kPa, reservoir_volume: 10 L }' >"$T/air-small.yaml"
run_json air-small "$T/airs.json" air "$T/air-small.yaml"
jstr air-small "$T/airs.json" rows.13.application 14
$JGET "$T/airs.json" rows.14 >/dev/null 2>&1; [ $? -eq 3 ] && ok || bad "air without spring_apply_pressure: more than 14 rows"
jcheck air-small "$T/airs.json" rows.13.reservoir_pressure 7199.4196238250 1e-6
jstr air-small "$T/airs.json" warning_pressure null
jstr air-small "$T/airs.json" warning_application null
jstr air-small "$T/airs.json" fmvss121_ratio_pass false
jcheck air-small "$T/airs.json" volume_ratio 2.5 1e-15
# errors
expect_usage air-none "vehicles/gillespie-car.yaml: air needs 'air_system' in the vehicle file" air vehicles/gillespie-car.yaml
grep -v 'air_system\|chamber_volume' "$T/air-small.yaml" >"$T/air-nores.yaml"
printf '%s\n' '  front: { gain: 10000 N*m/MPa }' '  rear: { gain: 10000 N*m/MPa }' 'air_system: { supply_pressure: 800 kPa }' >>"$T/air-nores.yaml"
expect_usage air-nores "air needs 'air_system.reservoir_volume' in the vehicle file" air "$T/air-nores.yaml"
expect_usage air-over "--pressure: 900.0 kPa is above the supply pressure, air_system.supply_pressure = 860.0 kPa" air $MT --pressure 0.9MPa
expect_usage air-zero "--pressure must be > 0" air $MT --pressure 0
expect_usage air-dim "--pressure: expected a pressure" air $MT --pressure 3kg
expect_usage air-n0 "--applications must lie in [1, 100000] (got '0')" air $MT --applications 0
expect_usage air-nbig "--applications must lie in [1, 100000]" air $MT --applications 100001
expect_usage air-nfrac "--applications: expected a whole number, got '2.5'" air $MT --applications 2.5

# ---- SPEC 4.14: the axles form, two lone axles ----
# Every shipped two-axle vehicle rewritten in the axles form (generated here
# by tests/cli/axles_form, never committed twice) gives the same tables byte
# for byte and the same JSON numbers (relative 1e-9: the loads come back
# from the CG position) from every subcommand.
AXF=${AXLES_FORM:-build/tests/axles_form}
for v in vehicles/*.yaml; do
	b=$(basename "$v" .yaml)
	grep -q '^axles:' "$v" && continue # already in the axles form
	grep -q '^units:' "$v" && continue # a combination (SPEC 4.15)
	if ! $AXF "$v" >"$T/ax-$b.yaml" 2>"$T/err"; then bad "axles form of $v: $(cat "$T/err")"; continue; fi
	while IFS= read -r cmd; do
		sub=${cmd%% *}
		rest=${cmd#"$sub"}
		for fmt in table json; do
			# shellcheck disable=SC2086
			bc $sub "$v" $rest -f $fmt >"$T/eq1" 2>"$T/eqe1"; r1=$?
			# shellcheck disable=SC2086
			bc $sub "$T/ax-$b.yaml" $rest -f $fmt 2>"$T/eqe2" | sed "s|$T/ax-$b.yaml|$v|g" >"$T/eq2"
			r2=$(bc $sub "$T/ax-$b.yaml" $rest -f $fmt >/dev/null 2>&1; echo $?)
			if [ "$r1" != "$r2" ]; then bad "axles form $b $cmd -f $fmt: exit $r1 vs $r2"; continue; fi
			if [ $fmt = table ]; then
				grep -v "Wall time" "$T/eq1" >"$T/eq1t"
				grep -v "Wall time" "$T/eq2" >"$T/eq2t"
				cmp -s "$T/eq1t" "$T/eq2t" && ok || bad "axles form $b $cmd: the tables differ"
			else
				grep -v '"wall_time"\|"seconds"\|"file"' "$T/eq1" >"$T/eq1j"
				grep -v '"wall_time"\|"seconds"\|"file"' "$T/eq2" >"$T/eq2j"
				awk -f tests/cli/jsoneq.awk "$T/eq1j" "$T/eq2j" >"$T/eqm" && ok || bad "axles form $b $cmd: JSON $(cat "$T/eqm")"
			fi
		done
	done <<'EOFEQ'
show
stop --speed 60mph --force 2000lbf
stop --speed 100km/h --mu 0.81
stop --speed 100km/h --pressure 0.5MPa
stop --speed 30km/h --circuit-failure rear --mu 0.6
stop --speed 30km/h --emergency
ideal --mu 0.8
efficiency
efficiency --vs-mu
proportion
proportion --optimize
booster
check
retarder --speed 30km/h --force 10kN
diagram
diagram --kind adhesion
diagram --kind efficiency
thermal --speed 100km/h --decel 0.5g
thermal --speed 60km/h --decel 0.3g --stops 3 --interval 30 --hot-stop 60km/h
EOFEQ
done
# the mining truck's simulated stop (per-axle inertia, tyres and tyre model on
# each axle): the loads' last bits move the adaptive sub-steps, so 1e-6
run_json ax-sim1 "$T/s1.json" simulate $MT --speed 40km/h --pressure step:0.63MPa@0 --mu 0.8 --every 1
run_json ax-sim2 "$T/s2.json" simulate "$T/ax-mining-truck.yaml" --speed 40km/h --pressure step:0.63MPa@0 --mu 0.8 --every 1
d1=$($JGET "$T/s1.json" summary.distance)
jcheck ax-sim "$T/s2.json" summary.distance "$d1" "$(awk -v d="$d1" 'BEGIN { print d * 1e-6 }')"
jstr ax-sim "$T/s2.json" summary.rear_locked "$($JGET "$T/s1.json" summary.rear_locked)"
# names are the file's: a steer axle and a drive axle
sed 's/name: front/name: steer/; s/name: rear/name: drive/' "$T/ax-mining-truck.yaml" >"$T/ax-named.yaml"
run_json ax-named "$T/axn.json" stop "$T/ax-named.yaml" --speed 25km/h --mu 0.9 --grade -9%
jstr ax-named "$T/axn.json" axles.0.name steer
jstr ax-named "$T/axn.json" axles.1.name drive
run_json ax-named-eff "$T/axe.json" efficiency "$T/ax-named.yaml" --vs-mu
jstr ax-named-eff "$T/axe.json" rows.3.limiting_axle drive
# SPEC 4.14's per-axle arrays, in JSON only (tables and CSV keep their columns)
run_json ax-eff "$T/axeff.json" efficiency $GC --pressure-step 100psi --pressure-max 700psi
jcheck ax-eff "$T/axeff.json" rows.3.axles.0.braking_coefficient "$($JGET "$T/axeff.json" rows.3.mu_front)" 0
jcheck ax-eff "$T/axeff.json" rows.3.axles.1.pressure "$($JGET "$T/axeff.json" rows.3.pressure_rear)" 0
jcheck ax-eff "$T/axeff.json" rows.3.application_pressure 2757902.9 0.1       # 400 psi
run_json ax-mu "$T/axmu.json" efficiency $GC --vs-mu
jcheck ax-mu "$T/axmu.json" rows.7.axles.1.efficiency "$($JGET "$T/axmu.json" rows.7.efficiency_rear)" 0
run_json ax-ideal "$T/axid.json" ideal $GC
jcheck ax-ideal "$T/axid.json" rows.4.axles.0.force "$($JGET "$T/axid.json" rows.4.front_force)" 0
run_json ax-stop "$T/axst.json" stop $MT --speed 25km/h --mu 0.9 --grade -9% --set air_system.supply_pressure=100MPa
jstr ax-stop "$T/axst.json" axles.1.locked true
jstr ax-stop "$T/axst.json" axles.0.locked false
a=$($JGET "$T/axst.json" axles.0.force); b=$($JGET "$T/axst.json" axles.1.force)
jcheck ax-stop "$T/axst.json" brake_force "$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.17g", a + b }')" 1e-6
bc efficiency $GC --pressure-step 100psi --pressure-max 700psi -f csv | head -1 | grep -q "axles\|application" && bad "CSV gained axles" || ok
run_json ax-sim-sum "$T/axss.json" simulate $SC --speed 100km/h --pedal ramp:300N@0-0.2 --mu 0.3 \
	--set hydraulics.booster.ratio=2.96 --every 1
jstr ax-sim-sum "$T/axss.json" summary.axles.1.name rear
jstr ax-sim-sum "$T/axss.json" summary.axles.0.locked "$($JGET "$T/axss.json" summary.front_locked)"
jcheck ax-sim-sum "$T/axss.json" summary.axles.1.peak_slip "$($JGET "$T/axss.json" summary.peak_slip_rear)" 0
run_json ax-show "$T/axsh.json" show $GC
jcheck ax-show "$T/axsh.json" support_spacing 2.7559 1e-12                  # 108.5 in
jcheck ax-show "$T/axsh.json" supports.1.static_load 8291.485 0.001          # 4074 - 2210 lbf
jstr ax-show "$T/axsh.json" supports.0.axles.0 front
jcheck ax-show "$T/axsh.json" axles.1.position 2.7559 1e-12
# the vehicle man page's axles-form example loads and stops
awk '/^\.SH THE AXLES FORM/,/^\.EE/' man/brakecalc-vehicle.5 | sed -n '/^\.EX/,/^\.EE/p' | grep -v '^\.E[XE]' |
	sed 's/\\-/-/g' >"$T/man-axles.yaml"
run_json man-axles "$T/mx.json" stop "$T/man-axles.yaml" --speed 30km/h --mu 0.5 --load measured
jstr man-axles "$T/mx.json" axles.0.name steer
# the axles form's loads by support: the truck's measured axle loads
sed 's/^  full: .*/  full: { axle_loads: { front: 17620 kg, rear: 30920 kg }, cg_height: 1.6 m }/' \
	"$T/ax-mining-truck.yaml" >"$T/ax-loads.yaml"
run_json ax-loads "$T/axl.json" show "$T/ax-loads.yaml"
jcheck ax-loads "$T/axl.json" loads.0.mass 48540 1e-9
jcheck ax-loads "$T/axl.json" loads.0.front_fraction 0.36300 0.00001       # 17620 / 48540

# ---- the man page's EXAMPLES run as they are written ----
sed -n '/^\.SH EXAMPLES/,/^\.SH /p' man/brakecalc.1 | sed -n 's/^\\&\$ //p' | sed 's/\\-/-/g; s/\\(aq/'"'"'/g' >"$T/examples"
[ -s "$T/examples" ] && ok || bad "no EXAMPLES in man/brakecalc.1"
while read -r line; do
	cmd=$(printf '%s\n' "$line" | sed "s|^brakecalc|$BC|")
	sh -c "$cmd" >/dev/null 2>"$T/err"
	rc=$?
	if [ $rc -le 1 ] && [ ! -s "$T/err" ]; then ok; else bad "man example '$line': exit $rc $(cat "$T/err")"; fi
done <"$T/examples"

# ---- SPEC 4.14 on three axles: the 6x4 truck against the independent hand
# calculation of tests/golden/truck-6x4-hand.txt (relative 1e-5)
TR=vehicles/truck-6x4.yaml
run_json "truck efficiency" "$T/tr-eff.json" efficiency $TR --pressure-max 400kPa --pressure-step 100kPa
jcheck "truck z 100 kPa" "$T/tr-eff.json" rows.0.z 0.0993666 1e-6
jcheck "truck eta 100 kPa" "$T/tr-eff.json" rows.0.efficiency 0.840732 1e-6
jcheck "truck f steer 200 kPa" "$T/tr-eff.json" rows.1.axles.0.braking_coefficient 0.16829 2e-6
jcheck "truck f drive1 400 kPa" "$T/tr-eff.json" rows.3.axles.1.braking_coefficient 0.673484 2e-6
jcheck "truck f drive2 400 kPa" "$T/tr-eff.json" rows.3.axles.2.braking_coefficient 0.995207 2e-6
jcheck "truck eta 400 kPa" "$T/tr-eff.json" rows.3.efficiency 0.556968 2e-6
jstr "truck axle name" "$T/tr-eff.json" rows.3.axles.2.name drive2
run_json "truck efficiency vs mu" "$T/tr-mu.json" efficiency $TR --vs-mu --mu-max 0.8 --mu-step 0.1
jstr "truck locks first mu 0.5" "$T/tr-mu.json" rows.4.limiting_axle drive2
jcheck "truck lock drive2 mu 0.5" "$T/tr-mu.json" rows.4.axles.2.lock_pressure 261357 3
jcheck "truck efficiency mu 0.5" "$T/tr-mu.json" rows.4.efficiency 0.688108 2e-6
jcheck "truck lock drive2 mu 0.3" "$T/tr-mu.json" rows.2.axles.2.lock_pressure 184909 2
run_json "truck empty vs mu" "$T/tr-mu2.json" efficiency $TR --load empty --vs-mu --mu-max 0.8 --mu-step 0.1
jcheck "truck empty lock drive2 mu 0.8" "$T/tr-mu2.json" rows.7.axles.2.lock_pressure 161174 2
jcheck "truck empty efficiency mu 0.8" "$T/tr-mu2.json" rows.7.efficiency 0.525366 2e-6
run_json "truck show" "$T/tr-show.json" show $TR
jcheck "truck supports l_s" "$T/tr-show.json" support_spacing 6.0452 1e-9
jcheck "truck bogie static" "$T/tr-show.json" supports.1.static_load 151239.5 0.1
jcheck "truck drive1 static" "$T/tr-show.json" axles.1.static_load 75619.8 0.1
jcheck "truck bogie C" "$T/tr-show.json" supports.1.load_transfer 0.12 1e-12
run_json "truck stop" "$T/tr-stop.json" stop $TR --speed 60km/h --mu 0.5
jstr "truck stop limiting axle" "$T/tr-stop.json" limiting_axle drive2
jcheck "truck stop application" "$T/tr-stop.json" application_pressure 261357 3
jstr "truck stop drive2 locks" "$T/tr-stop.json" axles.2.limited_by lock
# the per-axle f columns in the table and CSV of a vehicle with more than two axles
bc efficiency $TR --pressure-max 400kPa --pressure-step 100kPa -f csv >"$T/tr.csv" 2>&1 &&
	head -1 "$T/tr.csv" | grep -q 'f_steer,f_drive1,f_drive2' && ok || bad "truck efficiency CSV columns: $(head -1 "$T/tr.csv")"
# the ideal puts every axle at f_j = z
run_json "truck ideal" "$T/tr-ideal.json" ideal $TR
z=$($JGET "$T/tr-ideal.json" rows.10.z)
f=$($JGET "$T/tr-ideal.json" rows.10.axles.2.force); n=$($JGET "$T/tr-ideal.json" rows.10.axles.2.load)
near "$(awk -v f="$f" -v n="$n" 'BEGIN { print f / n }')" "$z" 1e-9 && ok || bad "truck ideal f_j = z: $f / $n vs $z"
# simulate: a wheel per axle (SPEC 4.14) on the five-axle test vehicle; its
# quasi-static z at 600 kPa (efficiency) against the simulated MFDD, the
# tyres' slip taking a few per cent
FA=tests/cli/data/five-axle.yaml
run_json "simulate five axles" "$T/sim5.json" simulate $FA --speed 60km/h --pressure step:600kPa@0 --mu 0.8 --every 0.5
jstr "simulate five axles: summary names" "$T/sim5.json" summary.axles.4.name tag
jstr "simulate five axles: row keys" "$T/sim5.json" rows.0.wheel_speed_drive2 "$($JGET "$T/sim5.json" rows.0.wheel_speed_drive2)"
[ "$($JGET "$T/sim5.json" rows.1.pressure_tag)" = 600000 ] && ok || bad "simulate five axles: pressure_tag"
run_json "five axles at 600 kPa" "$T/eff5.json" efficiency $FA --pressure-max 600kPa --pressure-step 600kPa
awk -v m="$($JGET "$T/sim5.json" summary.mfdd)" -v z="$($JGET "$T/eff5.json" rows.0.z)" \
	'BEGIN { d = m / (z * 9.80665); exit !(d > 0.9 && d < 1.02) }' && ok || bad "simulate five axles: MFDD vs quasi-static z"
bc simulate $FA --speed 60km/h --pressure step:600kPa@0 --mu 0.8 --every 0.5 -f csv >"$T/sim5.csv" &&
	head -1 "$T/sim5.csv" | grep -q 'slip_steer1,slip_steer2,slip_drive1,slip_drive2,slip_tag' && ok ||
	bad "simulate five axles CSV: $(head -1 "$T/sim5.csv")"
run_json "simulate axle failure" "$T/sim5f.json" simulate $FA --speed 60km/h --pressure step:600kPa@0 --mu 0.8 \
	--every 0.5 --circuit-failure tag
jstr "simulate axle failure named" "$T/sim5f.json" summary.circuit_failure "axle tag"
awk -v a="$($JGET "$T/sim5f.json" summary.distance)" -v b="$($JGET "$T/sim5.json" summary.distance)" \
	'BEGIN { exit !(a > b) }' && ok || bad "simulate axle failure: no longer stop"

# size --axle (SPEC 4.14): the front caliper of the Surrey car for a 0.70
# front share: K_f scales with d^2, so d = 56 mm x sqrt((0.7/0.3) / (phi0/(1 - phi0)))
# with phi0 the file's share
run_json "size --axle front" "$T/sz-front.json" size vehicles/surrey-fwd-car.yaml --front-share 0.7 --axle front
phi0=$($JGET "$T/sz-front.json" current_front_share)
jcheck "size --axle front diameter" "$T/sz-front.json" piston_diameter \
	"$(awk -v p="$phi0" 'BEGIN { printf "%.15g", 0.056 * sqrt((0.7 / 0.3) / (p / (1 - p))) }')" 1e-12
jstr "size --axle names it" "$T/sz-front.json" axle front
expect_usage size-axle-unknown "--axle: no axle 'nope'" size vehicles/surrey-fwd-car.yaml --front-share 0.7 --axle nope

# --circuit-failure AXLE fails one axle (SPEC 4.14): the truck's drive2 at
# 400 kPa leaves the steer axle and drive1, 36,579.6 N + 92,866.7 N / 2 (the
# efficiency table's support forces at 400 kPa, the bogie's axles equal)
run_json "stop axle failure" "$T/tr-fail.json" stop $TR --speed 60km/h --circuit-failure drive2 --pressure 400kPa
jcheck "stop axle failure force" "$T/tr-fail.json" brake_force 83012.95 0.1
jstr "stop axle failure state" "$T/tr-fail.json" brake_state "circuit-failure axle drive2"
jcheck "stop axle failure drive2 force" "$T/tr-fail.json" axles.2.force 0 0
run_json "stop circuit failure rear truck" "$T/tr-failr.json" stop $TR --speed 60km/h --circuit-failure rear --pressure 400kPa
jcheck "stop rear circuit fails the bogie" "$T/tr-failr.json" brake_force 36579.6 0.1
expect_usage stop-failure-unknown "expected front, rear or an axle's name" stop $TR --speed 60km/h --circuit-failure bogus --pressure 400kPa

# --set and the Monte Carlo address axles and groups by name (SPEC 4.14)
run_json "set axle by name" "$T/tr-set.json" show $TR --set 'axles.drive1.brakes.gain=30000 N*m/MPa'
jcheck "set axle by name: gain" "$T/tr-set.json" axles.1.gain 0.03 1e-15
jcheck "set axle by name: others kept" "$T/tr-set.json" axles.2.gain 0.032774128 1e-12
expect_usage set-axle-unknown "no list element is named 'nope'" show $TR --set axles.nope.position=1m
# load_transfer drawn uniform on 0.12 +/- 0.1: the efficiency on mu 0.5 lies
# between the two ends' (C = 0.22 and C = 0.02, each by --set)
run_json "mc load_transfer 0" "$T/mc-c0.json" efficiency $TR --vs-mu --mu-max 0.5 --mu-step 0.5 --monte-carlo 300 \
	--tolerance groups.bogie.load_transfer=range:0
jcheck "mc load_transfer range 0 is the nominal" "$T/mc-c0.json" rows.0.efficiency_p95 "$($JGET "$T/mc-c0.json" rows.0.efficiency)" 1e-15
run_json "mc load_transfer" "$T/mc-c.json" efficiency $TR --vs-mu --mu-max 0.5 --mu-step 0.5 --monte-carlo 2000 \
	--tolerance groups.bogie.load_transfer=range:0.1
run_json "set C low" "$T/c-lo.json" efficiency $TR --vs-mu --mu-max 0.5 --mu-step 0.5 --set groups.bogie.load_transfer=0.22
run_json "set C high" "$T/c-hi.json" efficiency $TR --vs-mu --mu-max 0.5 --mu-step 0.5 --set groups.bogie.load_transfer=0.02
lo=$($JGET "$T/c-lo.json" rows.0.efficiency); hi=$($JGET "$T/c-hi.json" rows.0.efficiency)
p05=$($JGET "$T/mc-c.json" rows.0.efficiency_p05); p95=$($JGET "$T/mc-c.json" rows.0.efficiency_p95)
awk -v lo="$lo" -v hi="$hi" -v a="$p05" -v b="$p95" 'BEGIN { exit !(lo < hi && lo <= a && a < b && b <= hi) }' && ok ||
	bad "mc load_transfer spread: C ends $lo..$hi, p05 $p05 p95 $p95"
run_json "mc axle gain by name" "$T/mc-g.json" efficiency $TR --vs-mu --mu-max 0.5 --mu-step 0.5 --monte-carlo 2000 \
	--tolerance axles.drive2.brakes.gain=sigma:5%
awk -v a="$($JGET "$T/mc-g.json" rows.0.efficiency_p05)" -v b="$($JGET "$T/mc-g.json" rows.0.efficiency_p95)" \
	'BEGIN { exit !(a < b) }' && ok || bad "mc axle gain by name: no spread"
expect_usage tol-axle-unknown "no axle 'nope'" efficiency $TR --vs-mu --monte-carlo 10 --tolerance axles.nope.brakes.gain=sigma:5%
expect_usage tol-group-lone "is not one" efficiency $TR --vs-mu --monte-carlo 10 --tolerance groups.steer.load_transfer=sigma:0.01

# diagram --kind coefficient (SPEC 4.14, Gillespie Fig 3.13): a curve per axle
# and load, class coefficient with data-axle; its points are efficiency's
# braking coefficients (the 50th of 100 steps to the 120 psi supply)
bc diagram $TR --kind coefficient >"$T/coef.svg" 2>"$T/err" && ok || bad "diagram coefficient: $(cat "$T/err")"
[ "$(grep -c 'class="coefficient" data-load="[a-z]*" data-axle=' "$T/coef.svg")" -eq 6 ] && ok ||
	bad "diagram coefficient: not 6 series: $(grep -c 'class="coefficient"' "$T/coef.svg")"
grep -q 'class="coefficient" data-load="laden" data-axle="drive2"' "$T/coef.svg" && ok || bad "diagram coefficient: no drive2 series"
pt=$(grep 'class="coefficient" data-load="laden" data-axle="steer"' "$T/coef.svg" | sed 's/.*data-points="\([^"]*\)".*/\1/' |
	tr ' ' '\n' | sed -n 51p)
px=${pt%,*} py=${pt#*,}
run_json "coefficient at the 50th step" "$T/coef.json" efficiency $TR --pressure-max "${px}Pa" --pressure-step "${px}Pa"
jcheck "diagram coefficient point" "$T/coef.json" rows.0.axles.0.braking_coefficient "$py" 1e-9
bc diagram vehicles/gillespie-car.yaml --kind adhesion >"$T/adh.svg" &&
	grep -q 'class="adhesion-rear" data-load="gvwr" data-axle="rear"' "$T/adh.svg" && ok || bad "adhesion series lack data-axle"

# proportioning.axles (SPEC 4.14): a valve on drive2 alone, knee 300 kPa,
# slope 0.3: at 500 kPa drive1 sees 500 kPa and drive2 300 + 0.3 x 200 = 360
run_json "valve on named axles" "$T/tr-valve.json" efficiency $TR --pressure-max 500kPa --pressure-step 500kPa \
	--set 'proportioning={knee: 300 kPa, slope: 0.3, axles: [drive2]}'
jcheck "valve axles: drive1 unvalved" "$T/tr-valve.json" rows.0.axles.1.pressure 500000 1e-6
jcheck "valve axles: drive2 valved" "$T/tr-valve.json" rows.0.axles.2.pressure 360000 1e-6
jcheck "valve axles: steer unvalved" "$T/tr-valve.json" rows.0.axles.0.pressure 500000 1e-6
run_json "valve axles in show" "$T/tr-vshow.json" show $TR --set 'proportioning={knee: 300 kPa, slope: 0.3, axles: [drive2]}'
jstr "show valve axles" "$T/tr-vshow.json" valve.axles.0 drive2
expect_usage valve-axles-unknown "proportioning.axles: no axle 'nope'" show $TR --set 'proportioning={knee: 300 kPa, slope: 0.3, axles: [nope]}'

# the two-axle truck (vehicles/truck-4x2.yaml) against its independent hand
# calculation, tests/golden/truck-4x2-hand.txt (half a unit in the last digit it gives); its axles
# form is made and compared by the equivalence test above
T2=vehicles/truck-4x2.yaml
run_json "truck 4x2 efficiency" "$T/t2-eff.json" efficiency $T2 --pressure-max 600kPa --pressure-step 200kPa
jcheck "truck 4x2 z 200 kPa" "$T/t2-eff.json" rows.0.z 0.229907 5e-7
jcheck "truck 4x2 f_r 400 kPa" "$T/t2-eff.json" rows.1.mu_rear 0.652229 5e-7
jcheck "truck 4x2 eta 400 kPa" "$T/t2-eff.json" rows.1.efficiency 0.778403 5e-7
jcheck "truck 4x2 W_f 600 kPa" "$T/t2-eff.json" rows.2.load_front 87757.8842 5e-5
run_json "truck 4x2 vs mu" "$T/t2-mu.json" efficiency $T2 --vs-mu --mu-max 0.8 --mu-step 0.1
jcheck "truck 4x2 rear lock mu 0.5" "$T/t2-mu.json" rows.4.lock_pressure_rear 331158.864 5e-4
jcheck "truck 4x2 front lock mu 0.3" "$T/t2-mu.json" rows.2.lock_pressure_front 307666.033 5e-4
jcheck "truck 4x2 efficiency mu 0.8" "$T/t2-mu.json" rows.7.efficiency 0.738596 5e-7
jstr "truck 4x2 rear first" "$T/t2-mu.json" rows.7.limiting_axle rear

# ECE R13's N1 covers goods vehicles up to 3,500 kg: the 15 t truck is not one
bc check $T2 --standard ece-r13-n1 -f json >"$T/n1.json" 2>&1
jstr "N1 not for a 15 t truck" "$T/n1.json" applicable false
grep -q 'covers vehicles up to 3500 kg GVWR' "$T/n1.json" && ok || bad "N1 reason: $(cat "$T/n1.json" | head -5)"

# ideal: the installed distribution's lock z per axle on each --mu (SPEC
# 4.14), z = efficiency x mu: drive2 at 0.688108 x 0.5 (the hand calculation)
run_json "truck ideal lock z" "$T/tr-ilz.json" ideal $TR --mu 0.5
jcheck "truck ideal drive2 lock z" "$T/tr-ilz.json" lockup.0.axles.2.lock_z 0.344054 1e-6
jcheck "truck ideal drive2 lock pressure" "$T/tr-ilz.json" lockup.0.axles.2.lock_pressure 261357 1

# --circuit-failure on a group with --mu: the intact bogie's common pressure
# rises until drive2, the first to lock, reaches mu N (SPEC 4.14). By hand,
# steer failed (no spring brake), F1 = F2 = F: N_2 = W_2s/2 - (2F h + 2F k)/(2 l_s)
# - C 2F with k = -C s, so F = (mu W_2s / 2) / (1 + mu (h + k)/l_s + 2 mu C)
# = 0.25 x 151,239.5 / (1 + 0.5 x (1.778 - 0.158496)/6.0452 + 0.12) = 30,152.6 N
run_json "truck group failure mu" "$T/tr-gf.json" stop $TR --speed 60km/h --circuit-failure front --mu 0.5
jcheck "group failure: drive2 at its lock" "$T/tr-gf.json" axles.2.force 30152.6 0.1
jcheck "group failure: drive1 on the same line" "$T/tr-gf.json" axles.1.force 30152.6 0.1
jstr "group failure: drive2 locks" "$T/tr-gf.json" axles.2.limited_by lock
jstr "group failure: drive1 limited by it" "$T/tr-gf.json" axles.1.limited_by axle

# ---- SPEC 4.15: combination vehicles ----
# The shipped 3-S2 at 20 and 60 psi against the hand calculation of
# tests/unit/check_combination.c (lbf: H 4466.3 / 16822.70, V 28925.7 /
# 32286.59, steer 13265.3 / 17031.43; eta 0.88871 at 60 psi).
S2=vehicles/tractor-semitrailer-3s2.yaml
run_json "3-S2 show" "$T/s2-show.json" show $S2
jstr "3-S2 units" "$T/s2-show.json" units.1.name semitrailer
jstr "3-S2 towed by" "$T/s2-show.json" units.1.towed_by fifth-wheel
jcheck "3-S2 kingpin load" "$T/s2-show.json" units.1.static_coupling_load 124550.204 0.01 # 28,000 lbf
jcheck "3-S2 unit mass" "$T/s2-show.json" units.0.mass 8164.66266 1e-4                   # 18,000 lb
jstr "3-S2 axle unit" "$T/s2-show.json" axles.3.unit semitrailer
jcheck "3-S2 static steer" "$T/s2-show.json" axles.0.static_load 53378.66 0.01           # 12,000 lbf
run_json "3-S2 efficiency" "$T/s2-eff.json" efficiency $S2 --pressure-step 20psi --pressure-max 60psi
jcheck "3-S2 H at 20 psi" "$T/s2-eff.json" rows.0.couplings.0.horizontal_force 19867.3 0.5  # 4466.3 lbf
jcheck "3-S2 V at 60 psi" "$T/s2-eff.json" rows.2.couplings.0.vertical_load 143617.5 0.5    # 32286.59 lbf
jcheck "3-S2 steer load 60 psi" "$T/s2-eff.json" rows.2.axles.0.load 75759.58 0.05          # 17031.43 lbf
jcheck "3-S2 eta 60 psi" "$T/s2-eff.json" rows.2.efficiency 0.88871 1e-5
jstr "3-S2 coupling type" "$T/s2-eff.json" rows.0.couplings.0.type fifth-wheel
jstr "3-S2 coupling unit" "$T/s2-eff.json" rows.0.couplings.0.unit tractor
jstr "3-S2 unit rows" "$T/s2-eff.json" rows.0.units.1.name semitrailer
jcheck "3-S2 trailer coefficient" "$T/s2-eff.json" rows.2.units.1.braking_coefficient 0.66266 2e-5
bc efficiency $S2 --pressure-step 20psi --pressure-max 60psi -f csv >"$T/s2.csv"
head -1 "$T/s2.csv" | grep -q 'couplings.tractor.type,couplings.tractor.horizontal_force \[N\],couplings.tractor.vertical_load \[N\]' &&
	head -1 "$T/s2.csv" | grep -q 'units.semitrailer.braking_coefficient' && ok || bad "3-S2 CSV coupling columns: $(head -1 "$T/s2.csv")"
bc efficiency $S2 --pressure-step 20psi --pressure-max 60psi -f table | grep -q 'H_tractor' && ok || bad "3-S2 table coupling columns"
# the lock order and its consequences (SPEC 4.15)
run_json "3-S2 vs mu" "$T/s2-mu.json" efficiency $S2 --vs-mu --mu-step 0.3 --mu-max 0.9
jstr "3-S2 mu 0.3 drive first" "$T/s2-mu.json" rows.0.limiting_axle drive1
jstr "3-S2 mu 0.3 jackknife" "$T/s2-mu.json" rows.0.lock_order.0.consequence jackknife
jstr "3-S2 mu 0.6 trailer first" "$T/s2-mu.json" rows.1.lock_order.0.consequence trailer-swing
jstr "3-S2 steer last" "$T/s2-mu.json" rows.1.lock_order.4.consequence steering
jstr "3-S2 lock order unit" "$T/s2-mu.json" rows.1.lock_order.0.unit semitrailer
bc efficiency $S2 --vs-mu --mu-step 0.3 --mu-max 0.3 | grep -q 'drive1;drive2;trailer1;trailer2;steer' && ok ||
	bad "3-S2 lock order column"
# ideal: every axle at f_j = z, the couplings H = z V
run_json "3-S2 ideal" "$T/s2-id.json" ideal $S2 --z-step 0.2 --z-max 0.6 --mu 0.5
for k in 1 2 3; do
	h=$($JGET "$T/s2-id.json" rows.$k.couplings.0.horizontal_force)
	vv=$($JGET "$T/s2-id.json" rows.$k.couplings.0.vertical_load)
	z=$($JGET "$T/s2-id.json" rows.$k.z)
	near "$h" "$(awk -v z="$z" -v v="$vv" 'BEGIN { printf "%.12g", z * v }')" 1e-6 && ok || bad "ideal H = z V row $k: $h vs $z x $vv"
	f=$($JGET "$T/s2-id.json" rows.$k.axles.3.force)
	n=$($JGET "$T/s2-id.json" rows.$k.axles.3.load)
	near "$(awk -v f="$f" -v n="$n" 'BEGIN { printf "%.12g", f / n }')" "$z" 1e-12 && ok || bad "ideal f = z row $k"
done
jstr "3-S2 ideal lock order" "$T/s2-id.json" lockup.0.lock_order.0.name trailer1
# stop on a surface: limited at the first lock, capped at the supply
run_json "3-S2 stop mu" "$T/s2-st.json" stop $S2 --speed 60mph --mu 0.9
jstr "3-S2 stop first lock" "$T/s2-st.json" limiting_axle trailer1
jstr "3-S2 stop lock order" "$T/s2-st.json" lock_order.0.consequence trailer-swing
jstr "3-S2 stop couplings" "$T/s2-st.json" couplings.0.type fifth-wheel
run_json "3-S2 stop capped" "$T/s2-cap.json" stop $S2 --speed 60mph --mu 0.9 --load empty
run_json "3-S2 stop supply" "$T/s2-sup.json" stop $S2 --speed 60mph --mu 0.9 --set 'units.semitrailer.axles.trailer1.brakes.gain=200 in*lbf/psi' \
	--set 'units.semitrailer.axles.trailer2.brakes.gain=200 in*lbf/psi' --set 'units.tractor.axles.drive1.brakes.gain=200 in*lbf/psi' \
	--set 'units.tractor.axles.drive2.brakes.gain=200 in*lbf/psi' --set 'units.tractor.axles.steer.brakes.gain=200 in*lbf/psi'
jcheck "3-S2 weak brakes: at the supply" "$T/s2-sup.json" application_pressure 827370.875 0.01 # 120 psi
jstr "3-S2 weak brakes: limited by supply" "$T/s2-sup.json" axles.0.limited_by supply
run_json "3-S2 failure" "$T/s2-fl.json" stop $S2 --speed 60mph --mu 0.6 --circuit-failure trailer1
jstr "3-S2 failed axle locks not" "$T/s2-fl.json" axles.3.force 0
expect_usage "3-S2 simulate" "simulate: not for combination vehicles" simulate $S2 --speed 60mph --pressure step:5bar@0
expect_usage "3-S2 proportion" "proportion: not for combination vehicles" proportion $S2 --optimize
expect_usage "3-S2 size" "size: not for combination vehicles" size $S2 --front-share 0.3
# FMVSS 121 (49 CFR 571.121 S5.3.1, Table II): loaded with the S6.1.10
# control trailer within 250 ft; the tractor alone (bobtail) within 235 ft,
# predicted without wheel lock, fails: its lightly loaded drive axles lock
# early (no bobtail proportioning valve in the file; the CFR lets some
# wheels lock, the prediction does not)
bc check $S2 --standard fmvss121 -f json >"$T/s2-121.json"
[ $? -eq 1 ] && ok || bad "fmvss121 exit"
jstr "fmvss121 applicable" "$T/s2-121.json" applicable true
jcheck "fmvss121 loaded limit" "$T/s2-121.json" tests.0.limit 76.2 1e-9
jstr "fmvss121 loaded pass" "$T/s2-121.json" tests.0.pass true
jcheck "fmvss121 light limit" "$T/s2-121.json" tests.1.limit 71.628 1e-9
jstr "fmvss121 light fails" "$T/s2-121.json" tests.1.pass false
jstr "fmvss121 trailer axles out" "$T/s2-121.json" tests.0.axles.3.pressure null
# both sides of the 250 ft line: the loaded stop against speed (60 mph
# passes; the same tractor with a quarter of its brakes fails)
bc check $S2 --standard fmvss121 -f json --set 'units.tractor.axles.drive1.brakes.gain=300 in*lbf/psi' \
	--set 'units.tractor.axles.drive2.brakes.gain=300 in*lbf/psi' --set 'units.tractor.axles.steer.brakes.gain=300 in*lbf/psi' >"$T/s2-121w.json"
jstr "fmvss121 weak tractor fails" "$T/s2-121w.json" tests.0.pass false
bc check vehicles/truck-6x4.yaml --standard fmvss121 -f json >"$T/r121.json"
jstr "fmvss121 not for a rigid truck" "$T/r121.json" applicable false
bc check $S2 --standard ece-r13h -f json >"$T/s2-r13.json"
jstr "R13-H not for a combination" "$T/s2-r13.json" applicable false
grep -q 'Annex 10' "$T/s2-r13.json" && ok || bad "R13 combination reason"
bc check $S2 --standard fmvss135 -f json >"$T/s2-135.json"
jstr "FMVSS 135 not for a combination" "$T/s2-135.json" applicable false
# Monte Carlo: the first lock's kind in probability (SPEC 4.15)
run_json "3-S2 mc" "$T/s2-mc.json" efficiency $S2 --vs-mu --mu-step 0.3 --mu-max 0.6 --monte-carlo 4000 \
	--tolerance units.tractor.axles.drive1.brakes.gain=sigma:10% --tolerance loads.laden.semitrailer.cg_height=sigma:3in \
	--tolerance units.semitrailer.axles.trailer1.brakes.pushout_pressure=sigma:1psi
for k in 0 1; do
	s=$($JGET "$T/s2-mc.json" rows.$k.p_first_lock.steering)
	j=$($JGET "$T/s2-mc.json" rows.$k.p_first_lock.jackknife)
	t=$($JGET "$T/s2-mc.json" rows.$k.p_first_lock.trailer_swing)
	near "$(awk -v a="$s" -v b="$j" -v c="$t" 'BEGIN { print a + b + c }')" 1 1e-9 && ok || bad "p_first_lock sums to 1 row $k: $s $j $t"
done
j0=$($JGET "$T/s2-mc.json" rows.0.p_first_lock.jackknife)
j1=$($JGET "$T/s2-mc.json" rows.1.p_first_lock.jackknife)
awk -v a="$j0" -v b="$j1" 'BEGIN { exit !(a > 0.5 && b < 0.5) }' && ok || bad "jackknife more likely on mu 0.3 than 0.6: $j0 $j1"
expect_usage "tolerance on an unknown unit" "no unit 'dolly'" efficiency $S2 --vs-mu --monte-carlo 10 --tolerance units.dolly.axles.x.brakes.gain=sigma:1%
expect_usage "tolerance on another unit's axle" "belongs to unit 'tractor'" efficiency $S2 --vs-mu --monte-carlo 10 \
	--tolerance units.semitrailer.axles.steer.brakes.gain=sigma:1%
expect_usage "tolerance on a combination's load" "loads.laden.UNIT.cg_height" efficiency $S2 --vs-mu --monte-carlo 10 \
	--tolerance loads.laden.cg_height=sigma:1in
# diagram: the coefficient per axle, grouped by unit
bc diagram $S2 --kind coefficient >"$T/s2.svg" && ok || bad "3-S2 coefficient diagram"
[ "$(grep -c 'data-unit=' "$T/s2.svg")" -eq 4 ] && ok || bad "3-S2 diagram: one group per unit and load"
# a car and centre-axle caravan, by hand at 6 MPa: H 4589.63 N, V 1505.69 N
run_json "caravan" "$T/cv.json" efficiency vehicles/car-caravan.yaml --pressure-step 6MPa --pressure-max 6MPa
jcheck "caravan H" "$T/cv.json" rows.0.couplings.0.horizontal_force 4589.63 0.01
jcheck "caravan V" "$T/cv.json" rows.0.couplings.0.vertical_load 1505.69 0.01
jstr "caravan hitch" "$T/cv.json" rows.0.couplings.0.type hitch
# a full trailer on a drawbar: no vertical load, H = -1033.00 lbf at 40 psi
run_json "drawbar" "$T/db.json" efficiency tests/cli/data/truck-drawbar.yaml --pressure-step 40psi --pressure-max 40psi
jcheck "drawbar H" "$T/db.json" rows.0.couplings.0.horizontal_force -4595.03 0.01
jcheck "drawbar V" "$T/db.json" rows.0.couplings.0.vertical_load 0 0
# a tractor alone in the units form is the same file in the axles form
# (rewritten here, not committed twice): every subcommand's JSON the same
sed -e '/^units:/d' -e '/^  - name: tractor$/d' -e 's/^    axles:/axles:/' -e 's/^      - /  - /' \
	-e 's/^    groups:/groups:/' -e 's/^    tractor: \(.*\)$/    \1/' tests/cli/data/tractor-alone.yaml >"$T/ta-axles.yaml"
while IFS= read -r cmd; do
	# shellcheck disable=SC2086
	bc $cmd tests/cli/data/tractor-alone.yaml -f json 2>&1 | grep -v '"file"' >"$T/ta1.json"
	# shellcheck disable=SC2086
	bc $cmd "$T/ta-axles.yaml" -f json 2>&1 | grep -v '"file"' >"$T/ta2.json"
	cmp -s "$T/ta1.json" "$T/ta2.json" && [ -s "$T/ta1.json" ] && ok || bad "tractor alone, units vs axles form: $cmd"
done <<'CMDS'
show
efficiency
efficiency --vs-mu
ideal --mu 0.5,0.8
stop --speed 60mph --mu 0.6
stop --speed 60mph --pressure 60psi
stop --speed 60mph --mu 0.6 --circuit-failure front
efficiency --load fuelled --vs-mu
CMDS

# ---- SPEC 4.17: rolling resistance f0 + f2 v^2 ----
# The Surrey ENG3170 report's f0 = 0.010, f2 = 6.5e-6 s^2/m^2 on its laden car:
# f = 0.01585 at 30 m/s; stop --force 6kN from 100 km/h by the closed form
# with F0 = 6000 + f0 W and C = f2 W: 101.7323 m, 7.34060 s (SPEC 4.17).
RR='rolling_resistance={f0: 0.010, f2: 6.5e-6 s^2/m^2}'
run_json "f2 stop" "$T/rr.json" stop vehicles/surrey-fwd-car.yaml --speed 100km/h --force 6kN --set "$RR"
jcheck "f2 stop distance" "$T/rr.json" distance 101.7323 5e-5
jcheck "f2 stop time" "$T/rr.json" time 7.34060 5e-6
run_json "f2 retarder" "$T/rr-ret.json" retarder vehicles/surrey-fwd-car.yaml --speed 30m/s --force 500N --set "$RR"
jcheck "f at 30 m/s" "$T/rr-ret.json" rolling_resistance 0.01585 1e-12
run_json "f2 show" "$T/rr-show.json" show vehicles/surrey-fwd-car.yaml --set "$RR"
jcheck "show f2" "$T/rr-show.json" rolling.f2 6.5e-6 1e-18
# the map with f2 = 0 is the number: the same stop to 1e-9
bc stop vehicles/gillespie-car.yaml --speed 60mph --pressure 500psi --set rolling_resistance=0.012 -f json >"$T/rr1.json"
bc stop vehicles/gillespie-car.yaml --speed 60mph --pressure 500psi --set 'rolling_resistance={f0: 0.012, f2: 0}' -f json >"$T/rr2.json"
jcheck "f2 = 0 is f0 alone" "$T/rr2.json" distance "$($JGET "$T/rr1.json" distance)" 1e-9

# ---- SPEC 4.17: the balance bar ----
# The PoliTo FSAE car's brakes (tests/cli/data/polito-bar.yaml, SPEC 4.17's
# data): the torque-ratio factor (4 x 24^2 x 94)/(2 x 24^2 x 83) / (19/16)^2
# = 2.26506 / 1.41016 = 1.6062, so with k = (1 - s)/s x 1.41016 the
# installed front share 2.26506 / (2.26506 + k) is 0.61631, 0.66253, 0.70669
# at s = 0.50, 0.55, 0.60
PB=tests/cli/data/polito-bar.yaml
for sv in "0.50 0.61631" "0.55 0.66253" "0.60 0.70669"; do
	set -- $sv
	run_json "bar $1" "$T/pb.json" show $PB --set hydraulics.balance_bar.front_share=$1
	jcheck "bar $1 installed share" "$T/pb.json" installed_front_share $2 5e-6
done
run_json "bar show" "$T/pb.json" show $PB
jcheck "bar k" "$T/pb.json" hydraulics.balance_bar.rear_pressure_ratio 1.1537642 1e-6   # 0.45/0.55 x (19/16)^2 = 0.818182 x 1.41015625
jcheck "bar ratio" "$T/pb.json" hydraulics.balance_bar.ratio 1.222222 1e-6
jstr "bar in range" "$T/pb.json" hydraulics.balance_bar.beyond_range false
bc show $PB --set hydraulics.balance_bar.front_share=0.75 -f json >"$T/pb3.json" 2>"$T/err"
jstr "bar beyond 2:1" "$T/pb3.json" hydraulics.balance_bar.beyond_range true
grep -q 'beyond 2:1' "$T/err" && ok || bad "bar 2:1 warning: $(cat "$T/err")"
# position: the pivot 22.5 mm from the front clevis of 50 mm gives s = 0.55
run_json "bar position" "$T/pbp.json" show $PB --set 'hydraulics.balance_bar={position: {clevis_spacing: 50 mm, pivot_to_front: 22.5 mm}, front_master_cylinder_diameter: 19 mm, rear_master_cylinder_diameter: 16 mm}'
jcheck "bar position share" "$T/pbp.json" hydraulics.balance_bar.front_share 0.55 1e-12
# the rating caps each line: k > 1 puts the rear's k Pa at it first
run_json "bar rating" "$T/pbr.json" show $PB --set hydraulics.max_pressure=100bar --set hydraulics.balance_bar.front_share=0.5
jcheck "bar rating per line" "$T/pbr.json" pressure_limit 7091412.74 0.01 # 10 MPa / 1.41015625
# the neutral bar: two half-area bores at 0.5 with the compliance split
# between them give the Surrey car's numbers (1e-9)
D=16.829141392239830
BAR="hydraulics={pedal_ratio: 5, balance_bar: {front_share: 0.5, front_master_cylinder_diameter: $D mm, rear_master_cylinder_diameter: $D mm}, booster: {diameter: 11 in, vacuum: 0.4 bar, ratio: 2.96}, compliance: {front: {volume: 5 cm^3, pressure: 100 bar}, rear: {volume: 5 cm^3, pressure: 100 bar}}}"
run_json "neutral bar booster" "$T/nb1.json" booster vehicles/surrey-fwd-car.yaml --set "$BAR"
run_json "no bar booster" "$T/nb2.json" booster vehicles/surrey-fwd-car.yaml --set hydraulics.booster.ratio=2.96
for k in pressure_per_pedal_force saturation_z rows.10.pedal_travel rows.20.pressure; do
	x=$($JGET "$T/nb2.json" $k)
	jcheck "neutral bar $k" "$T/nb1.json" $k "$x" "$(awk -v x="$x" 'BEGIN { print (x < 0 ? -x : x) * 1e-9 }')"
done
run_json "neutral bar stop" "$T/nb3.json" stop vehicles/surrey-fwd-car.yaml --speed 100km/h --pedal-force 200N --set "$BAR"
jcheck "neutral bar stop" "$T/nb3.json" distance 57.038991107557 1e-7
expect_usage "bar and a bore" "a balance bar has two master cylinders" show $PB --set hydraulics.master_cylinder_diameter=20mm
expect_usage "bar and a system compliance" "with a balance bar give each circuit's" show $PB \
	--set 'hydraulics.compliance={volume: 5 cm^3, pressure: 100 bar}'
expect_usage "bar share and position" "exactly one of 'front_share' and 'position'" show $PB \
	--set 'hydraulics.balance_bar.position={clevis_spacing: 50 mm, pivot_to_front: 22.5 mm}'

# booster through the bar: the front line's pressure per pedal force
# B L_p s / A_f, the rear's k times it (SPEC 4.17)
run_json "bar booster" "$T/pbb.json" booster $PB --target-decel 1.2g --pedal-force 200N
pf=$($JGET "$T/pbb.json" pressure_per_pedal_force)
jcheck "bar rear line per pedal force" "$T/pbb.json" pressure_rear_per_pedal_force "$(awk -v p="$pf" 'BEGIN { printf "%.12g", p * 1.15376420454545 }')" 1e-6
jcheck "bar front line per pedal force" "$T/pbb.json" pressure_per_pedal_force \
	"$(awk -v b="$($JGET "$T/pbb.json" boost_ratio)" 'BEGIN { printf "%.12g", b * 3.03 * 0.55 / (3.14159265358979 / 4 * 0.019 * 0.019) }')" 1e-6
jcheck "bar booster share" "$T/pbb.json" balance_bar.front_share 0.55 1e-12
# ---- SPEC 4.17: loads and lock limits at a speed ----
# The PoliTo FSAE car (vehicles/polito-fsae.yaml, luisdamed/Braking_systems
# ideal_braking.m) with g0: the ideal share at 40 km/h is 0.630807 on mu 1.0
# and 0.695069 on mu 1.4 (the script, with g = 9.81: 0.6308, 0.6951); at
# 110 km/h on mu 1.4, 2.52446 g, N_f 3078.70 N, N_r 1350.97 N [2.524 g, 3079.3,
# 1351.3 N], share 0.695018. The script's deceleration subtracts the drag
# (Fx1 + Fx2 - F_drag); SPEC 4.17's balance m a = X + F_D adds it, so its
# printed 2.524 g is the same number only because both round alike.
PF=vehicles/polito-fsae.yaml
run_json "bias 40 mu 1" "$T/b1.json" bias $PF --mu 1.0 --speed 40km/h
jcheck "bias 40 mu 1 share" "$T/b1.json" rows.0.ideal_front_share 0.630807 5e-7
run_json "bias 40 mu 1.4" "$T/b2.json" bias $PF --mu 1.4 --speed 40km/h
jcheck "bias 40 mu 1.4 share" "$T/b2.json" rows.0.ideal_front_share 0.695069 5e-7
run_json "bias 110" "$T/b3.json" bias $PF --mu 1.4 --speed 110km/h --match-speed 110km/h --match-mu 1.4
jcheck "bias 110 decel" "$T/b3.json" rows.0.deceleration 24.7565 5e-5        # 2.52446 g
jcheck "bias 110 N_f" "$T/b3.json" rows.0.axles.0.load 3078.70 0.005
jcheck "bias 110 N_r" "$T/b3.json" rows.0.axles.1.load 1350.97 0.005
jcheck "bias 110 share" "$T/b3.json" rows.0.ideal_front_share 0.695018 5e-7
jcheck "bias 110 friction" "$T/b3.json" rows.0.axles.1.friction 1.4 1e-12
# the bar setting that meets that point, and the file's 0.55 there (rear first)
jcheck "bias 110 match" "$T/b3.json" match.bar_front_share 0.586565 5e-7
jcheck "bias 110 row bar" "$T/b3.json" rows.0.bar_front_share 0.586565 5e-7
jstr "bias 110 match in range" "$T/b3.json" match.beyond_range false
jcheck "bias 110 efficiency at 0.55" "$T/b3.json" rows.0.efficiency 0.94223 5e-6
jstr "bias 110 rear first" "$T/b3.json" rows.0.limiting_axle rear
jcheck "bias 110 downforce" "$T/b3.json" rows.0.downforce 1732.8395 1e-3   # 0.58 x 3.2 x (110/3.6)^2
jcheck "bias 110 drag" "$T/b3.json" rows.0.drag 606.4938 1e-3              # 0.58 x 1.12 x (110/3.6)^2
# drag at 0.6 m: 0.663146 [0.6632]
run_json "bias drag height" "$T/b4.json" bias $PF --mu 1.4 --speed 110km/h --set aero.drag_height=0.6m
jcheck "bias drag height share" "$T/b4.json" rows.0.ideal_front_share 0.663146 5e-7
# the same point from ideal --speed: the lockup lines meet there
run_json "ideal speed" "$T/is.json" ideal $PF --speed 110km/h --mu 1.4
jcheck "ideal speed meet Ff" "$T/is.json" lockup.0.meet_front_force "$(awk 'BEGIN { printf "%.9g", 1.4 * 3078.6984535519 }')" 1e-4
jcheck "ideal speed downforce front" "$T/is.json" aero.axles.0.downforce 814.43457 1e-4
# the installed lock on mu 1.4 at 110 km/h: X at the rear's lock / X at the ideal point
run_json "efficiency speed vs mu" "$T/es.json" efficiency $PF --vs-mu --speed 110km/h --mu-max 1.4 --mu-step 0.7
jcheck "efficiency speed mu 1.4" "$T/es.json" rows.1.efficiency 0.94223 5e-6
jcheck "efficiency speed decel max" "$T/es.json" rows.1.deceleration_max \
	"$(awk -v z="$($JGET "$T/es.json" rows.1.z_max)" 'BEGIN { printf "%.12g", (z * 275 * 9.80665 + 606.49382716) / 275 }')" 1e-6
jcheck "efficiency speed = bias" "$T/es.json" rows.1.z_max "$($JGET "$T/b3.json" rows.0.z_max)" 1e-12
# against pressure, eta = u / max f_j never above 1 with downforce
run_json "efficiency speed vs p" "$T/ep.json" efficiency $PF --speed 110km/h --pressure-step 250kPa --pressure-max 5MPa
n=0; badeta=0
while :; do
	e=$($JGET "$T/ep.json" rows.$n.efficiency 2>/dev/null) || break
	[ -z "$e" ] && break
	u=$($JGET "$T/ep.json" rows.$n.utilisation)
	z=$($JGET "$T/ep.json" rows.$n.z)
	awk -v e="$e" -v u="$u" -v z="$z" 'BEGIN { exit !(e <= 1 + 1e-12 && u < z) }' || badeta=1
	n=$((n + 1))
done
[ $n -ge 10 ] && [ $badeta -eq 0 ] && ok || bad "efficiency at speed: $n rows, eta <= 1 and u < z: $badeta"
# the invariant: beta = b/L with the drag through the CG gives the ideal
# share b/L + mu f_v h/L at every speed, as if there were no aero
INV="aero={drag_factor: 0.6496 kg/m, downforce_factor: 1.856 kg/m, balance: 0.4701639344262295}"
for sv in "0 1.0" "60 0.8" "150 1.4" "200 1.7"; do
	set -- $sv
	run_json "invariant $1 $2" "$T/inv.json" bias $PF --speed ${1}km/h --mu $2 --set "$INV"
	jcheck "invariant $1 $2" "$T/inv.json" rows.0.ideal_front_share "$(awk -v m=$2 'BEGIN { printf "%.15g", 0.4701639344262295 + m * 0.245 / 1.525 }')" 1e-12
done
run_json "invariant friction" "$T/inv.json" bias $PF --speed 100km/h --mu 1.5 --set "$INV" \
	--set 'friction={speed: {table: [[0 km/h, 1], [200 km/h, 0.88]]}}'
jcheck "invariant friction" "$T/inv.json" rows.0.ideal_front_share "$(awk 'BEGIN { printf "%.15g", 0.4701639344262295 + 1.5 * 0.94 * 0.245 / 1.525 }')" 1e-12
jcheck "friction factor at 100 km/h" "$T/inv.json" rows.0.axles.0.friction 1.41 1e-12   # 1.5 x 0.94
# the forms of one downforce agree: {force, speed}, the factor, a centre of pressure
run_json "downforce factor" "$T/df1.json" bias $PF --speed 110km/h --mu 1.2 --set 'aero={downforce_factor: 1.856 kg/m, balance: 0.47}'
run_json "downforce force" "$T/df2.json" bias $PF --speed 110km/h --mu 1.2 \
	--set 'aero={downforce: {force: 1732.83950617284 N, speed: 110 km/h}, balance: 0.47}'
run_json "downforce cop front" "$T/df3.json" bias $PF --speed 110km/h --mu 1.2 \
	--set 'aero={downforce_factor: 1.856 kg/m, centre_of_pressure: {from: front, distance: 0.80825 m}}'
run_json "downforce cop rear" "$T/df4.json" bias $PF --speed 110km/h --mu 1.2 \
	--set 'aero={downforce_factor: 1.856 kg/m, centre_of_pressure: {from: rear, distance: 0.71675 m}}'
x=$($JGET "$T/df1.json" rows.0.ideal_front_share)
for f in df2 df3 df4; do jcheck "downforce forms $f" "$T/$f.json" rows.0.ideal_front_share "$x" 1e-12; done
# zero downforce and a drag height at the CG height are neutral (1e-9)
for sp in 0 80; do
	run_json "no aero $sp" "$T/na1.json" efficiency $PF --vs-mu --speed ${sp}km/h --set 'aero={drag_factor: 0.6496 kg/m}'
	run_json "neutral aero $sp" "$T/na2.json" efficiency $PF --vs-mu --speed ${sp}km/h \
		--set 'aero={drag_factor: 0.6496 kg/m, downforce_factor: 0 kg/m, balance: 0.3, drag_height: 0.245 m}'
	for k in rows.4.efficiency rows.9.z_max rows.9.lock_pressure_rear; do
		x=$($JGET "$T/na1.json" $k)
		jcheck "neutral aero $sp $k" "$T/na2.json" $k "$x" "$(awk -v x="$x" 'BEGIN { print (x < 0 ? -x : x) * 1e-9 }')"
	done
done
# --speed 0 is the analysis at rest: the same rows as without --speed
bc efficiency $PF --vs-mu -f csv | sed -n '/^mu,/,$p' >"$T/s0a.csv"
bc efficiency $PF --vs-mu --speed 0km/h -f csv | sed -n '/^mu,/,$p' | cut -d, -f1-5,7- >"$T/s0b.csv"
cmp -s "$T/s0a.csv" "$T/s0b.csv" && ok || bad "efficiency --speed 0 differs from the analysis at rest"
expect_usage "speed combination" "not modelled" ideal vehicles/tractor-semitrailer-3s2.yaml --speed 80km/h \
	--set 'aero={drag_factor: 3 kg/m, drag_height: 2 m}'
expect_usage "bias combination" "bias" bias vehicles/tractor-semitrailer-3s2.yaml
expect_usage "match without bar" "balance_bar" bias vehicles/gillespie-car.yaml --match-speed 50km/h --match-mu 1
expect_usage "match half" "go together" bias $PF --match-speed 50km/h
expect_usage "speed and sweep" "not both" bias $PF --speed 50km/h --speed-max 100km/h
expect_usage "speed risk" "lockup-risk" efficiency vehicles/gillespie-car.yaml --lockup-risk --monte-carlo 10 --road-mu 0.5 --speed 10km/h
expect_usage "lift off at speed" "no load" bias $PF --speed 200km/h --set 'aero={downforce_factor: -2 kg/m, balance: 0}'
# the default sweep: 0 to 200 km/h by 10, mu 1
run_json "bias default" "$T/bd.json" bias $PF
jcheck "bias default last speed" "$T/bd.json" rows.20.speed 55.5555555556 1e-9
$JGET "$T/bd.json" rows.21.speed >/dev/null 2>&1 && bad "bias default: more than 21 rows" || ok
# ---- SPEC 4.17: stop at a speed ----
# Gillespie example 2 with the new keys at their neutral values: 214.86 ft,
# 4.912 s (214.7 ft, 4.908 s with 32.2 ft/s^2), the closed form to 1e-9
NEU='aero={drag_factor: 0.00935 lbf*s^2/ft^2, downforce_factor: 0 kg/m, balance: 0.5}'
bc stop vehicles/gillespie-light-truck.yaml --speed 60mph --force 2000lbf -f json >"$T/g2a.json"
run_json "ex2 neutral keys" "$T/g2b.json" stop vehicles/gillespie-light-truck.yaml --speed 60mph --force 2000lbf \
	--set "$NEU" --set 'rolling_resistance={f0: 0.0, f2: 0}' --set 'friction={speed: {table: [[0 mph, 1]]}}'
jcheck "ex2 neutral 214.86 ft" "$T/g2b.json" distance 65.4898 0.0001
jcheck "ex2 neutral time" "$T/g2b.json" time 4.912 0.0005
for k in distance time brake_energy; do
	x=$($JGET "$T/g2a.json" $k)
	jcheck "ex2 neutral $k" "$T/g2b.json" $k "$x" "$(awk -v x="$x" 'BEGIN { print x * 1e-9 }')"
done
jstr "ex2 neutral closed form" "$T/g2b.json" integration "closed form"
# --mu following the lock limit: with a constant friction table and no
# downforce the quadrature is the closed form (1e-10)
PFD='aero={drag_factor: 0.6496 kg/m}'
bc stop $PF --speed 110km/h --mu 1.4 --set "$PFD" -f json >"$T/sq1.json"
run_json "stop quadrature" "$T/sq2.json" stop $PF --speed 110km/h --mu 1.4 --set "$PFD" \
	--set 'friction={speed: {table: [[0 km/h, 1]]}}' --rise-time 0.2s
bc stop $PF --speed 110km/h --mu 1.4 --set "$PFD" --rise-time 0.2s -f json >"$T/sq1.json"
jstr "stop quadrature used" "$T/sq2.json" integration "quadrature in speed"
for k in distance time braking_distance; do
	x=$($JGET "$T/sq1.json" $k)
	jcheck "quadrature = closed form $k" "$T/sq2.json" $k "$x" "$(awk -v x="$x" 'BEGIN { print x * 1e-10 }')"
done
# the energy balance: brake + rolling + drag = kinetic + potential (1e-9)
ebal() { # NAME FILE
	awk -v b="$($JGET "$2" brake_energy)" -v r="$($JGET "$2" rolling_energy)" -v d="$($JGET "$2" drag_energy)" \
		-v k="$($JGET "$2" kinetic_energy)" -v p="$($JGET "$2" potential_energy)" \
		'BEGIN { e = (b + r + d) - (k + p); if (e < 0) e = -e; exit !(e <= 1e-9 * k) }' && ok || bad "$1: energy balance"
}
run_json "stop downforce mu" "$T/sd1.json" stop $PF --speed 110km/h --mu 1.4
ebal "stop downforce mu" "$T/sd1.json"
run_json "stop downforce rolling grade" "$T/sd2.json" stop $PF --speed 110km/h --mu 1.2 --grade -8% \
	--set 'rolling_resistance={f0: 0.015, f2: 6.5e-6 s^2/m^2}' --rise-time 0.3s --clearance-time 0.1s
ebal "stop downforce rolling grade" "$T/sd2.json"
run_json "stop downforce force" "$T/sd3.json" stop $PF --speed 110km/h --force 4kN \
	--set 'rolling_resistance={f0: 0.015, f2: 6.5e-6 s^2/m^2}'
ebal "stop downforce force" "$T/sd3.json"
jstr "stop f2 K quadrature" "$T/sd3.json" integration "quadrature in speed"
# the lock limit rises with the downforce: at 110 km/h more than at the end
awk -v a="$($JGET "$T/sd1.json" brake_force)" -v b="$($JGET "$T/sd1.json" brake_force_final)" 'BEGIN { exit !(a > 1.5 * b) }' &&
	ok || bad "stop --mu: the downforce's brake force at speed"
# at v0 the brake force is bias's X at the first lock (uncapped here)
jcheck "stop --mu = bias at v0" "$T/sd1.json" brake_force \
	"$(awk -v z="$($JGET "$T/b3.json" rows.0.z_max)" 'BEGIN { printf "%.12g", z * 275 * 9.80665 }')" 1e-6
# stopping distance non-increasing in the downforce
prev=1e9
for k in 0 0.5 1 2 4; do
	bc stop $PF --speed 120km/h --mu 1.3 --set "aero={drag_factor: 0.6496 kg/m, downforce_factor: $k kg/m, balance: 0.45}" -f json >"$T/sdk.json"
	d=$($JGET "$T/sdk.json" distance)
	awk -v d="$d" -v p="$prev" 'BEGIN { exit !(d <= p * (1 + 1e-12)) }' && ok || bad "stop distance rises with downforce $k: $d > $prev"
	prev=$d
done
# the pressure cap: a 30 bar rating caps the lock limit at speed
run_json "stop capped at speed" "$T/sd4.json" stop $PF --speed 110km/h --mu 1.4 --set hydraulics.max_pressure=30bar
jstr "stop capped limiting" "$T/sd4.json" limiting_axle null
jstr "stop capped, then the rear" "$T/sd4.json" limiting_axle_final rear
ebal "stop capped at speed" "$T/sd4.json"
expect_usage "stop impossible at speed" "the vehicle cannot stop" stop $PF --speed 60km/h --force 100N --grade -30% \
	--set 'aero={downforce_factor: 1 kg/m, balance: 0.5}'
# ---- SPEC 4.17: size --balance-bar ----
# MIT FSAE (aaroexxt/FSAE-Brake-Optimization, sampleOutput.png), its ideal
# front share 0.708146 (from its tyre fit's load sensitivity; SPEC 4.17's g0
# figure) at 14.8190 m/s^2: bores 0.625/1.000 in give the bar's rear share
# 0.513399 [0.513] and the pedal ratio 3.27341 [3.274] at 1000 N, the lines
# at 8.04740 / 3.31663 MPa [1167.407 / 481.226 psi]. By hand: p_f = T/(2 mu A
# r) with T = 3567.967 x 0.2032 / 2 = 362.505 N*m, A = pi/4 (1.25 in)^2,
# r = 3.5 in; k = (1470.493/3567.967) = 0.412138; s = A_f/(A_f + k A_r) =
# 0.390625/(0.390625 + 0.412138) = 0.486601; L_p = p_f A_f / (s 1000 N).
MIT=tests/cli/data/mit-fsae.yaml
run_json "size bar MIT" "$T/sbm.json" size $MIT --balance-bar --front-share 0.708146 --target-decel 14.8190m/s^2 \
	--pedal-force 1000N --standard-sizes 0.8125in,0.9375in,0.75in,0.625in,0.7in,0.875in,1in
jcheck "MIT bar rear share" "$T/sbm.json" bar_front_share 0.486601 1e-6
jcheck "MIT pedal ratio" "$T/sbm.json" pedal_ratio 3.27341 5e-6
jcheck "MIT front line" "$T/sbm.json" pressure_front 8047400 10
jcheck "MIT rear line" "$T/sbm.json" pressure_rear 3316630 10
jcheck "MIT k" "$T/sbm.json" rear_pressure_ratio 0.412138 1e-6
jcheck "MIT rear bore at 0.5" "$T/sbm.json" rear_master_cylinder_diameter 0.0247282 1e-7  # 0.625 in / sqrt(k)
jcheck "MIT standard bore" "$T/sbm.json" standard_master_cylinder_diameter 0.0254 1e-12
jcheck "MIT standard setting" "$T/sbm.json" standard_bar_front_share 0.486601 1e-6
# the bar setting at the installed share is the file's own (round trip)
x=$($JGET "$T/pb.json" installed_front_share)
run_json "size bar round trip" "$T/sbr.json" size $PB --balance-bar --front-share "$x"
jcheck "size bar round trip" "$T/sbr.json" bar_front_share 0.55 1e-9
# at --bar-share 0.55 the rear bore that gives the file's share is the file's 16 mm
run_json "size bar bore" "$T/sbb.json" size $PB --balance-bar --front-share "$x" --bar-share 0.55
jcheck "size bar bore" "$T/sbb.json" rear_master_cylinder_diameter 0.016 1e-9
# PoliTo: the ideal point at 110 km/h on mu 1.4 (24.7565 m/s^2) needs 0.586565,
# as bias --match-* says
run_json "size bar ideal at speed" "$T/sbi.json" size $PF --balance-bar --ideal-at 24.756459m/s^2 --speed 110km/h
jcheck "size bar ideal at speed" "$T/sbi.json" bar_front_share 0.586565 1e-6
expect_usage "size bar needs a bar" "balance_bar" size vehicles/gillespie-car.yaml --balance-bar --front-share 0.6
expect_usage "size bar options" "go with --balance-bar" size $PB --front-share 0.6 --bar-share 0.5
expect_usage "size bar pedal pair" "go together" size $PB --balance-bar --front-share 0.6 --pedal-force 300N
# ---- SPEC 4.17: the Monte Carlo at a speed, the new tolerance paths ----
# a zero spread on each new path gives the nominal back exactly; a spread on
# the bar moves the rear-first probability across 0 and 1 around the point
ONE='aero={drag_factor: 0.6496 kg/m, downforce_factor: 1.856 kg/m, balance: 0.47, drag_height: 0.3 m}'
for tp in hydraulics.balance_bar.front_share hydraulics.balance_bar.rear_master_cylinder_diameter aero.balance \
	aero.downforce_factor aero.drag_height; do
	run_json "mc speed $tp" "$T/mcs.json" efficiency $PF --vs-mu --speed 110km/h --mu-max 1.4 --mu-step 0.7 \
		--set "$ONE" --monte-carlo 200 --tolerance "$tp=sigma:0"
	jcheck "mc speed $tp nominal" "$T/mcs.json" rows.1.efficiency_mean "$($JGET "$T/mcs.json" rows.1.efficiency)" 1e-12
done
run_json "mc speed bar" "$T/mcb.json" efficiency $PF --vs-mu --speed 110km/h --mu-max 1.4 --mu-step 0.7 \
	--monte-carlo 4000 --tolerance hydraulics.balance_bar.front_share=sigma:0.03
awk -v p="$($JGET "$T/mcb.json" rows.1.p_rear_first)" 'BEGIN { exit !(p > 0.5 && p < 1) }' && ok ||
	bad "mc speed bar: P(rear first) at 110 km/h, mu 1.4"
expect_usage "mc pair downforce" "takes no tolerance" efficiency $PF --vs-mu --monte-carlo 10 \
	--tolerance aero.downforce_coefficient=sigma:0.1
expect_usage "mc balance absent" "no such key" efficiency $PF --vs-mu --monte-carlo 10 --tolerance aero.balance=sigma:0.05
# ---- SPEC 4.17: simulate with downforce, drag height and friction against speed ----
# at t = 0 the axle loads carry the downforce: 1268.0 + 814.43 and 1428.9 + 918.40 N
run_json "sim downforce" "$T/sdf.json" simulate $PF --speed 110km/h --pressure step:1MPa@0 --t-end 0.01
jcheck "sim downforce front load" "$T/sdf.json" rows.0.load_front 2082.386 0.01
jcheck "sim downforce rear load" "$T/sdf.json" rows.0.load_rear 2347.282 0.01
# zero downforce with the drag through the CG is the run without them (1e-9)
run_json "sim no downforce" "$T/sn1.json" simulate $PF --speed 110km/h --pressure step:3MPa@0 --set "$PFD"
run_json "sim neutral downforce" "$T/sn2.json" simulate $PF --speed 110km/h --pressure step:3MPa@0 \
	--set 'aero={drag_factor: 0.6496 kg/m, downforce_factor: 0 kg/m, balance: 0.4, drag_height: 0.245 m}' \
	--set 'friction={speed: {table: [[0 km/h, 1]]}}'
x=$($JGET "$T/sn1.json" summary.distance)
jcheck "sim neutral downforce" "$T/sn2.json" summary.distance "$x" "$(awk -v x="$x" 'BEGIN { print x * 1e-9 }')"
# the downforce holds the locked tyres harder: a shorter stop
run_json "sim downforce lock" "$T/sdf2.json" simulate $PF --speed 110km/h --pressure step:3MPa@0
awk -v a="$($JGET "$T/sn1.json" summary.distance)" -v b="$($JGET "$T/sdf2.json" summary.distance)" 'BEGIN { exit !(b < a) }' &&
	ok || bad "simulate: downforce does not shorten the locked stop"
# friction falling with speed lengthens it; the drag above the CG moves load rearwards
run_json "sim friction speed" "$T/sfs.json" simulate $PF --speed 110km/h --pressure step:3MPa@0 \
	--set 'friction={speed: {table: [[0 km/h, 1], [200 km/h, 0.8]]}}'
awk -v a="$($JGET "$T/sdf2.json" summary.distance)" -v b="$($JGET "$T/sfs.json" summary.distance)" 'BEGIN { exit !(b > a) }' &&
	ok || bad "simulate: friction falling with speed does not lengthen the stop"
run_json "sim drag height" "$T/sdh.json" simulate $PF --speed 110km/h --pressure step:1MPa@0 --t-end 0.01 \
	--set aero.drag_height=0.6m
jcheck "sim drag height front" "$T/sdh.json" rows.0.load_front "$(awk 'BEGIN { printf "%.9g", 2082.386183475 - 606.4938271605 * (0.6 - 0.245) / 1.525 }')" 0.01
# ---- SPEC 4.17: the driveline and --gear ----
# T_w = T_e i_N i_f / eta = 20 x 1.6 x 3.5 / 0.9 = 124.444 N*m on the rear,
# F_E = T_w / r = 124.444 / 0.235 = 529.551 N at the tyres
DL='driveline={driven: rear, engine_braking: 20 N*m, gear_ratios: [2.6, 2.0, 1.6], final_drive: 3.5, efficiency: 0.9, declutch_speed: 15 km/h}'
DL0='driveline={driven: rear, engine_braking: 20 N*m, gear_ratios: [2.6, 2.0, 1.6], final_drive: 3.5, efficiency: 0.9}'
run_json "driveline show" "$T/dls.json" show $PF --set "$DL"
jcheck "driveline wheel torque" "$T/dls.json" driveline.wheel_torque.2 124.44444 1e-4
jstr "driveline driven" "$T/dls.json" driveline.driven.0 rear
# engaged to rest: the closed form with F0 = F_b + F_E, the same as --force F_b + F_E
run_json "gear closed form" "$T/dg1.json" stop $PF --speed 100km/h --force 3kN --gear 3 --set "$DL0" --no-aero
run_json "gear as force" "$T/dg2.json" stop $PF --speed 100km/h --force 3529.5508274231679N --no-aero
jcheck "gear = force" "$T/dg1.json" distance "$($JGET "$T/dg2.json" distance)" 1e-9
jcheck "gear driveline force" "$T/dg1.json" driveline_force 529.55083 1e-4
jstr "gear closed form used" "$T/dg1.json" integration "closed form"
ebal2() { # NAME FILE: brake + rolling + drag + driveline = kinetic + potential (1e-9)
	awk -v b="$($JGET "$2" brake_energy)" -v r="$($JGET "$2" rolling_energy)" -v d="$($JGET "$2" drag_energy)" \
		-v g="$($JGET "$2" driveline_energy)" -v k="$($JGET "$2" kinetic_energy)" -v p="$($JGET "$2" potential_energy)" \
		'BEGIN { e = (b + r + d + g) - (k + p); if (e < 0) e = -e; exit !(e <= 1e-9 * k) }' && ok || bad "$1: energy balance"
}
ebal2 "gear closed form" "$T/dg1.json"
# the clutch opens at 15 km/h: the quadrature, split there
run_json "gear declutch" "$T/dg3.json" stop $PF --speed 100km/h --force 3kN --gear 3 --set "$DL"
jstr "gear declutch quadrature" "$T/dg3.json" integration "quadrature in speed"
ebal2 "gear declutch" "$T/dg3.json"
awk -v a="$($JGET "$T/dg3.json" driveline_energy)" 'BEGIN { exit !(a > 0) }' && ok || bad "gear: no driveline energy"
# on a surface the driven axle's brakes get its limit less F_E
run_json "gear mu" "$T/dg4.json" stop $PF --speed 110km/h --mu 1.4 --gear 3 --set "$DL"
ebal2 "gear mu" "$T/dg4.json"
jcheck "gear mu rear driveline" "$T/dg4.json" axles.1.driveline_force 529.55083 1e-4
jcheck "gear mu front driveline" "$T/dg4.json" axles.0.driveline_force 0 0
awk -v a="$($JGET "$T/dg4.json" brake_force)" -v b="$($JGET "$T/sd1.json" brake_force)" 'BEGIN { exit !(a < b) }' && ok ||
	bad "gear mu: the brakes' force is not below the no-gear one"
# bias with the gear: the driveline's force per axle, the brakes' force the rest
run_json "bias gear" "$T/bg.json" bias $PF --mu 1.4 --speed 100km/h --gear 3 --set "$DL"
jcheck "bias gear driveline" "$T/bg.json" rows.0.axles.1.driveline_force 529.55083 1e-4
jcheck "bias gear tyre = brake + driveline" "$T/bg.json" rows.0.axles.1.force \
	"$(awk -v n="$($JGET "$T/bg.json" rows.0.axles.1.load)" 'BEGIN { printf "%.12g", 1.4 * n - 529.5508274231679 }')" 1e-6
jcheck "bias gear number" "$T/bg.json" gear 3 0
# efficiency --vs-mu --gear: the tyre force at the lock includes the driveline's
run_json "efficiency gear" "$T/eg.json" efficiency $PF --vs-mu --speed 80km/h --gear 3 --mu-max 1.4 --mu-step 0.7 --set "$DL"
expect_usage "gear locks on the engine" "lock on the engine" efficiency $PF --vs-mu --speed 80km/h --gear 1 --set "$DL"
expect_usage "gear without driveline" "driveline" stop $PF --speed 50km/h --mu 1 --gear 2
expect_usage "gear out of range" "gears 1 to 3" stop $PF --speed 50km/h --mu 1 --gear 4 --set "$DL"
expect_usage "gear not whole" "a gear number" stop $PF --speed 50km/h --mu 1 --gear 1.5 --set "$DL"
expect_usage "gear vs pressure" "goes with --vs-mu" efficiency $PF --gear 2 --set "$DL"
# simulate: the driven wheels carry T_w tanh(w / w_eps); the energies balance
run_json "simulate gear" "$T/sg.json" simulate $PF --speed 100km/h --pressure step:2MPa@0 --gear 3 --set "$DL"
awk -v k="$($JGET "$T/sg.json" summary.energy_kinetic_lost)" -v b="$($JGET "$T/sg.json" summary.energy_brake)" \
	-v s="$($JGET "$T/sg.json" summary.energy_slip)" -v a="$($JGET "$T/sg.json" summary.energy_aero)" \
	-v r="$($JGET "$T/sg.json" summary.energy_rolling)" -v g="$($JGET "$T/sg.json" summary.energy_grade)" \
	-v e="$($JGET "$T/sg.json" summary.energy_driveline)" \
	'BEGIN { d = k - (b + s + a + r + g + e); if (d < 0) d = -d; exit !(e > 0 && d <= 1e-6 * k) }' && ok ||
	bad "simulate --gear: energy balance"
# ---- SPEC 4.17: friction falling with load ----
# MIT FSAE's tyre fit as the load sensitivity (tests/cli/data/mit-fsae.yaml):
# the ideal point on mu 1.5301115, both axles at their limits, loads
# 2506.874 / 827.387 N, forces 3567.967 / 1470.493 N, 14.8190 m/s^2, front
# share 0.708146 [2507.655/827.745, 3568.666/1471.066 N, 14.823 with 9.81];
# by hand: N_f = 1667.13 + X/6, X = F(N_f) + F(N_r) with F(N) = 1.9516687 N -
# 2.10778635e-4 N^2 per axle, a quadratic in X (a bisection in awk agrees)
run_json "sens ideal" "$T/si.json" bias $MIT --mu 1.5301115 --speed 0km/h
jcheck "sens ideal N_f" "$T/si.json" rows.0.axles.0.load 2506.874 0.002
jcheck "sens ideal N_r" "$T/si.json" rows.0.axles.1.load 827.387 0.002
jcheck "sens ideal F_f" "$T/si.json" rows.0.axles.0.force 3567.967 0.002
jcheck "sens ideal F_r" "$T/si.json" rows.0.axles.1.force 1470.493 0.002
jcheck "sens ideal decel" "$T/si.json" rows.0.deceleration 14.8190 0.0001
jcheck "sens ideal share" "$T/si.json" rows.0.ideal_front_share 0.708146 1e-6
jcheck "sens bar rear share" "$T/si.json" rows.0.bar_front_share 0.486601 1e-6   # rear 0.513399 [0.513]
jstr "sens falling" "$T/si.json" rows.0.falling_load false
# the brake torque per brake at that point, F r / 2 with r = 8 in: 362.505 /
# 149.402 N*m [362.576 / 149.460]
jcheck "sens front torque" "$T/si.json" rows.0.axles.0.force "$(awk 'BEGIN { printf "%.9g", 362.505 * 2 / 0.2032 }')" 0.01
jcheck "sens rear torque" "$T/si.json" rows.0.axles.1.force "$(awk 'BEGIN { printf "%.9g", 149.402 * 2 / 0.2032 }')" 0.01
run_json "sens show" "$T/ss.json" show $MIT
jcheck "sens peak load" "$T/ss.json" friction.peak_load 2314.83 0.01
# the ideal point of ideal --mu is the same point; its lines are curves (null)
run_json "sens lockup" "$T/sl.json" ideal $MIT --mu 1.5301115
jcheck "sens lockup meet" "$T/sl.json" lockup.0.meet_front_force 3567.967 0.002
jstr "sens lockup curves" "$T/sl.json" lockup.0.front_intercept null
# a sensitivity of 0 is constant friction (1e-9)
bc efficiency $MIT --vs-mu --set 'friction={speed: {table: [[0 km/h, 1]]}}' -f json >"$T/s0.json"
run_json "sens zero" "$T/s1.json" efficiency $MIT --vs-mu --set 'friction={load: {reference_load: 1000 N, sensitivity: 0}}'
for k in rows.3.efficiency rows.7.z_max rows.9.lock_pressure_rear rows.5.axles.0.efficiency; do
	x=$($JGET "$T/s0.json" $k)
	jcheck "sens zero $k" "$T/s1.json" $k "$x" "$(awk -v x="$x" 'BEGIN { print (x < 0 ? -x : x) * 1e-9 }')"
done
# every row's efficiency is at most 1: the ideal point is the most the tyres give
run_json "sens efficiency" "$T/se.json" efficiency $MIT --vs-mu --mu-max 2 --mu-step 0.1
n=0; badeta=0
while e=$($JGET "$T/se.json" rows.$n.efficiency 2>/dev/null); do
	awk -v e="$e" 'BEGIN { exit !(e == "null" || e <= 1 + 1e-12) }' || badeta=1
	n=$((n + 1))
done
[ $n -eq 20 ] && [ $badeta -eq 0 ] && ok || bad "sensitivity: efficiency above 1 ($n rows)"
# past the peak load the rows are null with falling_load, one warning, the sweep goes on
FALL='friction={load: {reference_load: 700 N, sensitivity: -0.5}}'
bc efficiency $MIT --vs-mu --mu-max 2 --mu-step 0.1 --set "$FALL" -f json >"$T/sf.json" 2>"$T/err"
[ "$(grep -c 'beyond the peak' "$T/err")" -eq 1 ] && ok || bad "falling load: one warning: $(cat "$T/err")"
jstr "falling first rows" "$T/sf.json" rows.0.falling_load false
jstr "falling last row" "$T/sf.json" rows.19.falling_load true
jstr "falling last row null" "$T/sf.json" rows.19.efficiency null
expect_usage "falling stop" "peak of mu N" stop $MIT --speed 60km/h --mu 2 --set "$FALL"
expect_usage "falling requirement" "beyond the peak of mu N" proportion $MIT --set "$FALL" \
	--set 'requirements=[{name: r1, load: race, mu: 1.8, decel: 1.0 g}]'
bc ideal $MIT --mu 1.8 --set "$FALL" -f json >"$T/sfi.json" 2>"$T/err"
jstr "falling lockup" "$T/sfi.json" lockup.0.falling_load true
jstr "falling lockup null" "$T/sfi.json" lockup.0.meet_front_force null
grep -q 'beyond the peak' "$T/err" && ok || bad "ideal falling: no warning"
# check's stop predictions are stop's at a speed (SPEC 4.17): FMVSS 135's cold
# effectiveness on the PoliTo car with two roles is stop --mu 0.9 with the
# 500 N pedal limit, the lock limit followed at each speed
sed 's/^  race: .*/  gvwr: { mass: 300 kg, front_fraction: 0.47, cg_height: 0.25 m, role: gvwr }\n  light: { mass: 275 kg, front_fraction: 0.4701639344262295, cg_height: 0.245 m, role: lightly_loaded }/' \
	$PF >"$T/pr.yaml"
run_json "check at speed" "$T/cs.json" check "$T/pr.yaml" --standard fmvss135
run_json "stop for check" "$T/cs2.json" stop "$T/pr.yaml" --load gvwr --speed 100km/h --mu 0.9 --pedal-force-limit 500N
jcheck "check = stop at speed" "$T/cs.json" tests.0.value "$($JGET "$T/cs2.json" distance)" 1e-9
# ---- SPEC 4.17: review regressions ----
# a {front, rear} downforce whose parts cancel still moves the loads
run_json "cancelling downforce" "$T/cd.json" bias $PF --speed 100km/h \
	--set 'aero={drag_factor: 0.6496 kg/m, downforce_coefficient: {front: 1.5, rear: -1.5}, frontal_area: 1 m^2}'
awk -v s="$($JGET "$T/cd.json" rows.0.ideal_front_share)" 'BEGIN { exit !(s > 0.8) }' && ok || bad "cancelling downforce ignored"
# a sensitivity of 0 is constant friction, past the ideal point's lift-off too
for mu in 3.5 4; do
	bc efficiency $MIT --vs-mu --mu-max $mu --mu-step $mu --set 'friction={speed: {table: [[0 km/h, 1]]}}' -f json >"$T/z0.json"
	run_json "sens 0 mu $mu" "$T/z1.json" efficiency $MIT --vs-mu --mu-max $mu --mu-step $mu \
		--set 'friction={load: {reference_load: 1000 N, sensitivity: 0}}'
	jcheck "sens 0 z_max mu $mu" "$T/z1.json" rows.0.z_max "$($JGET "$T/z0.json" rows.0.z_max)" 1e-9
done
# a single result needs only its first lock below the peak: the front locks
# first below it, the ideal point lies past it (the rows are null, stop is not)
run_json "first lock below the peak" "$T/fl.json" stop $MIT --set loads.race.mass=700kg --mu 1.5 --speed 50km/h
jcheck "first lock below the peak" "$T/fl.json" distance 10.977438 1e-5
bc efficiency $MIT --set loads.race.mass=700kg --vs-mu --mu-max 1.5 --mu-step 1.5 -f json >"$T/fl2.json" 2>/dev/null
jstr "its row is null" "$T/fl2.json" rows.0.falling_load true
# an air density beside drag_factor is not read (as before SPEC 4.17)
sed 's/^aero: .*/aero: { drag_factor: 0.00935 lbf*s^2\/ft^2, air_density: 0 kg\/m^3 }/' vehicles/gillespie-light-truck.yaml >"$T/glt.yaml"
run_json "air density unread" "$T/glt.json" show "$T/glt.yaml"
# a lock the surface cannot hold during the response phase is an error, not nulls
expect_usage "driveline locks mid-stop" "lock on the engine" stop $PF --speed 40km/h --mu 1 --gear 1 --rise-time 3s \
	--set 'friction={speed: {slope: -0.01 s/m}}' --set 'driveline={driven: rear, engine_braking: 282 N*m, gear_ratios: [1]}'
# --no-aero: the brake force at v0 is the axles' own, without downforce
run_json "no-aero at v0" "$T/na.json" stop $PF --mu 1.4 --speed 110km/h --no-aero \
	--set 'friction={speed: {table: [[0 km/h, 1], [200 km/h, 0.88]]}}'
jcheck "no-aero at v0" "$T/na.json" brake_force "$(awk -v a="$($JGET "$T/na.json" axles.0.force)" -v b="$($JGET "$T/na.json" axles.1.force)" 'BEGIN { printf "%.12g", a + b }')" 1e-6
# ---- SPEC 4.16: brake temperatures and fade ----
TPC=tests/cli/data/thermal-pcbrake.yaml
TRP=tests/cli/data/thermal-repeat.yaml
TDH=tests/cli/data/thermal-downhill.yaml
SU=vehicles/surrey-fwd-car.yaml
# PC-BRAKE TEMPERATURE 2013 single stop (Limpert & Gamero) with g0, 0.8 g:
# t_s 4.5565 s, gamma 0.864843, q0 2.93867e6 W/m^2, peak 548.23 K (527.14 F)
# at t_s / 2 = 2.2782 s, depth 8.51 mm (the seed prints 527.1 F with the
# exact 4/(3 sqrt(2 pi)), 523.1 F with its 0.527: the exact one is used)
run_json "thermal pcbrake" "$T/tp.json" thermal $TPC --speed 117.28ft/s --decel 0.8g --slip 0.08
jcheck "pcbrake t_s" "$T/tp.json" applications.0.duration 4.5565 5e-5
jcheck "pcbrake gamma" "$T/tp.json" axles.0.heat_partition 0.864843 5e-7
jcheck "pcbrake q0" "$T/tp.json" axles.0.surface.heat_flux_initial 2.93867e6 5
jcheck "pcbrake peak" "$T/tp.json" axles.0.surface.peak_temperature 548.23 0.005
jcheck "pcbrake peak time" "$T/tp.json" axles.0.surface.peak_time 2.2782 0.0005
jcheck "pcbrake depth" "$T/tp.json" axles.0.surface.penetration_depth 0.00851 0.000005
jstr "pcbrake semi-infinite" "$T/tp.json" axles.0.surface.semi_infinite_valid true
jstr "pcbrake rear no surface keys" "$T/tp.json" axles.1.surface null
jcheck "pcbrake ambient 100 degF" "$T/tp.json" ambient_temperature 310.92777777777775 1e-9
bc thermal $TPC --speed 117.28ft/s --decel 0.8g --slip 0.08 -u us -f table >"$T/tp.txt" 2>&1 && grep -q 'T surface' "$T/tp.txt" &&
	grep -q '\[degF\]' "$T/tp.txt" && grep -q '527\.1' "$T/tp.txt" && ok || bad "pcbrake -u us: $(head -3 "$T/tp.txt")"
# repeated stops: T_n - T_amb = dT (1 - e^{-n beta}) / (1 - e^{-beta}), dT 50 K, beta 0.1
run_json "thermal repeated" "$T/tr.json" thermal $TRP --speed 31.6227766016838m/s --decel 10m/s^2 --stops 50 --interval 600 --every 600
for n in 1 2 5 10 15 20 50; do
	want=$(awk -v n=$n 'BEGIN { b = 0.1; printf "%.9g", 50 * (1 - exp(-n * b)) / (1 - exp(-b)) }')
	v=$($JGET "$T/tr.json" applications.$((n - 1)).axles.0.temperature_end)
	awk -v v="$v" -v w="$want" 'BEGIN { r = (v - 293.15 - w) / w; exit !(r < 5e-4 && r > -5e-4) }' && ok ||
		bad "repeated stop $n: $v - 293.15 vs the series $want (0.05 %)"
done
jstr "repeated mode" "$T/tr.json" mode cycle
# the downhill: (P / hA)(1 - e^{-t/tau}), 25.25, 111.30, 217.12, 343.46 K
run_json "thermal downhill" "$T/td.json" thermal $TDH --descent --speed 10m/s --grade -5% --time 1800s --every 60
i=0
for pair in 1:25.25 5:111.30 12:217.12 30:343.46; do
	v=$($JGET "$T/td.json" rows.${pair%%:*}.temperature_front)
	near "$v" "$(awk -v a="${pair#*:}" 'BEGIN { printf "%.6f", a + 293.15 }')" 0.005 && ok || bad "downhill row ${pair%%:*}: $v"
done
jcheck "downhill time constant" "$T/td.json" axles.0.time_constant 920 1e-9
jcheck "downhill brake force" "$T/td.json" brake_force 800.0078 0.001
# the energy balance: brakes + rolling + drag + retarder = kinetic + potential (1e-6)
for args in "$SU --speed 100km/h --decel 0.7g --stops 5 --interval 30 --grade -3%" \
	"vehicles/mining-truck.yaml --descent --speed 25km/h --grade -9% --distance 2km" \
	"vehicles/mining-truck.yaml --speed 40km/h --decel 0.25g --stops 3 --interval 60"; do
	# shellcheck disable=SC2086
	bc thermal $args -f json >"$T/te.json" 2>/dev/null
	awk -v b="$($JGET "$T/te.json" brake_energy)" -v r="$($JGET "$T/te.json" rolling_energy)" \
		-v d="$($JGET "$T/te.json" drag_energy)" -v t="$($JGET "$T/te.json" retarder_energy)" \
		-v k="$($JGET "$T/te.json" kinetic_energy)" -v p="$($JGET "$T/te.json" potential_energy)" \
		'BEGIN { x = b + r + d + t; y = k + p; e = x - y; if (e < 0) e = -e; exit !(y > 0 && e <= 1e-6 * y) }' &&
		ok || bad "energy balance: thermal $args"
	# each brake: heat = stored + convected + radiated
	for j in 0 1; do
		awk -v q="$($JGET "$T/te.json" axles.$j.heat)" -v s="$($JGET "$T/te.json" axles.$j.heat_stored)" \
			-v c="$($JGET "$T/te.json" axles.$j.heat_convected)" -v r="$($JGET "$T/te.json" axles.$j.heat_radiated)" \
			'BEGIN { e = q - s - c - r; if (e < 0) e = -e; exit !(q > 0 && e <= 1e-6 * q) }' && ok ||
			bad "heat balance axle $j: thermal $args"
	done
done
# Type-II: g0 sin(atan 0.06) x 6000 m = 3524.06 J/kg in 720 s = 4.8945 W/kg; 7 %: 4108.74
run_json "type2" "$T/t2.json" thermal vehicles/mining-truck.yaml --preset ece-r13-type2
jcheck "type2 energy" "$T/t2.json" specific_energy 3524.06 0.005
jcheck "type2 power" "$T/t2.json" specific_power 4.8945 0.00005
jstr "type2 unverified" "$T/t2.json" preset.verified false
jstr "type2 retarder holds" "$T/t2.json" retarder_holds true
run_json "type2a" "$T/t2a.json" thermal vehicles/mining-truck.yaml --preset ece-r13-type2a
jcheck "type2a energy" "$T/t2a.json" specific_energy 4108.74 0.005
# Type-I: the category's row, the first application at 3 m/s^2, its pressure held
run_json "type1 M2" "$T/t1.json" thermal $SU --preset ece-r13-type1 --category M2 --max-speed 100km/h --hot-stop 80km/h
jcheck "type1 v1" "$T/t1.json" preset.initial_speed 22.2222222222 1e-9
jcheck "type1 n" "$T/t1.json" preset.applications 15 0
jcheck "type1 interval" "$T/t1.json" preset.interval 55 0
jstr "type1 verified" "$T/t1.json" preset.verified true
jcheck "type1 held" "$T/t1.json" applications.14.pressure "$($JGET "$T/t1.json" applications.0.pressure)" 1e-6
jcheck "type1 first decel" "$T/t1.json" applications.0.mean_deceleration 3 1e-6
jcheck "type1 hot ratio" "$T/t1.json" hot_stop.mfdd_ratio 1 1e-9
run_json "type1 M1" "$T/t1m.json" thermal $SU --preset ece-r13-type1 --category M1 --max-speed 180km/h
jstr "type1 M1 unverified" "$T/t1m.json" preset.verified false
jcheck "type1 M1 row" "$T/t1m.json" preset.interval 45 0
# fade with the pressure held lengthens the later stops; held deceleration does not
FADE='brakes.front.thermal.fade=[[100 degC, 1], [300 degC, 0.85], [500 degC, 0.6]]'
run_json "fade hold" "$T/fh.json" thermal $SU --speed 100km/h --decel 0.6g --stops 10 --interval 30 --hold --set "$FADE"
awk -v a="$($JGET "$T/fh.json" applications.0.duration)" -v b="$($JGET "$T/fh.json" applications.9.duration)" \
	-v r="$($JGET "$T/fh.json" applications.9.performance_ratio)" 'BEGIN { exit !(b > a && r < 1) }' && ok || bad "held pressure: fade does not lengthen"
run_json "fade decel" "$T/fd.json" thermal $SU --speed 100km/h --decel 0.6g --stops 10 --interval 30 --set "$FADE"
jcheck "held decel keeps the stop" "$T/fd.json" applications.9.duration "$($JGET "$T/fd.json" applications.0.duration)" 1e-6
run_json "no-fade" "$T/fn.json" thermal $SU --speed 100km/h --decel 0.6g --stops 10 --interval 30 --hold --set "$FADE" --no-fade
jcheck "no-fade every stop alike" "$T/fn.json" applications.9.duration "$($JGET "$T/fn.json" applications.0.duration)" 1e-6
jstr "no-fade flag" "$T/fn.json" fade_applied false
# temperatures rise with n in a uniform cycle from ambient
awk -v a="$($JGET "$T/fd.json" applications.3.axles.0.temperature_end)" -v b="$($JGET "$T/fd.json" applications.4.axles.0.temperature_end)" \
	'BEGIN { exit !(b > a) }' && ok || bad "temperatures do not rise with n"
# stop's end temperature is thermal --no-fade's
run_json "stop temperatures" "$T/st.json" stop $SU --speed 100km/h --decel 0.8g
run_json "thermal no-fade twin" "$T/stt.json" thermal $SU --speed 100km/h --decel 0.8g --no-fade
jcheck "stop T end = thermal's" "$T/st.json" axles.0.temperature_end "$($JGET "$T/stt.json" axles.0.temperature_end)" 1e-8
jcheck "stop T start" "$T/st.json" axles.1.temperature_start 293.15 1e-9
bc stop vehicles/gillespie-car.yaml --speed 100km/h --decel 0.8g -f json >"$T/sg.json"
grep -q temperature "$T/sg.json" && bad "stop without thermal keys has temperatures" || ok
# simulate: a temperature column per axle, summary.axles temperature_end
run_json "simulate temperatures" "$T/sm.json" simulate $SU --speed 100km/h --pressure step:7MPa@0 --every 0.5
awk -v a="$($JGET "$T/sm.json" rows.0.temperature_front)" -v b="$($JGET "$T/sm.json" summary.axles.0.temperature_end)" \
	'BEGIN { exit !(a > 293.14 && a < 293.16 && b > 330) }' && ok || bad "simulate temperatures"
bc simulate vehicles/gillespie-car.yaml --speed 100km/h --pressure step:7MPa@0 -f csv | head -1 | grep -q temperature &&
	bad "simulate without thermal keys has temperatures" || ok
# show: gamma and its source
run_json "show thermal" "$T/sh.json" show $SU
jstr "show gamma source" "$T/sh.json" axles.0.thermal.heat_partition_source pad
jcheck "show gamma" "$T/sh.json" axles.0.thermal.heat_partition 0.864843 5e-7
jstr "show faces" "$T/sh.json" axles.1.thermal.faces 2
bc show vehicles/gillespie-car.yaml -f json | grep -q '"thermal"' && bad "show without keys has thermal" || ok
# a cycle file
printf 'time,initial_speed,final_speed,decel\n0,27.78,0,6\n60,22.22,5,4\n150,30,10,5\n' >"$T/cy.csv"
run_json "cycle" "$T/cy.json" thermal $SU --cycle "$T/cy.csv"
jcheck "cycle applications" "$T/cy.json" applications.2.start_time 150 1e-9
jcheck "cycle v2" "$T/cy.json" applications.1.final_speed 5 1e-12
printf 'time,v1,v2,decel\n0,27.78,0,6\n' >"$T/cyb.csv"
expect_usage "cycle header" "cyb.csv:1:1: expected the header" thermal $SU --cycle "$T/cyb.csv"
printf 'time,initial_speed,final_speed,decel\n0,27.78,0,6\n0,22,0,4\n' >"$T/cyc.csv"
expect_usage "cycle times" "cyc.csv:3:1: times increase" thermal $SU --cycle "$T/cyc.csv"
# a hot stop and its cold twin; --t-end cools on
run_json "hot stop" "$T/hs.json" thermal $SU --speed 100km/h --decel 0.6g --stops 5 --interval 30 --hot-stop 100km/h --set "$FADE"
awk -v r="$($JGET "$T/hs.json" hot_stop.mfdd_ratio)" 'BEGIN { exit !(r < 1 && r > 0.5) }' && ok || bad "hot stop ratio"
run_json "t-end" "$T/tt.json" thermal $SU --speed 100km/h --decel 0.6g --t-end 600
jcheck "t-end time" "$T/tt.json" time 600 1e-9
# table and CSV run; CSV holds the rows
bc thermal $SU --speed 100km/h --decel 0.6g -f csv >"$T/t.csv" && grep -q 'temperature_front' "$T/t.csv" && ok || bad "thermal csv"
# bad options: usage errors naming the option, exit 2, nothing on stdout
expect_usage "thermal --stops 0" "--stops" thermal $SU --speed 100km/h --decel 0.6g --stops 0 --interval 30
expect_usage "thermal --slip 1" "--slip must lie in [0, 1)" thermal $SU --speed 100km/h --decel 0.6g --slip 1
expect_usage "thermal --every 0" "--every must be > 0" thermal $SU --speed 100km/h --decel 0.6g --every 0
expect_usage "thermal uphill descent" "--grade" thermal $SU --descent --speed 30km/h --grade 5% --time 60
expect_usage "thermal preset" "--preset: expected ece-r13-type1" thermal $SU --preset fmvss135
expect_usage "type1 category" "needs the vehicle's category" thermal $SU --preset ece-r13-type1 --max-speed 100km/h
expect_usage "type1 max speed" "needs the maximum speed" thermal $SU --preset ece-r13-type1 --category M2
expect_usage "preset with --speed" "--speed is not taken with it" thermal $SU --preset ece-r13-type1 --category M2 --speed 10km/h
expect_usage "thermal --mu" "--mu" thermal $SU --speed 100km/h --mu 0.8
expect_usage "thermal no keys" "thermal needs brakes.front.thermal.rotor.mass" thermal vehicles/gillespie-car.yaml --speed 100km/h --decel 0.6g
expect_usage "thermal no control" "say how hard it brakes" thermal $SU --speed 100km/h
expect_usage "thermal over limit" "above the" thermal vehicles/mining-truck.yaml --speed 30km/h --pressure 1MPa
expect_usage "thermal bare ambient" "outside 150-3000 K" thermal $SU --speed 100km/h --decel 0.6g --ambient 20
expect_usage "thermal category" "--category: expected M1" thermal $SU --preset ece-r13-type1 --category X9 --max-speed 100km/h
# review regressions (SPEC 4.16): the cold twin and the hot stop end their
# steps on the ramp's kinks (a clearance time, rise 0): the cold twin of the
# first application is the application itself; v 0.3 + v^2/6 = 88.97 m
run_json "clearance cold twin" "$T/cc.json" thermal $SU --speed 80km/h --decel 3 --clearance-time 0.3 --hot-stop 80km/h
jcheck "clearance ratio 1" "$T/cc.json" applications.0.performance_ratio 1 1e-9
jcheck "clearance distance" "$T/cc.json" applications.0.distance 88.9711934 1e-6
jcheck "clearance hot stop" "$T/cc.json" hot_stop.distance 88.9711934 1e-6
# rows at k DT exactly (0.3, not 0.30000000000000004); a tiny --every ends
jcheck "row 3 time" "$T/tp.json" rows.3.t 0.3 0
# shellcheck disable=SC2086
timeout 300 $BC thermal $TPC --speed 100km/h --decel 5 --every 1e-15 -f csv >/dev/null 2>&1 && ok || bad "--every 1e-15 does not end"
# a descent's failure time does not depend on its length
FF='[[100 degC, 1.0], [300 degC, 0.05]]'
for d in 30km 30000km; do
	expect_usage "descent fails at 56 s ($d)" "at t = 56 s" thermal vehicles/mining-truck.yaml --set "brakes.front.thermal.fade=$FF" \
		--set "brakes.rear.thermal.fade=$FF" --descent --speed 30km/h --grade -10% --no-retarder --distance $d
done
# a final speed below the terminal speed is an error that says so
expect_usage "unreachable v2" "cannot slow to 0.00 km/h" thermal $SU --set 'aero={drag_coefficient: 0.3, frontal_area: 2 m^2}' \
	--speed 200km/h --force 1000N --grade -10%
# a gentle stop is not cut short
run_json "gentle stop" "$T/gs.json" thermal $TPC --speed 10km/h --decel 0.0001 --every 10000
jcheck "gentle stop" "$T/gs.json" applications.0.duration 27777.7777778 1e-5
# a stiff brake (a tiny rotor radiating) is integrated, never nulls: its heat balances
run_json "stiff brake" "$T/sb.json" thermal $TPC --speed 100km/h --decel 5 \
	--set 'brakes.front.thermal={rotor: {mass: 1e-6 kg, specific_heat: 460 J/kg/K}, radiation: {emissivity: 1, area: 1 m^2}}'
awk -v q="$($JGET "$T/sb.json" axles.0.heat)" -v s="$($JGET "$T/sb.json" axles.0.heat_stored)" \
	-v r="$($JGET "$T/sb.json" axles.0.heat_radiated)" 'BEGIN { e = q - s - r; if (e < 0) e = -e; exit !(q > 0 && e <= 1e-6 * q) }' &&
	ok || bad "stiff brake heat balance"
# --allow-over-limit computes a pressure beyond the supply (SPEC 4.13)
run_json "thermal over limit allowed" "$T/ol.json" thermal vehicles/mining-truck.yaml --speed 40km/h --pressure 900kPa --allow-over-limit
jcheck "over limit pressure" "$T/ol.json" applications.0.pressure 900000 0
# show: the same columns on every axle row when only some have the keys
bc show vehicles/gillespie-car.yaml --set 'brakes.rear.thermal={rotor: {mass: 6 kg, specific_heat: 460 J/kg/K}}' -f csv |
	sed -n '1,3p' | awk -F, '{ print NF }' | uniq | wc -l | grep -qx 1 && ok || bad "show CSV rows of unequal width"
# check's hot pressure and pedal force are taken
run_json "check hot pressure" "$T/chp.json" check $SU --standard ece-r13-type1 --category N1 --max-speed 160km/h --hot-stop 80km/h --hot-pressure 3MPa
jcheck "check hot pressure" "$T/chp.json" tests.0.hot_stop.pressure 3000000 0
run_json "check M1 with options" "$T/chm.json" check $SU --standard ece-r13-type1 --category M1 --hot-pressure 3MPa
jstr "check M1 with options" "$T/chm.json" applicable false
expect_usage "check two hot controls" "give one of --hot-pressure and --hot-pedal-force" check $SU --standard ece-r13-type1 \
	--category N1 --max-speed 160km/h --hot-stop 80km/h --hot-pressure 3MPa --hot-pedal-force 200N
# the thermal keys are tolerance paths (nothing a Monte Carlo command reports moves)
run_json "thermal tolerance" "$T/tt1.json" efficiency $SU --vs-mu --monte-carlo 1000 \
	--tolerance brakes.front.thermal.rotor.mass=sigma:5% --tolerance brakes.rear.thermal.rotor.specific_heat=range:10J/kg/K
run_json "no tolerance" "$T/tt0.json" efficiency $SU --vs-mu --monte-carlo 1000
jcheck "thermal tolerance moves nothing" "$T/tt1.json" rows.5.efficiency_p50 \
	"$($JGET "$T/tt0.json" rows.5.efficiency_p50)" 0
expect_usage "thermal tolerance no key" "the vehicle file has no such key" efficiency $SU --vs-mu --monte-carlo 10 \
	--tolerance brakes.rear.thermal.heat_partition=range:0.05
# check --standard ece-r13-type1
run_json "check type1" "$T/ck.json" check $SU --standard ece-r13-type1 --category M2 --max-speed 100km/h --hot-stop 80km/h
jstr "check type1 test" "$T/ck.json" tests.0.name hot-vs-type0
jstr "check type1 clause" "$T/ck.json" tests.0.clause "Annex 4 1.5.3.1.1"
jstr "check type1 category" "$T/ck.json" category M2
jcheck "check type1 limit" "$T/ck.json" tests.0.limit "$(awk -v m="$($JGET "$T/ck.json" tests.0.hot_stop.mfdd_cold)" 'BEGIN { printf "%.12g", 0.6 * m }')" 1e-9
expect_usage "check type1 hot stop" "needs --hot-stop V" check $SU --standard ece-r13-type1 --category M2 --max-speed 100km/h
run_json "check type1 M1" "$T/ck1.json" check $SU --standard ece-r13-type1 --category M1
jstr "check type1 M1 n/a" "$T/ck1.json" applicable false
expect_usage "check type1 no keys" "thermal keys" check vehicles/gillespie-car.yaml --standard ece-r13-type1 --category M2 --max-speed 100km/h --hot-stop 80km/h
# the category: ece-r13h and ece-r13-n1 are not applicable on another
run_json "r13h on N1" "$T/c13.json" check vehicles/gillespie-car.yaml --standard ece-r13h --set category=N1
jstr "r13h on N1 n/a" "$T/c13.json" applicable false
run_json "r13-n1 on M1" "$T/c14.json" check vehicles/gillespie-car.yaml --standard ece-r13-n1 --set category=M1
jstr "r13-n1 on M1 n/a" "$T/c14.json" applicable false
bc check vehicles/gillespie-car.yaml --standard ece-r13h --set category=M1 -f json >"$T/c15.json" # exit 1: it fails R13-H
jstr "r13h on M1 applies" "$T/c15.json" applicable true
bc diagram vehicles/gillespie-car.yaml --kind adhesion --set category=N1 >"$T/dn.svg" && grep -q 'N1 corridor' "$T/dn.svg" && ok || bad "diagram category from the file"
# ---- SPEC 4.18: lockups a year (Gillespie Fig 3.16) ----
# the car without tolerances, roads uniform 0.2-0.9, 100,000 samples from the
# default generator start: p_any_lock 0.01557 x 1.5 x 10,000 = 233.6 a year
run_json "lockups a year" "$T/ly.json" efficiency $G --lockup-risk --monte-carlo 100000 --road-mu uniform:0.2,0.9
jcheck "p any lock" "$T/ly.json" p_any_lock_per_application 0.01557 1e-12
jcheck "applications a year" "$T/ly.json" applications_per_year 15000 0
jcheck "lockups a year" "$T/ly.json" lockups_per_year 233.55 1e-9
jcheck "rear-first lockups a year" "$T/ly.json" rear_first_lockups_per_year \
	"$(awk -v p="$($JGET "$T/ly.json" p_rear_first_per_application)" 'BEGIN { printf "%.12g", p * 15000 }')" 1e-9
# 15 lockups a year (p = 0.001 on Fig 3.16's use) is one in 3.5 weeks
bc efficiency $G --lockup-risk --monte-carlo 100000 --road-mu uniform:0.2,0.9 \
	--applications-per-mile "$(awk 'BEGIN { printf "%.17g", 15 / (0.01557 * 10000) }')" -f table >"$T/ly.txt" 2>&1
grep -q 'Lockups a year, any wheel *15.00$' "$T/ly.txt" && grep -q 'one in 3.5 weeks' "$T/ly.txt" && ok ||
	bad "15 lockups a year: $(grep -i lockups "$T/ly.txt")"
run_json "miles a year" "$T/ly2.json" efficiency $G --lockup-risk --monte-carlo 100000 --road-mu uniform:0.2,0.9 \
	--miles-per-year 20000 --applications-per-mile 3
jcheck "miles a year" "$T/ly2.json" lockups_per_year 934.2 1e-9
expect_usage "applications per mile 0" "--applications-per-mile" efficiency $G --lockup-risk --monte-carlo 100 \
	--road-mu 0.5 --applications-per-mile 0
expect_usage "miles a year without risk" "go with --lockup-risk" efficiency $GC --miles-per-year 5000
# the shipped car's tolerances are the README's in-use ones; its lockup_risk the roads above
bc efficiency $GC --vs-mu --monte-carlo 20000 -f json | grep -v '"seconds"\|"threads"' >"$T/tolf.json"
bc efficiency $G --vs-mu --monte-carlo 20000 --tolerance brakes.rear.gain=sigma:10% --tolerance loads.gvwr.cg_height=sigma:1in -f json |
	grep -v '"seconds"\|"threads"' | cmp -s - "$T/tolf.json" && ok || bad "the car's tolerances are not the README's"
run_json "the car's lockup risk" "$T/lyf.json" efficiency $GC --lockup-risk --monte-carlo 100000
jstr "the car's road mu" "$T/lyf.json" road_mu.distribution uniform
# ---- SPEC 4.18: -o FILE, atomic, by extension ----
mkdir -p "$T/od"
for ext in csv json txt table CSV; do
	case $ext in csv|CSV) f=csv ;; json) f=json ;; *) f=table ;; esac
	bc efficiency $GC -o "$T/od/e.$ext" >"$T/od/stdout" 2>"$T/err" && [ ! -s "$T/od/stdout" ] && ok || bad "-o e.$ext: $(cat "$T/err")"
	bc efficiency $GC -f $f >"$T/od/ref"
	cmp -s "$T/od/ref" "$T/od/e.$ext" && ok || bad "-o e.$ext differs from -f $f on stdout"
done
bc stop $GC --speed 100km/h --decel 0.7g -f json >"$T/od/sref"
bc stop $GC --speed 100km/h --decel 0.7g -f json -o "$T/od/s.dat" && cmp -s "$T/od/s.dat" "$T/od/sref" && ok || bad "-f json -o s.dat"
bc efficiency $GC -f table -o - >"$T/od/dash" && bc efficiency $GC -f table | cmp -s - "$T/od/dash" && ok || bad "-o - is not stdout"
# the mode a plain create gives, 0666 less the umask
( umask 027; bc efficiency $GC -o "$T/od/m.csv" ) && [ "$(stat -c %a "$T/od/m.csv")" = 640 ] && ok || bad "-o mode $(stat -c %a "$T/od/m.csv")"
# a failing run leaves FILE as it was and no temporary file
echo old >"$T/od/keep.json"
expect_usage "-o failing run" "stop needs --speed" stop $GC -o "$T/od/keep.json"
[ "$(cat "$T/od/keep.json")" = old ] && [ "$(ls "$T/od" | grep -c tmp)" = 0 ] && ok || bad "-o failing run touched the file: $(ls "$T/od")"
expect_usage "-o failing run, no file" "stop needs --speed" stop $GC -o "$T/od/new.json"
[ ! -e "$T/od/new.json" ] && ok || bad "-o failing run made a file"
# exit 1 is written
bc check $GC --standard ece-r13h -o "$T/od/c.json"; rc=$?
[ $rc -eq 1 ] && grep -q '"pass": false' "$T/od/c.json" && ok || bad "-o exit 1 result: rc $rc"
expect_usage "-o unknown extension" ".csv, .json, .txt or .table" ideal $GC -o "$T/od/x.xls"
expect_usage "-o no extension" ".csv, .json, .txt or .table" ideal $GC -o "$T/od/x"
expect_usage "-o svg from ideal" "only diagram writes SVG" ideal $GC -o "$T/od/x.svg"
expect_usage "-o csv from diagram" "diagram writes SVG" diagram $GC -o "$T/od/x.csv"
[ ! -e "$T/od/x.xls" ] && [ ! -e "$T/od/x.svg" ] && [ ! -e "$T/od/x.csv" ] && ok || bad "a refused -o made a file"
bc diagram $GC -o "$T/od/d.SVG" && grep -q '<svg' "$T/od/d.SVG" && ok || bad "diagram -o d.SVG"
expect_usage "-o twice" "given twice" ideal $GC -o "$T/od/a.csv" --output "$T/od/b.csv"
# stop's mu: the surface of --mu, null otherwise
run_json "stop mu" "$T/smu.json" stop $GC --speed 100km/h --mu 0.81
jcheck "stop mu" "$T/smu.json" mu 0.81 0
run_json "stop mu null" "$T/smn.json" stop $GC --speed 100km/h --decel 0.5g
jstr "stop mu null" "$T/smn.json" mu null
# show's source and header_comment (SPEC 4.18), JSON only
run_json "show source" "$T/ssrc.json" show $GC --set 'source=[Gillespie 1992, SAE R-114]'
jstr "show source 1" "$T/ssrc.json" source.1 "SAE R-114"
$JGET "$T/ssrc.json" header_comment | grep -qF 'Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992, ch. 3, braking-efficiency\nexample' &&
	ok || bad "header_comment: $($JGET "$T/ssrc.json" header_comment | cut -c1-80)"
run_json "show no source" "$T/ssrc0.json" show tests/cli/data/thermal-pcbrake.yaml
jstr "show no source" "$T/ssrc0.json" source "[]"
run_json "show one-string source" "$T/ssrc1.json" show $GC --set 'source=Gillespie 1992'
jstr "show one-string source" "$T/ssrc1.json" source.0 "Gillespie 1992"
grep -v '^#' tests/cli/data/thermal-pcbrake.yaml >"$T/nohc.yaml"
run_json "no header comment" "$T/nohc.json" show "$T/nohc.yaml"
jstr "no header comment" "$T/nohc.json" header_comment null
run_json "review keys" "$T/rk.json" show $GC --set 'review={stop_speeds: [30 km/h, 60 mph], booster: {target_decel: 0.8 g, pedal_force: 290 N}}'
# ---- SPEC 4.18: -f auto, RFC 4180 CSV, --table ----
T6=vehicles/truck-6x4.yaml
# piped output is -f csv byte for byte; on a terminal (script's pty) -f table
for args in "efficiency $GC" "ideal $GC --all-loads" "stop $GC --speed 100km/h --mu 0.8" "show $T6" "check $SU"; do
	# shellcheck disable=SC2086
	bc $args >"$T/auto.out" 2>/dev/null
	bc $args -f csv 2>/dev/null | cmp -s - "$T/auto.out" && ok || bad "piped $args is not -f csv"
done
if command -v script >/dev/null 2>&1; then
	script -qc "$BC efficiency $GC" /dev/null </dev/null | tr -d '\r' >"$T/pty.out"
	bc efficiency $GC -f table | cmp -s - "$T/pty.out" && ok || bad "efficiency on a pty is not -f table: $(head -3 "$T/pty.out")"
	script -qc "$BC efficiency $GC -f auto" /dev/null </dev/null | tr -d '\r' | cmp -s - "$T/pty.out" && ok || bad "-f auto on a pty"
fi
# csv_shape FILE: CRLF on every record, no blank record, each with the header's
# number of fields (quoted commas are one field)
csv_shape() {
	awk 'BEGIN { bad = 0 }
	{ if (substr($0, length($0), 1) != "\r") { bad = 1; print "no CRLF on record " NR; exit 1 }
	  line = substr($0, 1, length($0) - 1)
	  if (line == "") { print "blank record " NR; bad = 1; exit 1 }
	  n = 1; q = 0
	  for (i = 1; i <= length(line); i++) { ch = substr(line, i, 1); if (ch == "\"") q = !q; else if (ch == "," && !q) n++ }
	  if (NR == 1) nf = n; else if (n != nf) { print "record " NR " has " n " fields, the header " nf; bad = 1; exit 1 } }
	END { exit bad }' "$1"
}
for args in "efficiency $GC" "efficiency $GC --vs-mu" "ideal $GC --all-loads" "check $SU" "check $GC --standard ece-r13h" \
	"proportion $GC" "show $GC" "show $T6" "efficiency $T6" "ideal $T6" "efficiency vehicles/tractor-semitrailer-3s2.yaml --vs-mu" \
	"stop $T6 --speed 60km/h --mu 0.8" "booster $SU --target-decel 0.8g --pedal-force 290N" "bias vehicles/polito-fsae.yaml" "air $MT" \
	"check --list" "retarder $MT"; do
	# shellcheck disable=SC2086
	bc $args -f csv >"$T/shape.csv" 2>/dev/null
	[ -s "$T/shape.csv" ] && csv_shape "$T/shape.csv" >"$T/shape.err" && ok || bad "CSV of $args is not one RFC 4180 table: $(cat "$T/shape.err")"
done
# nested tables flattened with their naming columns
bc ideal $GC --all-loads -f csv >"$T/ia.csv"
[ "$(head -1 "$T/ia.csv" | cut -d, -f1-2)" = "load,z [g]" ] && [ "$(grep -c '^gvwr,' "$T/ia.csv")" = 25 ] &&
	[ "$(grep -c '^lightly_loaded,' "$T/ia.csv")" = 25 ] && [ "$(wc -l <"$T/ia.csv")" = 51 ] && ok || bad "ideal --all-loads CSV: $(head -2 "$T/ia.csv")"
bc check $SU -f csv >"$T/ck2.csv"
head -1 "$T/ck2.csv" | grep -q '^standard,name,clause,' && grep -q '^ece-r13h,' "$T/ck2.csv" && grep -q '^fmvss105-gillespie,' "$T/ck2.csv" &&
	ok || bad "check over the file's standards: $(head -2 "$T/ck2.csv")"
grep -q '"R13-H Annex 5, 3.1.2"' "$T/ck2.csv" && ok || bad "a comma in a field is quoted"
# CSV records equal the JSON table they flatten; an N-axle file's with a column group per axle
bc efficiency $T6 -f csv >"$T/e6.csv"
bc efficiency $T6 -f json >"$T/e6.json"
head -1 "$T/e6.csv" | grep -q 'axles.steer.pressure \[kPa\],axles.steer.force \[N\],axles.steer.load \[N\],axles.steer.braking_coefficient,axles.drive1.pressure' &&
	ok || bad "6x4 efficiency CSV column groups: $(head -1 "$T/e6.csv")"
[ "$(($(wc -l <"$T/e6.csv") - 1))" = "$($JGET "$T/e6.json" rows | grep -c '"pressure_front"')" ] && ok || bad "6x4 CSV and JSON rows"
col=$(head -1 "$T/e6.csv" | tr ',' '\n' | grep -n '^axles.drive1.force' | cut -d: -f1)
jstr "6x4 CSV = JSON drive1 force" "$T/e6.json" rows.4.axles.1.force "$(sed -n 6p "$T/e6.csv" | cut -d, -f"$col")"
col=$(head -1 "$T/e6.csv" | tr ',' '\n' | grep -n '^f_drive2$' | cut -d: -f1)
jstr "6x4 CSV = JSON f_drive2" "$T/e6.json" rows.2.f_drive2 "$(sed -n 4p "$T/e6.csv" | cut -d, -f"$col")"
# a two-axle file's axles (its front/rear keys again) are not flattened
bc efficiency $GC -f csv | head -1 | grep -q 'axles\.' && bad "two-axle CSV flattened its axles" || ok
# --table NAME: one table, CSV or aligned
bc show $T6 --table axles -f csv >"$T/tax.csv"
[ "$(wc -l <"$T/tax.csv")" = 4 ] && head -1 "$T/tax.csv" | grep -q '^axle,group,' && ok || bad "show --table axles: $(head -1 "$T/tax.csv")"
bc show $GC --table summary -f csv >"$T/tsum.csv"
[ "$(wc -l <"$T/tsum.csv")" = 2 ] && head -1 "$T/tsum.csv" | grep -q '^name,' && ok || bad "show --table summary: $(cat "$T/tsum.csv")"
bc ideal $GC --all-loads --table loads.rows -f table >"$T/tlr.txt"
head -1 "$T/tlr.txt" | grep -q '^ *load  *z ' && [ "$(wc -l <"$T/tlr.txt")" = 52 ] && ok || bad "-f table --table loads.rows: $(head -3 "$T/tlr.txt")"
expect_usage "unknown --table" "its tables: rows, summary" efficiency $GC --table nosuch
expect_usage "unknown --table, nested" "loads.rows" ideal $GC --all-loads --table rows
bc efficiency $GC --table rows -f json | cmp -s - "$T/ly.json" && bad "--table changed JSON?" || ok
bc efficiency $GC -f json >"$T/ej1.json"; bc efficiency $GC -f json --table rows | cmp -s - "$T/ej1.json" && ok || bad "--table moves JSON"
# stop --mu's surface in every format
bc stop $GC --speed 100km/h --mu 0.81 -f csv | head -1 | grep -q '^load,mode,mu,' && ok || bad "stop CSV mu column"
bc stop $GC --speed 100km/h --mu 0.81 -f table | grep -q '^Surface friction  *0.810$' && ok || bad "stop table mu line"
# ---- SPEC 4.18: grid values are decimals; round default grids ----
# gcol FILE N: column N of the CSV's records, one per line
gcol() { tail -n +2 "$1" | tr -d '\r' | cut -d, -f"$2" | tr '\n' ' ' | sed 's/ $//'; }
bc efficiency $GC -f csv >"$T/g1.csv"
[ "$(gcol "$T/g1.csv" 1)" = "500 1000 1500 2000 2500 3000 3500 4000 4500 5000 5500 6000 6500" ] && ok || bad "Gillespie default grid si: $(gcol "$T/g1.csv" 1)"
bc efficiency $GC -f csv -u us >"$T/g2.csv"
[ "$(gcol "$T/g2.csv" 1)" = "$(seq -s ' ' 50 50 950)" ] && ok || bad "Gillespie default grid us: $(gcol "$T/g2.csv" 1)"
run_json "Gillespie locked on mu 1" "$T/g1.json" efficiency $GC --vs-mu --mu-step 1 --mu-max 1
jcheck "every axle locked on mu 1" "$T/g1.json" rows.0.lock_pressure_front 6220310 10
bc efficiency $MT -f csv >"$T/g3.csv"
[ "$(gcol "$T/g3.csv" 1)" = "$(seq -s ' ' 50 50 850)" ] && ok || bad "mining default grid si: $(gcol "$T/g3.csv" 1)"
bc efficiency $MT -f csv -u us >"$T/g4.csv"
[ "$(gcol "$T/g4.csv" 1)" = "$(seq -s ' ' 10 10 120)" ] && ok || bad "mining default grid us: $(gcol "$T/g4.csv" 1)"
bc efficiency $GC -f csv -u us --pressure-step 100psi --pressure-max 700psi >"$T/g5.csv"
[ "$(gcol "$T/g5.csv" 1)" = "100 200 300 400 500 600 700" ] && ok || bad "Gillespie's table 100..700 psi: $(gcol "$T/g5.csv" 1)"
bc efficiency $GC -f json --pressure-step 100psi --pressure-max 700psi >"$T/g5.json"
bc stop $GC --speed 60mph --pressure 500psi -f json >"$T/g5s.json"
jstr "row 5 of 100psi is --pressure 500psi" "$T/g5.json" rows.4.pressure_front "$($JGET "$T/g5s.json" application_pressure)"
bc ideal $SU -f csv >"$T/g6.csv"
[ "$(gcol "$T/g6.csv" 1)" = "0 0.05 0.1 0.15 0.2 0.25 0.3 0.35 0.4 0.45 0.5 0.55 0.6 0.65 0.7 0.75 0.8 0.85 0.9 0.95 1 1.05 1.1 1.15 1.2" ] &&
	ok || bad "Surrey z grid: $(gcol "$T/g6.csv" 1)"
bc booster $SU --target-decel 0.8g --pedal-force 290N -f csv | tail -n +2 | cut -d, -f1 | tr -d '\r' | grep -v '\.' >"$T/g7"
[ "$(tr '\n' ' ' <"$T/g7")" = "$(seq -s ' ' 0 25 500) " ] && ok || bad "booster grid si: $(tr '\n' ' ' <"$T/g7")"
bc booster $SU --target-decel 0.8g --pedal-force 290N -f csv -u us | tail -n +2 | cut -d, -f1 | tr -d '\r' | grep -v '\.' >"$T/g8"
[ "$(tr '\n' ' ' <"$T/g8")" = "$(seq -s ' ' 0 10 120) " ] && ok || bad "booster grid us: $(tr '\n' ' ' <"$T/g8")"
bc bias vehicles/polito-fsae.yaml -f csv >"$T/g9.csv"
[ "$(gcol "$T/g9.csv" 1)" = "$(seq -s ' ' 0 10 200)" ] && ok || bad "bias grid si: $(gcol "$T/g9.csv" 1)"
bc bias vehicles/polito-fsae.yaml -f csv -u us >"$T/g10.csv"
[ "$(gcol "$T/g10.csv" 1)" = "$(seq -s ' ' 0 10 130)" ] && ok || bad "bias grid us: $(gcol "$T/g10.csv" 1)"
run_json "0.035 bar" "$T/g11.json" efficiency $GC --pressure-step 0.035bar --pressure-max 0.1bar
jstr "0.035 bar is 3500 Pa" "$T/g11.json" rows.0.pressure_front 3500
jstr "2 x 0.035 bar is 7000 Pa" "$T/g11.json" rows.1.pressure_front 7000
bc efficiency $GC --pressure-step 0.7bar --pressure-max 2.1bar -f csv >"$T/g12.csv"
[ "$(gcol "$T/g12.csv" 1)" = "70 140 210" ] && ok || bad "0.7 bar steps: $(gcol "$T/g12.csv" 1)"
bc efficiency $GC --vs-mu --mu-step 0.1 -f csv >"$T/g13.csv"
[ "$(gcol "$T/g13.csv" 1)" = "0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9 1" ] && ok || bad "mu grid: $(gcol "$T/g13.csv" 1)"
bc stop $GC --speed 123km/h --mu 0.8 -f csv >"$T/g14.csv"
[ "$(gcol "$T/g14.csv" 5)" = 123 ] && ok || bad "a typed speed prints back: $(gcol "$T/g14.csv" 5)"
# property: random steps in random units print as their decimals in CSV and
# JSON (the SI value: the decimal point shifted, or one multiplication)
for spec in "0.3:kPa:1000:si" "0.035:bar:100000:si" "7:psi:6894.757293168361:us" "12.5:psi:6894.757293168361:us" "0.15:MPa:1000000:si" "3:kPa:1000:si"; do
	IFS=: read -r st un fac us <<EOF
$spec
EOF
	bc efficiency $GC --pressure-step "$st$un" --pressure-max "$(awk -v s="$st" 'BEGIN { print s * 9 }')$un" -u "$us" -f csv >"$T/gp.csv"
	bc efficiency $GC --pressure-step "$st$un" --pressure-max "$(awk -v s="$st" 'BEGIN { print s * 9 }')$un" -f json >"$T/gp.json"
	dunit=$(head -1 "$T/gp.csv" | cut -d, -f1 | sed 's/.*\[\(.*\)\].*/\1/')
	i=1; okp=1
	while [ $i -le 9 ]; do
		want=$(awk -v s="$st" -v i=$i -v f="$fac" -v u="$un" -v d="$dunit" 'BEGIN {
			# the decimal i x step, exactly: scaled integers
			n = split(s, p, "."); dp = n > 1 ? length(p[2]) : 0; m = (p[1] p[2]) * i
			x = m / 10 ^ dp
			if (u == d) { printf "%.17g", x; exit }
			if (u == "bar") { printf "%.17g", (m "e" (2 - dp)) + 0; exit } if (u == "MPa") { printf "%.17g", (m "e" (3 - dp)) + 0; exit }
			printf "%.17g", x }')
		got=$(sed -n "$((i + 1))p" "$T/gp.csv" | cut -d, -f1 | tr -d '\r')
		[ "$(awk -v a="$got" 'BEGIN { printf "%.17g", a }')" = "$want" ] || { okp=0; echo "row $i: $got, want $want ($spec)"; }
		# JSON's SI: the decimal read as the unit parser reads it
		wsi=$(awk -v s="$st" -v i=$i -v f="$fac" -v u="$un" 'BEGIN {
			n = split(s, p, "."); dp = n > 1 ? length(p[2]) : 0; m = (p[1] p[2]) * i
			if (u == "psi") printf "%.17g", (m / 10 ^ dp) * f; else printf "%.17g", (m "e" (log(f) / log(10) - dp)) + 0 }')
		gsi=$($JGET "$T/gp.json" rows.$((i - 1)).pressure_front)
		[ "$(awk -v a="$gsi" 'BEGIN { printf "%.17g", a }')" = "$wsi" ] || { okp=0; echo "JSON row $i: $gsi, want $wsi ($spec)"; }
		i=$((i + 1))
	done
	[ $okp = 1 ] && ok || bad "grid $spec prints its decimals"
done
# ---- SPEC 4.18: report ----
# under valgrind the Monte Carlo parts take 2000 samples, not 100,000
case $BC in *valgrind*) RPMC="--monte-carlo 2000" ;; *) RPMC= ;; esac
bc report $GC $RPMC -f json >"$T/rp.json"; rc=$?
[ $rc -eq 1 ] && $JGET "$T/rp.json" && ok || bad "report -f json: exit $rc (Gillespie's car fails ece-r13h: 1)"
jstr "report sha256" "$T/rp.json" report.vehicle_sha256 "$(sha256sum $GC | cut -d' ' -f1)"
jstr "report generator" "$T/rp.json" report.generator "brakecalc $(bc --version | head -1 | cut -d' ' -f2)"
jstr "report pass" "$T/rp.json" report.pass false
jstr "report units" "$T/rp.json" report.units si
jstr "report standards" "$T/rp.json" report.standards.1 ece-r13h
jstr "report mc applies" "$T/rp.json" sections.monte-carlo.applicable true
jstr "report booster n/a" "$T/rp.json" sections.booster.applicable false
$JGET "$T/rp.json" sections.booster.reason | grep -q "needs 'hydraulics'" && ok || bad "report booster reason"
jstr "report source-list command" "$T/rp.json" sections.sources.parts.0.command null
jstr "report source-list source" "$T/rp.json" sections.sources.parts.0.result.source.0 \
	"Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992, ch. 3 (the braking-efficiency example and its table)"
jstr "report source-list command 0" "$T/rp.json" sections.sources.parts.0.result.command.0 report
# every part re-run gives its JSON exactly (timings aside)
jnorm() { tr -d ' \n' | sed 's/"seconds":[^,}]*,\{0,1\}//g; s/"threads":[^,}]*,\{0,1\}//g; s/"wall_time":[^,}]*,\{0,1\}//g'; }
nparts=0
for sec in summary distribution efficiency valve booster stopping compliance monte-carlo; do
	i=0
	while cmd=$($JGET "$T/rp.json" sections.$sec.parts.$i.command 2>/dev/null); do
		nparts=$((nparts + 1))
		args=$(printf '%s' "$cmd" | tr -d '\n' | sed 's/^ *\[ *"//; s/" *\] *$//; s/", *"/ /g')
		if [ "$($JGET "$T/rp.json" sections.$sec.parts.$i.svg 2>/dev/null)" = true ]; then
			# shellcheck disable=SC2086
			bc $args >"$T/part.svg" 2>/dev/null && grep -q '<svg' "$T/part.svg" && ok || bad "report part $sec.$i: $args"
		elif [ "$($JGET "$T/rp.json" sections.$sec.parts.$i.applicable)" = true ]; then
			# shellcheck disable=SC2086
			bc $args -f json 2>/dev/null | jnorm >"$T/part.a"
			$JGET "$T/rp.json" sections.$sec.parts.$i.result | jnorm >"$T/part.b"
			cmp -s "$T/part.a" "$T/part.b" && ok || bad "report part $sec.$i is not its command's JSON: $args"
		else
			# shellcheck disable=SC2086
			bc $args -f json >/dev/null 2>&1; prc=$?
			[ $prc -eq 2 ] && [ "$($JGET "$T/rp.json" sections.$sec.parts.$i.exit_status)" = 2 ] && ok || bad "report n/a part $sec.$i: $args exit $prc"
		fi
		i=$((i + 1))
	done
done
# Gillespie's car: 1 show, 3 distribution, 5 efficiency, 2 valve, 1 booster, 20 stops, 2 standards, 3 Monte Carlo
[ $nparts -eq 37 ] && ok || bad "report parts: $nparts, expected 37"
# the HTML: every data-value equals the JSON at its table's pointer
bc report $GC $RPMC -o "$T/rp.html"; rc=$?
[ $rc -eq 1 ] && [ -s "$T/rp.html" ] && ok || bad "report -o rp.html: exit $rc"
bc report $GC $RPMC >"$T/rp2.html"
cmp -s "$T/rp.html" "$T/rp2.html" && ok || bad "report -o differs from stdout"
awk -f tests/cli/htmlvals.awk "$T/rp.html" >"$T/rpvals"
[ "$(wc -l <"$T/rpvals")" -gt 1000 ] && ok || bad "report: only $(wc -l <"$T/rpvals") data values"
nbad=0
while read -r jp v; do
	got=$($JGET "$T/rp.json" "$jp" 2>&1) || got=null # a key the row lacks is null
	[ "$got" = "$v" ] || echo "$jp: html $v, json $got"
done <"$T/rpvals" >"$T/rpvals.bad"
[ ! -s "$T/rpvals.bad" ] && ok || bad "report data-value vs JSON: $(head -3 "$T/rpvals.bad")"
# the stopping table shows each stop's distance; the requirements' margins and passes; lockups a year
grep -q 'data-key="result.distance" data-value="' "$T/rp.html" && grep -q 'data-key="margin" data-value=' "$T/rp.html" &&
	grep -q 'data-key="pass" data-value="true"' "$T/rp.html" && grep -q 'data-key="lockups_per_year" data-value=' "$T/rp.html" &&
	ok || bad "report tables lack a required column"
# structure the tests read
for pat in '^<!DOCTYPE html>$' '<html lang="en"' '<meta charset="utf-8"/>' "<meta name=\"generator\" content=\"brakecalc " \
	"<title>Design review: Gillespie ch.3 passenger car</title>" '<p id="verdict" data-pass="false">' '<nav aria-label="Contents">' \
	'@page { size: A4' '@media print' '<section id="compliance" data-status="ok">' '<section id="booster" data-status="n/a">' \
	'<svg xmlns="http://www.w3.org/2000/svg" version="1.1" class="diagram" data-kind="force" role="img"' \
	'<div class="part" id="compliance-2" data-json="/sections/compliance/parts/1" data-pass="false">' \
	'<tr class="part" id="stopping-1" data-json="/sections/stopping/parts/0">'; do
	grep -q -- "$pat" "$T/rp.html" && ok || bad "report HTML lacks $pat"
done
[ "$(grep -c '<style' "$T/rp.html")" = 1 ] && ok || bad "report: not one <style>"
# self-contained: no script, link, img, iframe, object, embed, src, url() but url(#id), @import; every href an id
grep -qi '<script\|<link\|<img\|<iframe\|<object\|<embed\| src=\|@import' "$T/rp.html" && bad "report is not self-contained" || ok
grep -o 'url([^)]*)' "$T/rp.html" | grep -qv '^url(#' && bad "report has a url() that is not #id" || ok
grep -o 'href="[^"]*"' "$T/rp.html" | sed 's/href="#\(.*\)"/\1/' | sort -u >"$T/hrefs"
grep -o ' id="[^"]*"' "$T/rp.html" | sed 's/ id="\(.*\)"/\1/' | sort >"$T/ids"
[ -s "$T/hrefs" ] && [ -z "$(comm -23 "$T/hrefs" "$T/ids")" ] && ok || bad "report hrefs without an id: $(comm -23 "$T/hrefs" "$T/ids" | head -3)"
[ -z "$(uniq -d "$T/ids")" ] && ok || bad "report ids not unique: $(uniq -d "$T/ids" | head -3)"
# the inline SVG's series are diagram's
bc diagram $GC --kind force --mu 0.3,0.81 | grep 'data-points=' >"$T/df.series"
awk '/id="distribution-2"/,/<\/figure>/' "$T/rp.html" | grep 'data-points=' | sed 's/url(#distribution-2-/url(#/' >"$T/rf.series"
[ -s "$T/df.series" ] && cmp -s "$T/df.series" "$T/rf.series" && ok || bad "report's force diagram series differ from diagram's"
# the same bytes for any -j, and run to run
bc report $GC $RPMC -j 1 >"$T/rpj1.html"; bc report $GC $RPMC -j 2 >"$T/rpj2.html"
cmp -s "$T/rpj1.html" "$T/rpj2.html" && cmp -s "$T/rpj1.html" "$T/rp.html" && ok || bad "report bytes depend on -j"
if command -v xmllint >/dev/null 2>&1; then
	xmllint --noout "$T/rp.html" && ok || bad "report: xmllint"
else
	bad "xmllint is not installed (make deps)"
fi
if command -v tidy >/dev/null 2>&1; then
	tidy -q -e "$T/rp.html" >"$T/tidy" 2>&1 && ok || bad "report: tidy -q -e: $(head -3 "$T/tidy")"
else
	bad "tidy is not installed (make deps)"
fi
# a vehicle whose parts all pass, -u us, --no-monte-carlo, given lists
bc report vehicles/polito-fsae.yaml -u us --speeds 60mph --mu 0.5 --no-monte-carlo --standard ece-r13h -f json >"$T/rpp.json"; rc=$?
jstr "report us units" "$T/rpp.json" report.units us
jstr "report one stop" "$T/rpp.json" sections.stopping.parts.0.command.7 60mph
jstr "report mc n/a" "$T/rpp.json" sections.monte-carlo.applicable false
$JGET "$T/rpp.json" sections.stopping.parts.1.id >/dev/null 2>&1 && bad "report: --speeds 60mph --mu 0.5 gave more than one stop a load" || ok
# the Surrey car's booster from review.booster; its stop speeds
bc report $SU -f json --no-monte-carlo >"$T/rps.json"
jstr "report booster target" "$T/rps.json" sections.booster.parts.0.command.3 0.8g
jstr "report booster ok" "$T/rps.json" sections.booster.applicable true
bc report $SU --no-monte-carlo --set 'review.stop_speeds=[30 km/h, 60 mph]' -f json >"$T/rpv.json" 2>/dev/null
jstr "report stop speed as written" "$T/rpv.json" sections.stopping.parts.1.command.7 60mph
# bad input: exit 2, no file
expect_usage "report --speeds fast" "--speeds" report $GC --speeds fast -o "$T/bad.html"
expect_usage "report --standard nosuch" "unknown standard 'nosuch'" report $GC --standard nosuch -o "$T/bad.html"
expect_usage "report --monte-carlo 0" "--monte-carlo" report $GC --monte-carlo 0 -o "$T/bad.html"
expect_usage "report -o x.csv" "report writes HTML or JSON" report $GC -o "$T/bad.csv"
expect_usage "report -f csv" "report writes html or json" report $GC -f csv
expect_usage "ideal -o x.html" "only report writes HTML" ideal $GC -o "$T/bad.html"
expect_usage "ideal -f html" "only report writes HTML" ideal $GC -f html
expect_usage "report --no-monte-carlo --seed" "--no-monte-carlo" report $GC --no-monte-carlo --seed 3
expect_usage "report --table" "report writes no table" report $GC --table rows
expect_usage "diagram --table" "diagram writes no table" diagram $GC --table rows
expect_usage "diagram -f html" "diagram writes SVG" diagram $GC -f html
echo old >"$T/keep.csv"
expect_usage "a negative step" "the step must be > 0" efficiency $GC --pressure-step -1kPa -o "$T/keep.csv"
expect_usage "a zero step" "the step must be > 0" efficiency $GC --pressure-step 0
[ "$(cat "$T/keep.csv")" = old ] && ok || bad "a refused step replaced -o's file"
bc report $GC --no-monte-carlo --speeds '20 mph' --mu 0.5 -f json >"$T/rpsp.json" 2>/dev/null
jstr "report --speeds without spaces" "$T/rpsp.json" sections.stopping.parts.0.command.7 20mph
jstr "report --no-monte-carlo reason" "$T/rpsp.json" sections.monte-carlo.reason "--no-monte-carlo was given"
[ ! -e "$T/bad.html" ] && [ ! -e "$T/bad.csv" ] && ok || bad "a refused report made a file"
# sections of other features when the file has their keys: air and thermal
# (the mining truck), bias (PoliTo's downforce); none on Gillespie's car
bc report $MT --no-monte-carlo -f json >"$T/rpm.json"
jstr "report air section" "$T/rpm.json" sections.air.parts.0.command.0 air
jstr "report thermal section" "$T/rpm.json" sections.thermal.parts.1.command.3 ece-r13-type2
jstr "report thermal type-I n/a" "$T/rpm.json" sections.thermal.parts.0.applicable false
jstr "report bias section" "$T/rpp.json" sections.bias.parts.0.command.0 bias
$JGET "$T/rp.json" sections.air >/dev/null 2>&1 && bad "Gillespie's report has an air section" || ok
# design-review.sh -r DIR: a report per vehicle and an index
mkdir -p "$T/rv" "$T/rvin"
cp $GC vehicles/polito-fsae.yaml "$T/rvin/"
sh scripts/design-review.sh -b "$T/bcwrap" -r "$T/rv" -o "$T/rv.csv" "$T/rvin"; rc=$?
[ $rc -eq 1 ] && [ -s "$T/rv/gillespie-car.html" ] && [ -s "$T/rv/polito-fsae.html" ] && [ -s "$T/rv/index.html" ] && ok ||
	bad "design-review -r: exit $rc, $(ls "$T/rv")"
grep -q '<table id="vehicles">' "$T/rv/index.html" && grep -q "<tr data-file=\"$T/rvin/gillespie-car.yaml\" data-pass=\"false\">" "$T/rv/index.html" &&
	grep -q '<a href="polito-fsae.html">' "$T/rv/index.html" && ok || bad "design-review index: $(grep '<tr' "$T/rv/index.html" | head -3)"
[ "$(grep -o 'href="[^#][^"]*"' "$T/rv/index.html" | wc -l)" = 2 ] && ok || bad "design-review index links"
command -v xmllint >/dev/null 2>&1 && { xmllint --noout "$T/rv/index.html" && ok || bad "design-review index: xmllint"; }
echo "cli: $pass passed, $fail failed"
[ $fail -eq 0 ]
