"""The Python module `suspension` from an installed (and moved) prefix.

Run by install_test.sh as
    PYTHONPATH=<prefix>/lib/python3/dist-packages /usr/bin/python3 -m pytest test_python.py
with SUSPENSION_PREFIX=<prefix> and SUSPENSION_CLOSURE_FILE=<a closure file>.
Values are compared with the C API of the installed libsuspension_closure.so (ctypes) to the
last bit.
"""
import ctypes
import glob
import math
import os
import struct

import numpy as np
import pytest

import suspension

PREFIX = os.environ["SUSPENSION_PREFIX"]
CLOSURE_FILE = os.environ["SUSPENSION_CLOSURE_FILE"]


def test_imported_from_the_install_tree():
    assert os.path.realpath(suspension.__file__).startswith(os.path.realpath(PREFIX))
    assert "maron-pierce" in suspension.models()
    assert {"thomas", "zarraga", "boyer"} <= set(suspension.models())


@pytest.fixture(scope="module")
def capi():
    libs = glob.glob(os.path.join(PREFIX, "**", "libsuspension_closure.so"), recursive=True)
    assert libs, "libsuspension_closure.so not installed"
    lib = ctypes.CDLL(libs[0])
    lib.suspension_closure_make.argtypes = [ctypes.c_char_p, ctypes.c_double, ctypes.c_double,
                                            ctypes.POINTER(ctypes.c_void_p)]
    lib.suspension_closure_eval.argtypes = [ctypes.c_void_p, ctypes.c_double,
                                            ctypes.POINTER(ctypes.c_double),
                                            ctypes.POINTER(ctypes.c_double)]
    lib.suspension_closure_open.argtypes = [ctypes.c_char_p, ctypes.POINTER(ctypes.c_void_p)]
    lib.suspension_closure_close.argtypes = [ctypes.c_void_p]
    lib.suspension_closure_valid_range.argtypes = [ctypes.c_void_p,
                                                   ctypes.POINTER(ctypes.c_double),
                                                   ctypes.POINTER(ctypes.c_double)]
    lib.suspension_closure_dimension.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_int)]
    lib.suspension_last_error.restype = ctypes.c_char_p
    return lib


def c_eval(lib, handle, c):
    mu, dmu = ctypes.c_double(), ctypes.c_double()
    code = lib.suspension_closure_eval(handle, c, ctypes.byref(mu), ctypes.byref(dmu))
    assert code == 0, lib.suspension_last_error()
    return mu.value, dmu.value


def bits(x):
    return struct.pack("<d", x)


def test_issue_values():
    law = suspension.Closure("maron-pierce", c_star=0.77, A=2.0)
    mu, dmu = law.eval(0.3)
    assert isinstance(mu, float) and isinstance(dmu, float)
    assert abs(mu - 2.68402) < 5e-6 and abs(dmu - 11.4214) < 5e-5
    assert law.model == "maron-pierce"
    assert law.c_star == 0.77


CASES = [("maron-pierce", 0.77, 2.0), ("mooney", 0.99, 2.0), ("krieger-dougherty", 0.67, 2.0),
         ("eilers", 0.6, 2.5), ("einstein", 0.0, 2.0), ("thomas", 0.0, 0.0),
         ("zarraga", 0.62, 0.0), ("boyer", 0.585, 0.0)]


@pytest.mark.parametrize("model,c_star,A", CASES)
def test_values_equal_the_c_api_bit_for_bit(capi, model, c_star, A):
    handle = ctypes.c_void_p()
    assert capi.suspension_closure_make(model.encode(), c_star, A, ctypes.byref(handle)) == 0
    kwargs = {}
    if model not in ("einstein", "thomas"):
        kwargs["c_star"] = c_star
    if model in ("einstein", "mooney", "krieger-dougherty", "eilers"):
        kwargs["A"] = A
    law = suspension.Closure(model, **kwargs)
    c = np.linspace(0.0, 0.57, 58)
    mu, dmu = law.eval(c)
    for i, x in enumerate(c):
        ref_mu, ref_dmu = c_eval(capi, handle, float(x))
        assert bits(mu[i]) == bits(ref_mu) and bits(dmu[i]) == bits(ref_dmu), (model, x)
        s_mu, s_dmu = law.eval(float(x))
        assert bits(s_mu) == bits(ref_mu) and bits(s_dmu) == bits(ref_dmu)
    lo, hi = ctypes.c_double(), ctypes.c_double()
    capi.suspension_closure_valid_range(handle, ctypes.byref(lo), ctypes.byref(hi))
    assert law.valid_range == (lo.value, hi.value)
    d = ctypes.c_int()
    capi.suspension_closure_dimension(handle, ctypes.byref(d))
    assert law.dimension == d.value
    capi.suspension_closure_close(handle)


def test_arrays_keep_their_shape():
    law = suspension.Closure("boyer")
    c = np.array([[0.0, 0.1, 0.2], [0.3, 0.4, 0.5]])
    mu, dmu = law.eval(c)
    assert mu.shape == c.shape and dmu.shape == c.shape
    assert mu[1, 0] == law.eval(0.3)[0]
    assert mu[0, 0] == 1.0 and dmu[0, 0] == 2.5
    mu0, _ = law.eval(np.array([0.2]))
    assert mu0.shape == (1,)
    empty, _ = law.eval(np.zeros((0,)))
    assert empty.shape == (0,)
    # Lists and integer arrays are converted.
    assert law.eval([0.1, 0.2])[0].shape == (2,)
    assert law.eval(0)[0] == 1.0


