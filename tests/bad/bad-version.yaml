brakecalc: 2
