"""The `fspk` command. Exit status: 0 success, 1 a run or check that failed, 2 bad input."""
from __future__ import annotations

import argparse
import json
import shlex
import sys
import time
from pathlib import Path

from fspk_core.contract.presence import RunRefused
from fspk_core.contract.protocol import DEFAULT_DEADLINE_S
from fspk_core.recording.bag import COMPRESSIONS, DEFAULT_COMPRESSION


class InputError(Exception):
    """Bad input from the user: printed as one line, exit status 2."""


def _print_json(obj):
    print(json.dumps(obj, indent=None, sort_keys=False))


def cmd_atmosphere(args):
    from fspk_airframe.atmosphere import atmosphere
    t, p, rho, a = atmosphere([args.alt_m])
    _print_json({"alt_m": args.alt_m, "T_K": float(t[0]), "p_Pa": float(p[0]),
                 "rho_kg_m3": float(rho[0]), "a_m_s": float(a[0])})
    return 0


def cmd_trim(args):
    from fspk_airframe.trim import InitialValues

    from fspk_core.commands.offline_trim import solve_trim
    iv = InitialValues.from_request({"tas_kt": args.tas_kt, "gamma_deg": args.gamma_deg,
                                     "h0_ft": args.h_ft, "flap_deg": args.flap_deg,
                                     "spoiler_deg": args.spoiler_deg})
    result = solve_trim(args.aircraft, iv)
    _print_json(result)
    return 0 if result["converged"] else 1


def _linear_point(args):
    from fspk_core.commands.linear import LinearizationError, trim_point
    try:
        return trim_point(args.aircraft, args.tas_kt, args.gamma_deg, args.h_ft, args.flap_deg,
                          args.spoiler_deg)
    except LinearizationError as e:
        print(f"fspk: {e}", file=sys.stderr)
        return None


def cmd_linearize(args):
    import numpy as np

    from fspk_core.commands.linear import SETS, LinearizationError, linearize
    point = _linear_point(args)
    if point is None:
        return 1
    try:
        lin = linearize(args.aircraft, point, SETS[args.states], scas=args.scas)
    except LinearizationError as e:
        print(f"fspk: {e}", file=sys.stderr)
        return 1
    if args.npz:
        np.savez(args.npz, **{k: np.asarray(lin[k]) for k in "ABCD"},
                 states=lin["states"], inputs=lin["inputs"], outputs=lin["outputs"])
    _print_json(lin)
    return 0


def cmd_modes(args):
    from fspk_core.commands.linear import LinearizationError, linearize, modes
    point = _linear_point(args)
    if point is None:
        return 1
    try:
        out = modes(linearize(args.aircraft, point, scas=args.scas), args.klass, args.category)
    except LinearizationError as e:
        print(f"fspk: {e}", file=sys.stderr)
        return 1
    _print_json({"aircraft": args.aircraft, "tas_kt": args.tas_kt, "gamma_deg": args.gamma_deg,
                 "h_ft": args.h_ft, "flap_deg": args.flap_deg, "scas": args.scas, **out})
    return 0


def cmd_envelope(args):
    from fspk_core.commands.envelope import envelope
    if not 0.0 <= args.h_ft <= 40000.0:
        raise InputError(f"--h-ft {args.h_ft}: 0..40000 ft")
    result = envelope(args.aircraft, args.h_ft)
    _print_json(result)
    return 0


def cmd_check(args):
    from fspk_core.commands.check import check_aircraft
    ok, lines = check_aircraft(args.aircraft)
    print("\n".join(lines))
    return 0 if ok else 1


def cmd_verify(args):
    from fspk_core.commands.verify import plot, suite, table, verify
    result, series = verify(args.cases or suite())
    if args.plot:
        result["plots"] = [str(p) for p in plot(result, series, args.plot)]
    if args.json:
        _print_json(result)
    else:
        print(table(result))
        for p in result.get("plots", ()):
            print(f"plot: {p}")
    return 0 if result["passed"] else 1


