brakecalc: 1
wheelbase: 1.525 m
tire_radius: 0.235 m
loads:
  race: { mass: 275 kg, front_fraction: 0.47, cg_height: 0.245 m }
brakes:
  front: { gain: 200 N*m/MPa }
  rear: { gain: 50 N*m/MPa }
driveline: { driven: [rear, rear], torque_split: [0, 1], engine_braking: 20 N*m, gear_ratios: [2.0] }
