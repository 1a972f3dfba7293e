"""A parameter file for the `pfc fmu` tests (FMI 2 and FMI 3): every parameter away from its
default."""

PARAMS = """\
sample_period = 0.01
a = [-1.932, 1.092, -0.1577]
b = [0.001269, 0.0004517, -0.0003498]
alpha = 0.95
coincidence_horizon = 5
observer = "full"
observer_pole = 0.25
u_min = -250.0
u_max = 300.0
offset_free = true
"""