def cmd_drop_test(args):
    from fspk_core.commands.drop_test import drop_test, plot, sink_rates
    from fspk_core.data.aircraft import DataError
    try:
        result = drop_test(args.aircraft, sink_rates(args.sink_m_s), args.mass_kg,
                           args.pitch_deg)
    except (ValueError, DataError) as e:
        raise InputError(str(e)) from None
    if args.plot:
        result["plot"] = str(plot(result, args.plot))
    _print_json(result)
    return 0


def cmd_gyro(args):
    import math

    from fspk_instruments.gyro_horizon import A_DEFAULT, EPS_DEFAULT, turn_entry
    if not (args.t >= 0 and math.isfinite(args.t)) or args.t > 600:
        raise InputError(f"--t must be in [0, 600] s, got {args.t}")
    eps = EPS_DEFAULT if args.eps is None else args.eps
    x, y, changes = turn_entry(args.c, args.case, args.t, args.v_kmh, eps,
                               A_DEFAULT if args.a_deg is None else math.radians(args.a_deg))
    _print_json({"t": args.t, "x_rad": x, "y_rad": y, "error_rad": math.hypot(x, y),
                 "regimes": [{"t": round(t, 6), "regime": r} for t, r in changes]})
    return 0


def cmd_run(args):
    from fspk_core.commands.run import execute
    from fspk_core.commands.scenario import load_scenario, parse_overrides
    from fspk_core.numerics.units import RAD2DEG
    scn = load_scenario(args.scenario, seed=args.seed, duration_s=args.duration,
                        overrides=parse_overrides(args.set))
    if args.params:
        from fspk_core.commands.params import apply_params_file
        apply_params_file(scn, args.params, args.namespace)
    rate = 1.0 if args.realtime else (args.rate or 0.0)
    out = Path(args.out) if args.out else Path("runs") / (
        f"{scn.name}-{time.strftime('%Y%m%d-%H%M%S')}")
    _check_join_timeout(args)
    _check_namespace(args.namespace)
    _use_domain(args)
    status, summary = execute(scn, out, composed=args.composed, rate=rate,
                              fixed_point=args.fixed_point, policy=args.policy,
                              deadline_s=args.deadline, expect=args.expect or (),
                              join_timeout_s=args.join_timeout,
                              allow_join=args.allow_late_join, isolated=args.isolated,
                              log=lambda m: print(m, flush=True), plots=not args.no_plots,
                              namespace=args.namespace, progress=not args.quiet,
                              bag_compression=args.bag_compression)
    tr = summary.get("trim", {})
    if tr:
        print(f"  trim: converged={tr['converged']} after {tr['init_frames']} INIT frames, "
              f"throttle {tr['throttle_pct']:.1f} %, elevator "
              f"{tr['elevator'] * RAD2DEG:.2f} deg, theta0 {tr['theta0'] * RAD2DEG:.2f} deg")
    rtf = summary.get("real_time_factor")
    print(f"  flew {summary['run_frames']} frames ({summary['simulated_s']:.1f} s) in "
          f"{summary['graph_wall_s']:.1f} s: {rtf:.1f}x real time" if rtf else
          f"  flew {summary['run_frames']} frames")
    for ev in summary["events"]:
        if ev["kind"] != "reject":
            print(f"  event frame {ev['frame']}: {ev['source']} {ev['kind']} {ev['detail']}")
    for ch in summary["checks"]:
        v = ch["value"]
        shown = f"{v:.3f}" if isinstance(v, float) else str(v)
        if ch.get("not_reached"):
            print(f"  check not reached: {ch['name']}")
        else:
            print(f"  check {'PASS' if ch['passed'] else 'FAIL'}: {ch['name']} = {shown}")
    print(f"  bag: {out / 'run.mcap'}\n  summary: {out / 'summary.json'}"
          + (f"\n  plots: {out / 'plots'}/" if summary.get("plots") else "")
          + f"\n  report: {summary['report']}")
    if status:
        print(f"fspk: run failed: {summary['reason']}", file=sys.stderr)
        _print_log_tail(out, summary.get("culprit"))
    return status


