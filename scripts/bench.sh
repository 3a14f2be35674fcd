#!/bin/sh
# make bench: how long the subcommands and the valve optimisation take.
# Whole-command times are the median of N runs (process start included);
# the optimizer's own wall time is what `proportion --optimize` reports.
set -u
BC=${1:-./brakecalc}
N=${N:-21}

now_ns() { date +%s%N; }

median() { sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }

bench() {
	label=$1
	shift
	i=0
	while [ $i -lt "$N" ]; do
		t0=$(now_ns)
		"$BC" "$@" >/dev/null 2>&1
		t1=$(now_ns)
		echo $(((t1 - t0) / 1000))
		i=$((i + 1))
	done | median | awk -v l="$label" '{ printf "%-58s %8.2f ms\n", l, $1 / 1000 }'
}

echo "brakecalc bench ($N runs each, median, whole process; the first row is a C"
echo "hello-world started the same way, the cost included in every other row)"
BC_SAVE=$BC
BC=${HELLO:-true}
bench "baseline: C hello world" x
BC=$BC_SAVE
bench "show gillespie-car" show vehicles/gillespie-car.yaml
bench "stop (aero, response ramp integrated)" stop vehicles/mining-truck.yaml --speed 25km/h --mu 0.5 --grade -9%
bench "ideal, 25 rows, 2 lockup lines" ideal vehicles/surrey-fwd-car.yaml --mu 0.3,0.8
bench "efficiency --vs-mu, 100000 rows" efficiency vehicles/surrey-fwd-car.yaml --vs-mu --mu-step 0.00002 --mu-max 2 -f csv
bench "efficiency vs pressure, 100000 rows" efficiency vehicles/gillespie-car.yaml --pressure-step 0.07kPa --pressure-max 7MPa -f csv
bench "booster, 101 rows" booster vehicles/surrey-fwd-car.yaml --target-decel 1g --pedal-force 290N --pedal-force-step 5N
bench "proportion --optimize gillespie-car" proportion vehicles/gillespie-car.yaml --optimize
bench "stop --circuit-failure front --mu 0.2, mining truck" stop vehicles/mining-truck.yaml --speed 30km/h --circuit-failure front --mu 0.2
bench "retarder, mining truck" retarder vehicles/mining-truck.yaml
bench "air, mining truck (15 applications)" air vehicles/mining-truck.yaml
bench "air --applications 100000, CSV" air vehicles/mining-truck.yaml --pressure 0.6MPa --applications 100000 -f csv
bench "check ece-r13h (2 loads, adhesion sweeps)" check vehicles/gillespie-car.yaml --standard ece-r13h
bench "stop --mu capped at the supply, mining truck" stop vehicles/mining-truck.yaml --speed 25km/h --mu 0.9 --grade -9%
bench "check fmvss105-gillespie (4 triangles, 4 partial failures)" check vehicles/surrey-fwd-car.yaml --standard fmvss105-gillespie --set hydraulics.booster.ratio=2.96
bench "size --booster-failure (2 bisections)" size vehicles/surrey-fwd-car.yaml --booster-failure
bench "proportion --optimize, load-sensing valve" proportion tests/cli/data/load-sensing-car.yaml --optimize
bench "proportion --optimize, inertia valve" proportion tests/cli/data/inertia-car.yaml --optimize
bench "check fmvss135 (4 stops)" check vehicles/surrey-fwd-car.yaml --standard fmvss135 --set hydraulics.booster.ratio=2.96
bench "diagram --kind force (triangles)" diagram vehicles/gillespie-car.yaml
bench "diagram --kind adhesion" diagram vehicles/gillespie-car.yaml --kind adhesion
bench "proportion --optimize --also-gain-ratio (3 variables)" proportion tests/proportion/no-valve-passes.yaml --optimize --also-gain-ratio
bench "bias, default sweep (21 speeds), PoliTo" bias vehicles/polito-fsae.yaml
bench "thermal, one stop with the surface estimate, Surrey" thermal vehicles/surrey-fwd-car.yaml --speed 100km/h --decel 0.8g
bench "thermal --preset ece-r13-type1 M2 (15 stops, cold twins)" thermal vehicles/surrey-fwd-car.yaml --preset ece-r13-type1 --category M2 --max-speed 100km/h --hot-stop 80km/h
bench "thermal --preset ece-r13-type2, mining truck (720 s)" thermal vehicles/mining-truck.yaml --preset ece-r13-type2
bench "check ece-r13-type1 N3, mining truck" check vehicles/mining-truck.yaml --standard ece-r13-type1 --category N3 --max-speed 50km/h --hot-stop 40km/h
bench "stop --mu at 110 km/h with downforce, PoliTo (quadrature)" stop vehicles/polito-fsae.yaml --speed 110km/h --mu 1.4
bench "efficiency vs pressure, 100000 rows, JSON" efficiency vehicles/gillespie-car.yaml --pressure-step 0.07kPa --pressure-max 7MPa -f json
bench "report gillespie-car --no-monte-carlo (34 parts, HTML)" report vehicles/gillespie-car.yaml --no-monte-carlo
bench "report gillespie-car (37 parts, 3 x 100000 samples, HTML)" report vehicles/gillespie-car.yaml
bench "report gillespie-car -f json" report vehicles/gillespie-car.yaml -f json
bench "size --balance-bar, MIT" size tests/cli/data/mit-fsae.yaml --balance-bar --front-share 0.708146 --target-decel 14.819m/s^2 --pedal-force 1000N
echo
echo "optimizer wall time and objective evaluations as reported (median of $N):"
for f in vehicles/gillespie-car.yaml tests/cli/data/load-sensing-car.yaml tests/cli/data/inertia-car.yaml \
	tests/proportion/valve-essential.yaml tests/proportion/no-valve-passes.yaml; do
	i=0
	while [ $i -lt "$N" ]; do
		"$BC" proportion "$f" --optimize -f json 2>/dev/null | awk '/"wall_time"/ { gsub(/,/, "", $2); print $2 * 1000 }'
		i=$((i + 1))
	done | median | awk -v l="$f" '{ printf "  %-56s %8.2f ms", l, $1 }'
	"$BC" proportion "$f" --optimize -f json 2>/dev/null | awk '/"evaluations"/ { gsub(/,/, "", $2); printf "  %6d evaluations\n", $2 }'
