#!/usr/bin/python3
"""The picture of one voyage, replay or sweep run, drawn from its run directory's CSV files.

Usage: /usr/bin/python3 analysis/voyage_picture.py [--name FILE] [--title TEXT] [--dpi N] DIR...

Reads from each DIR (comma-separated, header row first; written by analysis/voyage_picture.cpp
for `holdwatch voyage`, `holdwatch replay` and the sweep's runs):
  nowcast.csv   t_s,hold,liquefied_fraction,...          one row per published state
  truth.csv     t_s,roll_rad,heel_rad,hold<k>_liquefied_fraction (k: every monitored hold,
                more may follow); no data rows when the recording has no truth
  forecast.csv  start_s,t_s,hold,liquefied_p10,liquefied_p50,liquefied_p90,heel_p10_rad,
                heel_p50_rad,heel_p90_rad    one row per forecast time; hold 0: the envelope
                of the monitored holds (what /cargo/forecast carries), k: hold k alone
  warnings.csv  t_s,priority,state,alert_id,instance,revision,text,...  every
                /stability/warning as published (names as in cli/replay_report.cpp)
and writes DIR/FILE (default voyage.png): on one time axis, a panel per monitored hold (truth
dashed, the nowcast line, each forecast as a p10-p90 band with its p50 line from its start),
a heel panel (truth heel and roll, the forecast heel bands) and an alert panel with one row per
alert (id/instance) and a bar per state interval, coloured by priority (report_csv's bridge
colours) and filled by state.

Design: the predictor republishes every standing alert each 10 s, so a row of warnings.csv is
a state that holds until the next row of the same alert changes it (or the run ends); the bars
are those intervals, never the repeats. The nowcast is one reduced bed per hold with no
spread, so it has no band, and the legend says so. Every DIR is read and checked before the
first picture is drawn: exit 1 with the file, line, column and reason, and nothing drawn.
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 (the backend is chosen first)
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from report_csv import (PRIORITIES, PRIORITY_COLOURS, InputError, choice, count,  # noqa: E402
                        fraction, name, number, read_csv)

# The BAM alert states (IEC 62923-1, MSC.302(87)) as replayStateName writes them; "normal" ends
# an interval and is not drawn.
STATES = ("active-unacknowledged", "active-silenced", "active-acknowledged",
          "rectified-unacknowledged")
# How a state fills its bar: the unacknowledged alert (the one that flashes on the bridge) is a
# full colour, a silenced one is crossed out, an acknowledged one pale, a rectified one that
# still wants its acknowledgement an outline with hatching in the priority colour.
STATE_STYLES = {
    "active-unacknowledged": {"alpha": 1.0, "hatch": None, "edge": "black", "fill": True},
    "active-silenced": {"alpha": 1.0, "hatch": "xx", "edge": "black", "fill": True},
    "active-acknowledged": {"alpha": 0.35, "hatch": None, "edge": None, "fill": True},
    "rectified-unacknowledged": {"alpha": 1.0, "hatch": "////", "edge": None, "fill": False},
}
STATE_LABELS = {"active-unacknowledged": "active, unacknowledged",
                "active-silenced": "active, silenced",
                "active-acknowledged": "active, acknowledged",
                "rectified-unacknowledged": "rectified, unacknowledged"}
TRUTH_STYLE = {"color": "black", "linestyle": "--", "linewidth": 1.3}
NOWCAST_COLOUR = "tab:blue"
FORECAST_COLOUR = "tab:purple"
FORECAST_ALPHA = 0.13  # several forecasts overlap: the band darkens where they agree
DEG = 180 / math.pi
DPI = 100  # 12 in wide: 1200 px


def hold_number(text):
    value = count(text)
    if value > 99:
        raise ValueError(f"{value} is not a hold number")
    return value


def load_nowcast(path):
    """{hold: ([t], [liquefied])} of every hold with a state, by time."""
    rows = read_csv(path, {"t_s": number, "hold": hold_number, "liquefied_fraction": fraction})
    out = {}
    for row in rows:
        if row["hold"] == 0:
            raise InputError(f"{path}: line {row['line']}: column hold: 0 is not a hold (1-based)")
        out.setdefault(row["hold"], []).append((row["t_s"], row["liquefied_fraction"]))
    return {h: tuple(map(list, zip(*sorted(v)))) for h, v in sorted(out.items())}


def load_truth(path, holds):
    """{"t": [...], "roll": [...], "heel": [...], hold: [...]} (lists empty without truth)."""
    columns = {"t_s": number, "roll_rad": number, "heel_rad": number}
    columns.update({f"hold{h}_liquefied_fraction": fraction for h in holds})
    rows = sorted(read_csv(path, columns), key=lambda r: r["t_s"])
    out = {"t": [r["t_s"] for r in rows], "roll": [r["roll_rad"] * DEG for r in rows],
           "heel": [abs(r["heel_rad"]) * DEG for r in rows]}  # as the forecast's: a magnitude
    for h in holds:
        out[h] = [r[f"hold{h}_liquefied_fraction"] for r in rows]
    return out


def load_forecasts(path, holds):
    """[{"hold", "start", "t", "liq": (p10, p50, p90), "heel": (p10, p50, p90) [deg]}]."""
    rows = read_csv(path, {"start_s": number, "t_s": number, "hold": hold_number,
                           "liquefied_p10": fraction, "liquefied_p50": fraction,
                           "liquefied_p90": fraction, "heel_p10_rad": number,
                           "heel_p50_rad": number, "heel_p90_rad": number})
    by_start = {}
    for row in rows:
        where = f"{path}: line {row['line']}"
        if row["hold"] != 0 and row["hold"] not in holds:
            raise InputError(f"{where}: column hold: {row['hold']} is not a monitored hold "
                             f"(nowcast.csv has {', '.join(map(str, holds)) or 'none'})")
        if row["t_s"] < row["start_s"]:
            raise InputError(f"{where}: column t_s: {row['t_s']} is before start_s "
                             f"{row['start_s']}")
        for quantity in ("liquefied", "heel"):
            unit = "_rad" if quantity == "heel" else ""
            p = [row[f"{quantity}_p{q}{unit}"] for q in (10, 50, 90)]
            if not p[0] <= p[1] <= p[2]:
                raise InputError(f"{where}: columns {quantity}_p10/p50/p90{unit}: {p[0]}, {p[1]}, "
                                 f"{p[2]} are not in rising order")
        by_start.setdefault((row["hold"], row["start_s"]), []).append(row)
    out = []
    for (hold, start), series in sorted(by_start.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        series.sort(key=lambda r: r["t_s"])
        out.append({"hold": hold, "start": start, "t": [r["t_s"] for r in series],
                    "liq": [[r[f"liquefied_p{q}"] for r in series] for q in (10, 50, 90)],
                    "heel": [[r[f"heel_p{q}_rad"] * DEG for r in series] for q in (10, 50, 90)]})
    return out


def load_alerts(path):
    """{(alert_id, instance): {"text", "rows": [(t, priority, state)] by time}}."""
    rows = read_csv(path, {"t_s": number, "priority": choice(*PRIORITIES),
                           "state": choice("normal", *STATES), "alert_id": count,
                           "instance": count, "revision": count, "text": name})
    out = {}
    for row in sorted(rows, key=lambda r: (r["t_s"], r["line"])):
        key = (row["alert_id"], row["instance"])
        alert = out.setdefault(key, {"text": row["text"], "rows": []})
        alert["rows"].append((row["t_s"], row["priority"], row["state"]))
    return out


def state_intervals(rows, end):
    """[(start, end, priority, state)]: each published state holds until the alert's next row
    with another priority or state, or until `end`; the cyclic repeats merge into one bar."""
    out = []
    current = None  # (start, priority, state)
    for t, priority, state in rows:
        if current and (priority, state) == current[1:]:
            continue  # a cyclic repeat of the standing state
        if current and current[2] != "normal":
            out.append((current[0], t, current[1], current[2]))
        current = (t, priority, state)
    if current and current[2] != "normal":
        out.append((current[0], max(end, current[0]), current[1], current[2]))
    return out


def load_run(run_dir):
    nowcast = load_nowcast(os.path.join(run_dir, "nowcast.csv"))
    holds = list(nowcast)
    truth = load_truth(os.path.join(run_dir, "truth.csv"), holds)
    forecasts = load_forecasts(os.path.join(run_dir, "forecast.csv"), holds)
    alerts = load_alerts(os.path.join(run_dir, "warnings.csv"))
    # The run ends with its last state, truth or warning (a standing alert's bar ends there); the
    # time axis goes on to the end of the last forecast.
    times = [t for ts, _ in nowcast.values() for t in ts] + truth["t"]
    times += [r[0] for a in alerts.values() for r in a["rows"]]
    start, end = (min(times), max(times)) if times else (0.0, 0.0)
    axis_end = max([end] + [f["t"][-1] for f in forecasts])
    return {"holds": holds, "nowcast": nowcast, "truth": truth, "forecasts": forecasts,
            "alerts": alerts, "start": start, "end": end,
            "axis_end": axis_end if axis_end > start else start + 1}


def draw_band(ax, forecast, quantity):
    low, mid, high = forecast[quantity]
    ax.fill_between(forecast["t"], low, high, color=FORECAST_COLOUR, alpha=FORECAST_ALPHA,
                    linewidth=0)
    ax.plot(forecast["t"], mid, color=FORECAST_COLOUR, linewidth=0.8)


def forecast_handles(what):
    return [Patch(facecolor=FORECAST_COLOUR, alpha=0.35, label=f"forecast p10-p90 {what}"),
            Line2D([], [], color=FORECAST_COLOUR, linewidth=0.8,
                   label="forecast p50 (each from its start)")]


def legend(ax, handles):
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=8,
              frameon=False)


def draw_hold(ax, run, hold):
    truth = run["truth"]
    handles = []
    if truth["t"]:
        ax.plot(truth["t"], truth[hold], **TRUTH_STYLE)
        handles.append(Line2D([], [], **TRUTH_STYLE, label="truth (simulator)"))
    else:
        handles.append(Line2D([], [], **TRUTH_STYLE, alpha=0, label="no truth recorded"))
    t, liquefied = run["nowcast"][hold]
    ax.plot(t, liquefied, color=NOWCAST_COLOUR, linewidth=1.8)
    handles.append(Line2D([], [], color=NOWCAST_COLOUR, linewidth=1.8,
                          label="nowcast (one reduced bed,\nno spread: no band)"))
    own = [f for f in run["forecasts"] if f["hold"] == hold]
    for f in own:
        draw_band(ax, f, "liq")
    if own:
        handles += forecast_handles("of this hold")
    ax.set_ylim(-0.02, 1.02)
    ax.set_ylabel(f"hold {hold}\nliquefied fraction")
    legend(ax, handles)


def draw_envelope(ax, run):
    """The forecast of /cargo/forecast when it is the worst of several holds' (hold 0)."""
    styles = ("-", "--", ":", "-.")
    handles = []
    for i, (hold, (t, liquefied)) in enumerate(run["nowcast"].items()):
        style = styles[i % len(styles)]
        ax.plot(t, liquefied, color=NOWCAST_COLOUR, linewidth=1, linestyle=style)
        handles.append(Line2D([], [], color=NOWCAST_COLOUR, linewidth=1, linestyle=style,
                              label=f"nowcast hold {hold}"))
    for f in run["forecasts"]:
        if f["hold"] == 0:
            draw_band(ax, f, "liq")
    handles += forecast_handles("of the worst\nmonitored hold")
    ax.set_ylim(-0.02, 1.02)
    ax.set_ylabel("worst hold\nliquefied fraction")
    legend(ax, handles)


