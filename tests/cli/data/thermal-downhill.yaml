# SPEC 4.16's downhill: 1633.6 kg at 10 m/s down 5 %, W sin(theta) v =
# 8000 W over four alike brakes (2 kW each, gamma 1), m 10 kg, c 460 J/(kg
# K), hA 5 W/K: tau = m c / hA = 920 s, T - T_amb = (P / hA)(1 - e^{-t/tau}).
# No rolling resistance or drag (none given). Geometry ASSUMED.
brakecalc: 1
name: SPEC 4.16 downhill car
wheelbase: 2.5 m
tire_radius: 0.3 m
loads:
  test: { mass: 1633.6 kg, front: 8010 N, cg_height: 0.5 m }
brakes:
  front:
    count: 2
    gain: 10 N*m/MPa
    thermal: { rotor: { mass: 10 kg, specific_heat: 460 J/kg/K }, heat_partition: 1,
               convection: { hA: 5 W/K } }
  rear:
    count: 2
    gain: 10 N*m/MPa
    thermal: { rotor: { mass: 10 kg, specific_heat: 460 J/kg/K }, heat_partition: 1,
               convection: { hA: 5 W/K } }
ambient_temperature: 20 degC