def test_a_bad_entry_raises_value_error_naming_index_and_value():
    law = suspension.Closure("maron-pierce", c_star=0.77)
    with pytest.raises(ValueError, match=r"c\[2\] = 0\.9: closure 'maron-pierce': c = 0\.9 is outside its domain"):
        law.eval(np.array([0.1, 0.2, 0.9, 0.3]))
    with pytest.raises(ValueError, match=r"c\[1, 0\] = nan"):
        law.eval(np.array([[0.1, 0.2], [math.nan, 0.3]]))
    with pytest.raises(ValueError, match=r"c\[0\] = -0\.1"):
        law.eval(np.array([-0.1]))
    with pytest.raises(ValueError, match="c = -1 is not a concentration"):
        law.eval(-1.0)
    # Nothing is returned for an array with a bad entry: the call raises.


def test_errors_raise_value_error_with_the_library_message():
    with pytest.raises(ValueError, match="key 'model': value 'maron-peirce' is not a known model"):
        suspension.Closure("maron-peirce", c_star=0.77)
    with pytest.raises(ValueError, match="key 'c_star': value '-0.5'"):
        suspension.Closure("mooney", c_star=-0.5)
    with pytest.raises(ValueError, match="key 'c_star': value '<absent>' is required"):
        suspension.Closure("maron-pierce")
    with pytest.raises(ValueError, match="key 'mu2'.*not a parameter of this model"):
        suspension.Closure("zarraga", mu2=0.8)
    # c_star and A are ignored by a law without them, as by the C API's make.
    assert suspension.Closure("zarraga", A=2.5).eval(0.3) == suspension.Closure("zarraga").eval(0.3)
    with pytest.raises(ValueError, match="key 'c_cap'"):
        suspension.Closure("maron-pierce", c_star=0.77).regularize(0.8)
    with pytest.raises(ValueError, match="does-not-exist.yaml"):
        suspension.Closure.open("does-not-exist.yaml")


def test_regularize_and_parameters():
    law = suspension.Closure("maron-pierce", c_star=0.77)
    assert law.c_cap == math.inf
    same = law.regularize(0.7315)
    assert same is law and law.c_cap == 0.7315
    mu_cap, slope = law.eval(0.7315)
    mu, dmu = law.eval(0.9)
    assert dmu == slope and mu == pytest.approx(mu_cap + slope * (0.9 - 0.7315), rel=1e-15)
    boyer = suspension.Closure("boyer", mu2=0.8)
    assert boyer.parameters == {"c_star": 0.585, "mu1": 0.32, "mu2": 0.8, "I0": 0.005}
    assert boyer.dimension == 3
    assert suspension.Closure("thomas").c_star == math.inf
    assert suspension.Closure("thomas").valid_range == (0.0, math.inf)
    assert suspension.Closure("einstein", dimension=3).parameters == {"A": 2.5}


def test_closure_file(capi):
    law = suspension.Closure.open(CLOSURE_FILE)
    assert law.valid_range == (0.05, 0.6)
    assert law.dimension == 2
    assert law.concentration_axis == "effective"
    assert law.mu0 == 0.001 and law.mu0_units == "Pa s"
    assert law.fit["stderr"]["c_star"] > 0
    assert law.provenance["table"]
    handle = ctypes.c_void_p()
    assert capi.suspension_closure_open(CLOSURE_FILE.encode(), ctypes.byref(handle)) == 0
    for x in (0.0, 0.2, 0.45):
        assert tuple(map(bits, law.eval(x))) == tuple(map(bits, c_eval(capi, handle, x)))
    lo, hi = ctypes.c_double(), ctypes.c_double()
    capi.suspension_closure_valid_range(handle, ctypes.byref(lo), ctypes.byref(hi))
    assert (lo.value, hi.value) == law.valid_range
    capi.suspension_closure_close(handle)


def test_fit_ranks_like_the_command():
    truth = suspension.Closure("maron-pierce", c_star=0.77)
    c = np.arange(0.05, 0.61, 0.05)
    mu, _ = truth.eval(c)
    fits = suspension.fit(c, mu, 0.02 * mu, models=["mooney", "maron-pierce", "krieger-dougherty"],
                          bootstrap=50)
    assert [f["rank"] for f in fits] == [1, 2, 3]
    best = fits[0]
    assert best["model"] == "maron-pierce"
    assert best["parameters"]["c_star"] == pytest.approx(0.77, abs=1e-8)
    assert best["chi2"] < 1e-12
    assert best["aicc"] <= fits[1]["aicc"] <= fits[2]["aicc"]
    assert best["stderr"]["c_star"] > 0
    lo, hi = best["ci"]["c_star"]
    assert lo <= 0.77 <= hi
    assert best["closure"].eval(0.3) == truth.eval(0.3)
    assert len(suspension.fit(c, mu, 0.02 * mu, bootstrap=0)) == 5
    with pytest.raises(ValueError, match=r"sigma\[0\]"):
        suspension.fit(c, mu, -mu, models=["mooney"])
