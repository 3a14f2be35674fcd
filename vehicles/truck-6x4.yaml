# Three-axle rigid truck, 6x4 (steer axle and a tandem drive bogie), US
# tandem dump truck proportions, in the N-axle form of SPEC 4.14.
#
# Weights and layout. The axle loads are the US federal limits: 34,000 lb on
# a tandem (two axles more than 40 in and not more than 96 in apart) and
# 20,000 lb on a single axle (23 CFR 658.17; quoted e.g. by calculator.academy's
# "Bridge Weight Calculator" page and Wikipedia, "Federal Bridge Gross Weight
# Formula"). The gross is the Federal Bridge Formula's
# W = 500 (L N/(N - 1) + 12 N + 36) lb for N = 3 axles spread over L = 22 ft
# (steer to last axle, 264 in): 500 (33 + 36 + 36) = 52,500 lb. With 34,000 lb
# on the bogie that leaves 18,500 lb on the steer axle (under the 20,000 lb
# single-axle limit, and within the 20,000 lb steer ratings dump trucks carry:
# analysis-inc.com, "A History and Overview of the Trucking Industry", part 3).
# Bogie spread 52 in: the spread of SPEC 4.14's walking-beam hand calculation,
# inside the 40-96 in tandem definition above; the 22 ft outer bridge then
# puts the drive axles at 212 and 264 in (wheelbase to the bogie centre 238 in).
#
# Tyres. Steer: 385/65R22.5 (Michelin XZY 3, load index 160 single = 4,500 kg
# per tyre, 19,840 lb per axle >= 18,500 lb; EU EPREL product information sheet
# 412934, https://eprel.ec.europa.eu/informationsheet/Fiche_412934_NL.pdf).
# Drive: 11R22.5 duals (Michelin XZY 3 148/145K, dual load index 145 = 2,900 kg
# per tyre, 25,570 lb per axle; EPREL sheet 409412,
# https://eprel.ec.europa.eu/informationsheet/Fiche_409412_NL.pdf).
# Rolling radii ASSUMED (no manufacturer data book was reachable): 11R22.5
# 516 mm (20.3 in, about 496 revolutions per mile, the usual published figure
# for the size); 385/65R22.5 524 mm (its nominal free radius
# (571.5 mm + 2 x 0.65 x 385 mm)/2 = 536 mm times the same 0.978
# rolling-to-free ratio as the 11R22.5).
#
# Brakes: S-cam drums, one per wheel end (count 2 per axle). Chamber force is
# effective area x pressure: a type 30 chamber has 30 in^2 (SGI Air Brake
# Manual; "Driving Commercial Vehicles" manual p. 144: 100 psi on a type 30
# gives 3,000 lb of pushrod force). Drive: 16.5 x 7 brakes, type 30 chambers.
# Steer: 16.5 x 5 brakes with type 24 chambers, the reduced-stopping-distance
# upgrade from 15 x 4 brakes and type 20 chambers (Heavy Duty Trucking, Sep
# 2014, p. 105, "typical 15-by-4-inch brake to 16.5-by-5-inch ... from a typical
# 20-square-inch chamber to a 24"). Slack length 5.5 in on both, ASSUMED
# (Freightliner's maintenance manuals ask less than 6 in with a type 36).
# Gains ASSUMED: the drive gain, 2,000 in*lbf/psi per brake, is the lower end
# of the 2,000-2,500 in*lbf/psi that the UMTRI "Factbook of the Mechanical
# Properties of the Components for Single-Unit and Articulated Heavy Trucks"
# (Fancher, Ervin, Winkler, Gillespie, UMTRI-86-12, 1986) is said to give for
# 16.5 x 7 S-cam drive brakes; the factbook's brake table itself was not read.
# It is 12.1 times the chamber-area x slack-length product, 30 in^2 x 5.5 in =
# 165 in^3. The steer gain applies the same 12.1 to 24 in^2 x 5.5 in =
# 132 in^3 (same 16.5 in drum, so the same cam-to-drum ratio): 1,600
# in*lbf/psi. Push-out (threshold) pressure 5 psi on all brakes, ASSUMED (the
# low end of the 5-10 psi usual for S-cam brakes; no source found).
# Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992, ch. 3 gives no
# numbers for a tandem: its Figs 3.12-3.13 (tractor-semitrailer efficiency
# and per-axle braking coefficient) are curves only; it names inter-axle load
# transfer as a reason heavy-vehicle efficiency falls below 1.
# Chamber volumes ASSUMED 70 in^3 (type 24) and 95 in^3 (type 30): FMVSS 121
# (49 CFR 571.121) Table V's rated volumes as recalled, not checked against
# the clause here (a type 30's displacement alone, 30 in^2 x its 2.5 in
# stroke (SGI Air Brake Manual), is 75 in^3).
#
# Bogie inter-axle load transfer C = 0.12, ASSUMED (the value SPEC 4.14's
# example uses; a torque-rod bogie; a walking beam with its brake torque
# reacted in the beam would be h_p/s, 0.3846 for a 20 in pivot on this 52 in
# spread).
#
# CG heights ASSUMED: 70 in laden (a payload of aggregate in a dump body),
# 45 in empty. Empty axle loads ASSUMED: 11,500 lb steer, 12,500 lb bogie.
brakecalc: 1
name: Three-axle rigid truck, 6x4 (US tandem dump truck)
# The sources of every number below (SPEC 4.18: the report lists them).
source:
  - "23 CFR 658.17 and the Federal Bridge Gross Weight Formula (US axle and gross weight limits)"
  - "UMTRI, Factbook of the Mechanical Properties of the Components for Single-Unit and Articulated Heavy Trucks"
  - "SGI Air Brake Manual; FMCSA CDL Manual (air brakes); \"Driving Commercial Vehicles\" manual"
  - "EU tyre label information sheets (EPREL) 409412 and 412934"
