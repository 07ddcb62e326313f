"""The ``pendpaper`` command line: write the paper's figures, check its numbers, compute frequencies.

::

    pendpaper figures --out DIR [--only fig12,fig13] [--format png|pdf|svg] [--dpi N] [--jobs N] [--data]
                      [--unit rad/s|Hz] [--pivot P --masses 1,1 --lengths 1,1 --cart-mass M --stiffness K --g G]
                      [--values START:STOP:NUM] [--link K] [--force]   (a data figure redrawn for other values)
    pendpaper check [--section 6.1] [--figure 12]
    pendpaper freq --pivot cart --masses 1,1 --lengths 1,1 [--cart-mass 1] [--stiffness 1] [--g 9.81] [--modes]
                   [--unit rad/s|Hz] [--hz]

Importing this module is light (numpy and scipy only): matplotlib and the figure modules load inside
the ``figures`` subcommand.
"""

from __future__ import annotations

import argparse
import logging
import re
import sys
import time
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path

import numpy as np

from . import __version__
from ._checking import CheckFailed
from ._frequency import check_unit
from ._namespace import require
from ._validation import finite, integer, positive
from .modal import modes, natural_frequencies
from .model import PIVOTS, STANDARD_GRAVITY, Chain

FORMATS = ("png", "pdf", "svg")


# ---------------------------------------------------------------------------------------------- figures
def figure_ids(only: str | None) -> list[str]:
    """The registered figure ids selected by ``--only`` (all of them when ``None``), in paper order.

    Accepts ``fig12``, ``fig9`` and ``12``; raises :class:`ValueError` naming any id that is not registered.
    """
    from .figures import FIGURES

    if only is None:
        return list(FIGURES)
    wanted = [item.strip() for item in only.split(",") if item.strip()]
    if not wanted:
        raise ValueError(f"--only must list figure ids such as fig12,fig13, got {only!r}")
    keys = []
    for item in wanted:
        match = re.fullmatch(r"(?:fig)?(\d{1,2})", item, flags=re.IGNORECASE)
        keys.append(f"fig{int(match.group(1)):02d}" if match else item)
    unknown = [item for item, key in zip(wanted, keys, strict=True) if key not in FIGURES]
    if unknown:
        known = f"{min(FIGURES)}..{max(FIGURES)}" if FIGURES else "none"
        raise ValueError(f"--only: unknown figure id(s) {', '.join(map(repr, unknown))}; registered ids: {known}")
    return sorted(set(keys))


def write_figure(key: str, out: Path, fmt: str, dpi: float | None, data: bool = False,
                 redraw: dict | None = None, unit: str = "rad/s") -> tuple[str, float, Path]:
    """Draw figure ``key`` and save it as ``out/key.fmt``; return ``(key, seconds, path)``.

    With ``data``, a data figure (fig08-fig50) also gets ``out/key.csv``, the numbers it plots, its curves in
    ``unit`` (:meth:`pendpaper.figures.FigureData.to_csv`).  ``redraw``: ``chain``, ``values`` and ``link`` for a
    data figure redrawn for other values (:func:`pendpaper.figures.figure_data`; ``None`` or missing: the
    paper's).  Existing files are replaced: :func:`run_figures` checks first that a redraw may replace them.
    """
    from .figures import FIGURES, figure_data
    from .figures.studies import STUDIES
    from .figures.study_figures import draw
    from .figures.style import paper_style

    start = time.perf_counter()
    numbers = figure_data(key, **(redraw or {})) if key in STUDIES else None
    fig = FIGURES[key].function() if numbers is None else draw(numbers)
    path = out / f"{key}.{fmt}"
    with paper_style():
        fig.savefig(path, format=fmt, **({} if dpi is None else {"dpi": dpi}))
    if data and numbers is not None:
        numbers.to_csv(out / f"{key}.csv", unit=unit, overwrite=True)
    return key, time.perf_counter() - start, path


def _write_task(task: tuple[str, Path, str, float | None, bool, dict | None, str]) -> tuple[str, float, Path]:
    *paper, redraw, unit = task
    return write_figure(*paper, **({"redraw": redraw} if redraw else {}), unit=unit)


REDRAW_OPTIONS = ("pivot", "masses", "lengths", "cart_mass", "stiffness", "g", "values", "link")