def draw_heel(ax, run):
    truth = run["truth"]
    handles = []
    if truth["t"]:
        ax.plot(truth["t"], truth["roll"], color="grey", linewidth=0.6, alpha=0.7)
        ax.plot(truth["t"], truth["heel"], color="black", linewidth=1.5)
        handles += [Line2D([], [], color="black", linewidth=1.5,
                           label="truth mean heel (either side)"),
                    Line2D([], [], color="grey", linewidth=0.6, label="truth roll")]
    for f in run["forecasts"]:
        draw_band(ax, f, "heel")
    if run["forecasts"]:
        handles += forecast_handles("of the heel")
    if not handles:
        ax.text(0.5, 0.5, "no truth and no forecast", transform=ax.transAxes, ha="center",
                va="center", color="dimgrey")
    ax.axhline(0, color="lightgrey", linewidth=0.8, zorder=0)
    ax.set_ylabel("heel, roll [deg]")
    legend(ax, handles)


def draw_alerts(ax, run):
    alerts = sorted(run["alerts"].items())
    for row, ((alert_id, instance), alert) in enumerate(alerts):
        for start, end, priority, state in state_intervals(alert["rows"], run["end"]):
            style = STATE_STYLES[state]
            colour = PRIORITY_COLOURS[priority]
            ax.broken_barh([(start, end - start)], (row - 0.35, 0.7),
                           facecolors=colour if style["fill"] else "white",
                           edgecolors=style["edge"] or colour, hatch=style["hatch"],
                           alpha=style["alpha"], linewidth=1)
    ax.set_yticks(range(len(alerts)))
    ax.set_yticklabels([f"{a['text']}  {i}/{n}" for (i, n), a in alerts], fontsize=8)
    ax.set_ylim(len(alerts) - 0.5, -0.5)  # the first alert id on top
    if not alerts:
        ax.set_yticks([])
        ax.set_ylim(-0.5, 0.5)
        ax.text(0.5, 0.5, "no alerts", transform=ax.transAxes, ha="center", va="center",
                color="dimgrey")
    handles = [Patch(facecolor=PRIORITY_COLOURS[p], edgecolor="black", label=p)
               for p in reversed(PRIORITIES)]
    for state in STATES:
        style = STATE_STYLES[state]
        handles.append(Patch(facecolor="darkorange" if style["fill"] else "white",
                             edgecolor=style["edge"] or "darkorange", hatch=style["hatch"],
                             alpha=style["alpha"], label=STATE_LABELS[state]))
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=8,
              frameon=False, title="colour: priority\nfill: state", title_fontsize=8)


