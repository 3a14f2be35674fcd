brakecalc: 1
name: "a\0b"
