#!/usr/bin/env python3
"""Figures and an HTML report from froude's flume runs and studies.

usage:
  froude_plot.py run RUN_DIR [--out DIR]   figures of one flume run (default DIR = RUN_DIR/figures)
  froude_plot.py study STUDY_DIR           the study's figures (STUDY_DIR/figures), every case's figures
                                           (STUDY_DIR/cases/<case>/figures) and STUDY_DIR/report.html

A run folder is what `froude run` writes for a flume case: jump_profile.csv, bed_shear.csv,
velocity_profiles.csv, summary.json, resolved.toml, frames.pvd + frames/*.vtp. A figure whose file is
missing (a run stopped before its averaging window has no jump_profile.csv) is left out with a message
and exit 2; the others are still made (the snapshot shows where a stopped run stood). A study
folder is what `froude study` writes: study.csv (required), study_columns.csv, study.json and
cases/<case>/ (one run folder per row). Missing values are left out of the figures, never guessed.

Per run: depth_profile.png, snapshot.png (needs frames), bed_shear.png (needs bed_shear.csv),
velocity_profiles.png (needs velocity_profiles.csv).
Per study, after the seed paper's Figs. 7-12: fig7_depth_ratio.png, fig8_energy_loss.png,
fig9_bed_shear_upstream.png, fig10_bed_shear_downstream.png, fig11_velocity_profiles.png,
fig12_bed_shear_porosity.png; report.html is self-contained (figures inline as data: URIs).

Exit codes: 0 done; 2 bad input (the message names the missing file or column).
Run with Debian's /usr/bin/python3 (standard library + matplotlib + numpy).
"""
import argparse
import base64
import csv
import html
import json
import math
import struct
import sys
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

# matplotlib is imported when the first figure is made (_mpl), so that bad input fails fast
plt = Rectangle = make_axes_locatable = None

DPI = 150
NAN = float("nan")


class InputError(Exception):
    """Bad or missing input: reported in one line, exit code 2."""


def _mpl():
    global plt, Rectangle, make_axes_locatable
    if plt is None:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as pyplot
        from matplotlib.patches import Rectangle as rect
        from mpl_toolkits.axes_grid1 import make_axes_locatable as mal
        plt, Rectangle, make_axes_locatable = pyplot, rect, mal


# ------------------------------------------------------------------------------------------------
# Small helpers

def num(v):
    """A float from a JSON/CSV value; nan for None, '', 'nan', text or anything else."""
    if v is None or isinstance(v, bool):
        return NAN
    if isinstance(v, (int, float)):
        return float(v)
    try:
        return float(str(v).strip())
    except ValueError:
        return NAN


def section(v):
    """[a, b] with a < b, both finite, or None."""
    if not isinstance(v, (list, tuple)) or len(v) != 2:
        return None
    a, b = num(v[0]), num(v[1])
    if not (math.isfinite(a) and math.isfinite(b)) or b <= a:
        return None
    return a, b


def fmt(v, digits=4):
    """A number to `digits` significant digits; an en dash for a missing one."""
    v = num(v)
    if not math.isfinite(v):
        return "\u2013"
    return f"{v:.{digits}g}"


def pct(v):
    return "\u2013" if not math.isfinite(v) else f"{v:+.1f} %"


def porosity_label(phi):
    if not math.isfinite(phi):
        return "porosity ?"
    if abs(phi - 1.0) < 1e-6:
        return "no obstacle"
    if abs(phi) < 1e-6:
        return "solid block"
    return f"porosity {phi:.2f}"


def read_csv(path, required, what=""):
    """A numeric CSV (header line, then rows) as {column: numpy array}. Missing file or required
    column: InputError naming it."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such file" + (f" ({what})" if what else ""))
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise InputError(f"{path}: empty file, no header line")
    header = [h.strip() for h in rows[0]]
    for c in required:
        if c not in header:
            raise InputError(f"{path}: no column '{c}' (columns: {', '.join(header)})")
    data = {h: [] for h in header}
    for r in rows[1:]:
        if not r:
            continue
        for i, h in enumerate(header):
            data[h].append(num(r[i]) if i < len(r) else NAN)
    return {h: np.array(v, dtype=float) for h, v in data.items()}


def read_json(path):
    try:
        with open(path) as f:
            d = json.load(f)
        return d if isinstance(d, dict) else {}
    except (OSError, ValueError):
        return {}


def read_toml(path):
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError):
        return {}


# ------------------------------------------------------------------------------------------------
# VTK XML PolyData (froude's frames)

_VTK_TYPES = {"Float32": "f4", "Float64": "f8", "Int8": "i1", "UInt8": "u1", "Int16": "i2",
              "UInt16": "u2", "Int32": "i4", "UInt32": "u4", "Int64": "i8", "UInt64": "u8"}


def _decode_array(el, header_bytes, order, path):
    typ = el.get("type")
    if typ not in _VTK_TYPES:
        raise InputError(f"{path}: DataArray '{el.get('Name')}' has unsupported type {typ}")
    dt = np.dtype(_VTK_TYPES[typ]).newbyteorder(order)
    fmt_ = el.get("format", "ascii")
    text = "".join((el.text or "").split())
    if fmt_ == "ascii":
        vals = np.array((el.text or "").split(), dtype=float).astype(dt.newbyteorder("="))
    elif fmt_ == "binary":
        hcode = (order + "I") if header_bytes == 4 else (order + "Q")

        def split(raw):
            if len(raw) < header_bytes:
                return None
            n = struct.unpack(hcode, raw[:header_bytes])[0]
            return raw[header_bytes:header_bytes + n] if len(raw) >= header_bytes + n else None

        data = None
        try:
            # froude: header and data in one base64 block
            data = split(base64.b64decode(text))
        except ValueError:
            data = None
        if data is None:
            # VTK's own writer: header and data encoded separately
            hc = 4 * math.ceil(header_bytes / 3)
            try:
                head = base64.b64decode(text[:hc])
                n = struct.unpack(hcode, head[:header_bytes])[0]
                body = base64.b64decode(text[hc:])
                data = body[:n] if len(body) >= n else None
            except (ValueError, struct.error):
                data = None
        if data is None:
            raise InputError(f"{path}: DataArray '{el.get('Name')}': binary data shorter than its header says")
        vals = np.frombuffer(data, dtype=dt).astype(dt.newbyteorder("="))
    else:
        raise InputError(f"{path}: DataArray '{el.get('Name')}' format '{fmt_}' is not supported (binary or ascii)")
    nc = int(el.get("NumberOfComponents", "1"))
    if nc > 1:
        vals = vals[: (len(vals) // nc) * nc].reshape(-1, nc)
    return vals


def read_vtp(path):
    """One VTK PolyData file: {'points': (n, 3) array, 'point_data': {name: array}}."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such file (a frame listed in frames.pvd)")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        raise InputError(f"{path}: not XML ({e})")
    if root.tag != "VTKFile" or root.get("type") != "PolyData":
        raise InputError(f"{path}: not a VTK PolyData file")
    header_bytes = 8 if root.get("header_type", "UInt32") == "UInt64" else 4
    order = ">" if root.get("byte_order", "LittleEndian") == "BigEndian" else "<"
    piece = root.find("PolyData/Piece")
    if piece is None:
        raise InputError(f"{path}: no PolyData/Piece element")
    pts = piece.find("Points/DataArray")
    if pts is None:
        raise InputError(f"{path}: no Points array")
    points = _decode_array(pts, header_bytes, order, path)
    if points.ndim == 1:
        points = points.reshape(-1, 3)
    n = int(piece.get("NumberOfPoints", str(len(points))))
    if len(points) != n:
        raise InputError(f"{path}: {len(points)} points, NumberOfPoints says {n}")
    pdata = {}
    for el in piece.findall("PointData/DataArray"):
        pdata[el.get("Name")] = _decode_array(el, header_bytes, order, path)
    return {"points": points, "point_data": pdata}


def last_pvd_frame(pvd):
    """(time, path of the .vtp) of the .pvd's last entry, or None."""
    pvd = Path(pvd)
    if not pvd.is_file():
        return None
    try:
        root = ET.parse(pvd).getroot()
    except ET.ParseError:
        return None
    sets = root.findall(".//DataSet")
    if not sets:
        return None
    last = sets[-1]
    return num(last.get("timestep")), pvd.parent / last.get("file", "")


# ------------------------------------------------------------------------------------------------
# One run folder

