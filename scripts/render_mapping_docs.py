"""The hand mapping on a demonstration, under the paper's cost and under the free-finger weight, beside
the human grasp (docs/evaluation/failures/svh_pen_mapping.png):

    .venv/bin/python scripts/render_mapping_docs.py --hand schunk_svh --category pen \
        --out docs/evaluation/failures/svh_pen_mapping.png
"""
from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import torch  # noqa: E402

from dexfg_framework.contact.posed_hand import PosedHand  # noqa: E402
from dexfg_framework.contact.render import render_grasp_grid  # noqa: E402
from dexfg_framework.synth.pipeline import SynthConfig, Synthesizer  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hand", default="schunk_svh")
    ap.add_argument("--category", default="pen")
    ap.add_argument("--weights", type=float, nargs="+", default=[1.0, 0.2], help="free-finger weights, one column each")
    ap.add_argument("--joint", default="right_hand_Thumb_Opposition", help="a joint whose mapped angle is printed")
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    torch.set_num_threads(1)
    items = []
    syn = None
    for w in args.weights:
        cfg = SynthConfig()
        syn = Synthesizer(args.hand, args.category, replace(cfg, mapping=replace(cfg.mapping, free_finger_weight=w)))
        q, _ = syn.initial_grasp()
        names = syn.model.actuated_joint_names
        angle = f"\n{args.joint.removeprefix('right_hand_')} {float(q[0, names.index(args.joint)]):.2f} rad" \
            if args.joint in names else ""
        label = "the paper's mapping" if w == 1 else f"free-finger weight {w:g}"
        items.append((f"{args.hand}, {label}{angle}", syn.demo.object,
                      PosedHand.from_model(syn.model, q.double(), syn.demo_wrist.double())))
    assert syn is not None
    human = syn.human.to_canonical(syn.demo_q)
    items.insert(0, (f"human demonstration\nthumb_cmc_rot {human['thumb_cmc_rot']:.2f} rad", syn.demo.object,
                     syn.demo.hand))
    path = render_grasp_grid(items, args.out, title=f"the hand mapping on the {args.category} demonstration "
                                                    "(before optimisation)")
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
