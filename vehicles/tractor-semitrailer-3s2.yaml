# Five-axle tractor-semitrailer, 3-S2 (steer axle, tandem drive bogie, tandem
# semitrailer bogie), US 80,000 lb class, in the combination form of SPEC 4.15.
# Every number is sourced below or marked ASSUMED.
#
# WEIGHTS (laden, role gvwr). The axle loads are the US federal Interstate
# limits: 34,000 lb on a tandem (two or more axles over 40 in and not over
# 96 in apart), 20,000 lb on a single axle, 80,000 lb gross (23 CFR 658.17;
# FHWA Office of Freight Management, "Questions and Answers About Vehicle Size
# and Weight", 23 CFR 658.17 section, https://ops.fhwa.dot.gov/freight/sw/faqs/qa.cfm).
# Both tandems may carry 34,000 lb when the drive tandem's first axle and the
# trailer tandem's last axle are 36 ft or more apart (the exception to the
# bridge formula in 23 U.S.C. 127, as FHWA's "Bridge Formula Weights" brochure
# puts it, quoted on thetruckersreport.com, "California trailer restrictions";
# here 247.2 + 492 - 233.2 = 506 in = 42.2 ft).
# Steer axle 12,000 lb: "The front steer axles on a tractor are usually limited
# to 12,000 lbs" (analysis-inc.com, "A History and Overview of the Trucking
# Industry", part 3). So 12,000 + 34,000 + 34,000 = 80,000 lb.
# Unit weights. Tractor 18,000 lb (fuelled, with driver), semitrailer tare
# 14,000 lb, hence payload 48,000 lb: "a 3 axle condo [sleeper] will weigh in the
# neighborhood of 18,000 lbs ... 31-32,000 lbs empty ... a payload of 48,000 lbs"
# (trucker forum quoted at poplasites.blogg.se, "axle weight distribution");
# tractors "typically ... 15,000 to 20,000 pounds", a 53-ft dry van "13,000 to
# 15,000 pounds" (engineerfix.com, "How Much Does a Tractor-Trailer Weigh").
# Both are typical values, not one weighed vehicle: ASSUMED within those ranges.
#
# GEOMETRY.
# Tractor: steer to drive-bogie centre l_t = 21.6 ft = 259.2 in, the WB1 of
# AASHTO's WB-67 [WB-20] interstate semitrailer design vehicle (Green Book
# Table 2-1/2-4; metric WB1 6.6 m in the table reproduced at
# scribd.com/document/641225099; US customary overall dimensions at
# swash17.github.io/FreightCurriculum, "Physical Dimensions and Weights").
# Drive-axle spread 52 in, ASSUMED (the spread of truck-6x4.yaml; inside the
# 40-96 in tandem definition above): drive1 at 259.2 - 26 = 233.2 in,
# drive2 at 285.2 in. Fifth wheel 12 in ahead of the bogie centre: "in actual
# practice, the kingpin is often set forward about 0.3 m [1 ft] from the axle
# centerline" (Harwood et al., "Review of Truck Characteristics as Factors in
# Roadway Design", NCHRP Report 505, 2003, p. 28; nap.edu record 23379), so the
# coupling is at 247.2 in and d_5 = 12 in. Fifth-wheel height 48 in: the
# middle of the 47-49 in dry-van range (exploringthelocallife.com, "5th Wheel
# Height On Semi Truck"; 48 in = 1.219 m).
# Semitrailer: 53-ft dry van, tandem slid so the kingpin-to-rear-axle distance
# is 41 ft = 492 in: "41' is definitely the predominant number" for the
# kingpin-setting marks on trailers (truckingtruth.com forum, "hard lesson
# learned", p. 3), and NCHRP Report 505 (p. 38) recommends a 12.5 m [41 ft]
# kingpin-to-rear-tandem (KCRT) distance for its design semitrailers, "the
# maximum limits applicable in 19 states" (California: 40 ft). Trailer
# axle spread 49 in, ASSUMED (a common slider spacing; 49 in centres are one of
# the standard spacings trailer builders list, e.g. J & J Trailers as quoted by
# truckinginfo.com, "Kilograms, pounds, tridems, spread tandems"): trailer1 at
# 492 - 49 = 443 in, trailer2 at 492 in; support at L_s = 467.5 in.
#
# STATIC BALANCE (z = 0), laden:
#   semitrailer: W_s = 62,000 lb, a_s = 256.37097 in behind the kingpin (467.5 x 34/62),
#     V = W_s (L_s - a_s)/L_s = 62,000 x 211.129/467.5 = 28,000 lb on the fifth
#     wheel; trailer tandem W_s - V = 34,000 lb (17,000 per axle, equal shares).
#   tractor: W_t = 18,000 lb, l_t = 259.2 in, d_5 = 259.2 - 247.2 = 12 in,
#     a_t = 105.06667 in (259.2/3 + 336,000/18,000): front = [W_t (l_t - a_t) + V d_5]/l_t
#     = [18,000 x 154.133 + 28,000 x 12]/259.2 = (2,774,400 + 336,000)/259.2
#     = 12,000 lb; drive tandem W_t + V - front = 18,000 + 28,000 - 12,000
#     = 34,000 lb (17,000 per axle).
#   (a_t and a_s were solved from those equations for the federal axle loads.)
#   Bobtail, the tractor alone would rest 10,704 lb steer / 7,296 lb drives
#   (18,000 x 154.133/259.2): a plausible sleeper split.
#   The payload CG sits a little ahead of the box middle: with the kingpin set
#   36 in back from the nose (ASSUMED, the usual US van setting) the 53-ft box
#   spans -36..600 in, middle 282 in; with the tare CG at 280.5 in (below) the
#   48,000 lb payload's CG is at (62,000 x 256.371 - 14,000 x 280.5)/48,000
#   = 249.3 in, loaded forward to put 34,000 lb on the drives.
# Empty (role lightly_loaded): the same tractor with the empty van.
#   Tare CG ASSUMED at 0.6 L_s = 280.5 in: V = 14,000 x 187/467.5 = 5,600 lb,
#   trailer tandem 8,400 lb; tractor front = (2,774,400 + 5,600 x 12)/259.2
#   = 10,963.0 lb, drives 18,000 + 5,600 - 10,963.0 = 12,637.0 lb;
#   gross 32,000 lb.
#
# CG HEIGHTS, ASSUMED (no measured tractor or van was found): tractor 42 in
# (1.07 m, the figure of SPEC 4.15's example); semitrailer laden 77 in: freight
# of uniform density stacked 70 in high on a 50 in floor (fifth wheel 48 in
# plus the upper coupler) has its CG at 85 in, the 14,000 lb tare ASSUMED at
# 50 in: (48,000 x 85 + 14,000 x 50)/62,000 = 77.1 in. Empty van 50 in.
#
# TYRES: 11R22.5 on every axle (steer singles, drive and trailer duals).
# Michelin XZY 3 11R22.5 148/145K: single index 148 = 3,150 kg per tyre,
# 13,890 lb per axle >= 12,000 lb; dual index 145 = 2,900 kg per tyre,
# 25,570 lb per axle >= 17,000 lb (EU EPREL sheet 409412,
# https://eprel.ec.europa.eu/informationsheet/Fiche_409412_NL.pdf, as in
# truck-4x2.yaml). Rolling radius 516 mm (20.315 in) ASSUMED, as in
# truck-6x4.yaml (about 496 revolutions per mile for the size).
#
# BRAKES: S-cam drums, one per wheel end (count 2 per axle), chamber force =
# effective area x pressure (SGI Air Brake Manual; "Driving Commercial
# Vehicles" p. 144: 100 psi on a type 30 gives 3,000 lb).
#   Steer: 15 x 4 brakes, type 20 chambers, the "typical 15-by-4-inch brake"
#     and "typical 20-square-inch chamber" of a steer axle before the reduced
#     stopping distance rule (Heavy Duty Trucking, Sep 2014, p. 105): gain
#     1,210 in*lbf/psi per brake, derived in truck-4x2.yaml (ASSUMED there:
#     12.1 x (15/16.5) x 20 in^2 x 5.5 in slack). This is the tractor of
#     Gillespie's era; a post-2011 tractor with 16.5 x 5 steer brakes (1,600,
#     truck-6x4.yaml) brakes its steer axle harder (see the note on the shape).
#   Drive and trailer: 16.5 x 7 brakes, type 30 chambers, gain 2,000
#     in*lbf/psi per brake: the lower end of the 2,000-2,500 in*lbf/psi the
#     UMTRI "Factbook of the Mechanical Properties of the Components for
#     Single-Unit and Articulated Heavy Trucks" (Fancher, Ervin, Winkler,
#     Gillespie, UMTRI-86-12, Dec 1986) is said to give for 16.5 x 7 S-cam
#     brakes; the factbook's brake table itself was NOT read (its stored copy,
#     docslib.org/download/12415603, was reachable only as a title page), so
#     the gain is ASSUMED as in truck-6x4.yaml (12.1 x 30 in^2 x 5.5 in).
#   Installed gain per static load: steer 2 x 1,210/12,000 = 0.202, drives and
#     trailer 2 x 2,000/17,000 = 0.235 in^3/lb each (the brakes are sized by
#     axle rating, not by the load they carry).
#   Push-out (threshold) pressures, referred to the treadle's application
#     pressure, ASSUMED from the valves each axle's air passes:
#     steer 5 psi: fed from the treadle through a quick-release valve; the
#       brake's own threshold, the low end of the 5-10 psi usual for S-cam
#       brakes (as truck-6x4.yaml; no source found);
#     drive 7 psi: the same 5 psi plus the drive relay valve's hold-off, a
#       standard relay valve "typically has a 2-4 psi differential between
#       control and delivery" (Bendix R-12P pilot relay valve, SD-03-1063);
#       the low end taken;
#     trailer 10 psi: 5 psi plus the trailer relay (ABS) valve's crack
#       pressure, "4.0 PSI +/-0.5 PSI" (Bendix A-18 trailer ABS manual), plus
#       1 psi for the tractor protection valve and the control line. (Balance
#       guides accept up to 4 psi between the tractor's and the trailer's
#       rearmost chambers: US Army TM 5-3820-256-24-4, "Air brakes - general
#       information"; here 3 psi.)
#   Chamber volumes: type 30 89 in^3, "For short stroke type 30 air chambers,
#     the volume is typically 89 CID" (Bendix A-18 trailer ABS manual,
#     "Reservoirs"); type 20 50 in^3 ASSUMED (20 in^2 x 2.5 in stroke, as
#     truck-4x2.yaml).
#   Inter-axle load transfer 0 in both tandems, ASSUMED: air-ride drive and
#     trailer suspensions (SPEC 4.14: `suspension: air` gives C = 0).
#
# THE SHAPE OF GILLESPIE FIG 3.12 (efficiency eta = z / max f_j against
# application pressure: "rises quickly to a value of 0.9 at low brake
# application pressures, but drops off again at higher pressure due to the
# spread in braking coefficient among the axles"; Gillespie, Fundamentals of
# Vehicle Dynamics, SAE 1992, ch. 3). Laden, from combo_oracle.py:
#   P [psi]  8     10    12    15    20    30    40    50    60    80    100
#   eta      0.32  0.46  0.67  0.84  0.89  0.92  0.93  0.92  0.89  0.83  0.77
# It arises in two parts:
#  - low pressure: the steer brakes start at 5 psi, the drives at 7, the
#    trailer at 10, so just above each threshold a few axles do all the work
#    and their f_j far exceed z. As P grows the thresholds matter less and the
#    f_j converge towards the installed gain/load ratios (0.202 steer, 0.235
#    elsewhere): eta climbs to 0.93 at 40 psi. From about 15 to 45 psi the
#    drive axles have the highest f_j (they would lock first: jackknife);
#  - high pressure: load transfer spreads the f_j again. The steer axle gains
#    (W_t z h_t + H h_5)/l_t plus the kingpin's growth, and the trailer tandem
#    loses, since the fifth wheel takes W_s z h_s/L_s (less H h_5/L_s) off
#    it: above about 47 psi the trailer axles have the highest f_j (they lock
#    first: trailer swing) and eta falls to 0.89 at 60 psi and 0.77 at 100.
#  With every push-out 5 psi the low-pressure rise disappears (eta 0.97 at
#  8 psi, 0.94 at 20, 0.85 at 60, 0.75 at 100: load transfer alone), so the
#  rise is the push-outs' doing and the fall the load transfer's.
#  (z passes 0.6 near 60 psi and 1.0 near 96 psi: these linear gains, as in
#  truck-6x4.yaml, would lock a laden axle on dry road well before a full
#  100 psi application; the curve ignores lock, as Gillespie's does.)
#
# AIR SUPPLY (brakecalc air), as truck-6x4.yaml: supply 120 psi (governor
# cut-out 120-145 psi, SGI Air Brake Manual, the low end), warning 60 psi
# (FMCSA CDL manual), spring brakes apply at 45 psi. Reservoirs: the tractor's
# chambers total 2 x 50 + 4 x 89 = 456 in^3 and FMVSS 121 S5.1.2.1 asks 12
# times that of a truck's service and supply reservoirs (as quoted in NHTSA
# interpretation aiam1545): 5,472 in^3 = 89.7 L; a trailer needs "a volume of
# air eight times that of the service brake chambers" (Bendix A-18 manual;
# FMVSS 121 S5.2.1): 8 x 4 x 89 = 2,848 in^3 = 46.7 L. reservoir_volume
# 170 L = 120 L tractor (as truck-6x4.yaml) + 50 L trailer, ASSUMED; whether
# brakecalc's one air_system stands for both units is the model's choice.
#
# FMVSS 121 control trailer (for `check`, not used here): S6.1.10 - a single
# axle of 18,000 lb GAWR, 258 +/- 6 in from the kingpin, the axle loaded to
# 4,500 lb, the ballast CG less than 24 in above the fifth wheel's top, the
# tractor loaded to GVWR over the kingpin only (text as reproduced by web
# copies of 49 CFR 571.121; verify against eCFR before coding it).
brakecalc: 1
name: 3-S2 tractor-semitrailer (US 80,000 lb, 53 ft dry van)
# The sources of every number below (SPEC 4.18: the report lists them).
source:
  - "23 CFR 658.17 (US federal axle and gross weight limits), FHWA \"Questions and Answers About Vehicle Size and Weight\""
  - "NCHRP Report 505, Review of Truck Characteristics as Factors in Roadway Design, 2003"
  - "UMTRI, Factbook of the Mechanical Properties of the Components for Single-Unit and Articulated Heavy Trucks"
  - "SGI Air Brake Manual; FMCSA CDL Manual (air brakes); Bendix A-18 trailer ABS manual"
  - "EU tyre label information sheet (EPREL) 409412"
