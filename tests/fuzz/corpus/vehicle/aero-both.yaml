brakecalc: 1
wheelbase: 2.75 m
tire_radius: 0.3 m
loads:
  laden: { mass: 1635 kg, front_fraction: 0.55, cg_height: 0.52 m }
brakes:
  front: { gain: 200 N*m/MPa }
  rear: { gain: 50 N*m/MPa }
aero: { drag_factor: 0.01 lbf*s^2/ft^2, drag_coefficient: 0.3, frontal_area: 2 m^2 }
