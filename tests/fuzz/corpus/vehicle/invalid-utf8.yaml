brakecalc: 1
name: caf√(
