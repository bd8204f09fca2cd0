"""Golden hashes: the closed-loop runs whose results are the project's record
(the paper run, its fault variants, random scenarios, and the momentum chain
on the same), pinned bit for bit by the SHA-256 of every array the controller
produces. A refactor must leave every hash as it is; a change that moves one
is a method change and must say so.

The closed loop is chaotic at round-off, so the hashes hold for one platform's
libm and compiler flags: they were recorded on x86-64 Linux (glibc, GCC 12,
the wheel's Release flags) and are skipped elsewhere, where the behavioural
tests still run. `python tests/test_golden.py` prints the current hashes.
"""

import dataclasses
import hashlib
import platform
import sys

import numpy as np
import pytest

import anmpc

# The arrays the controller produces; the plant's truth (theta) is included,
# since a change in the law moves it.
FIELDS = ("tau", "estimate", "statistic", "v", "raw_p1", "raw_p2", "h_hat", "residual",
          "fault_kind", "mode", "reason", "theta")


def _momentum_runs(prefix: str, momentum: anmpc.ControllerConfig) -> dict:
    encoder = anmpc.Encoder(counts_per_rev=2**16, seed=3)
    runs = {
        f"{prefix}_paper": lambda: anmpc.scenarios.paper(controller=momentum),
        f"{prefix}_paper_encoder": lambda: dataclasses.replace(
            anmpc.scenarios.paper(controller=momentum, duration=27.0), sensor=encoder),
    }
    for seed in range(5):
        runs[f"{prefix}_random_{seed}"] = (lambda s=seed: anmpc.scenarios.random(
            s, duration=15.0, controller=momentum,
            sensor=anmpc.Encoder(counts_per_rev=2**16, seed=s)))
    return runs


def _runs():
    runs = {
        "paper": lambda: anmpc.scenarios.paper(),
        "paper_fault_joint1": lambda: anmpc.scenarios.paper(fault_joint=1, fault_time=15.0, duration=20.0),
        "paper_no_fault": lambda: anmpc.scenarios.paper(fault_time=None, duration=20.0),
    }
    for seed in range(5):
        runs[f"random_{seed}"] = (lambda s=seed: anmpc.scenarios.random(s, duration=15.0))
    runs.update(_momentum_runs("momentum", anmpc.ControllerConfig.momentum_chain()))
    # Without the fits' prior.
    runs.update(_momentum_runs("momentum_no_prior", anmpc.ControllerConfig.momentum_chain(momentum_prior=0.0)))
    # With joint 2's rotor inertia in the model (opt-in).
    runs.update(_momentum_runs("momentum_armature", anmpc.ControllerConfig.momentum_chain(momentum_armature_sd=0.01)))
    # The preset without Coulomb friction in the model (the preset before
    # 2026-12-18 evening, bit for bit), and with a tilted base's gravity (opt-in).
    runs.update(_momentum_runs("momentum_frictionless", anmpc.ControllerConfig.momentum_chain(momentum_coulomb_sd=0.0)))
    runs.update(_momentum_runs("momentum_gravity", anmpc.ControllerConfig.momentum_chain(momentum_gravity_sd=0.2)))
    return runs


RUNS = _runs()

