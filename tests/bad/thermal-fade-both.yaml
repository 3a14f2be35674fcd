brakecalc: 1
wheelbase: 2.75 m
tire_radius: 0.3 m
loads:
  laden: { mass: 1635 kg, front_fraction: 0.55, cg_height: 0.52 m }
brakes:
  front:
    type: disc
    piston_diameter: 56 mm
    effective_radius: 135 mm
    pad_friction: 0.4
    thermal: { rotor: { mass: 6 kg, specific_heat: 460 J/kg/K }, fade: [[100 degC, 1]], fade_friction: [[100 degC, 0.4]] }
  rear: { gain: 50 N*m/MPa }