def parse_values(text: str) -> np.ndarray:
    """``--values``: ``"0.5:2:61"`` -> ``numpy.linspace(0.5, 2, 61)``, or comma-separated numbers ``"1,5,50"``."""
    parts = text.split(":")
    try:
        if len(parts) == 3:
            start, stop = (finite("--values", float(p)) for p in parts[:2])
            return np.linspace(start, stop, integer("--values NUM", int(parts[2]), low=1))
        if len(parts) == 1:
            return np.array(parse_numbers("--values", text))
    except ValueError:
        pass
    raise ValueError(f"--values must be START:STOP:NUM (numpy.linspace) or comma-separated numbers, got {text!r}")


def redraw_options(args: argparse.Namespace, key: str) -> dict | None:
    """What ``figures`` redraws data figure ``key`` for: the chain, values and link given, the paper's otherwise.

    The chain is the figure's own (the paper's) with each parameter given replacing the paper's: ``--masses``
    and ``--lengths`` together (they set the number of links), ``--pivot``, ``--cart-mass``, ``--stiffness``,
    ``--g``.  ``None`` when no option is given: the paper's figure.
    """
    from .figures.studies import STUDIES

    given = [name for name in REDRAW_OPTIONS if getattr(args, name, None) is not None]
    if not given:
        return None
    if key not in STUDIES:
        options = ", ".join("--" + name.replace("_", "-") for name in given)
        verb = "applies" if len(given) == 1 else "apply"
        raise ValueError(f"{options} {verb} to the data figures fig08-fig50 only, and {key} is a schematic")
    study = STUDIES[key]
    paper = study.chain()
    chain = None
    if any(getattr(args, name) is not None for name in REDRAW_OPTIONS[:6]):
        if (args.masses is None) != (args.lengths is None):
            raise ValueError("--masses and --lengths go together (they set the links of the chain)")
        pivot = args.pivot or paper.pivot
        masses = paper.masses if args.masses is None else parse_numbers("masses", args.masses)
        lengths = paper.lengths if args.lengths is None else parse_numbers("lengths", args.lengths)
        cart_mass = args.cart_mass if args.cart_mass is not None else (paper.cart_mass or 1.0)
        stiffness: object = 1.0 if paper.stiffness is None or args.masses is not None else paper.stiffness
        if args.stiffness is not None:
            numbers = parse_numbers("stiffness", args.stiffness)
            stiffness = numbers[0] if len(numbers) == 1 else numbers
        chain = Chain(pivot, masses, lengths, cart_mass=cart_mass if pivot == "cart" else None,  # type: ignore[arg-type]
                      stiffness=stiffness if pivot == "tilt" else None,  # type: ignore[arg-type]
                      g=paper.g if args.g is None else args.g)
    values = None if args.values is None else parse_values(args.values)
    if values is not None and study.growth and np.all(values == np.round(values)):
        values = values.astype(int)  # numbers of links added
    return {"chain": chain, "values": values, "link": args.link}


def run_figures(args: argparse.Namespace) -> int:
    """``pendpaper figures``: write every selected figure, one progress line each."""
    require("matplotlib", "pendpaper.figures", "figures").use("Agg")
    # PDF font subsetting reads a DejaVu font whose 'head' timestamps fontTools finds "very low" and logs a
    # warning per figure; the output is unaffected.
    logging.getLogger("fontTools.ttLib.tables._h_e_a_d").setLevel(logging.ERROR)
    keys = figure_ids(args.only)
    redraw = {key: redraw_options(args, key) for key in keys}
    out = Path(args.out)
    if any(redraw.values()):
        from .figures import figure_data

        for key, options in redraw.items():  # bad values are a usage error before anything is drawn
            if options and not figure_data(key, **options).is_papers and not args.force:
                written = [out / f"{key}.{args.format}", *([out / f"{key}.csv"] if args.data else [])]
                for path in filter(Path.exists, written):
                    raise ValueError(f"{path} exists, and {key} redrawn for other values than the paper's would "
                                     "replace it: pass --force, or another --out")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ValueError(f"--out {args.out!r} is not a directory that can be created: {exc.strerror}") from None
    tasks = [(key, out, args.format, args.dpi, args.data, redraw[key], args.unit) for key in keys]
    start = time.perf_counter()
    width = len(str(len(tasks)))
    if args.jobs > 1 and len(tasks) > 1:
        import multiprocessing

        with multiprocessing.get_context("fork").Pool(min(args.jobs, len(tasks))) as pool:
            results = pool.imap(_write_task, tasks)
            _report(results, len(tasks), width)
    else:
        _report(map(_write_task, tasks), len(tasks), width)
    tables = f" and {sum((out / f'{key}.csv').is_file() for key in keys)} data file(s)" if args.data else ""
    print(f"wrote {len(tasks)} figure(s){tables} to {out} in {time.perf_counter() - start:.1f} s", flush=True)
    return 0