# 2026-12-18: the momentum_* runs moved with the real-sensor preset's fits'
# prior (momentum_prior = 0.2, a method change: docs/momentum.md), and again
# (2026-12-18 morning) with the start treated as a restart of the fits,
# joint 2's fit 4x4 (a2's column zero unless momentum_armature_sd > 0), its
# sums in index order, and the residual test's friction hypothesis
# (residual_friction_width = 0.05), and the torque limited to (10, 6) N m (it binds
# in momentum_armature_paper_encoder only); momentum_no_prior_random_0, 2, 3
# and 4 held their hashes of before all of it. The runs that stop moved
# again with the preset's stop (stop = "hold": the working joint brakes and
# holds instead of coasting; docs/design.md §7, "Stops"); those that do not
# stop kept theirs.
# 2026-12-18 night: the momentum_* runs moved with Coulomb friction in the
# preset's model (momentum_coulomb_sd = 0.3, a method change the real-arms
# issue asks for: docs/design.md §12, "A real arm's terms");
# momentum_frictionless_* hold the hashes of the preset before it, bit for
# bit through the wider rows, and momentum_no_prior_random_0, 2, 3 and 4
# kept theirs.
GOLDEN = {
    "momentum_armature_paper": "8d717aa59e567a21f04cde86bbf6375272401c4d96560bb9b567e3f22eb00e08",
    "momentum_armature_paper_encoder": "59a64a95659b28f5a507b0c4894ceafad8cfb8aac53717823e57cd0c12d2dcdc",
    "momentum_armature_random_0": "de5ae125b40d9df995b9ed6069d1abe26ae9a791c6c5d33f00fcacf6540f39e9",
    "momentum_armature_random_1": "05e72d50017d481eb5a141d96f7836aec6d5dbc9141a102e7efaaee87fc7ee61",
    "momentum_armature_random_2": "0edc11f53fb9695f5ce7f36393b55779c7d9d6151a91e08e80663f27c97ee536",
    "momentum_armature_random_3": "ef353a0e50d801d722176554e270984f34e9b905d5969ee99786aa23c03efb7d",
    "momentum_armature_random_4": "6226b16af0de10de1b93ce95828ab30a254d1987d6ca2d2bb9faa6b6051ee573",
    "momentum_frictionless_paper": "af6404017ddb07367845c65306c8b1b5d8c5af45155fa27ec14312fb07146fa0",
    "momentum_frictionless_paper_encoder": "0231c05de78909cdbc0afc0c4d2fdd84eb983a5dcfa635fee80287a3e74cbabd",
    "momentum_frictionless_random_0": "6d239aa41d8b8703b9cab6c7a10d9798eac0f800678c9015698338d974cd0819",
    "momentum_frictionless_random_1": "05883bac2d88ba105d095ce36caa9694feb78c544f936b0497b9c8cf7abded47",
    "momentum_frictionless_random_2": "39f84472a0ffa9525e88409b9cd50efd0881cab483879bb27e84bb72ef812271",
    "momentum_frictionless_random_3": "4e48b51c4dcc6924d021ccd38dbdf5756765595f9bc7ec478647b2c35a5cb5e5",
    "momentum_frictionless_random_4": "3ada0cb81f0dcb8f83d04df453d06228f41f9176aeb0f3611efdd386ef6206f6",
    "momentum_gravity_paper": "160cf15a3c71ad02c6283f2abe9defe9e43be75913a816702269530a0ae9326e",
    "momentum_gravity_paper_encoder": "8688799f204c27af55f4be2b27bcb401c1bf80f8b33a7eca7113b1984a4360a1",
    "momentum_gravity_random_0": "79a6080e524c6b190461d7911d10bc36ffecefe2d448a153be336b8c0cbffe32",
    "momentum_gravity_random_1": "d7dcfe685996d7ad34fd4f5a2a7a4294275c6cd6618286307308a4ad2fe20b26",
    "momentum_gravity_random_2": "0c906d07a553a19826189dcdbeb3cd90a47d7ffd73118d0183f5ba77bb3a04c8",
    "momentum_gravity_random_3": "fd5dd19863a4f7dc8cb1d1d7522d82f34d9074abee185baee4d053b4334116e8",
    "momentum_gravity_random_4": "57a258aa56aeabb8bf3fd0117a67a803c84c97ee20ee06b0361dc2773b6daadb",
    "momentum_no_prior_paper": "283d5a579973c7b6a8f2107f0e6fcbca5eb9308e6311efa08fae2a48b09b2569",
    "momentum_no_prior_paper_encoder": "56a5a472eba6eda7f198636b5bec14fca370ff18e96d2e88af208d75e2820bdf",
    "momentum_no_prior_random_0": "8ce98501d4c90dcee9a8618f8f1407ab405a1cf1d4a4b9a19f3c6a281e7f7567",
    "momentum_no_prior_random_1": "0db9cb2fceea09e55dc2995c75e4172e9b06a45f10701fec04729134894bcd4f",
    "momentum_no_prior_random_2": "6bdc5c3395a0fb26399cecf689399579236c94b3d8fdfb372c210089128ed650",
    "momentum_no_prior_random_3": "be9fae8c4c97e4c4b095a2cfcd0c0ad4f02e39499412239384eed71fab6da97d",
    "momentum_no_prior_random_4": "40621e3062900d93d2f077ec1c739c92730c7a8c0a899e6102c490da606fa166",
    "momentum_paper": "ca3960252d7ecaaee1eb43593d52af8364483cdf06ad919234f3e2b15ac8481e",
    "momentum_paper_encoder": "5e449363691145f8405e45bfc5d5d83ae596765e7265ddc3c2eab375b47e7068",
    "momentum_random_0": "4059800542dbfb2e20f75c6159ae61237660185899dd2838a33e3b591dce4816",
    "momentum_random_1": "fb5bea949054470759ab47c1c4371bdd28e104c8b61e35c03c4c533121b53959",
    "momentum_random_2": "c13f18a23ec0de3d062b816ba032c03ade2283ff626c724d7579a4bdb3562837",
    "momentum_random_3": "461947cb3f0bf91b8df2454921d03079ba95c698647a42a5873f31fe9dca611d",
    "momentum_random_4": "a35cd65c23082b154f8c348f86af42e011e9c66c93e3bde34c6e5e0c9b95e6de",
    "paper": "d350a0c68e2a3ddf7b630489ae06883573b540365df1449579e324c519c9b4b3",
    "paper_fault_joint1": "562ecdd9bb139eaf1d12a67b3fdab7e41f59c59eb8aad970f35a07948a5abda4",
    "paper_no_fault": "c4015381e1db8e2440d59826405cddac6cb2e81aeea244159fc6745172e791fc",
    "random_0": "4f1418ab48f2cc582fbae334aca3bb6dc267cc425fa99493dcb47ff6279547fb",
    "random_1": "399e2c220f1063ce210131585a0ddfdeffc349519440f7268541aa594f53bc1f",
    "random_2": "8c551855eec6847f36873788b08d0b5915a3461fb9a79418b1570bd735f91e73",
    "random_3": "614119b62d224b2c08b6d560d03764376c93a0b49725508f84c14749625e1ae6",
    "random_4": "5fcf47d8174721e0b887082004a76dff2b0128c7fa365ca9ec13594139e76aa9",
}