def draw_run(run, title, path, dpi=DPI):
    holds = run["holds"]
    envelope = any(f["hold"] == 0 for f in run["forecasts"])
    heights = [2.0] * len(holds) + ([2.0] if envelope else []) + [2.0]
    heights.append(0.6 + 0.32 * max(1, len(run["alerts"])))
    fig, axes = plt.subplots(len(heights), 1, sharex=True, figsize=(12, sum(heights) + 0.8),
                             gridspec_kw={"height_ratios": heights})
    for ax, hold in zip(axes, holds):
        draw_hold(ax, run, hold)
    if envelope:
        draw_envelope(axes[len(holds)], run)
    draw_heel(axes[-2], run)
    draw_alerts(axes[-1], run)
    for ax in axes:
        ax.grid(True, alpha=0.3)
        if run["axis_end"] > run["end"]:  # forecasts reach past the run: mark where it stopped
            ax.axvline(run["end"], color="dimgrey", linestyle=":", linewidth=1)
    axes[-1].grid(axis="y", visible=False)
    axes[-1].set_xlim(run["start"], run["axis_end"])
    axes[-1].set_xlabel("time [s]")
    what = "liquefied fraction, heel and alerts on one time axis"
    if run["axis_end"] > run["end"]:
        what += f" (the run ends at {run['end']:.0f} s, the last forecast reaches on)"
    fig.suptitle(f"{title}: {what}", x=0.02, ha="left")
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.45 / fig.get_figheight()))  # room for the title
    # PNG whatever the name ends with (replay draws "replay.png.partial" and renames it).
    fig.savefig(path, dpi=dpi, bbox_inches="tight", format="png")
    plt.close(fig)


def main(argv):
    parser = argparse.ArgumentParser(prog="voyage_picture.py",
                                     description="the picture of a voyage from its CSV files")
    parser.add_argument("--name", default="voyage.png", help="file written into each DIR")
    parser.add_argument("--title", help="the picture's title (default: the directory's name)")
    parser.add_argument("--dpi", type=int, default=DPI, help="pixels per inch (12 in wide)")
    parser.add_argument("dirs", nargs="+", metavar="DIR")
    args = parser.parse_args(argv[1:])
    runs = []
    try:
        for run_dir in args.dirs:
            if not os.path.isdir(run_dir):
                raise InputError(f"{run_dir}: not a directory")
            runs.append((run_dir, load_run(run_dir)))
    except InputError as e:
        print(f"voyage_picture: {e}", file=sys.stderr)
        return 1
    for run_dir, run in runs:
        title = args.title or os.path.basename(os.path.normpath(os.path.abspath(run_dir)))
        path = os.path.join(run_dir, args.name)
        try:
            draw_run(run, title, path, args.dpi)
        except OSError as e:
            print(f"voyage_picture: {path}: cannot be written: {e.strerror}", file=sys.stderr)
            return 1
    print(f"voyage_picture: {len(runs)} picture(s) written ({args.name})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
