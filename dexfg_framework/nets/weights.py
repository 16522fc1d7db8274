"""DexFG-Net weights files (safetensors: tensors and JSON metadata; nothing is unpickled) and where
installed ones are found.

Metadata: ``format`` (dexfg-grasp-net), ``format_version``, ``kind`` (sampler | refine), ``hand``
and its ``hand_spec_hash`` and actuated joints, the ``categories`` the network conditions on, the
network ``config`` and ``info`` (command, seed, steps, seconds, the training data, versions).

Installed networks: ``*.safetensors`` in the folders of ``DEXFG_NETS`` (``:``-separated; default
``~/.local/share/dexfg/nets``), then in each hand folder's ``nets/`` (a hand plugin ships its
networks there); the first file of the right kind, hand and category wins.
"""
from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import torch
from safetensors import SafetensorError, safe_open
from safetensors.torch import load_file

from dexfg_framework.errors import DexfgError
from dexfg_framework.nets.features import RefineFeatures
from dexfg_framework.nets.grasp import GraspCoder
from dexfg_framework.nets.networks import GraspCVAE, RefineConfig, RefineNet, SamplerConfig
from dexfg_framework.tensorfile import save_module

if TYPE_CHECKING:
    from dexfg_framework.hands.model import HandModel
    from dexfg_framework.registry.manager import Registry

FORMAT = "dexfg-grasp-net"
FORMAT_VERSION = 1
Kind = Literal["sampler", "refine"]
KINDS = ("sampler", "refine")


@dataclass
class NetFile:
    """A network read from a weights file, with what it is for."""

    path: Path
    kind: str
    hand: str
    hand_spec_hash: str
    categories: list[str]
    net: torch.nn.Module
    info: dict

    def category_index(self, category: str) -> int:
        if category not in self.categories:
            raise DexfgError(f"{self.path}: the {self.kind} network was trained on {self.categories}, not on "
                             f"category {category!r}; train one with `dexfg train {self.kind} --hand {self.hand} "
                             f"--dataset ...` on grasps of {category!r}")
        return self.categories.index(category)


def save_net(path: str | Path, kind: Kind, net: torch.nn.Module, model: HandModel, categories: list[str],
             info: dict) -> Path:
    """Write ``net`` and its metadata to ``path`` atomically."""
    meta = {"format": FORMAT, "format_version": str(FORMAT_VERSION), "kind": kind, "hand": model.name,
            "hand_spec_hash": model.description.spec_hash(), "joints": json.dumps(model.actuated_joint_names),
            "categories": json.dumps(categories), "config": json.dumps(asdict(net.cfg)),  # type: ignore[call-overload]
            "info": json.dumps(info)}
    return save_module(path, net, meta)


def read_metadata(path: str | Path) -> dict:
    """The metadata of a weights file (clear errors for a missing, truncated or foreign file)."""
    path = Path(path)
    if not path.is_file():
        raise DexfgError(f"{path}: weights file not found")
    try:
        with safe_open(str(path), framework="pt") as f:
            meta = dict(f.metadata() or {})
    except (SafetensorError, OSError, ValueError) as e:
        raise DexfgError(f"{path}: not a readable safetensors file ({e}); it may be truncated: train or copy it again") from None
    if meta.get("format") != FORMAT:
        raise DexfgError(f"{path}: metadata 'format' is {meta.get('format')!r}, expected {FORMAT!r} (a DexFG-Net "
                         "weights file from `dexfg train sampler` or `dexfg train refine`)")
    if meta.get("format_version") != str(FORMAT_VERSION):
        raise DexfgError(f"{path}: format_version {meta.get('format_version')!r} is not supported (this DexFG reads "
                         f"{FORMAT_VERSION})")
    if meta.get("kind") not in KINDS:
        raise DexfgError(f"{path}: metadata 'kind' is {meta.get('kind')!r}, expected one of {KINDS}")
    try:
        meta["categories"] = json.loads(meta["categories"])
        meta["joints"] = json.loads(meta["joints"])
        meta["config"] = json.loads(meta["config"])
        meta["info"] = json.loads(meta.get("info", "{}"))
    except (KeyError, TypeError, ValueError) as e:
        raise DexfgError(f"{path}: damaged metadata ({type(e).__name__}: {e})") from None
    return meta


