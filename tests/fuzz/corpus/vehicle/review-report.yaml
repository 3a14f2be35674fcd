# A car for the design-review report: its sources,
# review speeds and booster target.
brakecalc: 1
name: review car
source: [Gillespie 1992, "Surrey ENG3170"]
wheelbase: 2.75 m
tire_radius: 0.3 m
loads:
  laden: { mass: 1635 kg, front_fraction: 0.55, cg_height: 0.52 m }
brakes:
  front: { count: 2, gain: 20 in*lbf/psi }
  rear: { count: 2, gain: 14 in*lbf/psi }
review:
  standards: [ece-r13h]
  stop_speeds: [30 km/h, 60 mph]
  booster: { target_decel: 0.8 g, pedal_force: 290 N }