axles:
  - name: steer
    position: 0 in
    tire_radius: 524 mm
    brakes: { type: s-cam-drum, count: 2, gain: 1600 in*lbf/psi, pushout_pressure: 5 psi,
              chamber_volume: 70 in^3 }
  - name: drive1
    position: 212 in
    group: bogie
    tire_radius: 516 mm
    brakes: { type: s-cam-drum, count: 2, gain: 2000 in*lbf/psi, pushout_pressure: 5 psi,
              chamber_volume: 95 in^3 }
  - name: drive2
    position: 264 in
    group: bogie
    tire_radius: 516 mm
    brakes: { type: s-cam-drum, count: 2, gain: 2000 in*lbf/psi, pushout_pressure: 5 psi,
              chamber_volume: 95 in^3 }
groups:
  bogie: { load_transfer: 0.12 }
loads:
  laden:
    role: gvwr
    axle_loads: { steer: 18500 lbf, bogie: 34000 lbf }
    cg_height: 70 in
  empty:
    role: lightly_loaded
    axle_loads: { steer: 11500 lbf, bogie: 12500 lbf }
    cg_height: 45 in
# Air supply (brakecalc air). Supply 120 psi: the governor unloads the
# compressor at 120-145 psi (SGI Air Brake Manual, "Basic air brake system",
# https://www.sgi.sk.ca/air-brake/-/knowledge_base/air-brake/basic-air-brake-system),
# the low end taken; FMVSS 121 S5.1.1.1 asks a truck's governor to cut in at
# 100 psi or more. Warning at 60 psi: the low-pressure warning must come on
# before the pressure falls below 60 psi (FMCSA CDL Manual, air brakes, as
# quoted by bigrigprep.com "Low-Pressure Warning Devices"; smartdrivetest.com:
# 60 psi, 414 kPa). Spring brakes apply at 45 psi: "between 20 and 45 psi"
# (same CDL Manual page), "below 45 psi (310 kPa)" (smartdrivetest.com); the
# upper end, where they first apply, taken. Reservoir ASSUMED 120 L: the
# chambers total 2 x 70 + 4 x 95 = 520 in^3 (8.52 L), so 120 L is 14.1 times
# that, above the 12 times FMVSS 121 S5.1.2.1 asks of the service and supply
# reservoirs together (clause quoted in NHTSA interpretation aiam1545).
air_system: { supply_pressure: 120 psi, warning_pressure: 60 psi, spring_apply_pressure: 45 psi,
              reservoir_volume: 120 L }
