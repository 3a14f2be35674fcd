# Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992, ch. 3, stopping examples
# 1 and 2: a 3635 lb vehicle braking from 60 mph with 2000 lb of brake force;
# example 2 adds aerodynamic drag with drag factor C = 0.00935 lb*s^2/ft^2.
# The book gives no geometry or brakes for this vehicle: the axle split, CG
# height, wheelbase, tyre radius and brake gains below are ASSUMED (a typical
# light truck) so that the file is complete; the stop examples use --force.
brakecalc: 1
name: Gillespie ch.3 light truck (stopping examples)
# The sources of every number below (SPEC 4.18: the report lists them).
source:
  - "Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992, ch. 3 (stopping examples 1 and 2)"
wheelbase: 125 in
tire_radius: 14 in
loads:
  curb:
    weight: 3635 lbf
    front_fraction: 0.56
    cg_height: 27 in
brakes:
  front: { count: 2, gain: 22 in*lbf/psi }
  rear: { count: 2, gain: 12 in*lbf/psi }
aero: { drag_factor: 0.00935 lbf*s^2/ft^2 }
# simulate: wheel inertia ASSUMED, 2.0 and 2.4 kg*m^2 per axle (larger wheels
# than the car's); the default (passenger-car) tyre.
wheel_inertia: { front: 2.0 kg*m^2, rear: 2.4 kg*m^2 }
# Design review: ECE R13 for N1 light goods vehicles.
review: { standards: [ece-r13-n1] }
