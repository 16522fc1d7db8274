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


def test_coverage_is_the_mean_distance_from_each_region_sample_to_its_own_segment():
    from dexfg_framework.optim.losses import CM, _coverage

    # two segments of two samples each; two regions, segment 0's own is region 1, segment 1 has none
    hand = torch.tensor([[[[0.0, 0, 0], [0.02, 0, 0]], [[5.0, 5, 5], [5.0, 5, 5]]]], requires_grad=True)
    reg = torch.tensor([[[[9.0, 9, 9], [9.0, 9, 9], [9.0, 9, 9]],
                         [[0.0, 0.01, 0], [0.02, 0.01, 0], [0.05, 0, 0]]]])
    same = torch.tensor([[[False, True], [False, False]]])
    # region 1's samples are 1 cm, 1 cm and 3 cm from their nearest samples of segment 0
    got = _coverage(hand, reg, same)
    assert torch.allclose(got, torch.tensor([(0.01 + 0.01 + 0.03) / 3 * CM]))
    got.sum().backward()
    # only segment 0 is pulled: its first sample towards (0, 0.01, 0), its second towards the other two
    assert hand.grad[0, 1].abs().sum() == 0 and hand.grad[0, 0].abs().sum() > 0
    assert _coverage(hand, reg, torch.zeros_like(same)).item() == 0.0


def test_set_distance_searched_in_blocks_of_rows_equals_one_search(monkeypatch):
    """The CPU search takes a cache-sized block of rows at a time: with blocks of one and of two
    rows (a last block shorter) the same pairs, values and gradients as one block of all rows."""
    import dexfg_framework.geometry.distance as distance

    g = torch.Generator().manual_seed(1)
    a = torch.randn(5, 4, 9, 3, generator=g, requires_grad=True)
    b = torch.randn(5, 3, 11, 3, generator=g, requires_grad=True)
    ref = _reference(a, b)
    whole = set_distance(a, b)
    g_whole = torch.autograd.grad(whole.sum(), (a, b))
    for rows in (1, 2):
        monkeypatch.setattr(distance, "CPU_SEARCH_ENTRIES", rows * 4 * 9 * 3 * 11)
        assert distance.rows_per_chunk(a.device, 4 * 9 * 3 * 11) == rows
        out = set_distance(a, b)
        assert torch.equal(out, whole) and torch.allclose(out, ref, atol=1e-5)
        for got, want in zip(torch.autograd.grad(out.sum(), (a, b)), g_whole):
            assert torch.equal(got, want)


def test_set_distance_of_no_sets_is_empty():
    a, b = torch.zeros(2, 0, 4, 3), torch.zeros(2, 3, 5, 3)
    assert set_distance(a, b).shape == (2, 0, 3) and set_distance(b, a).shape == (2, 3, 0)
    assert set_distance(torch.zeros(0, 2, 4, 3), torch.zeros(0, 3, 5, 3)).shape == (0, 2, 3)


def test_surface_coverage_is_each_region_samples_distance_to_its_own_segment_beyond_the_margin():
    """Region samples set 1, 2 and 8 mm out from the index distal's surface of a real hand: with a
    3 mm margin only the 8 mm ones count, 0.5 cm each, whatever the other segments are near."""
    import numpy as np

    from support import hand_model
    from dexfg_framework import canonical
    from dexfg_framework.optim.losses import _surface_coverage

    model = hand_model("allegro")
    seg = canonical.SEGMENT_INDEX["index_distal"]
    q = model.named_pose("open", torch.float64)
    W = torch.eye(4, dtype=torch.float64)[None]
    T = model.forward_kinematics(q, W)
    with torch.no_grad():
        x, n = (t[0] for t in model.surface_points(T))
    on = np.flatnonzero(model.surface.segment == seg)
    links = [i for i, s in enumerate(model.link_segment) if s == seg]
    with torch.no_grad():  # samples on the segment's shapes with free space in front of them
        d = model.signed_distance(T, torch.stack([x[on], x[on] + 0.008 * n[on]]), per_link=True)[..., links].amin(-1)
    good = on[((d[0].abs() < 1e-4) & ((d[1] - 0.008).abs() < 1e-4)).numpy()][:12]
    assert len(good) == 12
    offsets = torch.tensor([0.001, 0.002, 0.008] * 4, dtype=torch.float64)
    reg = (x[good] + offsets[:, None] * n[good])[None, None]  # (1, 1, 12, 3): one region
    idx = torch.as_tensor(on[:4])[None, None]  # (1, 1, 4): one pair row, the segment's samples
    same = torch.tensor([[[True]]])
    T = T.detach().requires_grad_(True)
    got = _surface_coverage(model, T, idx, reg, same, margin=0.3)
    assert got.item() == pytest.approx((0.8 - 0.3) * 4 / 12, abs=1e-3)
    got.sum().backward()
    assert T.grad.abs().sum() > 0
    assert _surface_coverage(model, T, idx, reg, torch.zeros_like(same), margin=0.3).item() == 0.0
    # all within the margin: nothing to ask
    near = (x[good] + 0.002 * n[good])[None, None]
    assert _surface_coverage(model, T, idx, near, same, margin=0.3).item() == pytest.approx(0.0, abs=1e-9)


def test_spill_counts_the_hand_near_samples_the_demonstration_did_not_touch():
    """Four object samples: two the demonstration touched (map at or above its 5 mm value), two it
    did not; the hand 1 mm and 7 mm from the untouched ones. Only the 1 mm one counts, 0.4 cm; a
    padded sample counts nothing."""
    from dexfg_framework.contact.extract import contact_value
    from dexfg_framework.optim.losses import _spill

    at5 = float(contact_value(torch.tensor(0.005, dtype=torch.float64)))
    contact = torch.tensor([[1.0, at5, at5 * 0.5, 0.0, 0.0]], dtype=torch.float64)
    d_obj = torch.tensor([[0.0, 0.001, 0.001, 0.007, -0.002]], dtype=torch.float64, requires_grad=True)
    mask = torch.tensor([[1.0, 1, 1, 1, 0]], dtype=torch.float64)
    got = _spill(d_obj, contact, mask, distance=0.5)
    assert got.item() == pytest.approx(0.4)
    got.sum().backward()
    assert d_obj.grad.tolist() == [[0.0, 0.0, -100.0, 0.0, 0.0]]  # only the near untouched sample pulls
