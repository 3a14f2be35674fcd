brakecalc: 1
wheelbase: 2.75 m
tire_radius: 0.3 m
loads: [ laden
brakes:
  front: { gain: 200 N*m/MPa }
  rear: { gain: 50 N*m/MPa }