class Run:
    """What the figures need from one flume run folder."""

    def __init__(self, folder):
        self.dir = Path(folder)
        if not self.dir.is_dir():
            raise InputError(f"{self.dir}: no such run folder")
        self._profile = None
        self.resolved = read_toml(self.dir / "resolved.toml")
        self.summary = read_json(self.dir / "summary.json")
        j = self.summary.get("jump")
        self.jump = j if isinstance(j, dict) else {}
        case = self.resolved.get("case") if isinstance(self.resolved.get("case"), dict) else {}
        self.name = str(case.get("name") or self.summary.get("case") or self.dir.name)
        self.shear = None
        if (self.dir / "bed_shear.csv").is_file():
            self.shear = read_csv(self.dir / "bed_shear.csv", ["x", "tau_b_mean"])
            # The seed's kinematic bed shear tau/rho (m^2/s^2) of the modelled stresses (laminar + SPS);
            # runs without the column have the laminar part only (Pa / rho0).
            rho0 = num(((self.resolved.get("physics") or {}) if isinstance(self.resolved.get("physics"), dict)
                        else {}).get("rho0", 1000.0))
            rho0 = rho0 if math.isfinite(rho0) and rho0 > 0 else 1000.0
            if "tau_model_kinematic_mean" in self.shear:
                self.shear["tau"] = self.shear["tau_model_kinematic_mean"]
            else:
                self.shear["tau"] = self.shear["tau_b_mean"] / rho0
            if "tau_b_std" in self.shear:
                self.shear["tau_std"] = self.shear["tau_b_std"] / rho0
        self.velocity = None
        if (self.dir / "velocity_profiles.csv").is_file():
            self.velocity = read_csv(self.dir / "velocity_profiles.csv", ["x", "z", "u_mean"])
        self.frame = last_pvd_frame(self.dir / "frames.pvd")
        numerics = self.resolved.get("numerics") if isinstance(self.resolved.get("numerics"), dict) else {}
        self.dx = num(numerics.get("dx"))
        self.features = self._features()

    @property
    def profile(self):
        """jump_profile.csv, read when a figure first needs it: a run stopped (interrupted, unstable)
        before its averaging window has none, and its other figures (the snapshot) are still made."""
        if self._profile is None:
            self._profile = read_csv(self.dir / "jump_profile.csv", ["x", "depth_mean"],
                                     "the time-averaged profile; a flume run writes it when its averaging "
                                     "window (time.average_from on) has samples")
        return self._profile

    def j(self, key):
        return num(self.jump.get(key))

    def _features(self):
        """The porous array / solid block on the bed: [{kind, x, length, height, label, empty}]."""
        fl = self.resolved.get("flume") if isinstance(self.resolved.get("flume"), dict) else {}
        out = []
        por = fl.get("porous")
        built = self.jump.get("porous") if isinstance(self.jump.get("porous"), dict) else {}
        if isinstance(por, dict):
            x, L, H = num(por.get("x")), num(por.get("length")), num(por.get("height"))
            phi = num(por.get("porosity"))
            if all(math.isfinite(v) for v in (x, L, H)):
                empty = math.isfinite(phi) and phi >= 1.0
                if empty:
                    label = "array region (porosity 1: empty)"
                else:
                    label = f"porous array, porosity {fmt(phi, 3)}"
                    g = num(built.get("porosity_geometric"))
                    if math.isfinite(g):
                        label += f" (built {g:.3f})"
                out.append({"kind": "porous", "x": x, "length": L, "height": H, "label": label, "empty": empty})
        obs = fl.get("obstacle")
        if isinstance(obs, dict):
            x, L, H = num(obs.get("x")), num(obs.get("thickness")), num(obs.get("height"))
            if all(math.isfinite(v) for v in (x, L, H)):
                out.append({"kind": "obstacle", "x": x, "length": L, "height": H, "label": "solid block",
                            "empty": False})
        return out

    def array_extent(self):
        """(x, length) of the first feature on the bed, or None."""
        for f in self.features:
            return f["x"], f["length"]
        return None


def _save(fig, path, written):
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    written.append(path)
    return path


def _draw_features(ax, run, zmin=0.0, legend=True):
    for f in run.features:
        style = dict(fill=not f["empty"], facecolor="0.75", edgecolor="0.25", hatch=None if f["empty"] else "///",
                     linestyle="--" if f["empty"] else "-", linewidth=1.0, zorder=1, alpha=0.6)
        ax.add_patch(Rectangle((f["x"], zmin), f["length"], f["height"], label=f["label"] if legend else None,
                               **style))


def fig_depth_profile(run, out, written):
    p = run.profile
    x, d = p["x"], p["depth_mean"]
    sd = p.get("depth_std")
    ok = np.isfinite(x) & np.isfinite(d)
    fig, ax = plt.subplots(figsize=(10, 4.4))
    if sd is not None:
        okb = ok & np.isfinite(sd)
        ax.fill_between(x[okb], (d - sd)[okb], (d + sd)[okb], color="C0", alpha=0.25, lw=0,
                        label="\u00b1 1 std of the laminar part over the window")
    ax.plot(x[ok], d[ok], color="C0", lw=1.5, label="depth (time-averaged)")
    ax.axhline(0.0, color="k", lw=0.8)
    _draw_features(ax, run)
    y1, y2 = run.j("y1"), run.j("y2")
    s1, s2 = section(run.jump.get("y1_section")), section(run.jump.get("y2_section"))
    if s1:
        ax.axvspan(*s1, color="C2", alpha=0.15, lw=0, label=f"y1 section [{s1[0]:.3g}, {s1[1]:.3g}] m")
        if math.isfinite(y1):
            ax.hlines(y1, *s1, color="C2", lw=2.0, label=f"y1 = {y1:.4g} m")
    if s2:
        ax.axvspan(*s2, color="C1", alpha=0.15, lw=0, label=f"y2 section [{s2[0]:.3g}, {s2[1]:.3g}] m")
        if math.isfinite(y2):
            ax.hlines(y2, *s2, color="C1", lw=2.0, label=f"y2 = {y2:.4g} m")
    ratio_b = run.j("y2_over_y1_belanger")
    if math.isfinite(y1) and math.isfinite(ratio_b):
        xb = s2 if s2 else (run.j("x_toe") if math.isfinite(run.j("x_toe")) else float(np.nanmin(x)),
                            float(np.nanmax(x)))
        ax.hlines(y1 * ratio_b, *xb, color="k", lw=1.2, linestyles="--",
                  label=f"Belanger y2 = y1 \u00b7 {ratio_b:.3g} = {y1 * ratio_b:.4g} m")
    xt, st = run.j("x_toe"), run.j("x_toe_spread")
    if math.isfinite(xt):
        if math.isfinite(st) and st > 0:
            ax.axvspan(xt - st, xt + st, color="C3", alpha=0.10, lw=0)
        ax.axvline(xt, color="C3", lw=1.2,
                   label=f"toe x = {xt:.3g} m" + (f" \u00b1 {st:.2g}" if math.isfinite(st) else ""))
    lines = []
    if math.isfinite(run.j("F1")):
        lines.append(f"F1 = {run.j('F1'):.3g}")
    if math.isfinite(run.j("y2_over_y1")):
        t = f"y2/y1 = {run.j('y2_over_y1'):.3g}"
        if math.isfinite(ratio_b):
            t += f" (Belanger {ratio_b:.3g})"
        lines.append(t)
    if math.isfinite(run.j("EL_over_E1")):
        t = f"E_L/E1 = {run.j('EL_over_E1'):.3g}"
        if math.isfinite(run.j("EL_over_E1_belanger")):
            t += f" (Belanger {run.j('EL_over_E1_belanger'):.3g})"
        lines.append(t)
    if not lines and run.jump.get("message"):
        lines.append(str(run.jump.get("message")))
    if lines:
        ax.text(0.01, 0.97, "\n".join(lines), transform=ax.transAxes, va="top", ha="left", fontsize=8,
                bbox=dict(boxstyle="round", facecolor="white", alpha=0.85, lw=0.5))
    upper = d + np.where(np.isfinite(sd), sd, 0.0) if sd is not None else d
    top = float(np.max(upper[ok])) if ok.any() else 1.0
    tops = [f["height"] for f in run.features] + [top if math.isfinite(top) and top > 0 else 1.0]
    tops += [v for v in (y2, y1 * ratio_b) if math.isfinite(v)]
    hmax = max(tops)
    ax.set_ylim(min(0.0, float(np.nanmin(d[ok])) if ok.any() else 0.0) - 0.02 * hmax, 1.15 * hmax)
    if ok.any():
        ax.set_xlim(float(np.nanmin(x[ok])), float(np.nanmax(x[ok])))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("depth above the bed (m)")
    ax.set_title(f"{run.name}: time-averaged depth profile")
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)
    ax.grid(alpha=0.3)
    return _save(fig, out / "depth_profile.png", written)


