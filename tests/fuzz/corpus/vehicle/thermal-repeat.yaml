# SPEC 4.16's repeated-stop car: 1840 kg, four alike brakes of m c = 4600 J/K,
# gamma 1, hA 0.76667 W/K (beta = hA t_c / (m c) = 0.1 at t_c = 600 s); from
# sqrt(1000) m/s to 0 at 10 m/s^2 each brake takes 1840 x 1000 / 2 / 4 J =
# 230 kJ, dT = 50 K. Equal gains give each axle half the force. Geometry
# ASSUMED (nothing in the series depends on it).
brakecalc: 1
name: SPEC 4.16 repeated-stop car
wheelbase: 2.5 m
tire_radius: 0.3 m
loads:
  test: { mass: 1840 kg, front: 9020.2 N, cg_height: 0.5 m }
brakes:
  front:
    count: 2
    gain: 10 N*m/MPa
    thermal: { rotor: { mass: 10 kg, specific_heat: 460 J/kg/K }, heat_partition: 1,
               convection: { hA: 0.76667 W/K } }
  rear:
    count: 2
    gain: 10 N*m/MPa
    thermal: { rotor: { mass: 10 kg, specific_heat: 460 J/kg/K }, heat_partition: 1,
               convection: { hA: 0.76667 W/K } }
ambient_temperature: 20 degC