def _print_log_tail(out: Path, culprit: str | None, lines: int = 6):
    """The last lines of the culprit's log (a node that died or raised), and where it is."""
    log = out / "logs" / f"{culprit}.log" if culprit else None
    if log is None or not log.exists():
        return
    tail = [ln for ln in log.read_text(errors="replace").splitlines() if ln.strip()][-lines:]
    if tail:
        print(f"  last lines of {log}:", file=sys.stderr)
        for ln in tail:
            print(f"    {ln}", file=sys.stderr)


def _check_namespace(ns: str):
    import re
    if not re.fullmatch(r"(/[A-Za-z][A-Za-z0-9_]*)+", ns or ""):
        raise InputError(f"--namespace: an absolute ROS name such as /ac1 (letters, digits, "
                         f"_), got {ns!r}")


def _check_join_timeout(args):
    if not args.join_timeout > 0:
        raise InputError(f"--join-timeout must be > 0 s, got {args.join_timeout}")


def cmd_node(args):
    from fspk_core.commands.node import resolve, run_node
    try:
        options = json.loads(args.options)
    except json.JSONDecodeError as e:
        raise InputError(f"--options: not JSON: {e}") from None
    _check_namespace(args.namespace)
    _use_domain(args)
    participant = resolve(args.kind, args.participant, options)
    return run_node(args.kind, participant, args.namespace, options,
                    log=lambda m: print(m, flush=True))


def cmd_replay(args):
    from fspk_core.commands.replay import replay
    if bool(args.inputs) == bool(args.as_sections):
        raise InputError("replay: give --inputs or --as SECTION[,SECTION...]")
    _check_join_timeout(args)
    _use_domain(args)
    out = Path(args.out) if args.out else Path(args.bag).with_name(
        Path(args.bag).name + "-replay")
    status, summary, result = replay(
        Path(args.bag), out, inputs=args.inputs,
        sections=[s for s in (args.as_sections or "").split(",") if s],
        expect=args.expect or (), join_timeout_s=args.join_timeout,
        log=lambda m: print(m, flush=True), plots=not args.no_plots, isolated=args.isolated)
    print(f"fspk: replayed {args.bag} -> {out}: {result['compared']} messages compared, "
          + ("identical" if result["identical"] else "DIFFERENT"))
    if not result["identical"]:
        d = result.get("first_difference")
        if d:
            print(f"  first difference: frame {d['frame']} {d['topic']}.{d['field']}: "
                  f"recorded {d['recorded']} replayed {d['replayed']}")
        for topic, n in result["missing"].items():
            print(f"  {topic}: {n} frames in only one of the two")
    if status >= 128:                          # interrupted: not a reproduction at all
        return status
    return 0 if result["identical"] else 1     # a reproduction, whatever the checks say


def cmd_report(args):
    from fspk_core.commands.report import rebuild_run_report
    run_dir = Path(args.dir)
    if not (run_dir / "metadata.yaml").exists():
        raise InputError(f"{run_dir}: not a run's folder (no metadata.yaml)")
    print(f"fspk: {rebuild_run_report(run_dir)}")
    return 0


def cmd_bag_recover(args):
    from fspk_core.recording.recovery import recover
    info = recover(Path(args.dir))
    print(f"fspk: recovered {info['messages']} messages, {info['frames']} frames "
          f"(last {info['last_frame']}) into {Path(args.dir) / 'run.mcap'}")
    from fspk_core.commands.report import rebuild_run_report
    try:
        # (the page without plot sheets: `fspk report DIR` draws them)
        print(f"fspk: {rebuild_run_report(Path(args.dir), plots=False)}")
    except (_input_errors() + (KeyError,)) as e:     # the bag is mended; say why no page
        print(f"fspk: the bag is mended, but its report page could not be made: {e}",
              file=sys.stderr)
    return 0


