"""Report pages: one self-contained HTML file per run (runs/<run>/report.html) and per batch
(<batch>/report.html) — styles and images inlined, no network, opens from the file system.

A run's page is made from its bag alone (the run_config and run_result topics, the frames,
the events) and the plot sheets beside it, so `fspk report RUN_DIR` rebuilds the page that
`fspk run` wrote. docs/results.md describes both pages.
"""
from __future__ import annotations

import base64
import html
import io
import json
import shlex
import textwrap
from pathlib import Path

from fspk_core.contract.protocol import DEFAULT_DEADLINE_S
from fspk_core.recording.bag import DEFAULT_COMPRESSION

STYLE = """
body{font:14px/1.45 system-ui,sans-serif;margin:2em auto;max-width:70em;color:#222;padding:0 1em}
h1{font-size:1.5em;margin-bottom:.2em} h2{font-size:1.15em;margin-top:1.6em;
border-bottom:1px solid #ccc} table{border-collapse:collapse;margin:.5em 0}
td,th{border:1px solid #ddd;padding:.25em .6em;text-align:left;vertical-align:top}
th{background:#f4f4f4} .pass{color:#0a6e0a;font-weight:600} .fail{color:#b00;font-weight:600}
code,pre{background:#f6f6f6;padding:.1em .3em;border-radius:3px;font-size:12.5px}
pre{padding:.6em;overflow-x:auto} img{max-width:100%;border:1px solid #eee;margin:.4em 0}
.verdict{font-size:1.2em;padding:.4em .8em;display:inline-block;border-radius:4px}
.ok{background:#e3f4e3} .notok{background:#fbe4e4} .muted{color:#777}
"""


def esc(v) -> str:
    return html.escape(str(v), quote=True)


def img_tag(png: bytes | Path, alt: str) -> str:
    data = png.read_bytes() if isinstance(png, Path) else png
    return (f'<img alt="{esc(alt)}" src="data:image/png;base64,'
            f'{base64.b64encode(data).decode()}">')


def table(header, rows) -> str:
    """Rows of HTML cells under a header of plain text (None: no header row)."""
    head = "" if header is None else "<tr>" + "".join(f"<th>{esc(h)}</th>" for h in header) + "</tr>"
    body = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table>{head}{body}</table>"


def page(title: str, body: str) -> str:
    return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
            f'<title>{esc(title)}</title><style>{STYLE}</style></head>'
            f'<body>{body}</body></html>\n')


def fig_png(fig) -> bytes:
    import matplotlib.pyplot as plt
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    plt.close(fig)
    return buf.getvalue()


def shown(v) -> str:
    if isinstance(v, bool) or v is None:
        return esc(v)
    if isinstance(v, float):
        return f"{v:.3f}"
    return esc(v)


def bound(ch: dict) -> str:
    if ch.get("equals") is not None:
        return f"= {ch['equals']}"
    parts = []
    if ch.get("min") is not None:
        parts.append(f"≥ {ch['min']}")
    if ch.get("max") is not None:
        parts.append(f"≤ {ch['max']}")
    return " and ".join(parts)


def verdict(passed: bool, not_reached: bool = False) -> str:
    if not_reached:
        return '<span class="muted">not reached</span>'
    return '<span class="pass">PASS</span>' if passed else '<span class="fail">FAIL</span>'


def checks_table(checks: list[dict]) -> str:
    return table(["check", "metric", "value", "bound", ""],
                 [[esc(c["name"]), f"<code>{esc(c['metric'])}</code>", shown(c["value"]),
                   esc(bound(c)), verdict(c["passed"], c.get("not_reached", False))]
                  for c in checks])


# --- a run --------------------------------------------------------------------------------

def reproduce_commands(config: dict, run_dir: Path) -> list[str]:
    """The command that flies the run again (every option that changes the flight or its
    graph), and the one that replays it exactly."""
    cmd = ["fspk", "run", config["scenario_path"], "--seed", str(config["seed"]),
           "--duration", f"{config['duration_s']:g}"]
    for key, value in (config.get("overrides") or {}).items():
        cmd += ["--set", f"{key}={value!r}"]
    if config.get("params_file"):
        cmd += ["--params", config["params_file"]]
    if config.get("composed"):
        cmd.append("--composed")
    if config.get("fixed_point"):
        cmd.append("--fixed-point")
    if config.get("rate"):
        cmd += ["--rate", f"{config['rate']:g}"]
    if config.get("policy", "abort") != "abort":
        cmd += ["--policy", config["policy"]]
    if config.get("deadline_s") not in (None, DEFAULT_DEADLINE_S):
        cmd += ["--deadline", f"{config['deadline_s']:g}"]
    if config.get("namespace", "/fspk") != "/fspk":
        cmd += ["--namespace", config["namespace"]]
    if config.get("isolated"):
        cmd.append("--isolated")
    if config.get("bag_compression", DEFAULT_COMPRESSION) != DEFAULT_COMPRESSION:
        cmd += ["--bag-compression", config["bag_compression"]]
    for name in config.get("expect", ()):
        cmd += ["--expect", name]
    return [shlex.join(cmd), shlex.join(["fspk", "replay", str(run_dir), "--inputs"])]