def fig_snapshot(run, out, written):
    if run.frame is None:
        return None
    t, vtp = run.frame
    f = read_vtp(vtp)
    pts = f["points"]
    pdat = f["point_data"]
    kind = pdat.get("kind")
    kind = np.zeros(len(pts), dtype=int) if kind is None or len(kind) != len(pts) else np.asarray(kind).ravel()
    vel = pdat.get("velocity")
    if vel is not None and len(vel) == len(pts):
        vel = np.asarray(vel, dtype=float).reshape(len(pts), -1)
        speed = np.sqrt(np.sum(vel * vel, axis=1))
    else:
        speed = np.full(len(pts), np.nan)
    x, z = pts[:, 0], pts[:, 1]
    fl, wl = kind == 0, kind != 0
    if len(pts) == 0:
        return None
    xlo, xhi = float(np.min(x)), float(np.max(x))
    zlo = float(np.min(z))
    zf = float(np.max(z[fl])) if fl.any() else float(np.max(z))
    zhi = min(float(np.max(z)), zf + 0.3 * max(zf - zlo, 1e-9)) if fl.any() else float(np.max(z))
    xr, zr = max(xhi - xlo, 1e-9), max(zhi - zlo, 1e-9)
    width = 12.0
    height = min(max(width * 0.82 * zr / xr + 1.3, 2.4), 9.0)
    fig, ax = plt.subplots(figsize=(width, height))
    dx = run.dx if math.isfinite(run.dx) else math.sqrt(xr * zr / max(len(pts), 1))
    ppm = width * 0.82 * 72.0 / xr  # points per metre along x
    s = float(np.clip((ppm * dx) ** 2 * 0.9, 0.05, 30.0))
    sel = (z <= zhi + dx)
    if wl.any():
        ax.scatter(x[wl & sel], z[wl & sel], s=s, c="0.55", marker="s", linewidths=0, rasterized=True,
                   label="wall particles")
    if fl.any():
        good = np.isfinite(speed[fl])
        vmax = float(np.nanpercentile(speed[fl], 99.5)) if good.any() else 1.0
        sc = ax.scatter(x[fl], z[fl], s=s, c=speed[fl], cmap="viridis", vmin=0.0, vmax=max(vmax, 1e-9),
                        linewidths=0, rasterized=True)
    ax.set_aspect("equal")
    ax.set_xlim(xlo - dx, xhi + dx)
    ax.set_ylim(zlo - dx, zhi + dx)
    if fl.any():
        cax = make_axes_locatable(ax).append_axes("right", size="1.2%", pad=0.08)
        cb = fig.colorbar(sc, cax=cax)
        cb.set_label("|v| (m/s)")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    tt = f"t = {t:.4g} s, " if math.isfinite(t) else ""
    ax.set_title(f"{run.name}: particles at {tt}{int(fl.sum())} fluid (coloured by speed), "
                 f"{int(wl.sum())} wall (grey)", fontsize=10)
    return _save(fig, out / "snapshot.png", written)


def fig_bed_shear(run, out, written):
    if run.shear is None:
        return None
    x, tau = run.shear["x"], run.shear["tau"]
    sd = run.shear.get("tau_std")
    ok = np.isfinite(x) & np.isfinite(tau)
    fig, ax = plt.subplots(figsize=(10, 4))
    for f in run.features:
        ax.axvspan(f["x"], f["x"] + f["length"], color="0.8", alpha=0.5 if not f["empty"] else 0.25,
                   lw=0, label=f["label"])
    if sd is not None:
        okb = ok & np.isfinite(sd)
        ax.fill_between(x[okb], (tau - sd)[okb], (tau + sd)[okb], color="C0", alpha=0.2, lw=0,
                        label="\u00b1 1 std of the laminar part over the window")
    ax.plot(x[ok], tau[ok], color="C0", lw=1.3, label="\u03c4_b/\u03c1 (laminar + SPS, time-averaged)")
    ax.axhline(0.0, color="k", lw=0.7)
    xt = run.j("x_toe")
    if math.isfinite(xt):
        ax.axvline(xt, color="C3", lw=1.0, label=f"toe x = {xt:.3g} m")
    if ok.any() and not np.any(tau[ok] != 0.0):
        ax.text(0.5, 0.25, "\u03c4_b is zero everywhere: no modelled stress on the bed in this case\n"
                "(physics.laminar_viscosity > 0 or physics.turbulence = \"sps\"; bed_shear.csv's tau_av_mean\n"
                "holds what the artificial viscosity transmits, numerical)", transform=ax.transAxes,
                ha="center", va="center", fontsize=9, color="0.3")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("bed shear stress \u03c4_b/\u03c1 (m\u00b2/s\u00b2)")
    ax.set_title(f"{run.name}: bed shear stress along the flume")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    return _save(fig, out / "bed_shear.png", written)


def velocity_stations(vel):
    """[(x, z, u, u_std)] per station, NaN rows dropped, in file order."""
    out = []
    xs = vel["x"]
    seen = []
    for v in xs:
        if math.isfinite(v) and not any(abs(v - s) < 1e-9 for s in seen):
            seen.append(float(v))
    usd = vel.get("u_std")
    for s in seen:
        m = (np.abs(xs - s) < 1e-9) & np.isfinite(vel["z"]) & np.isfinite(vel["u_mean"])
        sd = usd[m] if usd is not None else np.full(int(m.sum()), np.nan)
        out.append((s, vel["z"][m], vel["u_mean"][m], sd))
    return out


def fig_velocity_profiles(run, out, written):
    if run.velocity is None:
        return None
    st = velocity_stations(run.velocity)
    if not st:
        return None
    n = len(st)
    fig, axes = plt.subplots(1, n, figsize=(min(3.2 * n + 1, 16), 4.2), sharey=True, squeeze=False)
    try:
        p = run.profile
        eta = p.get("eta_mean")
    except InputError:  # the profiles are drawn without the surface line
        p, eta = None, None
    for ax, (xs, z, u, sd) in zip(axes[0], st):
        if np.isfinite(sd).any():
            okb = np.isfinite(sd)
            ax.fill_betweenx(z[okb], (u - sd)[okb], (u + sd)[okb], color="C0", alpha=0.2, lw=0, label="\u00b1 1 std")
        ax.plot(u, z, "o-", color="C0", ms=2.5, lw=1.2, label="u (time-averaged)")
        ax.axvline(0.0, color="k", lw=0.7)
        if eta is not None:
            okp = np.isfinite(p["x"]) & np.isfinite(eta)
            if okp.sum() >= 2:
                ax.axhline(float(np.interp(xs, p["x"][okp], eta[okp])), color="C1", ls=":", lw=1.2,
                           label="mean surface")
        ax.set_title(f"x = {xs:.3g} m", fontsize=10)
        ax.set_xlabel("u (m/s)")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("z (m)")
    axes[0][0].legend(fontsize=7, loc="best")
    fig.suptitle(f"{run.name}: velocity profiles u(z)", fontsize=11)
    return _save(fig, out / "velocity_profiles.png", written)


RUN_FIGURES = ["depth_profile.png", "snapshot.png", "bed_shear.png", "velocity_profiles.png"]


def run_figures(run, out):
    """Every per-run figure the folder has data for: (paths written, [InputError messages]). A figure
    whose input is bad is left out; the others are still made."""
    _mpl()
    written, errors = [], []
    out = Path(out)
    for f in (fig_depth_profile, fig_snapshot, fig_bed_shear, fig_velocity_profiles):
        try:
            f(run, out, written)
        except InputError as e:
            plt.close("all")
            errors.append(str(e))
    return written, errors


# ------------------------------------------------------------------------------------------------
# Study

TEXT_COLUMNS = {"case", "status", "steady", "warnings"}
SKIP_STATUS = {"pending", "running", "failed"}


class Case:
    def __init__(self, row, study_dir):
        self.row = row
        self.id = row.get("case", "").strip()
        self.status = (row.get("status") or "").strip()
        self.steady = (row.get("steady") or "").strip()
        w = row.get("warnings") or ""
        self.warnings = [s.strip() for s in w.split(";") if s.strip()]
        self.phi = self.n("porosity_asked")
        if not math.isfinite(self.phi):
            self.phi = self.n("flume.porous.porosity")
        self.F1_asked = self.n("F1_asked")
        if not math.isfinite(self.F1_asked):
            self.F1_asked = self.n("flume.inlet.froude")
        self.folder = Path(study_dir) / "cases" / self.id
        self.run = None
        self.problem = None  # why the run folder could not be read
        self.figures = []

    def n(self, col):
        return num(self.row.get(col))

    @property
    def plotted(self):
        return self.status.lower() not in SKIP_STATUS

    @property
    def fkey(self):
        """The F1 a case is grouped by: the asked one, else the measured one to 0.1."""
        if math.isfinite(self.F1_asked):
            return round(self.F1_asked, 3)
        f = self.n("F1")
        return round(f, 1) if math.isfinite(f) else None

    @property
    def pkey(self):
        return round(self.phi, 3) if math.isfinite(self.phi) else None

    def array_extent(self):
        x, L = self.n("array_x"), self.n("array_length")
        if math.isfinite(x) and math.isfinite(L):
            return x, L
        return self.run.array_extent() if self.run is not None else None


