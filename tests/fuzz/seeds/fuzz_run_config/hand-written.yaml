problem: zdt1
population: 10
shaping: entropy-bonus:beta=0.1