def digest(result) -> str:
    """SHA-256 of FIELDS. Another chain's own column (None: v under the
    momentum chain, residual under the paper chain) is hashed as the zeros
    the log held there until 2026-12-18, so the recorded hashes stand."""
    sha = hashlib.sha256()
    for name in FIELDS:
        value = getattr(result, name)
        array = np.ascontiguousarray(np.zeros((len(result.t), 2)) if value is None else value)
        sha.update(name.encode())
        sha.update(str(array.dtype).encode() + str(array.shape).encode())
        sha.update(array.tobytes())
    return sha.hexdigest()


RECORDED_ON = platform.system() == "Linux" and platform.machine() == "x86_64"


@pytest.mark.skipif(not RECORDED_ON, reason="golden hashes are recorded for x86-64 Linux (glibc) only")
@pytest.mark.parametrize("name", sorted(RUNS))
def test_run_is_bit_for_bit_the_recorded_one(name):
    assert digest(anmpc.simulate(RUNS[name]())) == GOLDEN[name], \
        f"{name}: the closed loop moved (a method change must update GOLDEN and say why)"


def test_every_run_has_a_hash():
    assert sorted(GOLDEN) == sorted(RUNS)


if __name__ == "__main__":  # pragma: no cover
    for key in sorted(RUNS):
        print(f'    "{key}": "{digest(anmpc.simulate(RUNS[key]()))}",', file=sys.stdout)
