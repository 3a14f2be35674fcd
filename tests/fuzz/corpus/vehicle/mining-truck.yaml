# Mining dump truck with S-cam air drum brakes (seeds/002, "Virtual Prototype and
# Experiment Study on Mining Truck Air Brake System").
# Mass 48,460 kg as its eq 15 uses; its measured axle loads 17,620 / 30,920 kg
# add up to 48,540 kg, so the front fraction is taken from them: 17620/48540 =
# 0.363. Tyre 18.00-25, R1 = 808.5 mm (Table 3). Brake torque constants
# 23,487 and 41,264 N*m/MPa per brake (from its eq 1-10 with Tables 1-2).
# Response times per axle: Table 12 averages of the service brake.
# The CG height and the wheelbase are not in the seed: ASSUMED 1.6 m and 4.5 m.
brakecalc: 1
name: Mining dump truck (seed 002)
wheelbase: 4.5 m
tire_radius: 808.5 mm
loads:
  full:
    mass: 48460 kg
    front_fraction: 0.363
    cg_height: 1.6 m
brakes:
  front: { type: s-cam-drum, count: 2, gain: 23487 N*m/MPa }
  rear: { type: s-cam-drum, count: 4, gain: 41264 N*m/MPa }
rolling_resistance: 0.015
response:
  front: { clearance_time: 0.1039 s, rise_time: 1.0047 s }
  rear: { clearance_time: 0.0853 s, rise_time: 1.0066 s }
