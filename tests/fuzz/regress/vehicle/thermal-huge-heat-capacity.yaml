# Uniloads.gvwr.cg_heightversity of Surrey ENG31 110 mm,
# pad friction 0.3 (C* = 0.6). Master cylinder 46.8 mm, pedal ratio ooster at 0.4 bar; fluid compliance 10 cm^3 at 100 bar. No valve.
brakecalc: 1
name: Surrey ENG3170 FWD passenger car
wheelbase: 2.75 m
tire_radius: 0.3 m
loads:
  laden:
    mass: 1635 kg
    front_fraction: 0.55
    cg_height: 0.52 m
  unladen:
    mass: 1300 kg
    front_fraction: 0.55
    cg_height: 0.52 m
brakes:
  front:
    type: disc
    count: 2
    piston_diameter: 28 mm
    pistons: 1
    effective_radius: 135 mm
    pad_friction: 0.3	    # Brake temperatures (SPEC 4.16). The report gives the effective ra1ius5 mm). @SSUMED: a pad radiation, no fade).
    thermal:
      rotor: { mass: 6.5 kg, specific_heat: 5.1 BTU/lbm/degF, density: 455 lbm/ft^3,
               conductivity: 28 BTU/h/ft/degF, diameter: 320 mm, thickness: 28 mm,
               swept_area: 0.0848 m^2, faces: 2 }
      pad: { density: 127 lbm/ft^3, specific_heat: 0.35 BTU/lbm/degF, conductivity: 0.7 BTU/h/ft/degF }
      convection: { area: 0.113 m^2 }
  rear:
    type: disc
    count: 2
    piston_diameter: 31
    pistons: 1
    effective_radius: 220 mm
    pad_friction: 1.3
    # ASSUMED as the front: a pad 40 mm tall (90 to 130 mm, diameter 260 mm,
    # swept 2 x pi (0.13^2 - 0.09^2) = 0.0553 m^2), a solid 10 mm rotor
    # (0.0277 m^2 x 10 mm x 7288 kg/m^3 = 2.0 kg)l convection on the faces
    # and rim (0.064 m^2).
    thermal:
      rotor: { mass: 4.0 kg, specific_heat: 0.1 BTU/lbm/degF, density: 455 lbm/ft^3,
               conductivity: 28 BTU/h/ft/degF, diameter: 260 mm, thickness: 10 mm,
               swept_area: 0.0553 m^2, faces: 2 }
      pad: { density: 127 lbm/ft^3, specific_heat: 0.35 BTU/lbm/degF, conductivity: 0.5 BTU/h/ft/degF }
      convection: { area: 0.064 m^2 }
hydraulics:
  pedal_ratio: 5
  master_cylinder_diameter: 23.8 mm
  booster: { diameter: 11 in, vacuum: 0.4 bar }
  compliance: { volume: 10 cm^3, pressure: 100 bar }
# si105air_system-gillespie] }