class Study:
    def __init__(self, folder):
        self.dir = Path(folder)
        path = self.dir / "study.csv"
        if not path.is_file():
            raise InputError(f"{path}: no such file (the study table `froude study` writes)")
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        if not rows:
            raise InputError(f"{path}: empty file, no header line")
        self.columns = [h.strip() for h in rows[0]]
        if "case" not in self.columns:
            raise InputError(f"{path}: no column 'case' (columns: {', '.join(self.columns)})")
        self.rows = []
        for r in rows[1:]:
            if not r or all(not c.strip() for c in r):
                continue
            self.rows.append({h: (r[i] if i < len(r) else "") for i, h in enumerate(self.columns)})
        self.units, self.meanings = {}, {}
        cpath = self.dir / "study_columns.csv"
        if cpath.is_file():
            with open(cpath, newline="") as f:
                for r in csv.DictReader(f):
                    name = (r.get("name") or "").strip()
                    if name:
                        self.units[name] = (r.get("unit") or "").strip()
                        self.meanings[name] = (r.get("meaning") or "").strip()
        self.meta = read_json(self.dir / "study.json")
        if not self.units and isinstance(self.meta.get("units"), dict):
            self.units = {str(k): str(v) for k, v in self.meta["units"].items()}
        self.name = str(self.meta.get("study") or self.dir.name)
        self.cases = [Case(r, self.dir) for r in self.rows]

    def load_runs(self):
        for c in self.cases:
            if not c.id or "/" in c.id or "\\" in c.id or c.id in (".", ".."):
                c.problem = f"case id {c.id!r} is not a folder name"
                continue
            if not c.folder.is_dir():
                if c.plotted:  # a pending or failed case may well have none
                    c.problem = f"no run folder {c.folder}"
                continue
            try:
                c.run = Run(c.folder)
            except InputError as e:
                c.problem = str(e)

    def plotted(self):
        return [c for c in self.cases if c.plotted]


def _porosity_styles(phis):
    """Colour and marker per porosity key, from the open channel (1) down to the solid block (0)."""
    markers = ["o", "s", "^", "D", "v", "P", "X", "*", "<", ">"]
    keys = sorted({p for p in phis if p is not None}, reverse=True)
    out = {}
    for i, p in enumerate(keys):
        out[p] = dict(color=f"C{i % 10}", marker=markers[i % len(markers)])
    out[None] = dict(color="0.4", marker="x")
    return out


def belanger_ratio(F):
    return (np.sqrt(1.0 + 8.0 * F * F) - 1.0) / 2.0


def belanger_loss(F):
    Y = belanger_ratio(F)
    return (Y - 1.0) ** 3 / (4.0 * Y * (1.0 + F * F / 2.0))


def _placeholder(path, title, reason, written):
    fig, ax = plt.subplots(figsize=(8, 3))
    ax.axis("off")
    ax.set_title(title)
    ax.text(0.5, 0.5, f"no data: {reason}", ha="center", va="center", fontsize=11, transform=ax.transAxes)
    return _save(fig, path, written)


def _scatter_by_porosity(ax, cases, ycol, ecol, styles):
    groups = {}
    for c in cases:
        F, y = c.n("F1"), c.n(ycol)
        if math.isfinite(F) and math.isfinite(y):
            groups.setdefault(c.pkey, []).append(c)
    drew_unsteady = False
    for p in sorted(groups, key=lambda k: -1 if k is None else k, reverse=True):
        cs = sorted(groups[p], key=lambda c: c.n("F1"))
        F = np.array([c.n("F1") for c in cs])
        y = np.array([c.n(ycol) for c in cs])
        e = np.array([c.n(ecol) for c in cs]) if ecol else np.full(len(cs), np.nan)
        st = styles.get(p, styles[None])
        lab = porosity_label(p if p is not None else NAN)
        ax.plot(F, y, "-", color=st["color"], lw=1.2, alpha=0.8)
        ee = np.where(np.isfinite(e), e, 0.0)
        ax.errorbar(F, y, yerr=ee, fmt="none", ecolor=st["color"], elinewidth=1.0, capsize=3)
        steady = np.array([c.steady.lower() != "no" for c in cs])
        if steady.any():
            ax.plot(F[steady], y[steady], st["marker"], color=st["color"], ms=6, ls="none", label=lab)
        if (~steady).any():
            ax.plot(F[~steady], y[~steady], st["marker"], mfc="none", mec=st["color"], ms=6, ls="none",
                    label=lab if not steady.any() else None)
            drew_unsteady = True
    return groups, drew_unsteady


def fig7(study, out, written):
    path = out / "fig7_depth_ratio.png"
    cs = [c for c in study.plotted() if math.isfinite(c.n("y2_over_y1")) and math.isfinite(c.n("F1"))]
    title = f"{study.name}: sequent-depth ratio y2/y1 against F1 (seed Fig. 7)"
    if not cs:
        return _placeholder(path, title, "no case with y2/y1 and F1", written)
    styles = _porosity_styles(c.pkey for c in study.cases)
    fig, ax = plt.subplots(figsize=(7.5, 5))
    _, unsteady = _scatter_by_porosity(ax, cs, "y2_over_y1", "y2_over_y1_spread", styles)
    F = np.array([c.n("F1") for c in cs])
    Fg = np.linspace(max(1.0, F.min() - 0.3), F.max() + 0.3, 200)
    ax.plot(Fg, belanger_ratio(Fg), "k--", lw=1.2, label="Belanger (\u221a(1+8F\u00b2)\u22121)/2")
    if unsteady:
        ax.plot([], [], "o", mfc="none", mec="0.3", ls="none", label="open marker: not steady")
    ax.set_xlabel("F1 (measured, -)")
    ax.set_ylabel("y2/y1 (-)")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return _save(fig, path, written)


def fig8(study, out, written):
    path = out / "fig8_energy_loss.png"
    cs = [c for c in study.plotted() if math.isfinite(c.n("EL_over_E1")) and math.isfinite(c.n("F1"))]
    title = f"{study.name}: relative energy loss E_L/E1 against F1 (seed Fig. 8)"
    if not cs:
        return _placeholder(path, title, "no case with E_L/E1 and F1", written)
    scale = 0.01 if study.units.get("EL_over_E1", "") == "%" else 1.0
    styles = _porosity_styles(c.pkey for c in study.cases)
    fig, ax = plt.subplots(figsize=(7.5, 5))
    _, unsteady = _scatter_by_porosity(ax, cs, "EL_over_E1", "EL_over_E1_spread", styles)
    F = np.array([c.n("F1") for c in cs])
    Fg = np.linspace(max(1.0, F.min() - 0.3), F.max() + 0.3, 200)
    ax.plot(Fg, belanger_loss(Fg) / scale, "k--", lw=1.2, label="free jump (Belanger): (Y\u22121)\u00b3/(4Y(1+F\u00b2/2))")
    tf = np.array([r[0] for r in SEED_TABLE1])
    ax.plot(tf, np.array([r[1] for r in SEED_TABLE1]) / 100.0 / scale, "x", color="0.35", ms=6,
            label="seed Table 1: block, experiment [5]")
    ax.plot(tf, np.array([r[2] for r in SEED_TABLE1]) / 100.0 / scale, "+", color="0.35", ms=8,
            label="seed Table 1: block, SPH (SPS)")
    if unsteady:
        ax.plot([], [], "o", mfc="none", mec="0.3", ls="none", label="open marker: not steady")
    ax.set_xlabel("F1 (measured, -)")
    ax.set_ylabel("E_L/E1 (%)" if scale != 1.0 else "E_L/E1 (-)")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    return _save(fig, path, written)


def choose_f1(cases, want=None):
    """The F1 key present for the most porosities (among `want` porosities if given); ties: the largest F1."""
    by = {}
    for c in cases:
        if c.fkey is None:
            continue
        if want is not None and not any(c.pkey is not None and abs(c.pkey - w) < 1e-3 for w in want):
            continue
        by.setdefault(c.fkey, set()).add(c.pkey)
    if not by:
        return None
    return max(by, key=lambda f: (len(by[f]), f))


def _shear_region(c, common, where):
    """Mask of the upstream (x < array_x) or downstream (x > array end) part of a case's bed_shear."""
    ext = c.array_extent() or common
    x = c.run.shear["x"]
    tau = c.run.shear["tau"]
    ok = np.isfinite(x) & np.isfinite(tau)
    if ext is None:
        return None
    if where == "up":
        return ok & (x < ext[0])
    return ok & (x > ext[0] + ext[1])


def _common_extent(cases):
    exts = [c.array_extent() for c in cases if c.array_extent() is not None]
    if not exts:
        return None
    return float(np.median([e[0] for e in exts])), float(np.median([e[1] for e in exts]))


