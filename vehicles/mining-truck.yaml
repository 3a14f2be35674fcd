# Mining dump truck with S-cam air drum brakes, from "Virtual Prototype and
# Experiment Study on Mining Truck Air Brake System".
# Mass 48,460 kg as its eq 15 uses; its measured axle loads 17,620 / 30,920 kg
# add up to 48,540 kg, so the front fraction is taken from them: 17620/48540 =
# 0.363. Tyre 18.00-25, R1 = 808.5 mm (Table 3).
# Brakes: two per axle. The paper's totals, 29,594 N*m front at 0.63 MPa and
# 52,819 N*m rear at 0.64 MPa, are 2 x gain x pressure, and its field stops
# (Table 8, 0.21-0.24 g at 0.61-0.66 MPa) follow from two (tests/cli/run.sh).
# Gains: the paper's quoted torque constants, 23,487 and 41,264 N*m/MPa per
# brake, are what every computation uses. The shoe geometry of its Tables 1 and
# 2 (Table 2 is headed "front" again; it is the rear) is given beside them, and
# `brakecalc show` prints what eq 1-10 make of it: with eq (8) as printed and the
# chamber's "r = 205 mm" read as its diameter, 38,083 and 42,145 N*m/MPa (1.62
# and 1.02 times the quoted constants); no reading found reproduces the quoted
# pair (their ratio is 1.76, the geometry's 1.11).
# Spring (emergency) brakes: the service torque at 0.62 MPa, 14.56 and 25.58
# kN*m per brake (the paper's "14.56 kN" is that torque), with the Table 13
# emergency response averages. Service response: Table 12 averages.
# Wet-road valve: halves the front pressure. Retarder: Table 10 test 001 (high
# gear, 0.048 g at 38.85 km/h).
# The CG height and the wheelbase are not in the paper: ASSUMED 1.6 m and 4.5 m.
brakecalc: 1
name: Mining dump truck (Virtual Prototype and Experiment Study on Mining Truck Air Brake System)
# The sources of every number below (SPEC 4.18: the report lists them).
source:
  - "\"Virtual Prototype and Experiment Study on Mining Truck Air Brake System\" (masses, brakes, air system, field stops of Table 8)"
wheelbase: 4.5 m
tire_radius: 808.5 mm
loads:
  full:
    mass: 48460 kg
    front_fraction: 0.363
    cg_height: 1.6 m
brakes:
  front:
    type: s-cam-drum
    count: 2
    gain: 23487 N*m/MPa
    shoes: { chamber_diameter: 205 mm, lever_arm: 160.47 mm, cam_base_diameter: 26.2 mm,
             cam_roller_friction: 0.1, cam_roller_arm: 13.4 mm, drum_radius: 254 mm,
             lining_width: 152 mm, groove_width: 21 mm, lining_friction: 0.3,
             pivot_distance: 214.3 mm, leading_normal_arm: 334.3 mm, trailing_normal_arm: 315.6 mm,
             leading_friction_arm: 267.5 mm, trailing_friction_arm: 240.7 mm,
             theta1: 13 deg, theta2: 144 deg, psi1: 13 deg, psi2: 87 deg, psi3: 91 deg, psi4: 144 deg,
             efficiency: 0.8 }
    emergency: { torque: 14.56 kN*m, clearance_time: 0.2941 s, rise_time: 1.1717 s }
    chamber_volume: 135 in^3   # ASSUMED: FMVSS 121 Table V type 36, 135 in^3 (see air_system)
    # Brake temperatures (SPEC 4.16). From Tables 1-2: drum radius 254 mm,
    # lining 152 mm wide less the 21 mm groove, so the rubbed area is 2 pi x
    # 0.254 x 0.131 = 0.209 m^2. ASSUMED: a cast-iron drum wall 20 mm thick
    # over the lining width plus 30 mm (182 mm): 2 pi x 0.264 x 0.02 x 0.182
    # m^3 x 7288 kg/m^3 = 44 kg, outer diameter 548 mm, outer surface 2 pi x
    # 0.274 x 0.182 = 0.313 m^2 cooled by the correlation; the PC-BRAKE
    # example's cast iron (c 0.1 BTU/lbm/F, k 28 BTU/(h ft F), rho 455
    # lbm/ft^3). The paper gives no lining properties, emissivity or fade:
    # gamma is 1 (all heat to the drum, the conservative bound).
    thermal:
      rotor: { mass: 44 kg, specific_heat: 0.1 BTU/lbm/degF, density: 455 lbm/ft^3,
               conductivity: 28 BTU/h/ft/degF, diameter: 548 mm, thickness: 20 mm,
               swept_area: 0.209 m^2 }
      convection: { area: 0.313 m^2 }
  rear:
    type: s-cam-drum
    count: 2
    gain: 41264 N*m/MPa
    shoes: { chamber_diameter: 205 mm, lever_arm: 171.5 mm, cam_base_diameter: 26.2 mm,
             cam_roller_friction: 0.1, cam_roller_arm: 13.4 mm, drum_radius: 254 mm,
             lining_width: 190 mm, groove_width: 21 mm, lining_friction: 0.3,
             pivot_distance: 206.2 mm, leading_normal_arm: 334.3 mm, trailing_normal_arm: 315.6 mm,
             leading_friction_arm: 267.5 mm, trailing_friction_arm: 240.7 mm,
             theta1: 8 deg, theta2: 141 deg, psi1: 8 deg, psi2: 74 deg, psi3: 78 deg, psi4: 141 deg,
             efficiency: 0.8 }
    emergency: { torque: 25.58 kN*m, clearance_time: 0.3055 s, rise_time: 1.4344 s }
    chamber_volume: 135 in^3   # ASSUMED: FMVSS 121 Table V type 36, 135 in^3 (see air_system)
    # As the front, lining 190 mm less 21 mm: 2 pi x 0.254 x 0.169 = 0.270
    # m^2; ASSUMED wall over 220 mm: 53 kg, outer 0.379 m^2.
    thermal:
      rotor: { mass: 53 kg, specific_heat: 0.1 BTU/lbm/degF, density: 455 lbm/ft^3,
               conductivity: 28 BTU/h/ft/degF, diameter: 548 mm, thickness: 20 mm,
               swept_area: 0.270 m^2 }
      convection: { area: 0.379 m^2 }
