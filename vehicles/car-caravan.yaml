# Passenger car towing a single-axle (centre-axle) touring caravan on a tow
# ball, in the combination form of SPEC 4.15 (coupling type `hitch`). The
# caravan is UNBRAKED in this file: its overrun brakes are ASSUMED absent
# (disconnected), the worst case for the car. A real caravan of this weight
# has overrun brakes by law (an unbraked trailer is limited to 750 kg in the
# UK and EU, trailer category O1; not checked against the regulation's text
# here); the quasi-static, pressure-driven model has no way to drive an
# overrun brake from the hitch force anyway, so "absent" is the case it can
# represent. Every number is sourced or marked ASSUMED.
#
# CAR: the University of Surrey ENG3170 brake-system design report's FWD
# saloon, as /work/main/vehicles/surrey-fwd-car.yaml has it: laden 1635 kg and
# unladen 1300 kg, both 55:45 front:rear, CG height 0.52 m, wheelbase 2.75 m,
# tyre rolling radius 0.3 m; discs front 56 mm piston at 135 mm, rear 31 mm
# at 110 mm, pad friction 0.3 (C* = 0.6); master cylinder 23.8 mm, pedal
# ratio 5, 11 in vacuum booster at 0.4 bar, compliance 10 cm^3 at 100 bar.
# In the axles form: front at 0, rear at 2.75 m, CG 0.45 x 2.75 = 1.2375 m
# behind the front axle (55 % of the weight on the front axle).
# Gains (SPEC 4.5, G = C* x pistons x pi d^2/4 x r_eff): front 0.6 x 2.4630e-3
# m^2 x 0.135 m = 1.9950e-4 m^3 = 199.50 N*m/MPa per brake; rear 0.6 x
# 7.5477e-4 m^2 x 0.110 m = 4.9815e-5 m^3 = 49.81 N*m/MPa. No push-out (the
# report gives none: 0), no proportioning valve.
#
# HITCH: tow ball 1.05 m behind the rear axle, position 3.80 m from the front
# axle, ASSUMED (a saloon's rear overhang plus the ball's reach; no drawing of
# the Surrey car exists; Australian tow vehicles, utes and 4x4s with long rear
# overhangs, average 1.24 m: C. Rivers, GORV magazine no. 25, p. 34, "Minimising
# hitch overhang is essential", an upper reference). Height 0.40 m: the tow
# ball must be 350-420 mm above the ground with the car laden (EC Directive
# 94/20/EC / UN R55, as stated by trailertrek.co.uk, "Towball heights", and
# Coachman's FAQ, coachman.co.uk/faq) and the caravan's coupling 385-455 mm
# with the caravan at its MTPLM (same sources); 0.40 m lies in both ranges, as
# a coupled pair must. ASSUMED the same height for both load conditions.
#
# CARAVAN: Bailey Pursuit 540-5 (2015), single axle: MRO 1182 kg, MTPLM
# 1,394 kg, shipping length 7.38 m, internal length 5.71 m, width 2.23 m,
# height 2.61 m (Caravan magazine review, "Key Features",
# https://www.outandaboutlive.co.uk/caravans/reviews/caravans/details/bailey-pursuit-540-5-caravan-review/900168).
# Axle 4.60 m behind the hitch, ASSUMED: no Bailey drawing was reachable; the
# shipping length includes the A-frame, so with the body about 6.0 m long
# (internal 5.71 m plus walls and lockers, ASSUMED) the A-frame and hitch
# take about 1.4 m and the body's middle is about 1.4 + 3.0 = 4.4 m behind the
# ball; touring caravans carry their axle a little behind the body's middle.
# Nose weight 7 % of the laden weight: "noseweight in the region of 5% to 7% of
# the actual laden weight of the caravan is safe" (NCC Caravan Towing Guide,
# p. 11, ncc.paperturn-view.com/towing-guide); the legal minimum is 4 % or
# 25 kg (Practical Caravan, "Technical terms explained", 16 Apr 2020). The
# Bath car-trailer study found 6-8 % best (drive.com.au, "How to avoid trailer
# trouble", 2009). The upper end taken.
# STATIC BALANCE (z = 0), laden: caravan W_s = 1394 kg at a_s = 4.278 m
# behind the ball, support L_s = 4.60 m: V = W_s (L_s - a_s)/L_s
# = 1394 x 0.322/4.60 = 97.58 kg on the ball (7.0 %), axle 1296.42 kg.
# Car: d_5 = l_t - x_hitch = 2.75 - 3.80 = -1.05 m (the hitch is behind the
# rear support, so the nose weight unloads the front axle):
# front = [W_t (l_t - a_t) + V d_5]/l_t = [1635 x 1.5125 - 97.58 x 1.05]/2.75
# = (2472.94 - 102.46)/2.75 = 861.99 kg (899.25 kg solo), rear = 1635 + 97.58
# - 861.99 = 870.59 kg (735.75 kg solo).
# Lightly loaded: car 1300 kg (unladen, 55:45), caravan at its MRO 1182 kg
# with its CG ASSUMED at the same 4.278 m (nose weight 82.74 kg, 7.0 %).
# Weight ratios (NCC TowCheck, towcheck.co.uk: caravan MTPLM up to 85 % of the
# car's kerbweight for the inexperienced, 100 % for the experienced): 1394/1300
# = 107 %, beyond both guidelines, and 1182/1300 = 91 %. The outfit is a test
# case, not a recommended match (a heavier tow car, or a lighter caravan such
# as a 750 kg unbraked micro-tourer, would be).
# Caravan CG heights ASSUMED: 0.95 m laden, 0.90 m at MRO (floor about 0.5 m
# up, body 2.61 m tall overall, mass concentrated in chassis, floor and
# furniture; no measurement found).
# Caravan tyre rolling radius 0.31 m ASSUMED (a 185R14C-size tyre,
# 651 mm nominal diameter; it does not matter while the axle is unbraked).
#
# UNBRAKED AXLE: brakes { count: 2, gain: 0 N*m/MPa } (no type: a bare gain).
# The loader (src/io/load_axles.c, load_brake_spec) accepts it: `type` must be
# disc, drum or s-cam-drum if given ("type: gain" is an error), a `gain` without
# `type` makes a bare-gain brake, and the gain is range-checked R_NONNEG
# (>= 0). Every axle must have `brakes` ("missing key 'brakes'" otherwise).
# With gain 0 the axle's force and f_j are 0 at every pressure, so it never
# sets max f_j and never locks: the caravan is carried by the car through H.
brakecalc: 1
name: Surrey FWD car towing an unbraked single-axle caravan (Bailey Pursuit 540-5)
# The sources of every number below (SPEC 4.18: the report lists them).
source:
  - "University of Surrey ENG3170 brake-system design report (the car)"
  - "Out and About Live, \"Bailey Pursuit 540-5 caravan review\" (the caravan's weights)"
