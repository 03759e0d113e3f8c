"""summary.md, summary.csv and plots/*.png from results.jsonl: NAVSIM-style tables per planner.

A planner's score is the mean over all its finished scenarios of each scenario's score (itself the
mean over the 4 s windows every 0.5 s of the rollout's nominal duration, as `cosim sim` reports it: a
run that ended early, off the road or with a planner error, has its missing frames counted as
failed, so every finished run is in the means). "± x" is the standard deviation over seeds of the
per-seed means (sample std; none with one seed). Runs that crashed or had bad input have no scores:
they are counted in their own column and table.
"""

from __future__ import annotations

import contextlib
import csv
import math
import os
import sys
import threading
from dataclasses import dataclass

import numpy as np

from cosim.batch.results import RESULTS, latest, read_records
from cosim.batch.suite import PlannerEntry, Suite


@dataclass(frozen=True)
class Metric:
    key: str  # csv column
    title: str  # table header
    path: tuple[str, ...]  # where in a record's metrics
    fmt: str = "{:.3f}"


def _m(key, title, *path, fmt="{:.3f}"):
    return Metric(key, title, tuple(path) or (key,), fmt)


EPDMS_COLS = [_m("nc", "NC"), _m("dac", "DAC"), _m("ddc", "DDC"), _m("tlc", "TLC"), _m("ep", "EP"), _m("ttc", "TTC"),
              _m("lk", "LK"), _m("hc", "HC"), _m("ec", "EC"), _m("epdms", "EPDMS")]
PDMS_COLS = [_m("nc", "NC"), _m("dac", "DAC"), _m("ttc_v1", "TTC", "closed_loop_pdms_cols", "ttc_v1"), _m("c", "C"),
             _m("ep_v1", "EP", "closed_loop_pdms_cols", "ep_v1"), _m("pdms", "PDMS")]
CL_COLS = [_m("ps_epdms", "EPDMS (pseudo-sim)", "pseudo_sim", "epdms"), _m("ps_pdms", "PDMS (pseudo-sim)", "pseudo_sim", "pdms"),
           _m("cls", "CLS", "nuplan", "cls"), _m("ds", "DS", "bench2drive", "driving_score", fmt="{:.1f}"),
           _m("success", "success", "bench2drive", "success"),
           _m("route_completion", "RC", "scenario", "route_completion"),
           _m("collision", "runs w/ at-fault coll.", "scenario", "at_fault_collision"),
           _m("off_road", "left road", "scenario", "left_drivable_area"),
           _m("red_light", "red lights", "scenario", "red_light_violations", fmt="{:.2f}")]
# the failures beside EPDMS: means per run
HEAD_COLS = [_m("at_fault_collisions", "at-fault coll./run", fmt="{:.2f}"), _m("off_road_events", "off-road/run", "off_road", fmt="{:.2f}"),
             _m("red_lights", "red lights/run", fmt="{:.2f}"), _m("rc", "RC", "route_completion"),
             _m("ended_early", "ended early", "failed_run", fmt="{:.2f}")]
OL_COLS = [_m("l2_1s", "L2 1s", "open_loop", "l2_1s", fmt="{:.2f}"), _m("l2_2s", "L2 2s", "open_loop", "l2_2s", fmt="{:.2f}"),
           _m("l2_3s", "L2 3s", "open_loop", "l2_3s", fmt="{:.2f}"), _m("l2_avg", "L2 avg", "open_loop", "l2_avg", fmt="{:.2f}"),
           _m("col_avg", "plan coll.", "open_loop", "col_avg"), _m("tpc_3s", "TPC 3s", "open_loop", "tpc_3s", fmt="{:.2f}"),
           _m("div_avg", "diversity", "open_loop", "div_avg", fmt="{:.2f}")]
ALL_METRICS = list({m.key: m for m in EPDMS_COLS + HEAD_COLS + PDMS_COLS + CL_COLS + OL_COLS}.values())
BY_KEY = {m.key: m for m in ALL_METRICS}


