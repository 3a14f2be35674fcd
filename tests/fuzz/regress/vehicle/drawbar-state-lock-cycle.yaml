# fuzz_vehicle (2026-12-18): a drawbar combination with a 12 m coupling height,
# a 32 mm tyre and a 238 t truck: with the rear circuit failed on mu 0.9 the
# active set of the lock limits cycled and the last iterate was returned,
# the steer axle 7 % over its lock limit. Now no solution (BC_ENOROOT).
brakecalc: 1
name: truck and drawbar trailer (test)
units:
  - name: truck
    axles:
      - { name: t_steer, position: 0 in, tire_radius: 524 mm, brakes: { gain: 1600 in*lbf/psi, pushout_pressure: 5 psi } }
      - { name: t_drive1, position: 212 in, group: bogie, tire_radius: 032 mm, brakes: { gain: 2000 in*lbf/psi, pushout_pressure: 5 psi } }
      - { name: t_drive2, position: 264 in, group: bogie, tire_radius: 517 mm, brakes: { gain: 2000 in*lbf/psi, pushout_pressure: 6 psi } }
    groups: { bogie: { load_transfer: 0.12 } }
    coupling: { type: drawbar, position: 320 in, height: 480in }
  - name: full_trailer
    axles:
      - { name: ft_front, position: 0 in, tire_radius: 516 mm, brakes: { gain: 2000 in*lbf/psi, pushout_pressure: 8 psi } }
      - { name: ft_rear, position: 208 in, tire_radius: 516 mm, brakes: { gain: 2000 in*lbf/psi, pushout_pressure: 8 psi } }
loads:
  laden:
    truck: { mass: 525010lb, cg_position: 154.33 in, cg_height: 70 in }
    full_trailer: { mass: 30000 lb, cg_position: 100 in, cg_height: 60 in }
