"""Pictures for docs/dexfg_net/: for one test instance of each named category, the partial cloud on
its completion beside the truth, and each hand's best DexFG-Net grasp (from a
``benchmarks/dexfg_net_table.py`` output folder) on the true object.

    python scripts/render_dexfg_net_docs.py --table out/dexfg_net_table [--categories mug hammer ...]
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import trimesh

from dexfg_framework.contact.posed_hand import PosedHand
from dexfg_framework.contact.render import render_grasp_views
from dexfg_framework.evaluate.metrics import final_grasp
from dexfg_framework.objects.cloud import read_cloud
from dexfg_framework.registry import get_registry
from dexfg_framework.shape.render import render_completion

OUT = Path(__file__).resolve().parents[1] / "docs" / "dexfg_net" / "pictures"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--table", type=Path, required=True)
    ap.add_argument("--categories", nargs="+", default=["mug", "hammer", "spray_bottle"])
    ap.add_argument("--hands", nargs="+", default=["allegro", "schunk_svh"])
    args = ap.parse_args()
    reg = get_registry(load_entrypoints=False)
    for name in args.categories:
        cat = reg.category(name)
        inst = cat.instance_name(cat.test_indices[0])
        cloud = read_cloud(args.table / "clouds" / f"{inst}.ply")
        z = np.load(args.table / "completions" / f"{inst}.npz")
        camera = np.asarray(cloud.meta["camera_pose"])
        completed = trimesh.Trimesh(z["vertices"], z["faces"], process=False).apply_transform(camera)
        points = cloud.points @ camera[:3, :3].T + camera[:3, 3]
        render_completion(points, completed, cat.instance(inst).mesh, OUT / f"plan_{name}_completion.png",
                          camera=camera[:3, 3], title=f"{inst}: partial cloud, completion, truth (orange)", size=3.0)
        for hand in args.hands:
            folder = args.table / hand / name / inst
            results = {}
            evaluation = folder / "evaluation.jsonl"
            if evaluation.is_file():
                results = {r["key"]: r for r in map(json.loads, evaluation.read_text().splitlines())}
            rec = json.loads((folder / "shards" / "shard-00000.jsonl").read_text().splitlines()[0])
            model = reg.hand_model(hand)
            q, W, _, which = final_grasp(model, rec)
            obj = cat.instance(inst).scaled(rec["scale"])
            res = results.get(rec["key"], {})
            sr = "" if "success" not in res else (", held" if res["success"] else f", failed in {res['failed_phase']}")
            render_grasp_views(obj, PosedHand.from_model(model, q, W), OUT / f"plan_{name}_{hand}.png",
                               title=f"{hand}: best DexFG-Net grasp on {inst} from its partial cloud ({which}{sr})",
                               size=2.4)
            print(f"{name} {hand}: {rec['key']} {which}{sr}")


if __name__ == "__main__":
    main()
