camera { location <0, 0, -5> look_at 0 }
sphere { 0, 1 finish { fluorescent { excitation 380 emission 450 quantum_yield 1.5 } } }
