"""The pair term's closest distance between point sets: the value and gradient of the full
distance matrix's minimum, differentiated through the closest pair only."""
import pytest
import torch

from dexfg_framework.geometry.distance import set_distance


def _reference(a, b):
    B, S, Ka, _ = a.shape
    R, Kb = b.shape[1:3]
    return torch.cdist(a.reshape(B, -1, 3), b.reshape(B, -1, 3)).reshape(B, S, Ka, R, Kb).amin(dim=(2, 4))


@pytest.mark.parametrize("dtype,tol", [(torch.float64, 1e-12), (torch.float32, 1e-5)])
def test_set_distance_matches_the_full_matrix_minimum(dtype, tol):
    g = torch.Generator().manual_seed(0)
    a = torch.randn(3, 4, 7, 3, generator=g, dtype=dtype, requires_grad=True)
    b = torch.randn(3, 5, 6, 3, generator=g, dtype=dtype, requires_grad=True)
    w = torch.randn(3, 4, 5, generator=g, dtype=dtype)
    ref = _reference(a, b)
    out = set_distance(a, b)
    assert out.shape == (3, 4, 5)
    assert torch.allclose(out, ref, atol=tol)
    for got, want in zip(torch.autograd.grad((out * w).sum(), (a, b)), torch.autograd.grad((ref * w).sum(), (a, b))):
        assert torch.allclose(got, want, atol=tol)


def test_set_distance_by_hand():
    a = torch.tensor([[[[0.0, 0, 0], [1.0, 0, 0]]]])  # one set of two points
    b = torch.tensor([[[[3.0, 0, 0], [5.0, 0, 0]], [[1.0, 2.0, 0], [9.0, 9.0, 0]]]])  # two sets
    assert torch.allclose(set_distance(a, b), torch.tensor([[[2.0, 2.0]]]))