def _report(results: Iterable[tuple[str, float, Path]], total: int, width: int) -> None:
    for i, (key, seconds, path) in enumerate(results, start=1):
        print(f"[{i:{width}d}/{total}] {key}  {seconds:.1f} s  -> {path}", flush=True)


# ---------------------------------------------------------------------------------------------- check
def figure_verdict(number: int) -> str:
    """What ``pendpaper check --figure NN`` prints first: the figure's verdict and the errata that concern it."""
    from .figures.status import general_errata, statuses, summary

    integer("--figure", number, low=1, high=50, what="a paper figure number")
    state = statuses()[number]
    lines = [f"Fig. {number}: {state.verdict()}"]
    for e in state.errata:
        lines += [f"  erratum {e.id} ({e.kind}; {e.where})", f"    the paper: {' '.join(e.paper.split())}",
                  f"    correct:   {' '.join(e.correct.split())}", f"    evidence:  the book's target {e.label}"]
    if number >= 8:
        lines += [f"  every data figure (8-50): {summary(e)} (erratum {e.id})" for e in general_errata()]
    return "\n".join(lines)


def run_check(args: argparse.Namespace) -> int:
    """``pendpaper check``: the table of the paper's printed numbers against ours; 1 if any status drifts.

    With ``--figure``, the figure's verdict and errata come first, also for a figure the paper prints no number for.
    """
    from . import published

    if args.figure is not None:
        print(figure_verdict(args.figure))
        try:
            published.records(section=args.section, figure=args.figure)
        except ValueError:
            where = f" in Sect. {args.section}" if args.section else ""
            print(f"The paper prints no number for Fig. {args.figure}{where}.")
            return 0
        print()
    report = published.check(section=args.section, figure=args.figure, enforce=False)
    print(report)
    if not report.ok:
        print(f"pendpaper check: {CheckFailed(report)}", file=sys.stderr)
        return 1
    return 0


# ---------------------------------------------------------------------------------------------- freq
def parse_numbers(name: str, text: str) -> list[float]:
    """``"1,1.5"`` -> ``[1.0, 1.5]``; a :class:`ValueError` naming ``name`` for anything else.

    Each number must be finite as a double: ``1e400`` (which overflows to ``inf``) and ``nan`` are refused.
    """
    try:
        return [finite(name, float(item)) for item in text.split(",")]
    except ValueError:
        raise ValueError(f"{name} must be comma-separated finite numbers such as 1,1, got {text!r}") from None


def chain_from_args(args: argparse.Namespace) -> Chain:
    """The :class:`~pendpaper.model.Chain` described by the ``freq`` options (cart mass and stiffness default to 1)."""
    masses = parse_numbers("masses", args.masses)
    lengths = parse_numbers("lengths", args.lengths)
    cart_mass = 1.0 if args.pivot == "cart" and args.cart_mass is None else args.cart_mass
    stiffness: float | list[float] | None = 1.0 if args.pivot == "tilt" else None
    if args.stiffness is not None:
        values = parse_numbers("stiffness", args.stiffness)
        stiffness = values[0] if len(values) == 1 else values
    return Chain(args.pivot, masses, lengths, cart_mass=cart_mass, stiffness=stiffness, g=args.g)  # type: ignore[arg-type]


def coordinate_names(chain: Chain) -> list[str]:
    """Names of the paper's coordinates: ``theta_0`` (cart, m) then ``theta_1 ... theta_n`` (rad)."""
    return ["theta_0"] * (chain.pivot == "cart") + [f"theta_{k}" for k in range(1, chain.n + 1)]


