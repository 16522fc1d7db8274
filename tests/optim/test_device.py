"""The optimisation follows the device and dtype of its inputs: float64 on the CPU here, CUDA
where a GPU is present (the ``cuda`` tests are skipped without one)."""
from __future__ import annotations

import numpy as np
import pytest
import torch

from dexfg_framework.errors import DexfgError
from dexfg_framework.optim.optimize import OptimConfig, optimize_grasp
from dexfg_framework.synth.pipeline import SynthConfig, Synthesizer, config_with, resolve_device
from dexfg_framework.optim.target import make_target

cuda = pytest.mark.skipif(not torch.cuda.is_available(), reason="no CUDA device")


@pytest.fixture(scope="module")
def problem():
    syn = Synthesizer("allegro", "mug", config_with(SynthConfig(), steps=15, seeds=3, refine=False))
    q0, _ = syn.initial_grasp()
    tgt = make_target(syn.maps, syn.demo.object, syn.finger_map, syn.scale)
    W0 = syn.demo.wrist.clone().double()
    W0[:, :3, 3] *= syn.scale
    return syn, q0, W0, tgt


def test_the_optimisation_runs_in_the_inputs_dtype(problem):
    syn, q0, W0, tgt = problem
    cfg = OptimConfig(steps=15, seeds=3)
    r32 = optimize_grasp(syn.model, tgt, q0.float(), W0.float(), cfg, seed=1)
    r64 = optimize_grasp(syn.model, tgt, q0.double(), W0.double(), cfg, seed=1)
    assert r32.q_all.dtype == torch.float32 and r64.q_all.dtype == torch.float64
    assert r64.wrist_all.dtype == torch.float64
    # the same start (jitter drawn from the seed alike) and the same descent, up to float32 rounding
    np.testing.assert_allclose(r64.history[0], r32.history[0], rtol=1e-4)
    np.testing.assert_allclose(r64.loss_all, r32.loss_all, rtol=2e-2)
    assert r64.history[-1].min() < r64.history[0].min()


def test_device_names_are_checked():
    assert resolve_device("cpu") == torch.device("cpu")
    with pytest.raises(DexfgError, match="not a torch device"):
        resolve_device("gpu0")
    if not torch.cuda.is_available():
        with pytest.raises(DexfgError, match="no CUDA device"):
            resolve_device("cuda")


@cuda
@pytest.mark.cuda
def test_the_optimisation_on_cuda_matches_the_cpu(problem):
    syn, q0, W0, tgt = problem
    cfg = OptimConfig(steps=15, seeds=3)
    cpu = optimize_grasp(syn.model, tgt, q0.float(), W0.float(), cfg, seed=1)
    gpu = optimize_grasp(syn.model, tgt.to("cuda"), q0.float().cuda(), W0.float().cuda(), cfg, seed=1)
    assert gpu.q_all.device.type == "cuda"
    np.testing.assert_allclose(gpu.history[0], cpu.history[0], rtol=1e-4)
    np.testing.assert_allclose(gpu.loss_all, cpu.loss_all, rtol=2e-2)


@cuda
@pytest.mark.cuda
def test_synthesis_on_cuda_writes_the_cpu_records():
    cfg = config_with(SynthConfig(), steps=15, seeds=3, refine=True)
    a = Synthesizer("allegro", "mug", cfg).synthesize_one(1)
    b = Synthesizer("allegro", "mug", cfg, device="cuda").synthesize_one(1)
    assert a["best_seed"] == b["best_seed"]
    for name in a["optimized"]["q"]:
        assert abs(a["optimized"]["q"][name] - b["optimized"]["q"][name]) < 1e-2, name
    assert abs(a["losses"]["total"] - b["losses"]["total"]) < 0.02 * abs(a["losses"]["total"]) + 1e-3
