format: suspension-closure/1
model: krieger-dougherty
parameters: {c_star: 0.6, A: 2.5}
