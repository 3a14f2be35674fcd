brakecalc: 1
wheelbase: 2.75 m
tire_radius: 0.3 m
loads:
  laden: { mass: 1635 kg, front_fraction: 0.55, cg_height: 0.52 m }
brakes:
  front:
    gain: 200 N*m/MPa
    thermal: { rotor: { mass: 6 kg, specific_heat: 460 J/kg/K }, convection: { area: 0.1 m^2 } }
  rear: { gain: 50 N*m/MPa }
