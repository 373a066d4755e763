"""Reading HDF5 datasets and attributes with h5dump (no h5py on this machine); numpy from
Debian's /usr/bin/python3. Used by the analysis scripts of this folder."""
import subprocess
import tempfile

import numpy as np


def dataset(path, name):
    """A dataset as a flat float array (full precision)."""
    with tempfile.NamedTemporaryFile("r", suffix=".txt") as raw:
        subprocess.run(["h5dump", "-m", "%.17g", "-y", "-w", "0", "-o", raw.name, "-d", name, path],
                       check=True, capture_output=True, text=True)
        text = raw.read()
    return np.array([float(v) for v in text.replace("\n", " ").split(",") if v.strip()])


def attribute(path, obj, name):
    """A numeric scalar attribute."""
    out = subprocess.run(["h5dump", "-m", "%.17g", "-a", obj + "/" + name, path],
                         check=True, capture_output=True, text=True).stdout
    body = out[out.index("DATA {") + 6:]
    return float(body.split(":")[1].split()[0].strip('"'))


def fit_parabola(y, v):
    """Least-squares v = c0 + c1 y + c2 y^2."""
    a = np.vstack([np.ones_like(y), y, y * y]).T
    return np.linalg.lstsq(a, v, rcond=None)[0]
