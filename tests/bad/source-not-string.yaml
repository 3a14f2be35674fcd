brakecalc: 1
wheelbase: 2.75 m
tire_radius: 0.3 m
loads:
  laden: { mass: 1635 kg, front_fraction: 0.55, cg_height: 0.52 m }
brakes:
  front: { gain: 200 N*m/MPa }
  rear: { gain: 50 N*m/MPa }
source: [Gillespie 1992, { page: 47 }]
