# Two-axle rigid truck, 4x2 (steer axle and one single drive axle on dual
# tyres), a US class 7 straight truck (box van or single-axle dump body) with
# air S-cam drum brakes, in the two-axle form of SPEC section 2.
#
# Weights. GVWR 33,000 lb: the top of class 7 ("Class 8 starts at 33,001
# pounds", Construction Equipment, "'Baby 8' T370 Tackles Heavy Work", Feb
# 2016, https://www.constructionequipment.com/field-test/article/10751394/baby-8-t370-tackles-heavy-work;
# box trucks "range from Class 3 to Class 7 (12,500 lb. to 33,000 lb. gross
# vehicle weight rating)", hyperleap.com "Truck classification"). Front axle
# rating 12,000 lb: the usual steer rating ("The front steer axles on a
# tractor are usually limited to 12,000 lbs", analysis-inc.com, "A History and
# Overview of the Trucking Industry", part 3; Freightliner's Business Class M2
# test truck carried a "12,000-lb. Meritor MFS-12-143A on 12,000-lb.
# Taperleafs" and "Meritor S-cam" brakes, Construction Equipment, "Freightliner
# Unveils A More Serious M2", Tom Berg, 28 Sep 2010,
# https://www.constructionequipment.com/freightliner-unveils-more-serious-m2).
# Rear axle rating 21,000 lb, ASSUMED (no spec sheet of a 4x2 giving it was
# reachable): the rating that with the 12,000 lb front makes 33,000 lb; it is
# above the 20,000 lb federal single-axle limit (23 CFR 658.17, see
# truck-6x4.yaml), which is a road limit, not the rating brake tests load to.
# Laden (role gvwr): the GVWR shared between the axles in proportion to their
# ratings, as the FMVSS brake tests load a vehicle ("loaded to its GVWR such
# that the weight on each axle ... is in proportion to its GAWR": FMVSS 105
# S6.1.1, 49 CFR 571.105, as quoted on community.goodsam.com; FMVSS 121's own
# loading clause not checked here): 12,000 lb front, 21,000 lb rear.
# Lightly loaded (role lightly_loaded), ASSUMED: 14,000 lb with 8,500 lb on
# the steer axle (a chassis-cab with body, engine over the front axle; no
# weighed truck was found).
# Wheelbase 218 in, ASSUMED (a common length for a 24-26 ft body on a
# conventional cab; no manufacturer sheet was reachable).
# CG heights ASSUMED: 65 in laden (payload in a van or dump body on a
# class 7 frame), 40 in lightly loaded.
#
# Tyres: 11R22.5 on both axles (front singles, rear duals). Michelin XZY 3
# 11R22.5 148/145K: single load index 148 = 3,150 kg per tyre, 13,890 lb per
# axle >= 12,000 lb; dual index 145 = 2,900 kg per tyre, 25,570 lb per axle
# >= 21,000 lb (EU EPREL product information sheet 409412,
# https://eprel.ec.europa.eu/informationsheet/Fiche_409412_NL.pdf; the sheet
# truck-6x4.yaml cites for its drive tyres). Rolling radius 516 mm (20.3 in)
# ASSUMED, as in truck-6x4.yaml (about 496 revolutions per mile, the usual
# published figure for the size).
#
# Brakes: S-cam drums, one per wheel end (count 2 per axle). Chamber force is
# effective area x pressure (SGI Air Brake Manual; "Driving Commercial
# Vehicles" manual p. 144: 100 psi on a type 30 gives 3,000 lb of pushrod
# force). Steer: 15 x 4 brakes with type 20 chambers, the "typical
# 15-by-4-inch brake" and "typical 20-square-inch chamber" of a steer axle
# (Heavy Duty Trucking, Sep 2014, p. 105). Drive: 16.5 x 7 brakes with type 30
# chambers (as truck-6x4.yaml's drive axles). Slack length 5.5 in on both,
# ASSUMED (as truck-6x4.yaml).
# Gains ASSUMED, derived as in truck-6x4.yaml: drive 2,000 in*lbf/psi per
# brake (the lower end of the 2,000-2,500 in*lbf/psi that the UMTRI
# "Factbook of the Mechanical Properties of the Components for Single-Unit
# and Articulated Heavy Trucks", UMTRI-86-12, 1986, is said to give for 16.5 x
# 7 S-cam brakes; the factbook's table itself was not read), which is 12.1
# times the chamber-area x slack product 30 in^2 x 5.5 in = 165 in^3. Steer:
# the same 12.1 scaled by the drum radius, 15/16.5 (same cam, smaller drum:
# torque per cam force goes with the drum radius), 11.0, times 20 in^2 x
# 5.5 in = 110 in^3: 1,210 in*lbf/psi. Push-out 5 psi on all brakes, ASSUMED
# (as truck-6x4.yaml: the low end of the 5-10 psi usual for S-cam brakes).
# With these the installed front share of brake force is
# 1210/(1210 + 2000) = 0.377 (equal radii, equal push-outs).
# Chamber volumes ASSUMED: type 30 95 in^3 (as truck-6x4.yaml, FMVSS 121
# Table V as recalled, not checked); type 20 50 in^3 (20 in^2 x 2.5 in, the
# stroke the SGI manual gives for a type 30; pre-fill volume ignored).
brakecalc: 1
name: Two-axle rigid truck, 4x2 (US class 7 straight truck, 33,000 lb GVWR)
# The sources of every number below (SPEC 4.18: the report lists them).
source:
  - "23 CFR 658.17 (US federal axle weight limits); 49 CFR 571.105 and 571.121"
  - "UMTRI, Factbook of the Mechanical Properties of the Components for Single-Unit and Articulated Heavy Trucks"
  - "SGI Air Brake Manual; FMCSA CDL Manual (air brakes); \"Driving Commercial Vehicles\" manual"
  - "EU tyre label information sheet (EPREL) 409412"
