# Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992, ch. 3, braking-efficiency
# example ("Weights: Wf = 2210 lb, Wr = 1864 lb ... Front brake gain = 20 in-lb/psi,
# Rear brake gain = 14 in-lb/psi, Proportioning valve design = 290/0.3").
# The copy of the chapter used lost h, L and r; h = 20.5 in, L = 108.5 in and r = 12.11 in
# reproduce its efficiency table (100-700 psi).
# The lightly_loaded condition is ASSUMED (driver only: 3300 lbf, 58 % front,
# CG 1 in lower); the book gives only the loaded vehicle.
brakecalc: 1
name: Gillespie ch.3 passenger car
# The sources of every number below (SPEC 4.18: the report lists them).
source:
  - "Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992, ch. 3 (the braking-efficiency example and its table)"
wheelbase: 108.5 in
tire_radius: 12.11 in
loads:
  gvwr:
    weight: 4074 lbf
    front: 2210 lbf
    cg_height: 20.5 in
  lightly_loaded:
    weight: 3300 lbf
    front_fraction: 0.58
    cg_height: 19.5 in
brakes:
  front: { count: 2, gain: 20 in*lbf/psi }
  rear: { count: 2, gain: 14 in*lbf/psi }
proportioning: { knee: 290 psi, slope: 0.3 }
# simulate: wheel inertia ASSUMED (Gillespie gives none): the Surrey report's
# 1.4 and 1.8 kg*m^2 per axle for a comparable saloon; the default tyre.
wheel_inertia: { front: 1.4 kg*m^2, rear: 1.8 kg*m^2 }
# Design review: the FMVSS 105 triangles Gillespie draws, and ECE R13-H.
review: { standards: [fmvss105-gillespie, ece-r13h] }
# In-use tolerances for the Monte Carlo (README's tolerance analysis): a 10 %
# scatter of the rear brake gain and an inch of CG height. ASSUMED spreads
# (Gillespie gives none), so that the design review has its tolerance section.
tolerances:
  brakes.rear.gain: { sigma: 10 % }
  loads.gvwr.cg_height: { sigma: 1 in }
# Lockup risk (Gillespie Fig 3.16, Gillespie's demand statistics as the
# default): roads of friction 0.2-0.9, uniform (ASSUMED, as the README's example).
lockup_risk: { road_mu: "uniform:0.2,0.9" }