def cmd_param(args):
    from fspk_core.commands.param_set import get_param, set_param
    _check_namespace(args.namespace)
    _use_domain(args)
    if args.param_command == "set":
        return set_param(args.node, args.name, args.value, args.namespace)
    return get_param(args.node, args.name, args.namespace)


def cmd_batch(args):
    from fspk_core.commands.batch import parse_vary, run_batch
    from fspk_core.commands.run import validate
    from fspk_core.commands.scenario import load_scenario
    if not 1 <= args.n <= 100000:
        raise InputError(f"--n must be 1..100000, got {args.n}")
    if args.workers is not None and not 1 <= args.workers <= min(256, args.n):
        raise InputError(f"--workers must be 1..{min(256, args.n)} (at most 256 processes, "
                         f"each flying at least one of the {args.n} members), got "
                         f"{args.workers}")
    if Path(args.out).exists() and not Path(args.out).is_dir():
        raise InputError(f"--out {args.out}: exists and is not a folder")
    scn = load_scenario(args.scenario, duration_s=args.duration)
    validate(scn)                         # every event against the aircraft, as fspk run
    vary = parse_vary(args.vary or [], args.n)
    summary = run_batch(scn, args.n, vary, Path(args.out), progress=True,
                        command=shlex.join(["fspk", *sys.argv[1:]]), workers=args.workers)
    print(f"fspk: {summary['n']} aircraft x {summary['frames']} frames in "
          f"{summary['wall_s']:.1f} s on {summary['processes']} process"
          f"{'es' if summary['processes'] > 1 else ''} "
          f"({summary['aircraft_frames_per_s']:.0f} aircraft-frames/s)"
          f"; {summary['members_passing']} pass every check, {summary['members_crashed']} "
          f"crashed, {summary['members_diverged']} diverged -> {Path(args.out) / 'batch.csv'}"
          f"\n  report: {summary['report']}")
    return 0


def cmd_compile(args):
    from fspk_core.commands.compile import compile_kernels
    return compile_kernels()


def cmd_bench(args):
    from fspk_core.commands.bench import main as bench_main
    return bench_main(quick=args.quick)


def build_parser():
    p = argparse.ArgumentParser(prog="fspk", description=(
        "fspk: the FSPK-I flight simulation program (NAL TR-702) as a ROS 2 node graph."))
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    for add in (_run_command, _graph_commands, _batch_commands, _analysis_commands,
                _record_commands):
        add(sub)
    return p


def _run_command(sub):
    r = sub.add_parser("run", help="fly a scenario through the graph; bag, summary, plots")
    r.add_argument("scenario")
    r.add_argument("--duration", type=float, help="simulated seconds (overrides the file)")
    r.add_argument("--out", help="output folder (default runs/<scenario>-<timestamp>)")
    r.add_argument("--composed", action="store_true", help="all nodes in one process")
    pace = r.add_mutually_exclusive_group()
    pace.add_argument("--realtime", action="store_true", help="pace at real time")
    pace.add_argument("--rate", type=float, help="pace at this factor of real time")
    r.add_argument("--fixed-point", action="store_true", help="emulate the M-70's pool")
    r.add_argument("--seed", type=int, help="turbulence seed (overrides the file)")
    r.add_argument("--policy", choices=("abort", "hold"), default="abort",
                   help="what a late participant does to the run (default abort)")
    r.add_argument("--deadline", type=float, default=DEFAULT_DEADLINE_S,
                   help="wall-clock seconds a frame may take (default 5)")
    r.add_argument("--expect", action="append", metavar="NAME",
                   help="wait for this participant to join before the first frame "
                        "(repeatable; fspk node, a node of your own)")
    r.add_argument("--join-timeout", type=float, default=60.0, metavar="S",
                   help="seconds to wait for the expected participants (default 60)")
    r.add_argument("--allow-late-join", action="store_true",
                   help="let participants nobody expected join the running graph")
    _domain_options(r, isolated=True)
    r.add_argument("--namespace", default="/fspk",
                   help="the aircraft's namespace: its nodes, topics, frames (default /fspk)")
    r.add_argument("--params", metavar="FILE",
                   help="plug-in options in ROS 2's parameters-file format")
    r.add_argument("--no-plots", action="store_true",
                   help="skip the plot sheets (bag and summary only)")
    r.add_argument("--bag-compression", choices=COMPRESSIONS, default=DEFAULT_COMPRESSION,
                   help=f"the bag's MCAP chunk compression (default {DEFAULT_COMPRESSION})")
    r.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="set a scenario value (initial.tas_kt, wind.sigma_u, ...: the keys "
                        "fspk batch --vary spreads); repeatable")
    r.add_argument("--quiet", action="store_true", help="no status line while it flies")
    r.set_defaults(func=cmd_run)