def format_numbers(values: np.ndarray, digits: int) -> list[str]:
    """``values`` with ``digits`` decimals, or in scientific notation when the largest is 1e12 or more or rounds to 0.

    The choice is made once for all of them, so that a column of numbers stays comparable.
    """
    largest = float(np.max(np.abs(values), initial=0.0))
    if largest >= 1e12 or 0 < largest < 0.5 * 10.0**-digits:
        return [f"{v:.{digits}e}" for v in values]
    return [f"{v:.{digits}f}" for v in np.round(values, digits) + 0.0]


def format_frequencies(chain: Chain, digits: int, with_modes: bool, unit: str = "rad/s") -> str:
    """The text ``pendpaper freq`` prints: one line per mode (in ``unit``, rad/s or Hz), then the shapes if asked."""
    rigid = chain.pivot == "cart"
    if with_modes:
        omega, shapes = modes(chain, unit=unit)
    else:
        omega, shapes = natural_frequencies(chain, unit=unit), None
    lines = [f"{chain.pivot} pivot, n = {chain.n}: natural frequencies ({unit})"]
    for j, w in enumerate(format_numbers(omega, digits)):
        note = "  (rigid-body translation of the cart)" if rigid and j == 0 else ""
        lines.append(f"  mode {j + (not rigid):>3d}  {w}{note}")
    if shapes is not None:
        lines.append("mode shapes (columns; M-orthonormal, paper coordinates)")
        header = "".join(f"{f'mode {j + (not rigid)}':>{digits + 9}}" for j in range(shapes.shape[1]))
        lines.append(f"  {'':<8}{header}")
        cells = np.reshape(format_numbers(shapes.ravel(), digits), shapes.shape)
        for name, row in zip(coordinate_names(chain), cells, strict=True):
            lines.append(f"  {name:<8}" + "".join(f"{v:>{digits + 9}}" for v in row))
    return "\n".join(lines)


def run_freq(args: argparse.Namespace) -> int:
    """``pendpaper freq``: natural frequencies (and mode shapes) of one chain."""
    print(format_frequencies(chain_from_args(args), args.digits, args.modes, "Hz" if args.hz else args.unit))
    return 0