def _value(rec: dict, m: Metric) -> float:
    v = rec.get("metrics") or {}
    for k in m.path:
        v = v.get(k) if isinstance(v, dict) else None
    if v is None or isinstance(v, (dict, list, str)):
        return math.nan
    return float(v)


@dataclass
class Stat:
    mean: float
    std: float  # over seeds
    n: int  # finished scenarios


def _stat(recs: list[dict], m: Metric) -> Stat:
    vals = [(r["seed"], _value(r, m)) for r in recs]
    vals = [(s, v) for s, v in vals if np.isfinite(v)]
    if not vals:
        return Stat(math.nan, math.nan, 0)
    by_seed: dict[int, list[float]] = {}
    for s, v in vals:
        by_seed.setdefault(s, []).append(v)
    per_seed = np.array([np.mean(v) for v in by_seed.values()])
    std = float(per_seed.std(ddof=1)) if len(per_seed) > 1 else math.nan
    return Stat(float(np.mean([v for _, v in vals])), std, len(vals))


def _fmt(x: float, m: Metric | None = None) -> str:
    return "–" if x is None or not np.isfinite(x) else (m.fmt if m else "{:.3f}").format(x)


def _pm(st: Stat, m: Metric) -> str:
    if not np.isfinite(st.mean):
        return "–"
    return _fmt(st.mean, m) + ("" if not np.isfinite(st.std) else f" ± {_fmt(st.std, m)}")


def _table(head: list[str], rows: list[list[str]], text_cols: int = 1) -> list[str]:
    out = ["| " + " | ".join(head) + " |", "|" + "|".join("---" if i < text_cols else "---:" for i in range(len(head))) + "|"]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return out


def _esc(s: str) -> str:
    return s.replace("|", "\\|")


