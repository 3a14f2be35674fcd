# The MIT Motorsports FSAE car of aaroexxt/FSAE-Brake-Optimization
# (CarParametersMY2021.m): m_tot 340 kg, l_WB 60 in, RWB 0.50 (rear weight
# bias), H_cg 10 in, r_tire 8 in; calipers of calip_piston_count 2 pistons of
# r_calip_piston 0.625 in (radius: 1.25 in bores, one a side) at r_calip
# 3.5 in, mu_calip 0.32; master cylinders of 5/8 in and 1 in (the script's
# chosen bores in sampleOutput.png), ideal_driver_pedal_force 1000 N.
# The tyre: the script's fit of cached_tire_fit.mat, F_x = 1.9516687 F_z -
# 4.2155727e-4 F_z^2 per tyre, is SPEC 4.17's load sensitivity exactly: mu
# 1.5301115 at N_ref 1000 N (its F_x / F_z there), s = -0.2755076 (run with
# --mu 1.5301115); its peak load N_ref (1 - s) / (-2 s) = 2314.83 N.
# ASSUMED: the bar at 0.5 (the script computes the setting; the file needs
# one), no aero (the script's C_l_A 3.27 and X_cp are not used by its bias
# calculation).
brakecalc: 1
name: MIT FSAE MY2021 (brake-bias test)
wheelbase: 60 in
tire_radius: 8 in
loads:
  race: { mass: 340 kg, front_fraction: 0.5, cg_height: 10 in }
brakes:
  front: { type: disc, count: 2, pistons: 1, piston_diameter: 1.25 in, effective_radius: 3.5 in, pad_friction: 0.32 }
  rear: { type: disc, count: 2, pistons: 1, piston_diameter: 1.25 in, effective_radius: 3.5 in, pad_friction: 0.32 }
hydraulics:
  pedal_ratio: 3.3
  balance_bar: { front_share: 0.5, front_master_cylinder_diameter: 0.625 in, rear_master_cylinder_diameter: 1.0 in }
friction:
  load: { reference_load: 1000 N, sensitivity: -0.2755076 }