units:
  - name: car
    axles:
      - name: front
        position: 0 m
        tire_radius: 0.3 m
        brakes: { type: disc, count: 2, piston_diameter: 56 mm, pistons: 1,
                  effective_radius: 135 mm, pad_friction: 0.3 }
      - name: rear
        position: 2.75 m
        tire_radius: 0.3 m
        brakes: { type: disc, count: 2, piston_diameter: 31 mm, pistons: 1,
                  effective_radius: 110 mm, pad_friction: 0.3 }
    coupling: { type: hitch, position: 3.80 m, height: 0.40 m }
  - name: caravan
    axles:   # position from the hitch (coupling) point, rearwards
      - name: van_axle
        position: 4.60 m
        tire_radius: 0.31 m
        brakes: { count: 2, gain: 0 N*m/MPa }
loads:
  laden:
    role: gvwr
    car: { mass: 1635 kg, cg_position: 1.2375 m, cg_height: 0.52 m }
    caravan: { mass: 1394 kg, cg_position: 4.278 m, cg_height: 0.95 m }
  unladen:
    role: lightly_loaded
    car: { mass: 1300 kg, cg_position: 1.2375 m, cg_height: 0.52 m }
    caravan: { mass: 1182 kg, cg_position: 4.278 m, cg_height: 0.90 m }
# The car's hydraulics (for `booster` and pedal-force modes), as in
# surrey-fwd-car.yaml. SPEC 4.15 does not say where a unit's hydraulics go in a
# combination file; top level is the two-axle files' place (only the car has
# any).
hydraulics:
  pedal_ratio: 5
  master_cylinder_diameter: 23.8 mm
  booster: { diameter: 11 in, vacuum: 0.4 bar }
  compliance: { volume: 10 cm^3, pressure: 100 bar }