units:
  - name: tractor
    axles:
      - name: steer
        position: 0 in
        tire_radius: 516 mm
        brakes: { type: s-cam-drum, count: 2, gain: 1210 in*lbf/psi, pushout_pressure: 5 psi,
                  chamber_volume: 50 in^3 }
      - name: drive1
        position: 233.2 in
        group: drive
        tire_radius: 516 mm
        brakes: { type: s-cam-drum, count: 2, gain: 2000 in*lbf/psi, pushout_pressure: 7 psi,
                  chamber_volume: 89 in^3 }
      - name: drive2
        position: 285.2 in
        group: drive
        tire_radius: 516 mm
        brakes: { type: s-cam-drum, count: 2, gain: 2000 in*lbf/psi, pushout_pressure: 7 psi,
                  chamber_volume: 89 in^3 }
    groups:
      drive: { load_transfer: 0 }
    coupling: { type: fifth-wheel, position: 247.2 in, height: 48 in }
  - name: semitrailer
    axles:   # positions from the kingpin, rearwards
      - name: trailer1
        position: 443 in
        group: trailer
        tire_radius: 516 mm
        brakes: { type: s-cam-drum, count: 2, gain: 2000 in*lbf/psi, pushout_pressure: 10 psi,
                  chamber_volume: 89 in^3 }
      - name: trailer2
        position: 492 in
        group: trailer
        tire_radius: 516 mm
        brakes: { type: s-cam-drum, count: 2, gain: 2000 in*lbf/psi, pushout_pressure: 10 psi,
                  chamber_volume: 89 in^3 }
    groups:
      trailer: { load_transfer: 0 }
loads:
  laden:
    role: gvwr
    tractor: { mass: 18000 lbm, cg_position: 105.06667 in, cg_height: 42 in }
    semitrailer: { mass: 62000 lbm, cg_position: 256.37097 in, cg_height: 77 in }
  empty:
    role: lightly_loaded
    tractor: { mass: 18000 lbm, cg_position: 105.06667 in, cg_height: 42 in }
    semitrailer: { mass: 14000 lbm, cg_position: 280.5 in, cg_height: 50 in }
air_system: { supply_pressure: 120 psi, warning_pressure: 60 psi, spring_apply_pressure: 45 psi,
              reservoir_volume: 170 L }
