# University of Surrey ENG3170 brake-system design report, FWD
# passenger car: laden 1635 kg and unladen 1300 kg, both taken 55:45 as the
# report does (its own passenger placement would move the laden split), h 0.52 m,
# L 2.75 m, r 0.3 m. Discs: front 56 mm pistons at 135 mm, rear 31 mm at 110 mm,
# pad friction 0.3 (C* = 0.6). Master cylinder 23.8 mm, pedal ratio 5, 11 in
# vacuum booster at 0.4 bar; fluid compliance 10 cm^3 at 100 bar. No valve.
brakecalc: 1
name: Surrey ENG3170 FWD passenger car
# The sources of every number below (SPEC 4.18: the report lists them).
source:
  - "University of Surrey ENG3170 brake-system design report, FWD passenger car"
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
    piston_diameter: 56 mm
    pistons: 1
    effective_radius: 135 mm
    pad_friction: 0.3
    # Brake temperatures (SPEC 4.16). The report gives the effective radius
    # only (135 mm). ASSUMED: a pad 50 mm tall, so the rubbed annulus runs
    # from 110 to 160 mm (rotor diameter 320 mm, swept pi (0.16^2 - 0.11^2)
    # x 2 faces = 0.0848 m^2); a vented rotor of two 9 mm cheeks with vanes
    # filling 30 % of a 10 mm gap (28 mm thick): (2 x 9 + 0.3 x 10) mm x
    # 0.0424 m^2 x 7288 kg/m^3 = 6.5 kg. Rotor and pad properties are the
    # PC-BRAKE example's cast iron and lining (Limpert & Gamero: rotor c 0.1
    # BTU/lbm/F, k 28 BTU/(h ft F), rho 455 lbm/ft^3; pad 0.35, 0.7, 127),
    # which give gamma = 0.865. Convection on the faces and rim (0.113 m^2)
    # by the correlation of SPEC 4.16. No source gives an emissivity or a
    # fade curve for this car: none is given (no radiation, no fade).
    thermal:
      rotor: { mass: 6.5 kg, specific_heat: 0.1 BTU/lbm/degF, density: 455 lbm/ft^3,
               conductivity: 28 BTU/h/ft/degF, diameter: 320 mm, thickness: 28 mm,
               swept_area: 0.0848 m^2, faces: 2 }
      pad: { density: 127 lbm/ft^3, specific_heat: 0.35 BTU/lbm/degF, conductivity: 0.7 BTU/h/ft/degF }
      convection: { area: 0.113 m^2 }
  rear:
    type: disc
    count: 2
    piston_diameter: 31 mm
    pistons: 1
    effective_radius: 110 mm
    pad_friction: 0.3
    # ASSUMED as the front: a pad 40 mm tall (90 to 130 mm, diameter 260 mm,
    # swept 2 x pi (0.13^2 - 0.09^2) = 0.0553 m^2), a solid 10 mm rotor
    # (0.0277 m^2 x 10 mm x 7288 kg/m^3 = 2.0 kg), convection on the faces
    # and rim (0.064 m^2).
    thermal:
      rotor: { mass: 2.0 kg, specific_heat: 0.1 BTU/lbm/degF, density: 455 lbm/ft^3,
               conductivity: 28 BTU/h/ft/degF, diameter: 260 mm, thickness: 10 mm,
               swept_area: 0.0553 m^2, faces: 2 }
      pad: { density: 127 lbm/ft^3, specific_heat: 0.35 BTU/lbm/degF, conductivity: 0.7 BTU/h/ft/degF }
      convection: { area: 0.064 m^2 }
hydraulics:
  pedal_ratio: 5
  master_cylinder_diameter: 23.8 mm
  booster: { diameter: 11 in, vacuum: 0.4 bar }
  compliance: { volume: 10 cm^3, pressure: 100 bar }
# simulate: the report's Q2 wheel inertias (1.4 and 1.8 kg*m^2, front and rear,
# from a solid-cylinder estimate) and its Appendix E3 Pacejka tyre (the default).
wheel_inertia: { front: 1.4 kg*m^2, rear: 1.8 kg*m^2 }
# Design review: ECE R13-H (an M1 car) and the FMVSS 105 triangles; FMVSS 135
# needs hydraulics.booster.ratio, which `brakecalc booster` computes (2.96).
# The booster the report sizes: 0.8 g at a 290 N pedal force (the Surrey
# report's Q1: its target deceleration and the driver's pedal-force limit).
review:
  standards: [ece-r13h, fmvss105-gillespie]
  booster: { target_decel: 0.8 g, pedal_force: 290 N }
