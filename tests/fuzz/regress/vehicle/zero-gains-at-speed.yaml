brakecalc: 1
wheelbase: 1.75 m
tire_radius: 0.3 m
loads:
  laden: { mass: 1635 kg, front_fraction: 0.55, cg_height: 4.52 m }
brakes:
  front: { gain: 000 N*m/MPa }
  rear: { gain: 00 N*m/MPa }
proportioning: { knee: 1580 psi, slope: 0.3 }