wheelbase: 218 in
tire_radius: 516 mm
loads:
  laden:
    role: gvwr
    weight: 33000 lbf
    front: 12000 lbf
    cg_height: 65 in
  lightly_loaded:
    role: lightly_loaded
    weight: 14000 lbf
    front: 8500 lbf
    cg_height: 40 in
brakes:
  front:
    type: s-cam-drum
    count: 2
    gain: 1210 in*lbf/psi
    pushout_pressure: 5 psi
    chamber_volume: 50 in^3
  rear:
    type: s-cam-drum
    count: 2
    gain: 2000 in*lbf/psi
    pushout_pressure: 5 psi
    chamber_volume: 95 in^3
# Air supply (brakecalc air), the sources of truck-6x4.yaml. Supply 120 psi:
# the governor unloads the compressor at 120-145 psi (SGI Air Brake Manual,
# "Basic air brake system",
# https://www.sgi.sk.ca/air-brake/-/knowledge_base/air-brake/basic-air-brake-system),
# the low end taken. Warning at 60 psi: the low-pressure warning must come on
# before the pressure falls below 60 psi (FMCSA CDL Manual, air brakes, as
# quoted by bigrigprep.com "Low-Pressure Warning Devices"). Spring brakes
# apply at 45 psi: "between 20 and 45 psi" (same CDL Manual page), the upper
# end taken. Reservoir ASSUMED 70 L: the chambers total 2 x 50 + 2 x 95 =
# 290 in^3 (4.752 L), so 70 L is 14.7 times that, above the 12 times FMVSS 121
# S5.1.2.1 asks of the service and supply reservoirs together (clause quoted
# in NHTSA interpretation aiam1545, https://nhtsa.gov/es/node/106796).
air_system: { supply_pressure: 120 psi, warning_pressure: 60 psi, spring_apply_pressure: 45 psi,
              reservoir_volume: 70 L }
# Design review. The standard that covers this truck is FMVSS 121 (49 CFR
# 571.121, air brake systems), which brakecalc does not build in; none of its
# built-in standards applies to a 33,000 lb air-braked truck. review names the
# FMVSS 105 triangles so that `check` runs and says so: it reports them not
# applicable (they are for light vehicles; FMVSS 105 is the hydraulic-brake
# standard). ECE R13's N1 adhesion check would run on this file but N1 is
# goods vehicles up to 3.5 t; this one is N3.
review: { standards: [fmvss105-gillespie] }
