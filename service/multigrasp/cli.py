"""The ``multigrasp`` console script: one verb per long job or tool.

Each verb lives in its own module exposing ``configure(parser)`` and ``main(args) -> int``;
modules are imported only when their verb runs, so ``multigrasp serve`` never imports the
simulator and ``multigrasp propose`` never imports torch.
"""

from __future__ import annotations

import argparse
import importlib
import sys

# verb -> (module, one-line help)
VERBS: dict[str, tuple[str, str]] = {
    "propose": ("multigrasp.commands.propose", "propose feasible grasp candidates on a scene cloud"),
    "serve": ("multigrasp.commands.serve", "run the HTTP grasp detection service"),
    "detect": ("multigrasp.commands.detect", "send a scene to the service and save (and plot) its grasps"),
    "train": ("multigrasp.commands.train", "train a grasp-type network on simulation shards"),
    "evaluate": ("multigrasp.commands.evaluate", "Table I metrics of model files on their test split"),
    "ensemble": (
        "multigrasp.commands.ensemble",
        "merge trained models (e.g. three seeds) into one averaging model file",
    ),
    "datagen": ("multigrasp.commands.datagen", "label grasp candidates in PyBullet and write dataset shards"),
    "clear-table": (
        "multigrasp.commands.clear_table",
        "the paper's Table II clearing benchmark in simulation",
    ),
    "outcomes": (
        "multigrasp.commands.outcomes",
        "list, summarise, plot and export the grasp outcomes robots reported",
    ),
}

# The extras (pyproject.toml) a verb, or an option of any verb, needs beyond the base install;
# checked after parsing (so --help works without them), named in the error when missing.
VERB_EXTRAS: dict[str, tuple[str, ...]] = {
    "train": ("train",),
    "evaluate": ("train",),
    "ensemble": ("train",),
    "datagen": ("sim",),
    "clear-table": ("sim",),
}
OPTION_EXTRAS: dict[str, str] = {"plot": "sim", "ray": "cluster"}  # e.g. `detect --plot`, `datagen --ray`


def _check_extras(verb: str, args: argparse.Namespace) -> None:
    from multigrasp.extras import require

    for extra in VERB_EXTRAS.get(verb, ()):
        require(extra, f"multigrasp {verb}")
    for option, extra in OPTION_EXTRAS.items():
        if getattr(args, option, None):
            require(extra, f"multigrasp {verb} --{option}")


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    parser = argparse.ArgumentParser(prog="multigrasp", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="verb", metavar="VERB")
    for verb, (_module, help_text) in VERBS.items():
        sub.add_parser(verb, help=help_text, add_help=False)
    if not argv or argv[0] not in VERBS:
        parser.print_help() if not argv or argv[0] in ("-h", "--help") else parser.parse_args(argv)
        return 0 if not argv or argv[0] in ("-h", "--help") else 2
    module = importlib.import_module(VERBS[argv[0]][0])
    verb_parser = argparse.ArgumentParser(prog=f"multigrasp {argv[0]}", description=VERBS[argv[0]][1])
    module.configure(verb_parser)
    args = verb_parser.parse_args(argv[1:])
    from multigrasp.extras import MissingExtra

    try:
        _check_extras(argv[0], args)
    except MissingExtra as exc:
        print(f"multigrasp {argv[0]}: {exc}", file=sys.stderr)
        return 2
    return int(module.main(args) or 0)


if __name__ == "__main__":
    raise SystemExit(main())