def reproduce_section(config: dict, run_dir: Path, events: list[dict]) -> list[str]:
    """The page's Reproduce section: the commands, and who joined from outside."""
    out = ["<h2>Reproduce</h2><p>Fly it again, or replay this recording exactly:</p>",
           "".join(f"<pre>{esc(c)}</pre>" for c in reproduce_commands(config, run_dir))]
    joined = joined_rows(events)
    if joined:
        out += ["<p>Participants that joined from outside (start each as shown, then the "
                "first command):</p>", table(["participant", "provides", "started by"], joined)]
    return out


def joined_rows(events: list[dict]) -> list[list[str]]:
    """Each participant that joined the run from outside, with the command that starts it
    (what it told the clock when it joined)."""
    rows = []
    for ev in events:
        if ev["source"] == "clock" and ev["kind"] == "join":
            d = ev["detail"] if isinstance(ev["detail"], dict) else json.loads(ev["detail"])
            rows.append([esc(d.get("participant", "?")), esc(", ".join(d.get("provides", ()))),
                         f"<code>{esc(d.get('command') or 'started by hand (it gave none)')}"
                         f"</code>"])
    return rows


def timeline_svg(events: list[dict], first_run_frame: int, dt: float, duration_s: float) -> str:
    """The run's events on a time axis (seconds from the end of the trim), as inline SVG:
    no plotting library, so a run without plot sheets pays nothing for it."""
    width, left, right, height = 900, 20, 20, 90
    span = max(duration_s, 1.0)

    def x(t):
        return left + (width - left - right) * min(max(t / span, 0.0), 1.0)
    colour = {"crash": "#c00", "limit": "#e80", "reject": "#999"}
    parts = [f'<svg width="{width}" height="{height}" '
             f'font-family="sans-serif" font-size="11">',
             f'<line x1="{left}" y1="60" x2="{width - right}" y2="60" stroke="#444"/>']
    step = 10 ** int(f"{span / 5:e}".split("e")[1])
    step *= 5 if span / step > 25 else 2 if span / step > 10 else 1
    t = 0.0
    while t <= span + 1e-9:
        parts.append(f'<line x1="{x(t):.1f}" y1="57" x2="{x(t):.1f}" y2="63" stroke="#444"/>'
                     f'<text x="{x(t):.1f}" y="76" text-anchor="middle">{t:g}</text>')
        t += step
    parts.append(f'<text x="{width - right}" y="88" text-anchor="end">time from the end of the '
                 f'trim [s]</text>')
    for i, e in enumerate(events):
        te = (e["frame"] - first_run_frame) * dt
        c = colour.get(e["kind"], "#1f77b4")
        parts.append(f'<line x1="{x(te):.1f}" y1="{12 + 12 * (i % 4)}" x2="{x(te):.1f}" y2="60" '
                     f'stroke="{c}" stroke-width="2"/><text x="{x(te) + 3:.1f}" '
                     f'y="{20 + 12 * (i % 4)}" fill="{c}">{esc(e["kind"])}</text>')
    parts.append("</svg>")
    return "".join(parts)


def event_rows(events, first_run_frame, dt):
    return [[str(e["frame"]), f"{(e['frame'] - first_run_frame) * dt:.2f}", esc(e["source"]),
             esc(e["kind"]), f"<code>{esc(json.dumps(e['detail']))}</code>"] for e in events]