wet_road_valve: 0.5
retarder: { deceleration: 0.048 g, speed: 38.85 km/h }
rolling_resistance: 0.015
# Air supply (brakecalc air): the paper's pressures, normal working pressure
# 0.86 MPa, the low-pressure alarm at 550 kPa and the spring brakes applying
# by themselves at 310 kPa. The paper gives no volumes. Chambers: its 205 mm
# effective diameter (330 cm^2, 51 in^2) is larger than any type in FMVSS 121
# (49 CFR 571.121) Table V, so each of the four is ASSUMED to be the largest
# there, type 36, at its rated volume of 135 in^3 (2.212 L; 8.849 L for all
# four). Reservoir: ASSUMED 120 L, the figure SPEC 4.13 writes for this truck;
# it is 13.56 times the chambers, above the 12 times (106.2 L) that FMVSS 121
# S5.1.2.1 asks of a US truck's service and supply reservoirs together.
air_system: { supply_pressure: 0.86 MPa, warning_pressure: 550 kPa, spring_apply_pressure: 310 kPa,
              reservoir_volume: 120 L }
response:
  front: { clearance_time: 0.1039 s, rise_time: 1.0047 s }
  rear: { clearance_time: 0.0853 s, rise_time: 1.0066 s }
# Design review: MSHA 57.14101 at the paper's SAE J1473 condition, 25 km/h on
# a 9 % downhill.
review: { standards: [msha-57.14101], speed: 25 km/h, grade: -9 % }
# simulate: 2 front tyres and 4 rear (duals), 86 kg*m^2 each, the largest
# (polar) moment of Table 3's (4.8, 4.8, 8.6)e7 kg*mm^2; the hubs and drums are
# not in it. The Fiala tyre of Table 3: U0 = 1.0, U1 = 0.9. Its CSLIP, "15000
# N/mm" front and "30000" rear, cannot be a slip stiffness as printed (that is a
# force per unit slip). Read here as N per % of slip, 1.5 MN per unit slip and
# tyre: the rear column is a dual pair modelled as one tyre (its CN and mass are
# doubled too), and 1.5 MN is the order of an 18.00-25 tyre's stiffness. With it
# the model's slips come out 5-10 times below the paper's 0.069 / 0.062 (the
# forces and the MFDD, which the brake torque sets, agree; tests/cli/run.sh).
wheel_inertia: { front: 172 kg*m^2, rear: 344 kg*m^2 }
tyres: { front: 2, rear: 4 }
tyre: { model: fiala, slip_stiffness: 1500 kN, mu_static: 1.0, mu_sliding: 0.9 }
