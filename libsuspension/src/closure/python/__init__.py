"""suspension: slurry viscosity closures mu_s(c) = mu0 mu_r(c) (the C++ closure API).

    import suspension
    law = suspension.Closure("maron-pierce", c_star=0.77)
    mu_r, dmu_r_dc = law.eval(0.3)      # 2.68402, 11.4214

See libsuspension/src/closure/README.md ("Python") for the whole interface.
"""
from ._suspension import Closure, fit, models, __version__

__all__ = ["Closure", "fit", "models", "__version__"]
