brakecalc: 1
wheelbase: 2.75 m
tire_radius: 0.3 m
loads:
  laden: { mass: 1635 kg, front_fraction: 0.55, cg_height: 0.52 m }
brakes:
  front: { gain: 200 N*m/MPa }
  rear:
    type: drum
    piston_diameter: 20 mm
    effective_radius: 115 mm
    shoes: { actuation_arm: 0.1 m, normal_arm: 0.02 m, friction_arm: 0.1 m, lining_friction: 0.3 }