def _graph_commands(sub):
    """Commands that join or rebuild a run: report, node."""
    rpt = sub.add_parser("report", help="rebuild a run's report.html from its bag")
    rpt.add_argument("dir", help="the run's folder")
    rpt.set_defaults(func=cmd_report)
    nd = sub.add_parser("node", help="run one participant that joins a running graph")
    nd.add_argument("kind", help="scas, dcs, pilot, a section, an fspk.plugins entry point, "
                                 "or module:Class (a SectionModel)")
    nd.add_argument("--participant", help="roster name (default the kind, or the class's name)")
    nd.add_argument("--namespace", default="/fspk", help="the run's namespace (default /fspk)")
    nd.add_argument("--options", default="{}", help="the model's options as JSON")
    _domain_options(nd, isolated=False)
    nd.set_defaults(func=cmd_node)


def _batch_commands(sub):
    """Many aircraft through the models, and the speeds."""
    bt = sub.add_parser("batch", help="N aircraft at once through the models (no ROS)")
    bt.add_argument("scenario")
    bt.add_argument("--n", type=int, required=True)
    bt.add_argument("--vary", action="append", metavar="KEY=LO:HI",
                    help="spread a value over the members (initial.tas_kt, wind.sigma_u, seed...)")
    bt.add_argument("--duration", type=float)
    bt.add_argument("--out", required=True)
    bt.add_argument("--workers", type=int, metavar="K",
                    help="processes to fly the members on (default one per core; at most one "
                         "per 200 members)")
    bt.set_defaults(func=cmd_batch)
    bn = sub.add_parser("bench", help="speeds of fspk and of JSBSim, side by side")
    bn.add_argument("--quick", action="store_true", help="short runs (a smoke test)")
    bn.set_defaults(func=cmd_bench)
    cp = sub.add_parser("compile", help="compile the models' kernels (make setup runs it)")
    cp.set_defaults(func=cmd_compile)


def _analysis_commands(sub):
    """One aircraft offline: the atmosphere, its trim and envelope, its linear models and
    modes, the checks of its data and of the models."""
    a = sub.add_parser("atmosphere", help="the standard atmosphere at one altitude (JSON)")
    a.add_argument("--alt-m", type=float, required=True)
    a.set_defaults(func=cmd_atmosphere)
    t = sub.add_parser("trim", help="trim an aircraft offline (JSON)")
    t.add_argument("--aircraft", default="qstol")
    t.add_argument("--tas-kt", type=float, required=True)
    t.add_argument("--gamma-deg", type=float, required=True)
    t.add_argument("--h-ft", type=float, required=True)
    t.add_argument("--flap-deg", type=float, default=0.0)
    t.add_argument("--spoiler-deg", type=float, default=0.0)
    t.set_defaults(func=cmd_trim)
    e = sub.add_parser("envelope", help="minimum speeds per flap with and without power, and "
                                        "the trim at the standard points (JSON)")
    e.add_argument("--aircraft", default="qstol", help="a name or a folder")
    e.add_argument("--h-ft", type=float, default=500.0, help="for the minimum speeds")
    e.set_defaults(func=cmd_envelope)
    _linear_commands(sub)
    _check_commands(sub)