def write_run_report(run_dir: Path, summary: dict, config: dict) -> Path:
    run_dir = Path(run_dir)
    first = summary.get("trim", {}).get("init_frames", 0)
    dt = summary["dt"]
    events = summary["events"]
    ok = summary["ok"]
    tr = summary.get("trim", {})
    params = [f"{name}.{k} = {v!r}" for name, values in (config.get("params") or {}).items()
              for k, v in values.items()]
    body = [f"<h1>{esc(summary['scenario'])}</h1>",
            f'<p class="muted">{esc(summary["scenario_file"])} · aircraft '
            f'{esc(summary["aircraft"])} · seed {esc(summary["seed"])} (turbulence seeds '
            f'{esc(summary["seeds"])}) · {esc(summary["layout"])}'
            f'{" · fixed point" if summary.get("fixed_point") else ""}</p>',
            f'<p class="verdict {"ok" if ok else "notok"}">'
            f'{"Every check passed" if ok else esc(summary["reason"])}</p>',
            *reproduce_section(config, run_dir, events),
            "<h2>Run</h2>",
            table(None, [[k, v] for k, v in [
                ("simulated", f"{summary['simulated_s']:.1f} s in {summary['run_frames']} "
                              f"RUN frames ({summary['frames']} frames with the trim)"),
                ("graph wall time", f"{summary['graph_wall_s']:.1f} s"
                 + (f" — {summary['real_time_factor']:.1f}× real time"
                    if summary.get("real_time_factor") else "")),
                ("overruns, restarts", f"{summary['overruns']}, {summary['restarts'] or 0}"),
                ("crash", esc(summary.get("crash") or "none")),
                ("--params", esc("; ".join(params) or "none")),
                *_replay_row(summary.get("replay")),
                ("bag", f"<code>{esc(run_dir / 'run.mcap')}</code>")]])]
    if tr:
        body += ["<h2>Trim</h2>", trim_table(tr)]
    body += ["<h2>Checks</h2>", checks_table(summary["checks"]) if summary["checks"]
             else "<p>This scenario has no checks.</p>"]
    body += ["<h2>Events</h2>"]
    if events:
        body += [timeline_svg(events, first, dt, summary["simulated_s"]),
                 table(["frame", "t [s]", "source", "kind", "detail"],
                       event_rows(events, first, dt))]
    else:
        body.append("<p>No events.</p>")
    metrics = summary.get("metrics", {})
    if metrics:
        body += ["<h2>Metrics</h2>", table(["metric", "value"], [
            [f"<code>{esc(k)}</code>", shown(v)] for k, v in metrics.items()])]
    sheets = plot_sheets(run_dir)
    body += ["<h2>Plots</h2>"] + [f"<h3>{esc(p.stem)}</h3>{img_tag(p, p.stem)}"
                                  for p in sheets]
    if not sheets:
        body.append("<p>No plot sheets: no RUN frame was flown.</p>" if not
                    summary["run_frames"] else "<p>No plot sheets (<code>fspk report DIR"
                                               "</code> draws them).</p>")
    path = run_dir / "report.html"
    path.write_text(page(f"fspk — {summary['scenario']}", "".join(body)))
    return path


def _replay_row(replay: dict | None) -> list[tuple[str, str]]:
    """A replay's comparison with the recording it replays (fspk replay)."""
    if not replay:
        return []
    played = ", ".join(replay["played"]) or "nothing (the inputs and commands)"
    if replay["identical"]:
        verdict = f"identical: {replay['compared']} messages"
    else:
        first = replay.get("first_difference") or {}
        verdict = (f"differs: first at frame {first.get('frame')} on {first.get('topic')} "
                   f"({first.get('field')})" if first else
                   f"differs: messages missing on {', '.join(replay['missing'])}")
    return [("replay of", f"<code>{esc(replay['of'])}</code>, played: {esc(played)} — "
                          f"{esc(verdict)}")]


def trim_table(tr: dict) -> str:
    """The trim the run's INIT frames reached (summary.json's `trim`)."""
    return table(["quantity", "value"], [
        ["converged", esc(tr["converged"])], ["INIT frames", esc(tr["init_frames"])],
        ["U₀, W₀ [m/s]", f"{tr['u0']:.3f}, {tr['w0']:.3f}"],
        ["θ₀ [deg]", f"{_deg(tr['theta0']):.3f}"],
        ["throttle [%]", f"{tr['throttle_pct']:.2f}"],
        ["elevator, stabilizer [deg]", f"{_deg(tr['elevator']):.3f}, "
                                       f"{_deg(tr['stabilizer']):.3f}"],
        ["flap, spoiler [deg]", f"{_deg(tr['flap']):.1f}, {_deg(tr['spoiler']):.1f}"],
        ["residuals u̇, ẇ, q̇", f"{tr['residual_u_dot']:.2e}, {tr['residual_w_dot']:.2e}, "
                               f"{tr['residual_q_dot']:.2e}"]])


