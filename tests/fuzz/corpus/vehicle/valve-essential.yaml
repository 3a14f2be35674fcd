# Constructed for the optimizer tests: a light truck whose laden load sits far
# aft with a high CG. Without a valve the FMVSS 105 triangles fail (smallest
# margin -6.8 %); a fitted valve passes them (+2.1 %).
brakecalc: 1
name: constructed light truck, valve essential
wheelbase: 3.3 m
tire_radius: 0.36 m
loads:
  gvwr: { mass: 3000 kg, front_fraction: 0.45, cg_height: 0.75 m }
  lightly_loaded: { mass: 2000 kg, front_fraction: 0.60, cg_height: 0.65 m }
brakes:
  front: { gain: 30 in*lbf/psi }
  rear: { gain: 20 in*lbf/psi }
