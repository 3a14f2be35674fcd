/*
 * brakecalc physics core: plain structs of SI doubles in, results out.
 * No I/O, no globals, no allocation: every function here is pure and can be
 * unit-tested on its own. Equations follow ../shared/SPEC.md section 4.
 * One header per model; this one includes them all.
 */
#ifndef BC_CORE_H
#define BC_CORE_H

#include "bc_vehicle.h"
#include "bc_limits.h"
#include "bc_heavy.h"
#include "bc_distribution.h"
#include "bc_speed.h"
#include "bc_combination.h"
#include "bc_ode.h"
#include "bc_quad.h"
#include "bc_simulate.h"
#include "bc_stop.h"
#include "bc_proportion.h"
#include "bc_standards.h"
#include "bc_opt.h"
#include "bc_montecarlo.h"
#include "bc_booster.h"
#include "bc_plot.h"
#include "bc_thermal.h"
#include "bc_grid.h"

#endif
