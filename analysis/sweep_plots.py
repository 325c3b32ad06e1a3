#!/usr/bin/python3
"""Pictures of a `holdwatch sweep` report, drawn from the report's CSV files.

Usage: /usr/bin/python3 analysis/sweep_plots.py REPORT_DIR

Reads from REPORT_DIR (comma-separated, header row first, an empty field is undefined):
  scores.csv           set,band,score,value
  reliability.csv      set,band,event,bin,p_low,p_high,forecasts,mean_probability,
                       observed_frequency,few   (band "all" is drawn)
  leads.csv            set,event,lead_s,missed
  nowcast_windows.csv  set,window,start_s,end_s,liquefied_samples,liquefied_rms,
                       moment_relative_rms,moment_relative_bias
and writes into it reliability_liquefy.png, reliability_heel.png, lead_times.png,
false_alerts_by_sea_state.png and nowcast_error.png.

The scores are defined in ../shared/docs/verification.md and analysis/voyage_scores.hpp. Every
picture shows the verification set (the one that counts) beside the calibration set (the seeds
used for tuning; a gap between the two is over-fitting). A CSV with no data rows gives pictures
that say so. Exits 0, or 1 with a message naming the file and the problem when a CSV is missing
or malformed; nothing is drawn then. Needs matplotlib (Debian's python3-matplotlib).
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 (the backend is chosen first)
import numpy  # noqa: E402 (a dependency of matplotlib)
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from report_csv import (PRIORITIES, PRIORITY_COLOURS, InputError, by_unique_key,  # noqa: E402
                        choice, count, flag, fraction, name, number, optional, read_csv)

SETS = ("verification", "calibration")
SET_LABELS = {"verification": "verification (the set that counts)",
              "calibration": "calibration (tuning seeds)"}
SET_COLOURS = {"verification": "tab:blue", "calibration": "tab:orange"}
SET_LAYERS = {"verification": 3, "calibration": 2}  # zorder: verification drawn on top

# Sea-state bands of the run's significant wave height (sea_band in analysis/voyage_scores.cpp).
BANDS = ("wmo0-4", "wmo5", "wmo6", "wmo7", "wmo8+", "all")
BAND_LABELS = {"wmo0-4": "WMO 0-4\nHs < 2.5 m", "wmo5": "WMO 5\nHs 2.5-4 m",
               "wmo6": "WMO 6\nHs 4-6 m", "wmo7": "WMO 7\nHs 6-9 m",
               "wmo8+": "WMO 8+\nHs ≥ 9 m", "all": "all\nsea states"}

# The score of each alert priority (report_csv.PRIORITIES) is false_<priority>s_per_100h.
SCORES_NEEDED = ("voyage_hours", "runs") + tuple(f"false_{p}s_per_100h" for p in PRIORITIES)

RELIABILITY_EVENTS = {"liquefy": "a hold liquefies within the forecast horizon",
                      "heel": "heel beyond the limit within the forecast horizon"}
LEAD_EVENTS = {"liquefaction": "liquefaction warning (9102/9103, warning or alarm)",
               "heel": "heel alarm (9104-9107, alarm)"}
FEW_FORECASTS = 20  # kFewForecasts of analysis/voyage_scores.cpp; only named in the legend
PERCENTILE_STYLES = {5: "--", 50: "-", 95: ":"}
DPI = 110


def bin_index(text):
    value = count(text)
    if value > 9:
        raise ValueError(f"{value} is not a bin 0..9")
    return value


def load_scores(path):
    """{(set, band): {score: value or None}} for every (set, band) the file has."""
    rows = read_csv(path, {"set": choice(*SETS), "band": choice(*BANDS), "score": name,
                           "value": optional(number)})
    out = {}
    for (set_name, band, score), row in by_unique_key(path, rows, ("set", "band", "score")).items():
        out.setdefault((set_name, band), {})[score] = row["value"]
    for (set_name, band), scores in out.items():
        absent = [s for s in SCORES_NEEDED if s not in scores]
        if absent:
            raise InputError(f"{path}: {set_name}/{band} has no row for {', '.join(absent)}")
    return out


def load_reliability(path):
    """{(set, event): [bin rows of band "all", by bin]}."""
    rows = read_csv(path, {"set": choice(*SETS), "band": choice(*BANDS),
                           "event": choice(*RELIABILITY_EVENTS), "bin": bin_index,
                           "p_low": fraction, "p_high": fraction, "forecasts": count,
                           "mean_probability": optional(fraction),
                           "observed_frequency": optional(fraction), "few": flag})
    out = {}
    for _, row in sorted(by_unique_key(path, rows, ("set", "band", "event", "bin")).items()):
        if row["p_low"] >= row["p_high"]:
            raise InputError(f"{path}: line {row['line']}: p_low {row['p_low']} is not below "
                             f"p_high {row['p_high']}")
        if row["band"] == "all":
            out.setdefault((row["set"], row["event"]), []).append(row)
    return out


def load_leads(path):
    """{(set, event): sorted lead times [s], a missed event as -inf}."""
    rows = read_csv(path, {"set": choice(*SETS), "event": choice(*LEAD_EVENTS),
                           "lead_s": optional(number), "missed": flag})
    out = {}
    for row in rows:
        if row["missed"] and row["lead_s"] is not None:
            raise InputError(f"{path}: line {row['line']}: a missed event (missed 1) has a lead_s")
        if not row["missed"] and row["lead_s"] is None:
            raise InputError(f"{path}: line {row['line']}: an event that was not missed "
                             f"(missed 0) has no lead_s")
        lead = -math.inf if row["missed"] else row["lead_s"]
        out.setdefault((row["set"], row["event"]), []).append(lead)
    return {key: sorted(leads) for key, leads in out.items()}


def load_nowcast_windows(path):
    """{set: [window rows, by start time]}."""
    rows = read_csv(path, {"set": choice(*SETS), "window": count, "start_s": number,
                           "end_s": number, "liquefied_samples": count,
                           "liquefied_rms": optional(number),
                           "moment_relative_rms": optional(number),
                           "moment_relative_bias": optional(number)})
    out = {}
    for row in by_unique_key(path, rows, ("set", "window")).values():
        if row["start_s"] >= row["end_s"]:
            raise InputError(f"{path}: line {row['line']}: start_s {row['start_s']} is not "
                             f"before end_s {row['end_s']}")
        out.setdefault(row["set"], []).append(row)
    return {set_name: sorted(windows, key=lambda w: w["start_s"])
            for set_name, windows in out.items()}


def say_in_middle(ax, message):
    ax.text(0.5, 0.5, message, transform=ax.transAxes, ha="center", va="center", fontsize=14,
            color="dimgrey")


def save(fig, path):
    fig.savefig(path, dpi=DPI, bbox_inches="tight")  # legends and labels outside the axes too
    plt.close(fig)


def draw_reliability(bins_by_set_event, event, path):
    fig, (diagram, sharpness) = plt.subplots(2, 1, figsize=(8, 9.5), sharex=True,
                                             gridspec_kw={"height_ratios": [3, 1.3]})
    fig.suptitle(f"Reliability: {RELIABILITY_EVENTS[event]}")
    diagram.plot([0, 1], [0, 1], color="grey", linewidth=1, label="perfect reliability")
    bar_width = 0.04  # [probability] of each set's bar; the bins are 0.1 wide
    any_forecasts = False
    for offset, set_name in zip((-0.5, 0.5), SETS):
        bins = bins_by_set_event.get((set_name, event), [])
        colour = SET_COLOURS[set_name]
        total = sum(b["forecasts"] for b in bins)
        any_forecasts = any_forecasts or total > 0
        drawn = [b for b in bins if b["forecasts"] > 0 and b["mean_probability"] is not None
                 and b["observed_frequency"] is not None]
        size = f"{total} forecasts" if total else "no forecasts"
        layer = SET_LAYERS[set_name]
        diagram.plot([b["mean_probability"] for b in drawn],
                     [b["observed_frequency"] for b in drawn],
                     color=colour, linewidth=1, alpha=0.6, zorder=layer,
                     label=f"{SET_LABELS[set_name]}: {size}")
        for b in drawn:
            diagram.plot(b["mean_probability"], b["observed_frequency"], "o", markersize=8,
                         color=colour, markerfacecolor="white" if b["few"] else colour,
                         alpha=0.45 if b["few"] else 1.0, zorder=layer)
            if b["few"]:
                diagram.annotate(f"few ({b['forecasts']})",
                                 (b["mean_probability"], b["observed_frequency"]),
                                 xytext=(5, 5), textcoords="offset points", fontsize=7,
                                 color="dimgrey")
        counted = [b for b in bins if b["forecasts"] > 0]
        sharpness.bar([(b["p_low"] + b["p_high"]) / 2 + offset * bar_width for b in counted],
                      [b["forecasts"] for b in counted], width=bar_width,
                      color=["white" if b["few"] else colour for b in counted],
                      edgecolor=colour)
    if not any_forecasts:
        say_in_middle(diagram, "no forecasts")
        say_in_middle(sharpness, "no forecasts")
    handles, labels = diagram.get_legend_handles_labels()
    handles.append(Line2D([], [], marker="o", linestyle="none", color="grey",
                          markerfacecolor="white", markersize=8))
    labels.append(f"bin with few forecasts (< {FEW_FORECASTS}): hollow, too few to judge")
    diagram.legend(handles, labels, loc="upper left", fontsize=8)
    diagram.set_xlim(0, 1)
    diagram.set_ylim(0, 1)
    diagram.set_ylabel("observed frequency of the event [-]")
    diagram.grid(alpha=0.3)
    diagram.tick_params(labelbottom=True)
    diagram.set_xlabel("mean forecast probability in the bin [-]")
    sharpness.set_yscale("log")
    if not any_forecasts:
        sharpness.set_ylim(1, 10)
    sharpness.set_xticks([i / 10 for i in range(11)])
    sharpness.set_xlabel("forecast probability bin [-]")
    sharpness.set_ylabel("forecasts [count, log]")
    sharpness.set_title("Sharpness: forecasts per bin (hollow: few)", fontsize=10)
    sharpness.legend(handles=[Patch(color=SET_COLOURS[s], label=s) for s in SETS], fontsize=8,
                     loc="upper center")
    fig.tight_layout()
    save(fig, path)


def nearest_rank(sorted_leads, percent):
    """Nearest-rank percentile, as the sweep computes it (analysis/voyage_scores.cpp)."""
    rank = max(1, math.ceil(percent / 100.0 * len(sorted_leads)))
    return sorted_leads[min(rank, len(sorted_leads)) - 1]


def draw_lead_times(leads_by_set_event, path):
    fig, axes = plt.subplots(2, 2, figsize=(12, 8.5), sharex="row", sharey="row")
    fig.suptitle("Lead times: truth crossing − first alert still standing at it "
                 "(positive = warned ahead)")
    for row_axes, event in zip(axes, LEAD_EVENTS):
        row_axes[0].set_ylabel("events [count]")
        warned_both = [v for s in SETS for v in leads_by_set_event.get((s, event), [])
                       if v != -math.inf]
        edges = numpy.histogram_bin_edges(warned_both, bins=min(30, max(5, round(
            math.sqrt(len(warned_both)))))) if warned_both else None
        for ax, set_name in zip(row_axes, SETS):
            leads = leads_by_set_event.get((set_name, event), [])
            warned = [v for v in leads if v != -math.inf]
            missed = len(leads) - len(warned)
            ax.set_title(f"{LEAD_EVENTS[event]}\n{SET_LABELS[set_name]}", fontsize=10)
            ax.set_xlabel("lead time [s]")
            ax.grid(alpha=0.3)
            if not leads:
                say_in_middle(ax, "no events")
                continue
            handles = []
            if warned:
                ax.hist(warned, bins=edges, color=SET_COLOURS[set_name], alpha=0.8)
                handles.append(Patch(color=SET_COLOURS[set_name], alpha=0.8,
                                     label=f"warned ahead: {len(warned)}"))
            for percent, style in PERCENTILE_STYLES.items():
                value = nearest_rank(leads, percent)
                if value == -math.inf:
                    handles.append(Line2D([], [], linestyle="none",
                                          label=f"p{percent}: a missed event"))
                else:
                    handles.append(ax.axvline(value, color="black", linestyle=style,
                                              label=f"p{percent} = {value:.1f} s"))
            ax.legend(handles=handles, loc="best", fontsize=8, title_fontsize=9,
                      title=f"{len(leads)} events, {missed} missed\n(no alert before the crossing)")
    fig.tight_layout()
    save(fig, path)


def draw_false_alerts(scores_by_set_band, path):
    fig, axes = plt.subplots(1, 2, figsize=(14, 6.5), sharey=True)
    fig.suptitle("False alerts per 100 h of voyage, by sea state and priority")
    bar_width = 0.26  # [band spacing]
    for ax, set_name in zip(axes, SETS):
        all_bands = scores_by_set_band.get((set_name, "all"))
        title = SET_LABELS[set_name]
        if all_bands is not None:
            title += (f"\n{format_value(all_bands['voyage_hours'], '.1f')} h of voyage, "
                      f"{format_value(all_bands['runs'], '.0f')} runs")
        ax.set_title(title, fontsize=10)
        tick_labels = []
        for position, band in enumerate(BANDS):
            scores = scores_by_set_band.get((set_name, band))
            if scores is None:
                tick_labels.append(f"{BAND_LABELS[band]}\nno voyages")
                continue
            tick_labels.append(f"{BAND_LABELS[band]}\n{format_value(scores['voyage_hours'], '.1f')}"
                               f" h, {format_value(scores['runs'], '.0f')} runs")
            for offset, priority in zip((-1, 0, 1), PRIORITIES):
                rate = scores[f"false_{priority}s_per_100h"]
                x = position + offset * bar_width
                if rate is None:
                    ax.text(x, 0, "n/a", ha="center", va="bottom", fontsize=7)
                    continue
                bars = ax.bar(x, rate, width=bar_width, color=PRIORITY_COLOURS[priority],
                              edgecolor="black", linewidth=0.5)
                ax.bar_label(bars, fmt="%.1f", fontsize=7)
        if not any((set_name, band) in scores_by_set_band for band in BANDS):
            say_in_middle(ax, "no voyages")
        ax.axvline(len(BANDS) - 1.5, color="grey", linestyle=":")
        ax.set_xticks(range(len(BANDS)))
        ax.set_xticklabels(tick_labels, fontsize=8)
        ax.set_xlim(-0.6, len(BANDS) - 0.4)
        ax.set_xlabel("sea-state band (voyage hours and runs in each)")
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylabel("false alerts [per 100 h of voyage]")
    fig.legend(handles=[Patch(facecolor=PRIORITY_COLOURS[p], edgecolor="black", label=p)
                        for p in PRIORITIES], title="priority", fontsize=8, ncol=len(PRIORITIES),
               loc="upper right")
    fig.tight_layout()
    save(fig, path)


def format_value(value, spec):
    return "n/a" if value is None else format(value, spec)


def undefined_as_nan(windows, column):
    return [math.nan if w[column] is None else w[column] for w in windows]


def draw_nowcast_error(windows_by_set, path):
    fig, (liquefied, moment) = plt.subplots(2, 1, figsize=(13, 8.5), sharex=True)
    fig.suptitle("Nowcast error per window of voyage time (all runs of the set together)")
    for set_name in SETS:
        windows = windows_by_set.get(set_name, [])
        colour = SET_COLOURS[set_name]
        layer = SET_LAYERS[set_name]
        starts = [w["start_s"] for w in windows]
        samples = sum(w["liquefied_samples"] for w in windows)
        size = f"{len(windows)} windows, {samples} hold states" if windows else "no windows"
        liquefied.plot(starts, undefined_as_nan(windows, "liquefied_rms"), "o-", markersize=3,
                       color=colour, zorder=layer, label=f"{SET_LABELS[set_name]}: {size}")
        moment.plot(starts, undefined_as_nan(windows, "moment_relative_rms"), "o-", markersize=3,
                    color=colour, zorder=layer, label=f"{set_name}: RMS error / truth RMS")
        moment.plot(starts, undefined_as_nan(windows, "moment_relative_bias"), "s--",
                    markersize=3, color=colour, alpha=0.7, zorder=layer,
                    label=f"{set_name}: mean error / truth RMS (bias)")
    if not windows_by_set:
        say_in_middle(liquefied, "no nowcast windows")
        say_in_middle(moment, "no nowcast windows")
    liquefied.set_title("Liquefied fraction of the monitored holds: RMS of nowcast − truth",
                        fontsize=10)
    liquefied.set_ylabel("liquefied fraction RMS error [-]")
    moment.set_title("Total cargo moment of the monitored holds, relative to the truth's RMS",
                     fontsize=10)
    moment.axhline(0, color="grey", linewidth=1)
    moment.set_ylabel("relative error [-]")
    moment.set_xlabel("window start, voyage time [s]")
    for ax in (liquefied, moment):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1))
    fig.tight_layout()
    save(fig, path)


def main(argv):
    if len(argv) != 2:
        print(f"usage: {argv[0]} REPORT_DIR", file=sys.stderr)
        return 1
    report_dir = argv[1]
    if not os.path.isdir(report_dir):
        print(f"sweep_plots: {report_dir}: not a directory", file=sys.stderr)
        return 1
    try:
        scores = load_scores(os.path.join(report_dir, "scores.csv"))
        reliability = load_reliability(os.path.join(report_dir, "reliability.csv"))
        leads = load_leads(os.path.join(report_dir, "leads.csv"))
        windows = load_nowcast_windows(os.path.join(report_dir, "nowcast_windows.csv"))
    except InputError as e:
        print(f"sweep_plots: {e}", file=sys.stderr)
        return 1
    try:
        for event in RELIABILITY_EVENTS:
            draw_reliability(reliability, event,
                             os.path.join(report_dir, f"reliability_{event}.png"))
        draw_lead_times(leads, os.path.join(report_dir, "lead_times.png"))
        draw_false_alerts(scores, os.path.join(report_dir, "false_alerts_by_sea_state.png"))
        draw_nowcast_error(windows, os.path.join(report_dir, "nowcast_error.png"))
    except OSError as e:
        print(f"sweep_plots: {e.filename}: cannot be written: {e.strerror}", file=sys.stderr)
        return 1
    print(f"sweep_plots: 5 pictures written to {report_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
