# frac1d: filled in by the frac1d component.
