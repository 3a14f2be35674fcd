brakecalc: 1
wheelbase: 2.75 m
tire_radius: 0.3 m
loads:
  laden: { mass: 1635 kg, front_fraction: 0.55, cg_height: 0.52 m }
brakes:
  front:
    type: drum
    piston_diameter: 22 mm
    effective_radius: 120 mm
    shoes: { layout: leading-trailing, actuation_arm: 200 mm, normal_arm: 160 mm, friction_arm: 100 mm, lining_friction: 0.4 }
    thermal: { rotor: { mass: 9 kg, specific_heat: 460 J/kg/K }, fade_friction: [[100 degC, 0.4], [500 degC, 1.7]] }
  rear: { gain: 50 N*m/MPa }