def load_net(path: str | Path, kind: Kind, model: HandModel, category: str | None = None,
             device: str | torch.device = "cpu") -> NetFile:
    """Read a ``kind`` network for ``model``'s hand from ``path``; refuses another hand, another
    version of the hand, another kind, or (given ``category``) one not trained on that category."""
    path = Path(path)
    meta = read_metadata(path)
    if meta["kind"] != kind:
        raise DexfgError(f"{path}: a {meta['kind']} network, not a {kind} network")
    if meta.get("hand") != model.name:
        raise DexfgError(f"{path}: weights of hand {meta.get('hand')!r}, not {model.name!r}")
    if meta.get("hand_spec_hash") != model.description.spec_hash() or meta["joints"] != model.actuated_joint_names:
        raise DexfgError(f"{path}: trained for another version of hand {model.name!r} (hand_spec_hash "
                         f"{meta.get('hand_spec_hash')!r}, installed {model.description.spec_hash()!r}); train it again")
    try:
        tensors = load_file(str(path), device=str(device))
    except (SafetensorError, OSError, ValueError) as e:
        raise DexfgError(f"{path}: cannot read the tensors ({e}); the file may be truncated") from None
    cats = meta["categories"]
    size = GraspCoder(model).size
    try:
        if kind == "sampler":
            cfg = SamplerConfig(**_fields(meta["config"]))
            net: torch.nn.Module = GraspCVAE(size, len(cats), cfg)
        else:
            rcfg = RefineConfig(**_fields(meta["config"]))
            net = RefineNet(size, RefineFeatures.size, len(cats), rcfg)
        net.load_state_dict(tensors)
    except (TypeError, RuntimeError) as e:
        raise DexfgError(f"{path}: the tensors do not fit a {kind} network for {model.name} "
                         f"({type(e).__name__}: {str(e).splitlines()[0]})") from None
    out = NetFile(path, kind, meta["hand"], meta["hand_spec_hash"], cats, net.to(device).eval(), meta["info"])
    if category is not None:
        out.category_index(category)
    return out


def _fields(config: dict) -> dict[str, Any]:
    """JSON config values back to a config dataclass's (lists were tuples)."""
    return {k: tuple(v) if isinstance(v, list) else v for k, v in config.items()}


def user_net_folders() -> list[Path]:
    """The folders of ``DEXFG_NETS`` (default ``~/.local/share/dexfg/nets``)."""
    env = os.environ.get("DEXFG_NETS")
    if env:
        return [Path(p) for p in env.split(os.pathsep) if p]
    return [Path.home() / ".local" / "share" / "dexfg" / "nets"]


def default_out(hand: str, kind: Kind) -> Path:
    """Where ``dexfg train KIND`` writes by default: the first user folder, ``HAND/KIND.safetensors``."""
    return user_net_folders()[0] / hand / f"{kind}.safetensors"


def installed(registry: Registry, hand: str | None = None) -> list[dict]:
    """Every DexFG-Net weights file found (user folders first, then the hand folders; only ``hand``'s
    when given), with its metadata or the problem that makes it unusable."""
    rows = []
    folders = [(str(f), f) for f in user_net_folders()]
    hands = {hand: registry.hand(hand)} if hand is not None else registry.hands()
    for name, desc in sorted(hands.items()):
        folders.append((f"hand {name}", Path(desc.folder) / "nets"))
    for where, folder in folders:
        if not folder.is_dir():
            continue
        for path in sorted(folder.rglob("*.safetensors")):
            row: dict = {"path": str(path), "where": where}
            try:
                meta = read_metadata(path)
            except DexfgError as e:
                row["problem"] = str(e)
            else:
                info = meta["info"]
                row.update({"kind": meta["kind"], "hand": meta["hand"], "categories": meta["categories"],
                            "hand_spec_hash": meta["hand_spec_hash"], "command": info.get("command"),
                            "seed": info.get("seed"), "steps": info.get("steps"),
                            "train_seconds": info.get("train_seconds"), "made": info.get("made"),
                            "grasps": (info.get("data") or {}).get("grasps"),
                            "final_loss": info.get("final_loss")})
                if hand is not None and meta["hand"] != hand:
                    continue  # another hand's file in a user folder
                desc = hands.get(meta["hand"])
                if desc is None:
                    row["problem"] = f"hand {meta['hand']!r} is not installed"
                elif desc.spec_hash() != meta["hand_spec_hash"]:
                    row["problem"] = f"trained for another version of hand {meta['hand']!r}"
            rows.append(row)
    return rows


def find_net(registry: Registry, kind: Kind, hand: str, category: str) -> Path:
    """The installed ``kind`` network for ``hand`` that covers ``category`` (see the module docstring)."""
    for row in installed(registry, hand):
        if row.get("kind") == kind and row.get("hand") == hand and "problem" not in row \
                and category in row.get("categories", []):
            return Path(row["path"])
    raise DexfgError(f"no {kind} network installed for hand {hand!r} and category {category!r} (looked in "
                     f"{', '.join(str(f) for f in user_net_folders())} and the hand's nets/ folder; `dexfg nets list` "
                     f"shows what is there); train one with `dexfg train {kind} --hand {hand} --dataset ...`")