def _linear_commands(sub):
    """The linear models at a trim point, and their modes."""
    for name, func, text in (("linearize", cmd_linearize, "A, B, C, D at a trim point (JSON)"),
                             ("modes", cmd_modes, "the modes and MIL-F-8785C levels at a trim "
                                                  "point (JSON)")):
        lp = sub.add_parser(name, help=text)
        lp.add_argument("--aircraft", default="qstol", help="a name or a folder")
        lp.add_argument("--tas-kt", type=float, required=True)
        lp.add_argument("--gamma-deg", type=float, default=0.0)
        lp.add_argument("--h-ft", type=float, required=True)
        lp.add_argument("--flap-deg", type=float, default=0.0)
        lp.add_argument("--spoiler-deg", type=float, default=0.0)
        lp.add_argument("--scas", action="store_true", help="with the shipped SCAS engaged")
        if name == "linearize":
            lp.add_argument("--states", choices=("all", "longitudinal", "lateral"),
                            default="all")
            lp.add_argument("--npz", metavar="FILE", help="also write A, B, C, D to FILE.npz")
        else:
            lp.add_argument("--class", dest="klass", choices=("I", "II", "III", "IV"),
                            default="III", help="MIL-F-8785C aircraft class (default III)")
            lp.add_argument("--category", choices=("A", "B", "C"), default="C",
                            help="flight-phase category (default C: approach)")
        lp.set_defaults(func=func)


def _check_commands(sub):
    """Checks of an aircraft and of the models: its data, drop tests, the NASA check cases,
    the 1942 gyro horizon."""
    c = sub.add_parser("check", help="validate an aircraft data set")
    c.add_argument("aircraft")
    c.set_defaults(func=cmd_check)
    d = sub.add_parser("drop-test", help="free drops onto the gear, lift = weight (JSON)")
    d.add_argument("--aircraft", default="qstol")
    d.add_argument("--sink-m-s", default="0.5:6:0.5", metavar="LO:HI:STEP",
                   help="sink rates [m/s] (default 0.5:6:0.5)")
    d.add_argument("--mass-kg", type=float, help="drop mass (default the aircraft's)")
    d.add_argument("--pitch-deg", type=float, default=0.0, help="attitude (default 0)")
    d.add_argument("--plot", metavar="DIR", help="write DIR/drop_test.png")
    d.set_defaults(func=cmd_drop_test)
    v = sub.add_parser("verify", help="fly check cases through the airframe node and compare "
                                      "them with their references (NASA TM-2015-218675)")
    v.add_argument("cases", nargs="*", help="case files (default: the suite in config/verify)")
    v.add_argument("--plot", metavar="DIR", help="write DIR/verify_<case>.png")
    v.add_argument("--json", action="store_true", help="JSON on stdout instead of the table")
    v.set_defaults(func=cmd_verify)
    g = sub.add_parser("gyro-horizon", help="the 1942 gyro horizon's turn-entry error (JSON)")
    g.add_argument("--c", type=float, required=True, help="turn-rate growth [rad/s^2]")
    g.add_argument("--case", choices=("constant-aoa", "constant-speed"), required=True)
    g.add_argument("--t", type=float, required=True, help="time from the turn entry [s]")
    g.add_argument("--v-kmh", type=float, default=300.0)
    g.add_argument("--eps", type=float, help="erection constant [1/s] (default 1/12)")
    g.add_argument("--a-deg", type=float, help="full-open angle of the air port (default 3)")
    g.set_defaults(func=cmd_gyro)