class Report:
    def __init__(self, suite: Suite, out: str):
        self.suite, self.out = suite, out
        recs = latest(read_records(os.path.join(out, RESULTS)))
        ids = {t.id for t in suite.tasks}
        self.records = [recs[t.id] for t in suite.tasks if t.id in recs]
        self.missing = [t.id for t in suite.tasks if t.id not in recs]
        self.ok = [r for r in self.records if r["status"] == "ok"]
        self.failed = [r for r in self.records if r["status"] != "ok"]
        # finished without scores: only a nominal duration shorter than one 4 s window does that
        self.unscored = [r for r in self.ok if (r.get("metrics") or {}).get("epdms") is None]
        self.ended_early = [r for r in self.ok if (r.get("metrics") or {}).get("failed_run")]
        self.planners = [p for p in suite.planners if any(t.planner == p for t in suite.tasks if t.id in ids)]
        self.nets = list(dict.fromkeys(s.net_name for s in suite.scenarios))
        self.seeds = sorted({s.seed for s in suite.scenarios})

    def ok_of(self, p: PlannerEntry, net: str | None = None) -> list[dict]:
        return [r for r in self.ok if r["planner"] == p.spec and (net is None or r["net"] == net)]

    def n_ended_early(self, p: PlannerEntry) -> int:
        return sum(1 for r in self.ended_early if r["planner"] == p.spec)

    def forgiven(self, p: PlannerEntry) -> tuple[dict, int, int]:
        """Frames the human filter forgave per subscore (closed loop), summed over runs; frames with a
        human window; all frames."""
        tot: dict[str, int] = {}
        with_human = frames = 0
        for r in self.ok_of(p):
            h, m = (r.get("metrics") or {}).get("human_filter") or {}, r.get("metrics") or {}
            frames += (m.get("frames") or {}).get("nominal", 0)
            if not isinstance(h, dict) or h.get("mode", "none") == "none":
                continue
            with_human += h.get("frames_with_human", 0)
            for k, v in h["forgiven_frames"]["closed_loop"].items():
                tot[k] = tot.get(k, 0) + v
        return tot, with_human, frames

    def n_failed(self, p: PlannerEntry, net: str | None = None) -> int:
        return sum(1 for r in self.failed if r["planner"] == p.spec and (net is None or r["net"] == net))

    # ---- markdown -------------------------------------------------------------------------------
    def markdown(self) -> str:
        s = self.suite
        L = [f"# cosim batch: {s.name}", ""]
        if s.description:
            L += [s.description, ""]
        L += [f"Suite `{os.path.relpath(s.path)}` (digest {s.digest}): {len(s.scenarios)} scenarios on {len(self.nets)} "
              f"network(s) ({', '.join(self.nets)}), seeds {', '.join(map(str, self.seeds))}, "
              f"{len(self.planners)} planner(s); {len(s.tasks)} runs: {len(self.ok)} finished, {len(self.failed)} failed"
              + (f", {len(self.missing)} not run yet (resume with --resume)" if self.missing else "") + ".",
              f"Human reference (expert run of each scenario): {'yes' if s.human else 'no'}.",
              "", "Scores are means over a planner's finished scenarios; each scenario's score is the mean over its "
              "4 s windows every 0.5 s (closed loop: the rollout as driven; pseudo-sim: NAVSIM's one-plan view). "
              "'± x' is the standard deviation over seeds of the per-seed means. Every finished run is in the means: "
              "a run that ended early (off the road, ego removed, planner error) counts its missing frames as failed "
              "(every subscore 0), and is counted under 'ended early'. Runs that crashed or had bad input have no "
              "scores; they are counted under 'crashed' and listed under Failures.", ""]

        def rows(cols, with_counts=False):
            out = []
            for p in self.planners:
                recs = self.ok_of(p)
                r = [_esc(p.label)] + ([str(len(recs)), str(self.n_failed(p)), str(self.n_ended_early(p))] if with_counts else [])
                out.append(r + [_fmt(_stat(recs, m).mean, m) for m in cols])
            return out

        L += ["## EPDMS (closed loop) and the failures beside it", ""]
        L += _table(["planner", "runs", "crashed", "ended early"] + [m.title for m in EPDMS_COLS + HEAD_COLS[:4]],
                    rows(EPDMS_COLS + HEAD_COLS[:4], True)) + [""]
        L += ["## What the human filter forgave (closed loop)", "",
              "Frames where a subscore failed and the expert itself failed it at the same route progress "
              "(docs/scoring.md); closed-loop NC is never forgiven.", ""]
        fk = ("nc", "dac", "ddc", "tlc", "ep", "ttc", "lk", "hc")
        frows = []
        for p in self.planners:
            tot, wh, n = self.forgiven(p)
            frows.append([_esc(p.label), str(n), str(wh)] + [str(tot.get(k, 0)) for k in fk])
        L += _table(["planner", "frames", "with a human"] + [k.upper() for k in fk], frows) + [""]
        L += ["## PDMS (closed loop)", ""]
        L += _table(["planner"] + [m.title for m in PDMS_COLS], rows(PDMS_COLS)) + [""]
        L += ["## Closed loop: pseudo-simulation, nuPlan CLS, Bench2Drive, scenario outcomes", ""]
        L += _table(["planner"] + [m.title for m in CL_COLS], rows(CL_COLS)) + [""]
        L += ["## Open loop (against the expert; L2 in m)", ""]
        L += _table(["planner"] + [m.title for m in OL_COLS], rows(OL_COLS)) + [""]

        cmp_cols = [BY_KEY[k] for k in ("epdms", "pdms", "ps_epdms", "cls", "ds", "route_completion", "collision",
                                         "at_fault_collisions", "off_road_events", "red_lights")]
        L += ["## Planners side by side (mean ± std over seeds)", ""]
        L += _table(["planner", "seeds"] + [m.title for m in cmp_cols],
                    [[_esc(p.label), str(len({r['seed'] for r in self.ok_of(p)}))] + [_pm(_stat(self.ok_of(p), m), m) for m in cmp_cols]
                     for p in self.planners]) + [""]

        for group, variants, base in self.ablation_groups():
            L += [f"## Ablation: {group} (mean ± std over seeds; Δ against {base.label if base else 'the first row'})", ""]
            ref = base or variants[0]
            order = [v for v in variants if v != base] + ([base] if base else [])
            ref_e, ref_p = _stat(self.ok_of(ref), BY_KEY["epdms"]).mean, _stat(self.ok_of(ref), BY_KEY["pdms"]).mean
            abl_cols = [BY_KEY[k] for k in ("epdms", "pdms", "cls", "ds", "l2_avg", "col_avg")]
            rows_ = []
            for p in order:
                recs = self.ok_of(p)
                e, pd = _stat(recs, BY_KEY["epdms"]).mean, _stat(recs, BY_KEY["pdms"]).mean
                rows_.append([_esc(p.label) + (" (reference)" if p == ref else ""), f"`{_esc(p.spec)}`", str(len(recs)), str(self.n_failed(p))]
                             + [_pm(_stat(recs, m), m) for m in abl_cols]
                             + [_delta(e, ref_e), _delta(pd, ref_p)])
            L += _table(["variant", "spec", "runs", "failed"] + [m.title for m in abl_cols] + ["Δ EPDMS", "Δ PDMS"], rows_, text_cols=2) + [""]

        L += self.hard_tables()
        if len(self.nets) > 1:
            L += ["## EPDMS per network", ""]
            L += _table(["planner"] + self.nets,
                        [[_esc(p.label)] + [_fmt(_stat(self.ok_of(p, n), BY_KEY["epdms"]).mean) for n in self.nets]
                         for p in self.planners]) + [""]

        L += ["## Failures", ""]
        if not self.failed:
            L += ["None.", ""]
        else:
            reasons: dict[str, list[dict]] = {}
            for r in self.failed:
                reasons.setdefault(_short(r.get("reason")), []).append(r)
            L += _table(["reason", "runs", "planners", "example"],
                        [[_esc(k), str(len(v)), _esc(", ".join(dict.fromkeys(r["label"] for r in v))), f"`{v[0]['id']}`"]
                         for k, v in sorted(reasons.items(), key=lambda kv: -len(kv[1]))], text_cols=4) + [""]
        if self.unscored:
            L += ["Finished but unscored (the nominal duration is shorter than one 4 s scoring window):", ""]
            ends: dict[tuple, list[dict]] = {}
            for r in self.unscored:
                ends.setdefault((r["label"], _short(r.get("end_reason"))), []).append(r)
            L += _table(["planner", "end of the rollout", "runs", "example"],
                        [[_esc(k[0]), _esc(k[1]), str(len(v)), f"`{v[0]['id']}`"] for k, v in ends.items()], text_cols=4) + [""]
        L += ["Plots: " + ", ".join(f"`plots/{f}`" for f in self.plot_names()), ""]
        return "\n".join(L)

    def hard_tables(self) -> list[str]:
        """Per scripted scenario type x planner: runs passed (no at-fault collision, never off the road, no
        red light, resolved within the type's time limit) and mean EPDMS; then why runs failed."""
        types = list(dict.fromkeys(r.get("hard_type") for r in self.records if r.get("hard_type")))
        if not types:
            return []
        L = ["## Hard scenarios: passed / runs (mean EPDMS) per type", "",
             "Passed = no at-fault collision, never off the road, no red light, the run did not fail, and the "
             "situation resolved within the type's time limit (docs/scenarios.md).", ""]
        rows = []
        for t in types + [None]:
            row = ["**all**" if t is None else t]
            for p in self.planners:
                recs = [r for r in self.ok_of(p) if r.get("hard_type") and (t is None or r["hard_type"] == t)]
                if not recs:
                    row.append("–")
                    continue
                passed = sum(1 for r in recs if ((r.get("metrics") or {}).get("hard_scenario") or {}).get("passed"))
                row.append(f"{passed}/{len(recs)} ({_fmt(_stat(recs, BY_KEY['epdms']).mean)})")
            rows.append(row)
        L += _table(["type"] + [_esc(p.label) for p in self.planners], rows) + [""]
        why: dict[tuple[str, str], int] = {}
        for r in self.ok:
            h = (r.get("metrics") or {}).get("hard_scenario") or {}
            if r.get("hard_type") and not h.get("passed"):
                for reason in (h.get("reason") or "no result").split("; "):
                    key = (r["label"], reason.split(" (")[0])
                    why[key] = why.get(key, 0) + 1
        if why:
            L += ["Why hard-scenario runs failed (a run can fail for several reasons):", ""]
            L += _table(["planner", "reason", "runs"], [[_esc(k[0]), _esc(k[1]), str(v)] for k, v in
                                                        sorted(why.items(), key=lambda kv: (kv[0][0], -kv[1]))], text_cols=2) + [""]
        if self.suite.skipped:
            L += ["Not placeable (skipped): " + "; ".join(_esc(x) for x in self.suite.skipped), ""]
        return L

    def ablation_groups(self) -> list[tuple[str, list[PlannerEntry], PlannerEntry | None]]:
        base = next((p for p in self.planners if p.spec == "momadv2"), None)
        groups: dict[str, list[PlannerEntry]] = {}
        for p in self.planners:
            g = p.group or ("MomADv2 variants" if p.spec.startswith("momadv2:") else None)
            if g:
                groups.setdefault(g, []).append(p)
        return [(g, v, base) for g, v in groups.items()]

    # ---- csv --------------------------------------------------------------------------------------
    def csv_rows(self) -> list[dict]:
        rows = []
        for p in self.planners:
            for scope in ["all"] + (self.nets if len(self.nets) > 1 else []):
                net = None if scope == "all" else scope
                recs = self.ok_of(p, net)
                row = {"planner": p.spec, "label": p.label, "group": p.group or "", "scope": scope,
                       "runs": len(recs), "failed": self.n_failed(p, net),
                       "ended_early": sum(1 for r in recs if (r.get("metrics") or {}).get("failed_run")),
                       "seeds": len({r["seed"] for r in recs})}
                for m in ALL_METRICS:
                    st = _stat(recs, m)
                    row[m.key] = _num(st.mean)
                    row[f"{m.key}_std_seeds"] = _num(st.std)
                rows.append(row)
        return rows

    # ---- plots ------------------------------------------------------------------------------------
    def plot_names(self) -> list[str]:
        names = ["scores.png", "subscores.png"]
        if len(self.nets) > 1:
            names.append("epdms_per_network.png")
        names += [f"ablation_{_file(g)}.png" for g, _, _ in self.ablation_groups()]
        return names

    def plots(self, d: str) -> None:
        import matplotlib  # a prefetch_plotting() thread still importing it: this waits for it (the module's lock)

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        os.makedirs(d, exist_ok=True)
        labels = [p.label for p in self.planners]
        x = np.arange(len(labels))

        def bars(ax, planners, keys, title):
            w = 0.8 / len(keys)
            for i, k in enumerate(keys):
                st = [_stat(self.ok_of(p), BY_KEY[k]) for p in planners]
                ax.bar(np.arange(len(planners)) + (i - (len(keys) - 1) / 2) * w, [s.mean for s in st], w,
                       yerr=[0 if not np.isfinite(s.std) else s.std for s in st], capsize=3, label=BY_KEY[k].title)
            ax.set_xticks(np.arange(len(planners)), [p.label for p in planners], rotation=30, ha="right")
            ax.set_ylim(0, 1.25)
            ax.set_title(title)
            ax.legend(fontsize=8, loc="upper right", ncol=len(keys))
            ax.grid(axis="y", alpha=0.3)

        fig, ax = plt.subplots(figsize=(max(6, 1.2 * len(labels) + 2), 4))
        bars(ax, self.planners, ["epdms", "pdms", "ps_epdms", "cls"], f"{self.suite.name}: scores (± std over seeds)")
        fig.tight_layout()
        fig.savefig(os.path.join(d, "scores.png"), dpi=110)
        plt.close(fig)

        sub = ["nc", "dac", "ddc", "tlc", "ep", "ttc", "lk", "hc", "ec"]
        fig, ax = plt.subplots(figsize=(max(8, 1.6 * len(labels) + 2), 4))
        vals = np.array([[_stat(self.ok_of(p), BY_KEY[k]).mean for k in sub] for p in self.planners])
        w = 0.8 / max(1, len(labels))
        for i, p in enumerate(self.planners):
            ax.bar(np.arange(len(sub)) + (i - (len(labels) - 1) / 2) * w, vals[i], w, label=p.label)
        ax.set_xticks(np.arange(len(sub)), [s.upper() for s in sub])
        ax.set_ylim(0, 1.25)
        ax.set_title("EPDMS sub-scores (closed loop)")
        ax.legend(fontsize=8, loc="upper right", ncol=min(6, len(labels)))
        ax.grid(axis="y", alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(d, "subscores.png"), dpi=110)
        plt.close(fig)

        if len(self.nets) > 1:
            grid = np.array([[_stat(self.ok_of(p, n), BY_KEY["epdms"]).mean for n in self.nets] for p in self.planners])
            fig, ax = plt.subplots(figsize=(1.3 * len(self.nets) + 3, 0.5 * len(labels) + 2))
            im = ax.imshow(np.ma.masked_invalid(grid), vmin=0, vmax=1, cmap="viridis", aspect="auto")
            for (i, j), v in np.ndenumerate(grid):
                ax.text(j, i, _fmt(v), ha="center", va="center", color="w" if np.isfinite(v) and v < 0.6 else "k", fontsize=8)
            ax.set_xticks(range(len(self.nets)), self.nets, rotation=30, ha="right")
            ax.set_yticks(x, labels)
            ax.set_title("EPDMS per network")
            fig.colorbar(im, ax=ax)
            fig.tight_layout()
            fig.savefig(os.path.join(d, "epdms_per_network.png"), dpi=110)
            plt.close(fig)

        for g, variants, base in self.ablation_groups():
            ps = [v for v in variants if v != base] + ([base] if base else [])
            fig, ax = plt.subplots(figsize=(max(6, 1.2 * len(ps) + 2), 4))
            bars(ax, ps, ["epdms", "pdms"], f"ablation: {g} (± std over seeds)")
            fig.tight_layout()
            fig.savefig(os.path.join(d, f"ablation_{_file(g)}.png"), dpi=110)
            plt.close(fig)


