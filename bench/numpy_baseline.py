"""A straightforward numpy implementation of the paper scenario's closed loop
(docs/design.md §1-§9), as a user might write it before reaching for anmpc: the
baseline that bench_python.py compares anmpc.simulate against. Not part of
the package; it recomputes each mode from a fresh sort."""

import numpy as np

NOMINAL = np.array([0.0711, 0.0173, 0.0152, 0.0390, 0.0350])
PAYLOAD = np.array([0.1502, 0.0374, 0.0483, 0.0390, 0.0400])


def mass(p, th2):
    c = np.cos(th2)
    return np.array([[p[0] + 2 * p[2] * c, p[1] + p[2] * c], [p[1] + p[2] * c, p[1]]])


def bias(p, th2, w):
    s = np.sin(th2)
    return np.array([-p[2] * (2 * w[0] * w[1] + w[1] ** 2) * s + p[3] * w[0],
                     p[2] * w[0] ** 2 * s + p[4] * w[1]])


def rk4(x, tau, p, h, dt, substeps=4):
    def f(y):
        return np.concatenate([y[2:], np.linalg.solve(mass(p, y[1]), h * tau - bias(p, y[1], y[2:]))])
    step = dt / substeps
    for _ in range(substeps):
        k1 = f(x)
        k2 = f(x + step / 2 * k1)
        k3 = f(x + step / 2 * k2)
        k4 = f(x + step * k3)
        x = x + step / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x


def mode(window, trim=0.1, bins=8, levels=3):
    s = np.sort(window)
    n = len(s)
    cut = int(trim * n)
    lo, hi = s[cut], s[n - 1 - cut]
    a, b = np.searchsorted(s, lo, "left"), np.searchsorted(s, hi, "right")
    for _ in range(levels):
        if not hi > lo:
            break
        edges = lo + np.arange(1, bins) * ((hi - lo) / bins)
        idx = np.concatenate([[a], np.clip(np.searchsorted(s, edges, "left"), a, b), [b]])
        j = int(np.argmax(np.diff(idx)))
        a, b = idx[j], idx[j + 1]
        lo, hi = s[a], s[b - 1]
    return 0.5 * (s[(a + b - 1) // 2] + s[(a + b) // 2])


def run(duration=30.0, dt=1e-3, horizon=10, window=200, min_fill=50):
    amplitude, frequency = np.array([0.5, 0.4]), np.array([0.5, 0.7])
    desired = lambda t: amplitude * (1 - np.cos(2 * np.pi * frequency * t))  # noqa: E731
    ht = horizon * dt
    x = np.concatenate([desired(0.0), [0.0, 0.0]])
    theta_prev, vel_prev = x[:2].copy(), np.zeros(2)
    taus = [np.zeros(2), np.zeros(2)]
    rows1, rows2, u1, u2 = [], [], [], []
    windows = [[] for _ in range(7)]
    prior = np.array([*NOMINAL[:4], *NOMINAL[1:3], NOMINAL[4]])
    estimate = NOMINAL.copy()
    fault = [False, False]
    n = int(round(duration / dt))
    theta_log = np.zeros((n, 2))
    for k in range(n):
        t = k * dt
        p_true = PAYLOAD if 10 <= t < 20 else NOMINAL
        h = np.array([1.0, 0.0 if t >= 25 else 1.0])
        theta = x[:2].copy()
        vel = (theta - theta_prev) / dt
        acc = (vel - vel_prev) / dt
        c, s = np.cos(theta[1]), np.sin(theta[1])
        u = 0.5 * (taus[0] + taus[1])
        rows1.append([acc[0], acc[1], (2 * acc[0] + acc[1]) * c - (2 * vel[0] * vel[1] + vel[1] ** 2) * s, vel[0]])
        rows2.append([acc[0] + acc[1], acc[0] * c + vel[0] ** 2 * s, vel[1]])
        u1.append(u[0])
        u2.append(u[1])
        for rows, us, offset, size in ((rows1, u1, 0, 4), (rows2, u2, 4, 3)):
            if len(rows) < size:
                continue
            d, rhs = np.array(rows[-size:]), np.array(us[-size:])
            det = abs(np.linalg.det(d))
            if np.abs(rhs).max() < 1e-9 or not det > 0 or np.linalg.norm(d, axis=1).prod() > 1e18 * det:
                continue
            for i, value in enumerate(np.linalg.solve(d, rhs)):
                windows[offset + i] = (windows[offset + i] + [value])[-window:]
        filtered = np.array([mode(np.array(w)) if len(w) >= min_fill else p for w, p in zip(windows, prior)])
        fault[0] |= np.abs(filtered[:4]).sum() > 1.0
        fault[1] |= np.abs(filtered[4:]).sum() > 0.5
        candidate = np.array([filtered[0], filtered[4], filtered[5], filtered[3], filtered[6]])
        if (candidate[0] > 0 and candidate[1] > 0 and candidate[3] >= 0 and candidate[4] >= 0
                and candidate[0] * candidate[1] - candidate[1] ** 2 - candidate[2] ** 2 > 0):
            estimate = candidate
        error = desired(t) - theta
        if fault[0] or fault[1]:
            tau = np.zeros(2)
        else:
            tc = 10.0 * np.tanh(np.abs(error) / 0.2)
            decay = np.where(tc > 0, np.exp(-ht / np.where(tc > 0, tc, 1.0)), 0.0)
            reference = desired(t + ht) - decay * error
            tau = mass(estimate, theta[1]) @ (2 / ht ** 2 * (reference - vel * ht - theta)) + bias(estimate, theta[1], vel)
        theta_log[k] = theta
        taus = [tau, taus[0]]
        theta_prev, vel_prev = theta, vel
        x = rk4(x, tau, p_true, h, dt)
    return theta_log