def _record_commands(sub):
    """What is done with a recording or a running graph: replay, bag tools, parameters."""
    rp = sub.add_parser("replay", help="re-fly a recorded run, or drive live sections from it")
    rp.add_argument("bag", help="a run's folder (DIR of fspk run)")
    rp.add_argument("--inputs", action="store_true",
                    help="replay the recorded pilot inputs and commands through a fresh graph")
    rp.add_argument("--as", dest="as_sections", metavar="SECTION[,SECTION...]",
                    help="play these sections' recorded outputs in place of the live nodes")
    rp.add_argument("--out", help="output folder (default BAG-replay)")
    rp.add_argument("--expect", action="append", metavar="NAME",
                    help="wait for this participant of yours to join (repeatable)")
    rp.add_argument("--join-timeout", type=float, default=60.0, metavar="S")
    rp.add_argument("--no-plots", action="store_true", help="skip the plot sheets")
    _domain_options(rp, isolated=True)
    rp.set_defaults(func=cmd_replay)
    b = sub.add_parser("bag", help="bag tools")
    bsub = b.add_subparsers(dest="bag_command", metavar="BAGCOMMAND")
    rc = bsub.add_parser("recover", help="a valid bag from a killed run's flushed chunks")
    rc.add_argument("dir", help="the run's folder")
    rc.set_defaults(func=cmd_bag_recover)
    pm = sub.add_parser("param", help="a running node's ROS parameters (ros2 param's set/get)")
    psub = pm.add_subparsers(dest="param_command", metavar="PARAMCOMMAND")
    for verb, helptext in (("set", "set one (a tunable option applies at the next frame)"),
                           ("get", "print one")):
        q = psub.add_parser(verb, help=helptext)
        q.add_argument("node", help="the node's name in the run's namespace (wing_leveler) "
                                    "or its full name (/fspk/wing_leveler)")
        q.add_argument("name")
        if verb == "set":
            q.add_argument("value", help="read as YAML: 1.5, 3, true, text")
        q.add_argument("--namespace", default="/fspk")
        _domain_options(q, isolated=False)
        q.set_defaults(func=cmd_param)


def _domain_options(parser, isolated: bool):
    """--domain (and --isolated): which ROS domain the command's graph uses."""
    if isolated:
        group = parser.add_mutually_exclusive_group()
        group.add_argument("--isolated", action="store_true",
                           help="a private ROS_DOMAIN_ID of 30-101, unseen by other nodes "
                                "(it prints the command that joins it)")
    else:
        group = parser
    group.add_argument("--domain", type=int, metavar="N",
                       help="this ROS_DOMAIN_ID instead of the environment's (0-101 on Linux)")


def _use_domain(args):
    """Apply --domain (checked) to this process's environment."""
    import os
    if args.domain is None:
        return
    if not 0 <= args.domain <= 101:
        raise InputError(f"--domain must be 0..101 (ROS 2's domains on Linux), got "
                         f"{args.domain}")
    os.environ["ROS_DOMAIN_ID"] = str(args.domain)


def _input_errors() -> tuple:
    """What bad input raises in any command (a data file, a scenario, an option, a
    recording, a refused run): the one place it becomes one line and exit 2, never a
    traceback (a command raises InputError for what it checks itself)."""
    from fspk_airframe.atmosphere import AtmosphereError
    from fspk_core.commands.node import NodeError
    from fspk_core.commands.verify import CaseError, ReferenceError
    from fspk_core.runtime.param_client import ParamError
    from fspk_core.commands.record import RecordError
    from fspk_core.commands.scenario import ScenarioError
    from fspk_core.contract.model import CommandError
    from fspk_core.data.aircraft import DataError
    from fspk_core.recording.recovery import RecoveryError
    from fspk_core.assembly.plugins import PluginError
    return (InputError, RunRefused, DataError, ScenarioError, CommandError, RecordError,
            RecoveryError, PluginError, ParamError, AtmosphereError, NodeError, CaseError,
            ReferenceError)


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return args.func(args)
    except _input_errors() as e:
        print(f"fspk: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("fspk: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