def plot_sheets(run_dir: Path) -> list[Path]:
    from fspk_core.commands.plots import SHEET_NAMES
    return [run_dir / "plots" / f"{name}.png" for name in SHEET_NAMES
            if (run_dir / "plots" / f"{name}.png").exists()]


def _deg(rad: float) -> float:
    from fspk_core.numerics.units import RAD2DEG
    return rad * RAD2DEG


def rebuild_run_report(run_dir: Path, plots: bool = True) -> Path:
    """`fspk report RUN_DIR`: the page again from the bag alone (the plot sheets too, if
    they are missing)."""
    from fspk_core.commands.record import summary_from_bag
    summary, config, series, events = summary_from_bag(Path(run_dir))
    if plots and not plot_sheets(Path(run_dir)) and "frame" in series:
        from fspk_core.commands.plots import write_plots
        write_plots(series, events, Path(run_dir) / "plots", summary["scenario"],
                    summary["dt"], summary["trim"].get("init_frames", 0))
    return write_run_report(Path(run_dir), summary, config)


# --- a batch ------------------------------------------------------------------------------

HISTOGRAMS = (("first_contact_sink_m_s", "first-contact sink rate [m/s]"),
              ("first_contact_abs_bank_deg", "bank at first contact [deg]"),
              ("first_contact_y_m", "lateral offset at first contact [m]"))
WORST_SHOWN = 10


def _bounds(checks, metric):
    """The check thresholds on a metric (on |y| also drawn at −y for a signed offset)."""
    out = []
    for ch in checks:
        if ch.metric == metric or (metric == "first_contact_y_m"
                                   and ch.metric == "first_contact_abs_y_m"):
            for b in (ch.min, ch.max):
                if b is not None:
                    out.append(float(b))
                    if ch.metric == "first_contact_abs_y_m":
                        out.append(-float(b))
    return out


def _column(rows, key):
    import numpy as np
    return np.array([r[key] if isinstance(r.get(key), (int, float)) and
                     not isinstance(r.get(key), bool) else np.nan for r in rows], dtype=float)


