format: suspension-closure/1
model: maron-pierce
parameters: {c_star: 0.77}
dimension: 3D
mu0: {value: 1, units: "1"}
