brakecalc: 1
wheelbase: 60 in
tire_radius: 8 in
loads:
  race: { mass: 340 kg, front_fraction: 0.5, cg_height: 10 in }
brakes:
  front: { gain: 200 N*m/MPa }
  rear: { gain: 50 N*m/MPa }
friction: { load: { reference_load: 1000 N, sensitivity: -1 } }
