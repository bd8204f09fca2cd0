"""The two mode filters on a window with 30 % wild outliers (README, "The two
mode filters side by side"): 140 samples around 0.0483 (standard deviation
0.2 %) and 60 Cauchy samples of scale 1e3, shuffled, the stream of
tests/test_mode_filter.py::test_robust_to_thirty_percent_wild_outliers.

    python bench/mode_filter_outliers.py [--seeds 5]

Prints, per seed, each method's relative error of the filtered value after
the 200 samples.
"""

import argparse

import numpy as np

from anmpc import _core

CENTRE = 0.0483


def stream(rng):
    inliers = rng.normal(CENTRE, 0.002 * CENTRE, 140)
    outliers = rng.standard_cauchy(60) * 1e3
    return rng.permutation(np.concatenate([inliers, outliers]))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", type=int, default=5)
    args = parser.parse_args()
    print("seed  exact [%]  grid [%]")
    for seed in range(args.seeds):
        samples = stream(np.random.default_rng(seed))
        errors = []
        for method in (_core.ModeMethod.exact, _core.ModeMethod.grid):
            f = _core.ModeFilter(window=200, min_fill=50, method=method)
            for x in samples:
                f.push(x)
            errors.append(100 * abs(f.value / CENTRE - 1))
        print(f"{seed:4d}  {errors[0]:9.3f}  {errors[1]:8.3f}")


if __name__ == "__main__":
    main()
