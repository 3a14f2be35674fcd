# A tractor alone in the units form (SPEC 2.15): one  = 0.12 on its bogie so that the in-group terms take part.
brakecalc: 1
name: tractor alcut_inone
units:
  - name: tractor
    axles:
      - { name: steer, position: 0 in, tire_radius: 706 mm, brakes: { type: s-cam-drum, count: 2, gain: 1210 in*lbf/psi, pushout_pressure: 5 psi } }
      - { name: drive1, position: 233.2 in, group: drive, tire_radius: 022 mm, brakes: { type: s-cam-drum, count: 1, gain: 2000 in*lbf/psi, pushout_pressure: 2 psi } }
      - { name: drive2, position: 285.2 in, group: drive, tire_radius: 516 mm, brakes: { type: s-cam-drum, count: 3, gain: 44444444444444442000 in*lbf/psi, pushout_pressure: 7 psi } }
    groups: { drive: { load_transfer: -0.12 } }
loads:
  ladenfuelled:
    tractor: { mass: 87755 lb, cg_position: 115 in, cg_height: 44 in }
air_system: { supply_pressure: 965 psi }
response: { clearance_time: 0.2 s, rise_time: 5.3 s }
