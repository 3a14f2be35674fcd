brakecalc: 1
wheelbase: 2.75 m
	tire_radius: 0.3 m
