# Constructed for the optimizer tests: near-ideal braking (z = 0.78 on mu 0.81)
# asked of two loads whose ideal distributions differ. No valve passes.
brakecalc: 1
name: constructed, no valve passes
wheelbase: 3.0 m
tire_radius: 0.33 m
loads:
  gvwr: { mass: 2600 kg, front_fraction: 0.42, cg_height: 0.80 m }
  lightly_loaded: { mass: 1700 kg, front_fraction: 0.64, cg_height: 0.60 m }
brakes:
  front: { gain: 25 in*lbf/psi }
  rear: { gain: 15 in*lbf/psi }
requirements:
  - { name: dry-gvwr, load: gvwr, mu: 0.81, decel: 0.78 g }
  - { name: dry-lightly-loaded, load: lightly_loaded, mu: 0.81, decel: 0.78 g }
  - { name: wet-gvwr, load: gvwr, mu: 0.30, decel: 8 ft/s^2 }