# ---------------------------------------------------------------------------------------------- parser
def _argument_type(convert: Callable[[str], object], requirement: str) -> Callable[[str], object]:
    """An argparse ``type``: ``convert(text)``, or the usage error ``must be {requirement}, got 'text'``."""
    def parse(text: str) -> object:
        try:
            return convert(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be {requirement}, got {text!r}") from None

    return parse


_positive_int = _argument_type(lambda text: integer("value", int(text), low=1), "an integer >= 1")
_positive_float = _argument_type(lambda text: positive("value", float(text)), "a finite number > 0")
_finite_float = _argument_type(lambda text: finite("value", float(text)), "a finite number")
_unit = _argument_type(check_unit, "rad/s or Hz (any case)")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``pendpaper`` and its subcommands."""
    parser = argparse.ArgumentParser(
        prog="pendpaper",
        description="Companion to Bondada & Nair (2023): figures, published numbers and natural frequencies "
        "of multiple pendulums on a fixed, translating or tilting pivot (frequencies in rad/s).",
    )
    parser.add_argument("--version", action="version", version=f"pendpaper {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    fig = sub.add_parser("figures", help="write the paper's figures (fig01 ... fig50) to a directory",
                         description="Regenerate the paper's figures; files are named after the figure id "
                         "(fig12.png, ...).")
    fig.add_argument("--out", required=True, metavar="DIR", help="output directory (created if missing)")
    fig.add_argument("--only", metavar="IDS", help="comma-separated figure ids, e.g. fig12,fig13 (or 12,13)")
    fig.add_argument("--format", choices=FORMATS, default="png", help="file format (default: png)")
    fig.add_argument("--dpi", type=_positive_float, help="resolution of raster output (default: the style's 200)")
    fig.add_argument("--jobs", type=_positive_int, default=2, help="worker processes (default: 2)")
    fig.add_argument("--data", action="store_true", help="also write figNN.csv, the numbers each data figure "
                     "(fig08-fig50) plots: the swept parameter, then one column per curve (in --unit)")
    fig.add_argument("--unit", type=_unit, default="rad/s", metavar="UNIT",
                     help="the curves' unit in the --data files: rad/s (omega, the default) or Hz (f = omega / 2 pi), "
                     "any case; every figure shows both, rad/s on the left axis and Hz on the right")
    redraw = fig.add_argument_group("a data figure (fig08-fig50) redrawn for other values",
                                    "Each option replaces the paper's (the defaults: the figure's own chain, sweep "
                                    "and link; help(pendpaper.figures.fig28) states them).")
    redraw.add_argument("--pivot", choices=PIVOTS, help="the chain's pivot (it must be the figure's)")
    redraw.add_argument("--masses", help="bob masses m_1,...,m_n in kg, top first (with --lengths)")
    redraw.add_argument("--lengths", help="link lengths l_1,...,l_n in m, top first (with --masses)")
    redraw.add_argument("--cart-mass", type=_finite_float, help="cart mass m_0 in kg (cart pivot)")
    redraw.add_argument("--stiffness", help="hinge stiffness k_r in N m/rad, one value or one per link (tilt pivot)")
    redraw.add_argument("--g", type=_finite_float, help="gravity in m/s^2")
    redraw.add_argument("--values", metavar="START:STOP:NUM", help="the swept values, numpy.linspace(START, STOP, "
                        "NUM), or comma-separated; a figure adding links: the numbers of links added, e.g. 0:10:11")
    redraw.add_argument("--link", type=_positive_int, help="the link swept, 1-based from the top (per-link sweeps)")
    redraw.add_argument("--force", action="store_true", help="let a figure redrawn for other values replace an "
                        "existing file of the same name in --out (the paper's figure, say); without it that is an "
                        "error")
    fig.set_defaults(run=run_figures)

    chk = sub.add_parser("check", help="compare every number the paper prints with the computed one",
                         description="Print the table 'id | printed | computed | status' of the paper's "
                         "printed numbers; exit 1 if any status differs from the expected one.")
    chk.add_argument("--section", help='restrict to a section, e.g. "6.1" or "6.1.1"')
    chk.add_argument("--figure", type=_positive_int, help="one figure: its verdict and errata, then the numbers "
                     "the paper quotes for it")
    chk.set_defaults(run=run_check)

    frq = sub.add_parser("freq", help="natural frequencies (rad/s) of a pendulum chain",
                         description="Natural (angular) frequencies in rad/s, ascending; the cart pivot adds "
                         "the rigid-body mode 0 (frequency 0).")
    frq.add_argument("--pivot", choices=PIVOTS, default="cart", help="pivot type (default: cart)")
    frq.add_argument("--masses", required=True, help="bob masses m_1,...,m_n in kg, top first, e.g. 1,1")
    frq.add_argument("--lengths", required=True, help="link lengths l_1,...,l_n in m, top first, e.g. 1,1")
    frq.add_argument("--cart-mass", type=_finite_float, help="cart mass m_0 in kg (cart pivot; default 1)")
    frq.add_argument("--stiffness", help="hinge stiffness k_r in N m/rad, one value or one per link "
                     "(tilt pivot; default 1)")
    frq.add_argument("--g", type=_finite_float, default=STANDARD_GRAVITY, help="gravity in m/s^2 (default: 9.81)")
    frq.add_argument("--modes", action="store_true", help="also print the mode shapes")
    frq.add_argument("--unit", type=_unit, default="rad/s", metavar="UNIT",
                     help="rad/s (angular frequencies omega, the default) or Hz (ordinary frequencies "
                     "f = omega / 2 pi), any case")
    frq.add_argument("--hz", action="store_true", help="the same as --unit Hz")
    frq.add_argument("--digits", type=int, choices=range(0, 16), default=3, metavar="D",
                     help="decimals printed (default: 3)")
    frq.set_defaults(run=run_freq)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit code (2 for bad input or a missing optional dependency, 1 for a
    failed check or an unwritable file).

    Every error is one line on stderr, ``pendpaper COMMAND: error: ...``, never a traceback; a missing optional
    dependency names the extra that installs it (``pendpaper.figures needs matplotlib: pip install
    'pendpaper[figures]'``).
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.run(args)
    except (ValueError, ModuleNotFoundError) as exc:  # bad input, named in the message, or a missing extra
        parser.exit(2, f"pendpaper {args.command}: error: {exc}\n")
    except OSError as exc:  # e.g. a figure that cannot be written
        parser.exit(1, f"pendpaper {args.command}: error: {exc}\n")


if __name__ == "__main__":
    sys.exit(main())
