# SPEC 4.16's golden single stop: the PC-BRAKE TEMPERATURE 2013 example
# (Limpert & Gamero): 4500 lb, 0.8 g from 117.28 ft/s, rotating-mass factor
# k = 1, tyre slip s = 0.08, 0.72 of the braking on the axle, 2 brakes, A_s
# 100 in^2, T_i 100 F; pad c 0.35, k 0.7, rho 127; rotor c 0.1, k 28, rho
# 455 (BTU, lb, ft, h, F). Printed: t_s 4.553 s (g = 32.2), gamma 0.865, q0
# 931,756 BTU/(h ft^2), T_max 527.1 F with the exact 4/(3 sqrt(2 pi)).
# The axle share 0.72 is made by gains 7.2 : 2.8 (no push-out, no valve).
# ASSUMED (the example needs none of them for its numbers): wheelbase, tyre
# radius, CG, the rotor masses (the bulk temperature only) and the rear's
# thermal keys; thickness 1 in (the penetration-depth check only).
brakecalc: 1
name: PC-BRAKE single-stop example
wheelbase: 100 in
tire_radius: 12 in
loads:
  test:
    weight: 4500 lbf
    front: 2700 lbf
    cg_height: 20 in
brakes:
  front:
    count: 2
    gain: 7.2 in*lbf/psi
    thermal:
      rotor: { mass: 20 lbm, specific_heat: 0.1 BTU/lbm/degF, density: 455 lbm/ft^3,
               conductivity: 28 BTU/h/ft/degF, swept_area: 100 in^2, thickness: 1 in }
      pad: { density: 127 lbm/ft^3, specific_heat: 0.35 BTU/lbm/degF, conductivity: 0.7 BTU/h/ft/degF }
  rear:
    count: 2
    gain: 2.8 in*lbf/psi
    thermal:
      rotor: { mass: 10 lbm, specific_heat: 0.1 BTU/lbm/degF }
ambient_temperature: 100 degF