def fig_shear_side(study, out, written, where):
    name = "fig9_bed_shear_upstream.png" if where == "up" else "fig10_bed_shear_downstream.png"
    side = "upstream of the array (x < array_x)" if where == "up" else "downstream of the array (x > array_x + length)"
    seed = "Fig. 9" if where == "up" else "Fig. 10"
    path = out / name
    cs = [c for c in study.plotted() if c.run is not None and c.run.shear is not None]
    f1 = choose_f1(cs)
    title = f"{study.name}: bed shear stress {side} (seed {seed})"
    if f1 is None:
        return _placeholder(path, title, "no case with bed_shear.csv and an F1", written), None
    group = [c for c in cs if c.fkey == f1]
    common = _common_extent(group) or _common_extent(cs)
    styles = _porosity_styles(c.pkey for c in study.cases)
    fig, ax = plt.subplots(figsize=(8.5, 5))
    drew = 0
    for c in sorted(group, key=lambda c: -1 if c.pkey is None else c.pkey, reverse=True):
        m = _shear_region(c, common, where)
        if m is None or not m.any():
            continue
        x, tau = c.run.shear["x"][m], c.run.shear["tau"][m]
        st = styles.get(c.pkey, styles[None])
        lab = f"{porosity_label(c.phi)} ({c.id})"
        ax.plot(x, tau, st["marker"], color=st["color"], ms=3, ls="none", label=lab)
        if len(x) >= 3:
            co = np.polyfit(x, tau, 2)
            xg = np.linspace(x.min(), x.max(), 100)
            ax.plot(xg, np.polyval(co, xg), "--", color=st["color"], lw=1.3)
        drew += 1
    if not drew:
        plt.close(fig)
        return _placeholder(path, title, "no bed-shear points in that region (array position unknown?)", written), f1
    ax.plot([], [], "k--", lw=1.3, label="2nd-order least-squares fit")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("bed shear stress \u03c4_b/\u03c1 (m\u00b2/s\u00b2)")
    ax.set_title(f"{study.name}: \u03c4_b {side}\nat F1 = {f1:g} (asked; the F1 run for the most porosities; "
                 f"seed {seed})", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    return _save(fig, path, written), f1


def fig11(study, out, written):
    path = out / "fig11_velocity_profiles.png"
    want = [1.0, 0.0, 0.85]
    cs = [c for c in study.plotted() if c.run is not None and c.run.velocity is not None]
    sel = [c for c in cs if c.pkey is not None and any(abs(c.pkey - w) < 1e-3 for w in want)]
    f1 = choose_f1(sel)
    title = f"{study.name}: velocity profiles (seed Fig. 11)"
    if f1 is None:
        return _placeholder(path, title, "no case of porosity 1, 0 or 0.85 with velocity_profiles.csv", written)
    group = [c for c in sel if c.fkey == f1]
    # one case per wanted porosity, in the seed's order (a) no obstacle (b) solid block (c) 0.85
    picked = []
    for w in want:
        for c in group:
            if abs(c.pkey - w) < 1e-3:
                picked.append(c)
                break
    stations = []
    for c in picked:
        for s, *_ in velocity_stations(c.run.velocity):
            if not any(abs(s - t) < 1e-9 for t in stations):
                stations.append(s)
    stations.sort()
    if not stations:
        return _placeholder(path, title, "velocity_profiles.csv has no stations", written)
    styles = _porosity_styles(c.pkey for c in study.cases)
    n = len(stations)
    fig, axes = plt.subplots(1, n, figsize=(min(3.2 * n + 1, 18), 4.5), sharey=True, squeeze=False)
    for ax, s in zip(axes[0], stations):
        for c in picked:
            for xs, z, u, _sd in velocity_stations(c.run.velocity):
                if abs(xs - s) < 1e-9:
                    st = styles.get(c.pkey, styles[None])
                    ax.plot(u, z, "-", marker=st["marker"], ms=2.5, color=st["color"], lw=1.2,
                            label=porosity_label(c.phi))
        ax.axvline(0.0, color="k", lw=0.6)
        ax.set_title(f"x = {s:.3g} m", fontsize=10)
        ax.set_xlabel("u (m/s)")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("z (m)")
    axes[0][0].legend(fontsize=7)
    fig.suptitle(f"{study.name}: u(z) at F1 = {f1:g} (asked) (seed Fig. 11)", fontsize=11)
    return _save(fig, path, written)


def _tau_stat(c, common, where, stat):
    """study.csv's tau_{up,down}_{max,mean}, else the same from the case's bed_shear.csv as `froude study`
    computes it: upstream from the y1 section's start to the array, downstream from the array's end to
    the y2 section's end; max of |tau_b|, signed mean; none where the bed shear is zero everywhere."""
    v = c.n(f"tau_{where}_{stat}")
    if math.isfinite(v) or c.run is None or c.run.shear is None:
        return v
    m = _shear_region(c, common, where)
    if m is None:
        return NAN
    x, tau = c.run.shear["x"], c.run.shear["tau"]
    if not np.any(tau[np.isfinite(tau)] != 0.0):
        return NAN
    if where == "up":
        s1 = section(c.run.jump.get("y1_section"))
        if s1:
            m = m & (x >= s1[0])
    else:
        s2 = section(c.run.jump.get("y2_section"))
        if s2:
            m = m & (x <= s2[1])
    if not m.any():
        return NAN
    return float(np.max(np.abs(tau[m])) if stat == "max" else np.mean(tau[m]))


def fig12(study, out, written):
    path = out / "fig12_bed_shear_porosity.png"
    title = f"{study.name}: bed shear against porosity (seed Fig. 12)"
    cs = [c for c in study.plotted() if c.pkey is not None and c.fkey is not None]
    common = _common_extent([c for c in cs if c.run is not None])
    data = {}
    for c in cs:
        vals = {(w, s): _tau_stat(c, common, w, s) for w in ("up", "down") for s in ("mean", "max")}
        if any(math.isfinite(v) for v in vals.values()):
            data.setdefault(c.fkey, []).append((c.phi, vals))
    if not data:
        return _placeholder(path, title, "no case with tau_up/tau_down values or bed_shear.csv", written)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=False)
    for i, f1 in enumerate(sorted(data)):
        pts = sorted(data[f1], key=lambda t: t[0])
        phi = np.array([p for p, _ in pts])
        for ax, w in zip(axes, ("up", "down")):
            for s, ls, mfc in (("mean", "-", None), ("max", "--", "none")):
                y = np.array([v[(w, s)] for _, v in pts])
                ok = np.isfinite(y)
                if ok.any():
                    ax.plot(phi[ok], y[ok], ls, marker="o", mfc=mfc, color=f"C{i % 10}", lw=1.2,
                            label=f"F1 = {f1:g}, " + ("mean \u03c4_b" if s == "mean" else "max |\u03c4_b|"))
    for ax, w in zip(axes, ("upstream of the array", "downstream of the array")):
        ax.set_xlabel("porosity \u03c6 (-)   (1 = no obstacle, 0 = solid block)")
        ax.set_ylabel("\u03c4_b/\u03c1 (m\u00b2/s\u00b2)")
        ax.set_title(w, fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(title, fontsize=11)
    return _save(fig, path, written)


STUDY_FIGURES = [
    ("fig7_depth_ratio.png", "Sequent-depth ratio y2/y1 against the measured F1, one series per porosity "
     "(error bars: the spread over the averaging window), with Belanger's ratio (seed Fig. 7)."),
    ("fig8_energy_loss.png", "Relative energy loss E_L/E1 against F1 per porosity, with the free jump's "
     "loss from Belanger's ratio and the seed's Table 1 block values (seed Fig. 8)."),
    ("fig9_bed_shear_upstream.png", "Bed shear stress upstream of the array at one F1 (the F1 run for the "
     "most porosities), with second-order least-squares fits dashed (seed Fig. 9)."),
    ("fig10_bed_shear_downstream.png", "Bed shear stress downstream of the array at the same F1, with "
     "second-order fits (seed Fig. 10)."),
    ("fig11_velocity_profiles.png", "Velocity profiles u(z) at the stations for no obstacle, the solid "
     "block and porosity 0.85 (those run) at one F1 (seed Fig. 11)."),
    ("fig12_bed_shear_porosity.png", "Mean (solid) and largest |\u03c4_b| (dashed) bed shear stress upstream "
     "(y1 section to the array) and downstream (the array's end to the y2 section) against porosity, per F1 "
     "(study.csv's tau_up/tau_down columns; seed Fig. 12)."),
]


def study_figures(study, out):
    _mpl()
    written = []
    out = Path(out)
    fig7(study, out, written)
    fig8(study, out, written)
    fig_shear_side(study, out, written, "up")
    fig_shear_side(study, out, written, "down")
    fig11(study, out, written)
    fig12(study, out, written)
    return written


# ------------------------------------------------------------------------------------------------
# The seed's stated results

# Seed, Table 1 "Validation for the submerged obstacle case" (Sec. 4.2: Habibzadeh et al.'s block,
# 0.79 m thick, 1.58 m high, 13.88 m from the gate): F1, E_L/E1 (%) experiment [5], SPH with SPS
# turbulence, SPH with artificial viscosity.
SEED_TABLE1 = [
    (4.0, 42.66, 38.87, 31.21),
    (4.5, 48.01, 42.65, 37.20),
    (5.0, 53.49, 46.97, 42.43),
    (6.0, 60.55, 54.53, 50.28),
    (7.0, 65.98, 62.00, 56.64),
]
TOL_PP = 5.0  # percentage points


def _group_mean(cases, col, phi, fpred):
    """{F1 key: (mean of col, [cases])} for porosity phi and F1 keys passing fpred."""
    out = {}
    for c in cases:
        if c.pkey is None or c.fkey is None or abs(c.pkey - phi) > 1e-3 or not fpred(c.fkey):
            continue
        v = c.n(col)
        if math.isfinite(v):
            out.setdefault(c.fkey, []).append((v, c))
    return {f: (float(np.mean([v for v, _ in l])), [c for _, c in l]) for f, l in out.items()}


def _relative_claim(cases, col, fpred, frange):
    """Percentage difference of porosity 0.68 from porosity 1 at each F1 in range, and their mean."""
    a = _group_mean(cases, col, 0.68, fpred)
    r = _group_mean(cases, col, 1.0, fpred)
    pairs = []
    for f in sorted(set(a) & set(r)):
        if r[f][0] != 0:
            pairs.append((f, a[f][0], r[f][0], 100.0 * (a[f][0] - r[f][0]) / r[f][0]))
    if not pairs:
        return None, f"needs porosity 0.68 and no-obstacle (porosity 1) cases at the same F1 {frange}"
    mean = float(np.mean([p[3] for p in pairs]))
    det = "; ".join(f"F1 = {f:g}: porosity 0.68 {va:.4g}, no obstacle {vr:.4g} ({pct(d)})" for f, va, vr, d in pairs)
    return mean, det


def seed_claims(study):
    """The seed's stated results with froude's numbers: [{id, source, claim, seed, froude, verdict, note}]."""
    cs = [c for c in study.plotted()]
    el_pct = 1.0 if study.units.get("EL_over_E1", "") == "%" else 100.0
    claims = []

    def add(cid, source, claim, seed, froude, verdict, note=""):
        claims.append(dict(id=cid, source=source, claim=claim, seed=seed, froude=froude, verdict=verdict,
                           note=note))

    ref_note = ("The seed does not name the reference of its reduction; taken as the case without an "
                "obstacle, as for its energy claim. F1 of a pair: the asked F1 (F1_asked).")
    for cid, fpred, frange, seedv, qtxt in (
            ("claim-y2y1-lowF", lambda f: f <= 1.5 + 1e-9, "F1 \u2264 1.5", -30.5,
             "\u201cfor F_r \u2264 1.5, the reduction in the conjugate depth ratio is of approximately 30.5%\u201d"),
            ("claim-y2y1-highF", lambda f: f >= 5.0 - 1e-9, "F1 \u2265 5.0", -22.1,
             "\u201cwhereas it is approximately 22.1% for F_r \u2265 5.0\u201d")):
        mean, det = _relative_claim(cs, "y2_over_y1", fpred, frange)
        if mean is None:
            add(cid, "Sec. 4.3.1", f"y2/y1 at porosity 0.68 below the no-obstacle case, {frange}: {qtxt}",
                pct(seedv), "\u2013", "not run in this study", det)
        else:
            ok = abs(mean - seedv) <= TOL_PP
            add(cid, "Sec. 4.3.1", f"y2/y1 at porosity 0.68 below the no-obstacle case, {frange}: {qtxt}",
                pct(seedv), f"{pct(mean)} ({det})",
                f"{'agrees' if ok else 'does not agree'} (within {TOL_PP:g} percentage points: "
                f"{abs(mean - seedv):.1f} pp apart)", ref_note)

    mean, det = _relative_claim(cs, "EL_over_E1", lambda f: f < 5.0 - 1e-9, "F1 < 5.0")
    q = ("\u201cThe difference between the energy dissipation for jumps on the porosity of 0.68 and the case "
         "without an obstacle is approximately 27.3% at Fr < 5.0\u201d")
    if mean is None:
        add("claim-el-27", "Sec. 4.3.2", f"E_L/E1 at porosity 0.68 above the no-obstacle case, F1 < 5.0: {q}",
            pct(27.3), "\u2013", "not run in this study", det)
    else:
        ok = abs(mean - 27.3) <= TOL_PP
        add("claim-el-27", "Sec. 4.3.2", f"E_L/E1 at porosity 0.68 above the no-obstacle case, F1 < 5.0: {q}",
            pct(27.3), f"{pct(mean)} ({det})",
            f"{'agrees' if ok else 'does not agree'} (within {TOL_PP:g} percentage points: "
            f"{abs(mean - 27.3):.1f} pp apart)",
            "Taken as the relative difference (E_L/E1 at 0.68 \u2212 no obstacle) / no obstacle.")
    mean, det = _relative_claim(cs, "EL_over_E1", lambda f: f > 1.5 + 1e-9, "F1 > 1.5")
    q = ("\u201cwhen the Fr > 1.5, the difference of energy dissipation of the model between the case without "
         "an obstacle and with the porosity of 0.68 is < 24.3%\u201d")
    if mean is None:
        add("claim-el-24", "Sec. 4.3.2", f"E_L/E1 difference, porosity 0.68 vs no obstacle, F1 > 1.5: {q}",
            "< 24.3 %", "\u2013", "not run in this study", det)
    else:
        ok = abs(mean) < 24.3
        add("claim-el-24", "Sec. 4.3.2", f"E_L/E1 difference, porosity 0.68 vs no obstacle, F1 > 1.5: {q}",
            "< 24.3 %", f"{pct(mean)} ({det})",
            f"{'agrees' if ok else 'does not agree'} (a bound: |difference| below 24.3 %)",
            "The seed's two F1 ranges (< 5.0 and > 1.5) overlap; each is checked as written.")

    # per F1, every porosity run: which porosity leads
    common = _common_extent([c for c in cs if c.run is not None])

    def value(c, col):
        if col.startswith("tau_"):   # from bed_shear.csv where study.csv has none
            _, where, stat = col.split("_")
            return _tau_stat(c, common, where, stat)
        return c.n(col)

    def by_f1(col):
        by = {}
        for c in cs:
            v = value(c, col)
            if c.fkey is not None and c.pkey is not None and math.isfinite(v):
                by.setdefault(c.fkey, {}).setdefault(c.pkey, []).append(v)
        return {f: {p: float(np.mean(v)) for p, v in d.items()} for f, d in by.items()}

    def ranking(d, high_first):
        order = sorted(d, key=lambda p: d[p], reverse=high_first)
        return (" > " if high_first else " < ").join(f"{porosity_label(p)} {d[p]:.4g}" for p in order)

    for cid, col, target, among, high, source, claim in (
            ("claim-el-max", "EL_over_E1", 0.68, None, True, "Abstract; Sec. 5",
             "porosity 0.68 dissipates the most energy: \u201cThe porosity of 0.68 is found to dissipate more "
             "energy than do other porosities\u201d (Abstract); \u201cAmong the five models, for the porosity of "
             "0.68, the energy dissipation in the hydraulic jump is maximum\u201d (Sec. 5)"),
            ("claim-y2y1-min", "y2_over_y1", 0.68, None, False, "Sec. 5",
             "\u201cthe lowest conjugate depth ratio occurs at the porosity of 0.68\u201d"),
            ("claim-tau-up-solid", "tau_up_mean", 0.0, None, True, "Sec. 4.3.3 (Fig. 9)",
             "upstream of the obstacle: \u201cThe shear stress due to a solid obstacle is larger than that due "
             "to others\u201d (compared: the mean \u03c4_b upstream of the array, tau_up_mean)"),
            ("claim-tau-068", "tau_down_mean", 0.68, (0.78, 0.85), True, "Sec. 4.3.3 (Fig. 12)",
             "\u201cthe shear stress for the porosity of 0.68 is larger than that for the porosities of 0.78 and "
             "0.85\u201d (compared: the mean \u03c4_b downstream of the array, tau_down_mean)")):
        rows, hits = [], 0
        for f, d in sorted(by_f1(col).items()):
            if among is not None:
                d = {p: v for p, v in d.items() if p == target or any(abs(p - a) < 1e-3 for a in among)}
            if target not in d or len(d) < 2:
                continue
            lead = (max if high else min)(d, key=lambda p: d[p])
            hits += lead == target
            rows.append(f"F1 = {f:g}: {ranking(d, high)}")
        who = porosity_label(target)
        others = "another porosity" if among is None else " or ".join(f"porosity {a:g}" for a in among)
        if not rows:
            add(cid, source, claim, who, "\u2013", "not run in this study",
                f"needs {who} and {others} at the same F1")
        else:
            verdict = "agrees" if hits == len(rows) else "does not agree"
            add(cid, source, claim, who,
                f"{who} leads at {hits} of {len(rows)} F1 values: " + "; ".join(rows),
                f"{verdict} ({who} first at every F1 run with it and {others})")

    for cid, col, above, source, claim in (
            ("claim-el-obstacles", "EL_over_E1", True, "Sec. 4.3.2",
             "\u201cfor similar Froude numbers for all models, the energy loss of a jump with an obstacle and "
             "porous media is higher than that without an obstacle or porous media\u201d"),
            ("claim-y2y1-obstacles", "y2_over_y1", False, "Sec. 5",
             "\u201cthe so-called conjugate depth ratio decreases when porous media are applied\u201d")):
        rows, hits, total = [], 0, 0
        for f, d in sorted(by_f1(col).items()):
            if 1.0 not in d or len(d) < 2:
                continue
            others = [p for p in d if p != 1.0]
            ok = [p for p in others if (d[p] > d[1.0]) == above and d[p] != d[1.0]]
            hits += len(ok)
            total += len(others)
            rows.append(f"F1 = {f:g}: " + ", ".join(
                f"{porosity_label(p)} {pct(100.0 * (d[p] - d[1.0]) / d[1.0]) if d[1.0] else '?'}" for p in
                sorted(others, reverse=True)))
        if not rows:
            add(cid, source, claim, "higher" if above else "lower", "\u2013", "not run in this study",
                "needs a no-obstacle case and another porosity at the same F1")
        else:
            add(cid, source, claim, ("higher" if above else "lower") + " than no obstacle",
                f"{hits} of {total} cases {'above' if above else 'below'} the no-obstacle case at their F1 "
                "(difference from it): " + "; ".join(rows),
                f"{'agrees' if hits == total else 'does not agree'} (every obstacle/array case at every F1)")

    # Table 1: the solid block's E_L/E1 (with SPS turbulence, where the study varies the model)
    solid = _group_mean([c for c in cs if _turbulence(c) in ("sps", "")], "EL_over_E1", 0.0, lambda f: True)
    geo = ""
    for c in cs:
        if c.pkey == 0.0:
            L = c.n("array_length")
            h = NAN
            if c.run is not None and c.run.features:
                h = c.run.features[0]["height"]
                if not math.isfinite(L):
                    L = c.run.features[0]["length"]
            geo = f" froude's solid case: {fmt(L, 3)} m long, {fmt(h, 3)} m high."
            break
    for F, exp, sps, av in SEED_TABLE1:
        cid = f"claim-table1-F{F:g}"
        claim = (f"Table 1, solid (submerged) obstacle, F1 = {F:g}: E_L/E1 = {sps:.2f} % (SPH, SPS), "
                 f"{exp:.2f} % (experiment [5]), {av:.2f} % (SPH, artificial viscosity)")
        hit = [f for f in solid if abs(f - F) < 0.05]
        if not hit:
            add(cid, "Table 1 (Sec. 4.2)", claim, f"{sps:.2f} %", "\u2013", "not run in this study",
                f"needs a porosity-0 case at F1 = {F:g}")
            continue
        v, cases = solid[hit[0]]
        vp = v * el_pct
        Fm = np.mean([c.n("F1") for c in cases])
        add(cid, "Table 1 (Sec. 4.2)", claim, f"{sps:.2f} %",
            f"{vp:.1f} % (measured F1 = {fmt(Fm, 3)}; {vp - sps:+.1f} pp from the seed's SPH, "
            f"{vp - exp:+.1f} pp from the experiment)",
            f"{'agrees' if abs(vp - sps) <= TOL_PP else 'does not agree'} (within {TOL_PP:g} percentage points "
            f"of the seed's SPS value)",
            "The seed's block (Sec. 4.2) is 0.79 m thick and 1.58 m high; the porous study's solid case may "
            "differ." + geo)
    return claims


# ------------------------------------------------------------------------------------------------
# report.html

CSS = """
body{font-family:system-ui,-apple-system,Segoe UI,Helvetica,Arial,sans-serif;margin:1.5em auto;max-width:1200px;
color:#222;line-height:1.4;padding:0 1em}
h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}h3{margin-top:1.5em}
table{border-collapse:collapse;font-size:.8em;margin:.5em 0}
th,td{border:1px solid #ccc;padding:.25em .45em;vertical-align:top}
th{background:#f0f0f0;position:sticky;top:0}
td.n{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}
.scroll{overflow-x:auto;max-height:40em;overflow-y:auto}
.completed{color:#16621b}.failed,.unstable{color:#a11}.interrupted,.pending{color:#a60}
.agree{color:#16621b;font-weight:600}.disagree{color:#a11;font-weight:600}.notrun{color:#777}
.note{background:#fff7df;border-left:4px solid #e0b030;padding:.5em 1em}
figure{margin:1em 0}figure img{max-width:100%;border:1px solid #ddd}figcaption{font-size:.85em;color:#444}
.warn{color:#8a4b00}.small{font-size:.85em;color:#555}
"""


def _turbulence(case):
    """The case's physics.turbulence where the study varies it ("sps", "none"), else ""."""
    return (case.row.get("physics.turbulence") or "").strip().strip('"').lower()


def table1_rows(study):
    """The seed's Table 1 with froude's columns beside it: for each of its F1, the solid-block cases
    (porosity 0) that ran, by turbulence model ("sps": the seed's SPS column; "none": its artificial
    viscosity column; a study that does not vary the model: its cases under "sps"). Each froude entry:
    (E_L/E1 of the jump, the basin's loss from the inflow to the tailwater, status text) in percent."""
    rows = []
    for F, exp, sps, av in SEED_TABLE1:
        cols = {}
        for c in study.cases:
            if not c.plotted or c.pkey is None or abs(c.pkey) > 1e-3 or c.fkey is None or abs(c.fkey - F) > 0.05:
                continue
            model = _turbulence(c) or "sps"
            notes = []
            if c.steady.lower() not in ("yes", "true", "1"):
                notes.append("not steady")
            if not math.isfinite(c.n("EL_over_E1")):
                notes.append("no free jump found")
            cols.setdefault(model, []).append((100.0 * c.n("EL_over_E1"), 100.0 * c.n("basin_EL_over_E_in"),
                                               ", ".join(notes) or "steady"))
        rows.append((F, exp, sps, av, cols))
    return rows


def _table1_cell(entries):
    if not entries:
        return "<td>not run</td>"
    parts = []
    for jump, basin, note in entries:
        parts.append(f"jump {fmt(jump, 3)} %, basin {fmt(basin, 3)} % ({html.escape(note)})")
    return "<td>" + "<br>".join(parts) + "</td>"


def _data_uri(path):
    return "data:image/png;base64," + base64.b64encode(Path(path).read_bytes()).decode("ascii")


def _figure_html(path, fid, caption, label):
    e = html.escape
    return (f'<figure id="{e(fid)}"><img alt="{e(label)}" src="{_data_uri(path)}">'
            f"<figcaption><b>{e(label)}</b>: {e(caption)}</figcaption></figure>\n")


def _cell(study, col, v):
    e = html.escape
    if col in TEXT_COLUMNS or col not in study.columns:
        if col == "status":
            return f'<td class="{e(v.strip().lower())}">{e(v)}</td>'
        if col == "warnings":
            items = [s.strip() for s in v.split(";") if s.strip()]
            return "<td class=\"warn\">" + "<br>".join(e(s) for s in items) + "</td>"
        return f"<td>{e(v)}</td>"
    x = num(v)
    if not math.isfinite(x) and v.strip() and v.strip().lower() not in ("nan", "-nan", "inf", "-inf"):
        return f"<td>{e(v)}</td>"  # a text factor value
    return f'<td class="n" title="{e(v)}">{fmt(x)}</td>'


def write_report(study, figdir):
    e = html.escape
    meta = study.meta
    out = []
    out.append("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">")
    out.append(f"<title>froude study {e(study.name)}</title><style>{CSS}</style></head><body>")
    out.append(f"<h1>froude study: {e(study.name)}</h1>")
    info = []
    if meta.get("description"):
        info.append(f"<p>{e(str(meta['description']))}</p>")
    dl = []
    for k, lab in (("study", "study"), ("base_case", "base case"), ("version", "froude version")):
        if meta.get(k) not in (None, ""):
            dl.append(f"<b>{e(lab)}</b>: {e(str(meta[k]))}")
    dl.append(f"<b>cases</b>: {len(study.cases)} ({', '.join(f'{n} {s}' for s, n in _status_counts(study))})")
    info.append("<p>" + " &nbsp;\u00b7&nbsp; ".join(dl) + "</p>")
    out.extend(info)
    if meta.get("departures"):
        out.append(f'<div class="note"><b>Departures from the seed</b>: {e(str(meta["departures"]))}</div>')
    skipped = [c for c in study.cases if not c.plotted]
    if skipped:
        out.append('<p class="note">Not in the figures: ' + ", ".join(
            f'<a href="#case-{e(c.id)}">{e(c.id)}</a> ({e(c.status or "no status")})' for c in skipped) + "</p>")

    # the table
    out.append("<h2 id=\"table\">The study table</h2>")
    out.append("<p class=\"small\">One row per case (study.csv); units from study_columns.csv in brackets; "
               "numbers to 4 significant digits (hover for the full value); \u2013: no value.</p>")
    out.append('<div class="scroll"><table><thead><tr>')
    for col in study.columns:
        u = study.units.get(col, "")
        lab = e(col) + (f"<br><span class=\"small\">[{e(u)}]</span>" if u and u != "-" else "")
        out.append(f'<th title="{e(study.meanings.get(col, ""))}">{lab}</th>')
    out.append("</tr></thead><tbody>")
    for c in study.cases:
        out.append("<tr>" + "".join(
            (f'<td><a href="#case-{e(c.id)}">{e(c.id)}</a></td>' if col == "case" else _cell(study, col, c.row.get(col, "")))
            for col in study.columns) + "</tr>")
    out.append("</tbody></table></div>")

    # study figures
    out.append("<h2 id=\"figures\">Study figures</h2>")
    for name, cap in STUDY_FIGURES:
        p = figdir / name
        if p.is_file():
            out.append(_figure_html(p, name.rsplit(".", 1)[0], cap, name))
        else:
            out.append(f"<p>{e(name)}: not made.</p>")

    # seed claims
    out.append("<h2 id=\"seed-claims\">The seed's stated results beside froude's</h2>")
    out.append(f"<p class=\"small\">froude's numbers are computed from study.csv over the cases in the figures "
               f"(not pending, running or failed). A percentage agrees when it is within {TOL_PP:g} percentage points "
               f"of the seed's; \u201cnot run in this study\u201d when the cases it needs are missing.</p>")
    out.append('<table id="claims"><thead><tr><th>source</th><th>the seed says</th><th>seed</th><th>froude</th>'
               "<th>verdict</th></tr></thead><tbody>")
    for cl in seed_claims(study):
        v = cl["verdict"]
        cls = "notrun" if v.startswith("not run") else ("disagree" if v.startswith("does not") else "agree")
        note = f"<br><span class=\"small\">{e(cl['note'])}</span>" if cl["note"] else ""
        out.append(f'<tr id="{e(cl["id"])}"><td>{e(cl["source"])}</td><td>{e(cl["claim"])}{note}</td>'
                   f'<td class="n">{e(cl["seed"])}</td><td>{e(cl["froude"])}</td><td class="{cls}">{e(v)}</td></tr>')
    out.append("</tbody></table>")

    # the seed's Table 1, where the study has solid-block cases at its F1
    t1 = table1_rows(study)
    if any(cols for *_, cols in t1):
        out.append("<h2 id=\"table1\">The seed's Table 1 (the solid block) beside froude's</h2>")
        out.append("<p class=\"small\">E_L/E1 in %. The experiment (Habibzadeh et al. 2011) and the seed's SPH columns as "
                   "the seed prints them. froude: the jump's loss (E1 - E2)/E1 between its y1 and y2 sections, and the "
                   "basin's, from the inflow to the tailwater at the outlet's gauge (the experiment's jumps are submerged: "
                   "with no toe, only the basin's loss is defined).</p>")
        out.append('<table id="table1-compare"><thead><tr><th>F1</th><th>experiment</th><th>seed, SPS</th>'
                   "<th>froude, SPS</th><th>seed, artificial viscosity</th><th>froude, artificial viscosity</th>"
                   "</tr></thead><tbody>")
        for F, exp, sps, av, cols in t1:
            out.append(f'<tr id="table1-F{F:g}"><td class="n">{F:g}</td><td class="n">{exp:.2f}</td>'
                       f'<td class="n">{sps:.2f}</td>{_table1_cell(cols.get("sps"))}<td class="n">{av:.2f}</td>'
                       f'{_table1_cell(cols.get("none"))}</tr>')
        out.append("</tbody></table>")

    # per case
    out.append("<h2 id=\"cases\">Cases</h2>")
    for c in study.cases:
        out.append(f'<h3 id="case-{e(c.id)}">{e(c.id)}</h3>')
        bits = [f"status <span class=\"{e(c.status.lower())}\">{e(c.status or '?')}</span>",
                f"steady {e(c.steady or '?')}", f"porosity asked {fmt(c.phi)}", f"F1 asked {fmt(c.F1_asked)}",
                f"F1 {fmt(c.n('F1'))}", f"y2/y1 {fmt(c.n('y2_over_y1'))}", f"E_L/E1 {fmt(c.n('EL_over_E1'))}"]
        out.append("<p>" + " &nbsp;\u00b7&nbsp; ".join(bits) + "</p>")
        if c.warnings:
            out.append("<ul class=\"warn\">" + "".join(f"<li>{e(w)}</li>" for w in c.warnings) + "</ul>")
        if c.problem:
            out.append(f"<p class=\"warn\">input problem: {e(c.problem)}</p>")
        elif c.run is None:
            out.append(f"<p class=\"small\">no run folder (cases/{e(c.id)}/), no figures.</p>")
        made = {p.name: p for p in c.figures}
        for name in RUN_FIGURES:
            rel = f"cases/{c.id}/figures/{name}"
            if name in made:
                out.append(_figure_html(made[name], f"{c.id}-{name.rsplit('.', 1)[0]}",
                                        _RUN_CAPTIONS[name], rel))
            elif c.run is not None:
                out.append(f"<p class=\"small\">{e(rel)}: not made ({e(_RUN_MISSING[name])}).</p>")
    out.append("<p class=\"small\">Written by scripts/froude_plot.py.</p></body></html>\n")
    path = study.dir / "report.html"
    tmp = path.with_suffix(".html.tmp")
    tmp.write_text("\n".join(out), encoding="utf-8")
    tmp.replace(path)
    return path


_RUN_CAPTIONS = {
    "depth_profile.png": "time-averaged depth (band: \u00b1 1 std), the array on the bed, the y1/y2 sections, "
                         "the toe and Belanger's y2.",
    "snapshot.png": "the last frame's particles, fluid coloured by speed, walls grey.",
    "bed_shear.png": "time-averaged bed shear stress along x, the array marked.",
    "velocity_profiles.png": "time-averaged u(z) at the velocity stations.",
}
_RUN_MISSING = {
    "depth_profile.png": "no profile",
    "snapshot.png": "no frames: frames.pvd absent or empty",
    "bed_shear.png": "no bed_shear.csv",
    "velocity_profiles.png": "no velocity_profiles.csv or no stations",
}


def _status_counts(study):
    counts = {}
    for c in study.cases:
        counts[c.status or "?"] = counts.get(c.status or "?", 0) + 1
    return sorted(counts.items())


# ------------------------------------------------------------------------------------------------

def cmd_run(args):
    run = Run(args.run_dir)
    out = Path(args.out) if args.out else run.dir / "figures"
    written, errors = run_figures(run, out)
    for p in written:
        print(p)
    if errors:
        raise InputError(errors[0] + (f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""))
    return 0


def cmd_study(args):
    study = Study(args.study_dir)
    study.load_runs()
    written = []
    for c in study.cases:
        if c.run is None:
            continue
        c.figures, errors = run_figures(c.run, c.folder / "figures")
        if errors:
            c.problem = "; ".join(errors)
        written.extend(c.figures)
    figdir = study.dir / "figures"
    written = study_figures(study, figdir) + written
    written.append(write_report(study, figdir))
    for p in written:
        print(p)
    for c in study.cases:
        if c.problem and c.plotted:
            print(f"froude_plot: case {c.id}: {c.problem}", file=sys.stderr)
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(prog="froude_plot.py", description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="figures of one flume run")
    r.add_argument("run_dir")
    r.add_argument("--out", help="figure folder (default RUN_DIR/figures)")
    s = sub.add_parser("study", help="study figures, per-case figures and report.html")
    s.add_argument("study_dir")
    args = ap.parse_args(argv)
    try:
        return cmd_run(args) if args.cmd == "run" else cmd_study(args)
    except InputError as e:
        print(f"froude_plot: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