def _delta(v: float, ref: float) -> str:
    return "–" if not (np.isfinite(v) and np.isfinite(ref)) else f"{v - ref:+.3f}"


def _num(x: float):
    return "" if x is None or not np.isfinite(x) else round(float(x), 6)


def _short(reason: str | None) -> str:
    r = (reason or "unknown").strip().splitlines()[0]
    return r if len(r) <= 160 else r[:157] + "..."


def _file(s: str) -> str:
    return "".join(c if c.isalnum() else "_" for c in s).strip("_").lower() or "group"


def prefetch_plotting() -> threading.Thread:
    """Import matplotlib (the Agg backend) and pyplot in a daemon thread, while the batch's runs go on in other
    processes and this one mostly waits: the report's plots then find them loaded instead of importing them after the
    last run (0.6-0.9 s of every batch command). On Linux the thread runs at the lowest priority (nice is per thread
    there): where the runs keep every core busy it takes only what they leave. A failure is left for plots() to raise."""
    def load() -> None:
        if sys.platform.startswith("linux"):  # elsewhere a thread id is not a pid setpriority may take
            with contextlib.suppress(OSError, AttributeError):
                os.setpriority(os.PRIO_PROCESS, threading.get_native_id(), 19)
        try:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot  # noqa: F401
        except Exception:  # noqa: BLE001 - plots() imports it again and reports what is wrong
            pass

    t = threading.Thread(target=load, name="cosim-prefetch-matplotlib", daemon=True)
    t.start()
    return t


def write_report(suite: Suite, out: str) -> Report:
    rep = Report(suite, out)
    md = rep.markdown()
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write(md + "\n")
    rows = rep.csv_rows()
    with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
        if rows:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
    rep.plots(os.path.join(out, "plots"))
    return rep