done
echo
echo "Monte Carlo, efficiency --vs-mu (10 friction values per sample), gillespie-car,"
echo "tolerances on the rear gain and the CG height; samples per second (best of 3):"
MC="efficiency vehicles/gillespie-car.yaml --vs-mu --tolerance brakes.rear.gain=sigma:10% --tolerance loads.gvwr.cg_height=sigma:1in -f json"
for j in 1 2; do
	for np in "" --no-percentiles; do
		n=$((j * 5000000))
		best=0
		for r in 1 2 3; do
			s=$("$BC" $MC --monte-carlo $n -j $j $np | awk '/"seconds"/ { gsub(/,/, "", $2); print $2 }')
			best=$(awk -v n=$n -v s="$s" -v b=$best 'BEGIN { r = n / s; print (r > b ? r : b) }')
		done
		awk -v j=$j -v np="${np:-with percentiles}" -v n=$n -v b=$best \
			'BEGIN { printf "  -j %d, %-18s %9d samples  %6.2f M samples/s\n", j, np, n, b / 1e6 }'
	done
done
best=0
for r in 1 2 3; do
	s=$("$BC" efficiency vehicles/gillespie-car.yaml --lockup-risk --road-mu uniform:0.2,0.9 --monte-carlo 10000000 \
		--tolerance brakes.rear.gain=sigma:10% -f json | awk '/"seconds"/ { gsub(/,/, "", $2); print $2 }')
	best=$(awk -v s="$s" -v b=$best 'BEGIN { r = 1e7 / s; print (r > b ? r : b) }')
done
awk -v b=$best 'BEGIN { printf "  lockup risk (1 friction draw, 1 demand draw), all cores  %6.2f M samples/s\n", b / 1e6 }'
echo
echo "Monte Carlo on the 3-S2 tractor-semitrailer (SPEC 4.15): the first lock's kind"
echo "(steering, jackknife, trailer swing) on 10 friction values per sample, tolerances"
echo "on a drive gain, a trailer push-out and the trailer's CG height (best of 3):"
for j in 1 2; do
	best=0
	for r in 1 2 3; do
		s=$("$BC" efficiency vehicles/tractor-semitrailer-3s2.yaml --vs-mu --no-percentiles --monte-carlo 2000000 -j $j \
			--tolerance units.tractor.axles.drive1.brakes.gain=sigma:10% \
			--tolerance units.semitrailer.axles.trailer1.brakes.pushout_pressure=sigma:1psi \
			--tolerance loads.laden.semitrailer.cg_height=sigma:3in -f json | awk '/"seconds"/ { gsub(/,/, "", $2); print $2 }')
		best=$(awk -v s="$s" -v b=$best 'BEGIN { r = 2e6 / s; print (r > b ? r : b) }')
	done
	awk -v j=$j -v b=$best 'BEGIN { printf "  -j %d  %6.2f M samples/s\n", j, b / 1e6 }'
done
echo
echo "Monte Carlo at a speed (SPEC 4.17; aim: within 20 % of zero speed): PoliTo,"
echo "bar share sigma 0.02, 10 friction values per sample, -j 1 (best of 3):"
for sp in 0km/h 110km/h; do
	best=0
	for r in 1 2 3; do
		s=$("$BC" efficiency vehicles/polito-fsae.yaml --vs-mu --no-percentiles --monte-carlo 2000000 -j 1 --speed $sp \
			--tolerance hydraulics.balance_bar.front_share=sigma:0.02 -f json | awk '/"seconds"/ { gsub(/,/, "", $2); print $2 }')
		best=$(awk -v s="$s" -v b=$best 'BEGIN { r = 2e6 / s; print (r > b ? r : b) }')
	done
	awk -v sp=$sp -v b=$best 'BEGIN { printf "  --speed %-8s  %6.2f M samples/s\n", sp, b / 1e6 }'
done
echo
echo "proportion --monte-carlo 1000000 (4 triangles per sample), all cores:"
bench "proportion --monte-carlo 1000000" proportion vehicles/gillespie-car.yaml --monte-carlo 1000000 --tolerance brakes.rear.gain=sigma:5%