def touchdown_png(rows, scn, gs_x: float) -> bytes:
    """First-contact points on the runway, with the touchdown box and centre-line limits."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle
    import numpy as np
    x, y = _column(rows, "first_contact_x_m"), _column(rows, "first_contact_y_m")
    ok = np.array([all(r[k] for k in r if k.startswith("check:")) for r in rows])
    fig, ax = plt.subplots(figsize=(10, 3.6))
    half = scn.runway["half_width_m"]
    ax.add_patch(Rectangle((0, -half), scn.runway["length_m"], 2 * half, color="#ddd",
                           zorder=0, label="runway"))
    past = [c for c in scn.checks if c.metric == "first_contact_past_gs_m"]
    lo = gs_x + (past[0].min if past and past[0].min is not None else 0.0)
    hi = gs_x + (past[0].max if past and past[0].max is not None else 300.0)
    ylim = [b for b in _bounds(scn.checks, "first_contact_y_m") if b > 0]
    yb = min(ylim) if ylim else half
    ax.add_patch(Rectangle((lo, -yb), hi - lo, 2 * yb, fill=False, ec="green", lw=1.5,
                           label=f"touchdown box ({lo - gs_x:g}–{hi - gs_x:g} m past the "
                                 f"antenna, ±{yb:g} m)"))
    ax.axhline(0, color="white", lw=1, ls="--")
    ax.axvline(gs_x, color="tab:purple", lw=0.8, ls=":", label="glide-slope antenna")
    ax.scatter(x[ok], y[ok], s=14, c="tab:blue", label="passed every check", zorder=3)
    ax.scatter(x[~ok], y[~ok], s=18, c="tab:red", marker="x", label="failed a check",
               zorder=3)
    finite = np.isfinite(x)
    xmax = max(hi + 100, float(np.nanmax(x[finite])) + 50 if finite.any() else hi + 100)
    ax.set_xlim(min(-50.0, float(np.nanmin(x[finite])) - 50 if finite.any() else -50), xmax)
    ax.set_ylim(-max(half, yb) * 1.3, max(half, yb) * 1.3)
    ax.set_xlabel("x from the threshold [m]")
    ax.set_ylabel("y (right of the centre line) [m]")
    ax.set_title(f"{scn.name}: first contact of {int(finite.sum())} of {len(rows)} members",
                 fontsize=10)
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    return fig_png(fig)


def histograms_png(rows, scn) -> bytes:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    fig, axes = plt.subplots(1, len(HISTOGRAMS), figsize=(12, 3.4))
    for ax, (key, label) in zip(axes, HISTOGRAMS):
        v = _column(rows, key)
        v = v[np.isfinite(v)]
        if v.size:
            ax.hist(v, bins=min(30, max(5, v.size // 3)), color="tab:blue", alpha=0.8)
        for b in _bounds(scn.checks, "first_contact_abs_bank_deg" if "bank" in key else key):
            ax.axvline(b, color="red", lw=1.2, ls="--")
        ax.set_xlabel(label, fontsize=8)
        ax.set_ylabel("members", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.set_title(f"{v.size} members with a contact" if v.size else "no contact",
                     fontsize=8)
    fig.suptitle("dashed: the scenario's check thresholds", fontsize=8)
    fig.tight_layout()
    return fig_png(fig)


def pass_rates(rows, scn) -> list[tuple[str, int]]:
    return [(ch.name, sum(bool(r[f"check:{ch.name}"]) for r in rows)) for ch in scn.checks]


def pass_rate_png(rows, scn) -> bytes:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rates = pass_rates(rows, scn)
    fig, ax = plt.subplots(figsize=(10, 0.45 * len(rates) + 1.0))
    names = [textwrap.fill(n, 36) for n, _ in rates][::-1]
    values = [100.0 * p / max(len(rows), 1) for _, p in rates][::-1]
    ax.barh(names, values, color=["tab:green" if v >= 95 else "tab:red" for v in values])
    ax.set_xlim(0, 100)
    ax.set_xlabel("members passing [%]", fontsize=8)
    ax.tick_params(labelsize=7)
    fig.tight_layout()
    return fig_png(fig)


def failures(row) -> list[str]:
    out = [k[len("check:"):] for k in row if k.startswith("check:") and not row[k]]
    if row.get("crash"):
        out.insert(0, f"crash: {row['crash']}")
    if row.get("diverged"):
        out.insert(0, f"diverged: {row['diverged_field']}")
    return out


def worst(rows, n=WORST_SHOWN) -> list[dict]:
    """The members that failed most: diverged, then crashed, then by checks failed and by
    first-contact sink rate."""
    def score(r):
        sink = r.get("first_contact_sink_m_s")
        return (bool(r.get("diverged")), bool(r.get("crash")), len(failures(r)),
                sink if isinstance(sink, float) else 0.0)
    return [r for r in sorted(rows, key=score, reverse=True) if failures(r)][:n]


def write_batch_report(out: Path, summary: dict, rows: list[dict], scn, gs_x: float,
                       command: str) -> Path:
    """The batch's pictures (touchdown.png, histograms.png, pass_rate.png) and report.html."""
    pictures = {"touchdown": touchdown_png(rows, scn, gs_x),
                "histograms": histograms_png(rows, scn)}
    if scn.checks:
        pictures["pass_rate"] = pass_rate_png(rows, scn)
    for name, png in pictures.items():
        (out / f"{name}.png").write_bytes(png)
    n = len(rows)
    body = [f"<h1>Batch: {esc(scn.name)}</h1>",
            f'<p class="muted">{esc(scn.path)} · {n} members · '
            f'{summary["frames"]} frames each · {summary["wall_s"]:.1f} s '
            f'({summary["aircraft_frames_per_s"]:.0f} aircraft-frames/s)</p>',
            f'<p class="verdict {"ok" if summary["members_passing"] == n else "notok"}">'
            f'{summary["members_passing"]} of {n} pass every check · '
            f'{summary["members_crashed"]} crashed · {summary["members_diverged"]} diverged</p>',
            f"<h2>Command</h2><pre>{esc(command)}</pre>",
            "<h2>Touchdown dispersion</h2>", img_tag(pictures["touchdown"], "touchdown points"),
            "<h2>First contact</h2>", img_tag(pictures["histograms"], "histograms")]
    if scn.checks:
        body += ["<h2>Pass rate per check</h2>", img_tag(pictures["pass_rate"], "pass rate"),
                 table(["check", "members passing", "%"],
                       [[esc(name), str(p), f"{100.0 * p / max(n, 1):.0f}"]
                        for name, p in pass_rates(rows, scn)])]
    bad = worst(rows)
    body += ["<h2>Worst members</h2>"]
    body.append(table(["member", "failed", "re-fly it in the graph"],
                      [[str(r["member"]), esc("; ".join(failures(r))),
                        f"<code>{esc(r['refly'])}</code>"] for r in bad])
                if bad else "<p>Every member passed every check.</p>")
    path = out / "report.html"
    path.write_text(page(f"fspk batch — {scn.name}", "".join(body)))
    return path
