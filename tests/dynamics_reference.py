"""The arm's equations of motion written again, independently of the package,
from docs/design.md §1, for the tests to compare against."""

import numpy as np


def mass(p, th2):
    c1, c2, c3 = p[0], p[1], p[2]
    c = np.cos(th2)
    return np.array([[c1 + 2 * c3 * c, c2 + c3 * c], [c2 + c3 * c, c2]])


def nonlinear(p, th2, w):
    """phi + psi."""
    c3, mu1, mu2 = p[2], p[3], p[4]
    s = np.sin(th2)
    return np.array([-c3 * (2 * w[0] * w[1] + w[1] ** 2) * s + mu1 * w[0],
                     c3 * w[0] ** 2 * s + mu2 * w[1]])


def rhs(x, tau, p, h):
    acc = np.linalg.solve(mass(p, x[1]), np.asarray(h) * tau - nonlinear(p, x[1], x[2:]))
    return np.concatenate([x[2:], acc])


def kinetic_energy(p, x):
    w = x[2:]
    return 0.5 * w @ mass(p, x[1]) @ w


def table_ii_c(p):
    """(c1, c2, c3, mu1, mu2) of a physical two-link arm (dict as plant.TABLE_II), by hand."""
    c1 = p["m1"] * p["lc1"] ** 2 + p["m2"] * (p["l1"] ** 2 + p["lc2"] ** 2) + p["I1"] + p["I2"]
    return np.array([c1, p["m2"] * p["lc2"] ** 2 + p["I2"], p["m2"] * p["l1"] * p["lc2"], p["mu1"], p["mu2"]])
