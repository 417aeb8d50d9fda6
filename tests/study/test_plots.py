#!/usr/bin/env python3
"""Tests of scripts/froude_plot.py on a synthetic study folder written here.

Run: /usr/bin/python3 tests/study/test_plots.py   (exit status nonzero on a failure; about 10-20 s)

The study: no obstacle (porosity 1) and porosity 0.68 at F1 = 1.5 and 5, the solid block (0) at
F1 = 5, and porosity 0.85 at F1 = 5 pending (a row without a run folder). The numbers are set so
that the seed-claim arithmetic has known answers: y2/y1 at 0.68 is exactly 25 % below no obstacle at
F1 = 1.5 (seed: 30.5 %, 5.5 points away: "does not agree") and 20 % below at F1 = 5 (seed: 22.1 %:
"agrees"); E_L/E1 at 0.68 is 25 % above at F1 = 1.5 (seed 27.3 %: "agrees"); the block's E_L/E1 at
F1 = 5 is 45.0 % (seed Table 1: 46.97 %, "agrees").
"""
import base64
import csv
import html.parser
import importlib.util
import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import time
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "froude_plot.py"
PY = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"

STUDY_FIGS = ["fig7_depth_ratio.png", "fig8_energy_loss.png", "fig9_bed_shear_upstream.png",
              "fig10_bed_shear_downstream.png", "fig11_velocity_profiles.png", "fig12_bed_shear_porosity.png"]

# case id: porosity, F1 asked, y2/y1, E_L/E1, status, steady, frames
CASES = {
    "phi1.00_F1.5": (1.00, 1.5, 1.700, 0.040, "completed", "yes", True),
    "phi0.68_F1.5": (0.68, 1.5, 1.275, 0.050, "completed", "no", False),   # run with --no-frames
    "phi1.00_F5": (1.00, 5.0, 6.600, 0.500, "completed", "yes", True),
    "phi0.68_F5": (0.68, 5.0, 5.280, 0.600, "completed", "yes", True),
    "phi0.00_F5": (0.00, 5.0, 5.500, 0.450, "completed", "yes", True),     # the block as [flume.obstacle]
    "phi0.85_F5": (0.85, 5.0, None, None, "pending", "no", None),          # no folder
    "phi0.78_F5": (0.78, 5.0, None, None, "failed", "no", None),           # a folder without jump_profile.csv
}
Y1 = 0.5
ARRAY_X, ARRAY_L, ARRAY_H = 8.0, 4.0, 1.0
STATIONS = [4.0, 12.0, 18.0]


def load_module():
    spec = importlib.util.spec_from_file_location("froude_plot", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


# ------------------------------------------------------------------------------------------------
# Writers of the inputs (independent of the script's readers)

def b64_array(fmt_char, values):
    """froude's layout: a UInt32 little-endian byte count, then the data, base64 in one block."""
    data = struct.pack("<%d%s" % (len(values), fmt_char), *values)
    return base64.b64encode(struct.pack("<I", len(data)) + data).decode("ascii")


def write_vtp(path, points, velocity, kind):
    n = len(points)
    flat = [c for p in points for c in (p[0], p[1], 0.0)]
    vel = [c for v in velocity for c in (v[0], v[1], 0.0)]
    ids = list(range(n))
    text = f"""<?xml version="1.0"?>
<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" header_type="UInt32">
  <PolyData>
    <Piece NumberOfPoints="{n}" NumberOfVerts="{n}" NumberOfLines="0" NumberOfStrips="0" NumberOfPolys="0">
      <PointData>
        <DataArray type="Float32" Name="velocity" NumberOfComponents="3" format="binary">
          {b64_array('f', vel)}
        </DataArray>
        <DataArray type="Float32" Name="density" format="binary">
          {b64_array('f', [1000.0] * n)}
        </DataArray>
        <DataArray type="Int32" Name="kind" format="binary">
          {b64_array('i', kind)}
        </DataArray>
        <DataArray type="Int32" Name="id" format="binary">
          {b64_array('i', ids)}
        </DataArray>
      </PointData>
      <Points>
        <DataArray type="Float64" Name="Points" NumberOfComponents="3" format="binary">
          {b64_array('d', flat)}
        </DataArray>
      </Points>
      <Verts>
        <DataArray type="Int32" Name="connectivity" format="binary">
          {b64_array('i', ids)}
        </DataArray>
        <DataArray type="Int32" Name="offsets" format="binary">
          {b64_array('i', [i + 1 for i in ids])}
        </DataArray>
      </Verts>
    </Piece>
  </PolyData>
</VTKFile>
"""
    Path(path).write_text(text)


def depth_at(x, y1, y2, toe):
    return y1 + (y2 - y1) * 0.5 * (1.0 + math.tanh((x - toe - 1.5) / 1.0))


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow(["nan" if isinstance(v, float) and math.isnan(v) else v for v in r])


def write_case(folder, cid, phi, f1, ratio, loss, frames):
    folder.mkdir(parents=True)
    y2 = Y1 * ratio
    toe = 5.0
    bel = (math.sqrt(1 + 8 * f1 * f1) - 1) / 2
    # resolved.toml: the block as [flume.obstacle], the others as [flume.porous]
    feature = (f"[flume.obstacle]\nx = {ARRAY_X}\nthickness = {ARRAY_L}\nheight = {ARRAY_H}\n" if phi == 0.0 else
               f"[flume.porous]\nx = {ARRAY_X}\nlength = {ARRAY_L}\nheight = {ARRAY_H}\ndiameter = 0.16\n"
               f"rows = 6\nporosity = {phi}\n")
    (folder / "resolved.toml").write_text(
        f'[case]\nname = "{cid}"\ndescription = "synthetic"\n\n[numerics]\ndx = 0.1\n\n'
        f"[flume]\nlength = 20.0\nwall_height = 3.0\n\n{feature}\n[flume.inlet]\ndepth = {Y1}\nfroude = {f1}\n\n"
        "# Derived at set-up\n[derived]\nh = 0.13  # m\nfluid_particles = 100\n")
    jump = {
        "x_toe": toe, "x_toe_spread": 0.3, "y1": Y1, "y2": y2, "F1": f1 * 0.98, "F1_spread": 0.05,
        "y2_over_y1": ratio, "y2_over_y1_spread": 0.1, "y2_over_y1_belanger": bel,
        "EL_over_E1": loss, "EL_over_E1_spread": 0.01, "EL_over_E1_belanger": None,
        "jump_length": 6.0, "roller_length": None, "y1_section": [2.0, 4.0], "y2_section": [14.0, 17.0],
        "porous": {"porosity_target": phi, "porosity_geometric": phi + 0.002, "porosity_particles": None},
    }
    (folder / "summary.json").write_text(json.dumps({"status": "completed", "case": cid, "jump": jump}))
    xs = [0.05 + 0.1 * i for i in range(200)]
    rows = []
    for x in xs:
        d = depth_at(x, Y1, y2, toe)
        rows.append([x, d, 0.02, d, 3.0 * Y1 / d, 1.5, 2.0, 2.0, d * 0.97, d * 0.98, 1.9, 40])
    write_csv(folder / "jump_profile.csv",
              ["x", "depth_mean", "depth_std", "eta_mean", "surface_u_mean", "discharge_mean",
               "momentum_flux_mean", "momentum_flux_planes_mean", "volume_depth_mean", "mass_depth_mean",
               "momentum_flux_advective_mean", "samples"], rows)
    write_csv(folder / "bed_shear.csv", ["x", "tau_b_mean", "tau_b_std"],
              [[x, (3.0 - phi) * (0.02 * (x - 10.0) ** 2 + 0.5) + 0.1 * math.sin(x), 0.1] for x in xs])
    vrows = []
    for s in STATIONS:
        d = depth_at(s, Y1, y2, toe)
        for k in range(40):
            z = 0.05 + 0.1 * k
            if z < d:
                vrows.append([s, z, (1.0 + phi) * (z / d) ** (1 / 7), 0.1, 0.0, 40])
            else:
                vrows.append([s, z, float("nan"), float("nan"), float("nan"), 0])
    write_csv(folder / "velocity_profiles.csv", ["x", "z", "u_mean", "u_std", "w_mean", "samples"], vrows)
    if frames:
        (folder / "frames").mkdir()
        pts, vel, kind = [], [], []
        for i in range(200):                   # a bed of wall particles
            pts.append((0.1 * i, -0.05))
            vel.append((0.0, 0.0))
            kind.append(1)
        for i in range(200):
            x = 0.05 + 0.1 * i
            for k in range(int(depth_at(x, Y1, y2, toe) / 0.1)):
                pts.append((x, 0.05 + 0.1 * k))
                vel.append((3.0 * Y1 / depth_at(x, Y1, y2, toe), 0.01 * k))
                kind.append(0)
        write_vtp(folder / "frames" / "frame_00000.vtp", pts[:210], vel[:210], kind[:210])
        write_vtp(folder / "frames" / "frame_00001.vtp", pts, vel, kind)
        (folder / "frames.pvd").write_text(
            '<?xml version="1.0"?>\n<VTKFile type="Collection" version="1.0" byte_order="LittleEndian">\n'
            '  <Collection>\n'
            '    <DataSet timestep="0" group="" part="0" file="frames/frame_00000.vtp"/>\n'
            '    <DataSet timestep="20" group="" part="0" file="frames/frame_00001.vtp"/>\n'
            '  </Collection>\n</VTKFile>\n')


STUDY_COLUMNS = ["case", "status", "steady", "flume.porous.porosity", "flume.inlet.froude", "porosity_asked",
                 "porosity_built", "porosity_fluid", "F1_asked", "F1", "F1_spread", "y1", "y2", "y2_over_y1",
                 "y2_over_y1_spread", "y2_over_y1_belanger", "EL_over_E1", "EL_over_E1_spread",
                 "EL_over_E1_belanger", "basin_EL_over_E_in", "jump_length", "roller_length", "Lj_over_y2", "x_toe", "x_toe_spread",
                 "toe_target", "array_x", "array_length", "tau_up_max", "tau_up_mean", "tau_down_max",
                 "tau_down_mean", "wall_seconds", "warnings"]
UNITS = {"y1": "m", "y2": "m", "jump_length": "m", "roller_length": "m", "x_toe": "m", "x_toe_spread": "m",
         "toe_target": "m", "array_x": "m", "array_length": "m", "tau_up_max": "Pa", "tau_up_mean": "Pa",
         "tau_down_max": "Pa", "tau_down_mean": "Pa", "wall_seconds": "s"}


def write_study(root):
    rows = []
    for cid, (phi, f1, ratio, loss, status, steady, frames) in CASES.items():
        if ratio is not None:
            write_case(root / "cases" / cid, cid, phi, f1, ratio, loss, frames)
            bel = (math.sqrt(1 + 8 * f1 * f1) - 1) / 2
            vals = {"F1": f1 * 0.98, "F1_spread": 0.05, "y1": Y1, "y2": Y1 * ratio, "y2_over_y1": ratio,
                    "y2_over_y1_spread": 0.1, "y2_over_y1_belanger": bel, "EL_over_E1": loss,
                    "EL_over_E1_spread": 0.01, "EL_over_E1_belanger": float("nan"),
                    "basin_EL_over_E_in": loss + 0.02, "jump_length": 6.0,
                    "roller_length": float("nan"), "Lj_over_y2": 6.0 / (Y1 * ratio), "x_toe": 5.0,
                    "x_toe_spread": 0.3, "toe_target": 5.0, "array_x": ARRAY_X, "array_length": ARRAY_L,
                    "tau_up_max": float("nan"), "tau_up_mean": float("nan"),   # computed from bed_shear.csv
                    "tau_down_max": 3.0, "tau_down_mean": 2.0 - phi, "wall_seconds": 123.456,
                    "porosity_built": phi + 0.002, "porosity_fluid": phi + 0.003}
        else:
            vals = {}
            if status == "failed":
                (root / "cases" / cid).mkdir(parents=True)
                (root / "cases" / cid / "summary.json").write_text('{"status": "failed"}')
        warnings = 'toe wandered 0.3 m; mass "lost, 3 %" over the window' if cid == "phi0.68_F1.5" else ""
        row = []
        for col in STUDY_COLUMNS:
            if col == "case":
                row.append(cid)
            elif col == "status":
                row.append(status)
            elif col == "steady":
                row.append(steady)
            elif col == "warnings":
                row.append(warnings)
            elif col in ("flume.porous.porosity", "porosity_asked"):
                row.append(phi)
            elif col in ("flume.inlet.froude", "F1_asked"):
                row.append(f1)
            else:
                row.append(vals.get(col, float("nan")))
        rows.append(row)
    write_csv(root / "study.csv", STUDY_COLUMNS, rows)
    with open(root / "study_columns.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["name", "unit", "meaning"])
        for col in STUDY_COLUMNS:
            w.writerow([col, UNITS.get(col, "-"), f"meaning of {col}, with a comma"])
    (root / "study.json").write_text(json.dumps({
        "study": "synthetic_porous", "description": "A synthetic study for the plotting tests",
        "base_case": "cases/porous_jump.toml", "version": "0.1.0-test",
        "departures": "Synthetic numbers, not a froude run.", "cases": []}))


class ReportParser(html.parser.HTMLParser):
    """Ids, images, external references, the text and the text of each <tr id=...>."""

    def __init__(self):
        super().__init__()
        self.ids, self.imgs, self.external, self.text = set(), [], [], []
        self.rows, self._row, self.figcaptions, self._cap = {}, None, [], None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if tag == "img":
            self.imgs.append(a)
        for k in ("src", "href"):
            v = a.get(k) or ""
            if v.startswith(("http:", "https:", "//")) or (tag in ("link", "script") and v):
                self.external.append(v)
        if tag == "tr" and "id" in a:
            self._row = a["id"]
            self.rows[self._row] = ""
        if tag == "figcaption":
            self._cap = ""

    def handle_endtag(self, tag):
        if tag == "tr":
            self._row = None
        if tag == "figcaption" and self._cap is not None:
            self.figcaptions.append(self._cap)
            self._cap = None

    def handle_data(self, data):
        self.text.append(data)
        if self._row is not None:
            self.rows[self._row] += data + " | "
        if self._cap is not None:
            self._cap += data


def is_png(path):
    with open(path, "rb") as f:
        return f.read(8) == PNG_MAGIC


class StudyReportTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="froude_plot_test_")
        cls.root = Path(cls.tmp.name) / "study"
        cls.root.mkdir()
        write_study(cls.root)
        t0 = time.time()
        cls.proc = subprocess.run([PY, str(SCRIPT), "study", str(cls.root)], capture_output=True, text=True,
                                  timeout=120)
        cls.seconds = time.time() - t0
        cls.report = cls.root / "report.html"
        cls.parser = ReportParser()
        if cls.report.is_file():
            cls.parser.feed(cls.report.read_text(encoding="utf-8"))
        cls.text = "".join(cls.parser.text)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_exit_zero_and_paths_printed(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        printed = self.proc.stdout.split()
        self.assertIn(str(self.root / "report.html"), printed)
        for name in STUDY_FIGS:
            self.assertIn(str(self.root / "figures" / name), printed)

    def test_study_figures_are_png(self):
        for name in STUDY_FIGS:
            p = self.root / "figures" / name
            self.assertTrue(p.is_file(), p)
            self.assertTrue(is_png(p), p)
            self.assertGreater(p.stat().st_size, 5000, f"{p} is suspiciously small (a placeholder?)")

    def test_case_figures_are_png(self):
        for cid, (_, _, ratio, _, _, _, frames) in CASES.items():
            figs = self.root / "cases" / cid / "figures"
            if ratio is None:
                self.assertFalse(figs.exists(), "a pending/failed case without a profile gets no figures")
                continue
            expect = ["depth_profile.png", "bed_shear.png", "velocity_profiles.png"] + (["snapshot.png"] if frames else [])
            for name in expect:
                self.assertTrue((figs / name).is_file(), figs / name)
                self.assertTrue(is_png(figs / name), figs / name)
            if not frames:
                self.assertFalse((figs / "snapshot.png").exists())

    def test_report_self_contained(self):
        self.assertTrue(self.report.is_file())
        self.assertEqual(self.parser.external, [])
        for img in self.parser.imgs:
            self.assertTrue(img.get("src", "").startswith("data:image/png;base64,"), img.get("alt"))

    def test_report_embeds_every_study_figure(self):
        by_alt = {img.get("alt"): img.get("src", "") for img in self.parser.imgs}
        for name in STUDY_FIGS:
            self.assertIn(name, by_alt, f"{name} not an <img alt>")
            src = by_alt[name]
            self.assertTrue(src.startswith("data:image/png;base64,"))
            raw = base64.b64decode(src.split(",", 1)[1])
            self.assertEqual(raw[:8], PNG_MAGIC)
            self.assertEqual(raw, (self.root / "figures" / name).read_bytes(), f"{name}: embedded != file")
            self.assertIn(name.rsplit(".", 1)[0], self.parser.ids)
            self.assertTrue(any(name in c for c in self.parser.figcaptions), f"{name} not in a caption")

    def test_report_names_every_case_and_case_figure(self):
        html_text = self.report.read_text(encoding="utf-8")
        for cid, (_, _, ratio, _, _, _, frames) in CASES.items():
            self.assertIn(cid, self.text)
            self.assertIn(f"case-{cid}", self.parser.ids)
            if ratio is not None:
                for name in ["depth_profile.png", "bed_shear.png", "velocity_profiles.png"] + (
                        ["snapshot.png"] if frames else []):
                    self.assertIn(f"cases/{cid}/figures/{name}", html_text)
        for name in STUDY_FIGS:
            self.assertIn(name, html_text)

    def test_report_table_and_notes(self):
        self.assertIn("synthetic_porous", self.text)
        self.assertIn("A synthetic study for the plotting tests", self.text)
        self.assertIn("0.1.0-test", self.text)
        self.assertIn("Synthetic numbers, not a froude run.", self.text)   # the departures note
        self.assertIn("[Pa]", self.text)                                      # units from study_columns.csv
        self.assertIn("[m]", self.text)
        self.assertIn('mass "lost, 3 %" over the window', self.text)          # a warning with a quoted comma
        self.assertIn("123.5", self.text)                                     # 4 significant digits
        self.assertNotIn("123.456", self.text)                                # (the full value is in a title)
        self.assertIn("pending", self.text)
        # the failed case's folder has no jump_profile.csv: said in its section, and on stderr
        self.assertIn("input problem", self.text)
        self.assertIn("jump_profile.csv", self.proc.stderr + self.text)

    def test_seed_claims_section(self):
        self.assertIn("seed-claims", self.parser.ids)
        self.assertIn("The seed's stated results beside froude's", self.text)
        rows = self.parser.rows

        def row(cid):
            self.assertIn(cid, rows, f"no claim row {cid}")
            return rows[cid]

        r = row("claim-y2y1-lowF")   # 1.275 vs 1.700: -25.0 %, seed -30.5 %: 5.5 points apart
        self.assertIn("-25.0 %", r)
        self.assertIn("-30.5 %", r)
        self.assertIn("does not agree", r)
        self.assertIn("Sec. 4.3.1", r)
        r = row("claim-y2y1-highF")  # 5.28 vs 6.6: -20.0 %, seed -22.1 %
        self.assertIn("-20.0 %", r)
        self.assertIn("agrees", r)
        self.assertNotIn("does not agree", r)
        r = row("claim-el-27")       # 0.05 vs 0.04: +25.0 %, seed 27.3 %
        self.assertIn("+25.0 %", r)
        self.assertIn("agrees", r)
        self.assertNotIn("does not agree", r)
        r = row("claim-el-24")       # F1 > 1.5: +20.0 % < 24.3 %
        self.assertIn("+20.0 %", r)
        self.assertNotIn("does not agree", r)
        r = row("claim-el-max")      # 0.68 leads at both F1
        self.assertIn("2 of 2", r)
        self.assertNotIn("does not agree", r)
        r = row("claim-table1-F5")   # 45.0 % beside the seed's 46.97 %
        self.assertIn("45.0 %", r)
        self.assertIn("46.97 %", r)
        self.assertIn("-2.0 pp", r)
        self.assertNotIn("does not agree", r)
        r = row("claim-el-obstacles")   # the block's 0.45 is below no obstacle's 0.5 at F1 = 5: -10.0 %
        self.assertIn("2 of 3", r)
        self.assertIn("-10.0 %", r)
        self.assertIn("does not agree", r)
        r = row("claim-y2y1-obstacles")  # 5.5 vs 6.6: -16.7 %
        self.assertIn("3 of 3", r)
        self.assertIn("-16.7 %", r)
        self.assertNotIn("does not agree", r)
        r = row("claim-tau-up-solid")   # tau_up_mean from bed_shear.csv (nan in study.csv): (3 - phi) * ...
        self.assertIn("solid block leads at 1 of 1", r)
        self.assertNotIn("does not agree", r)
        self.assertIn("not run in this study", row("claim-tau-068"))   # 0.78 failed, 0.85 pending
        self.assertIn("not run in this study", row("claim-table1-F4"))
        self.assertIn("not run in this study", row("claim-table1-F7"))

    def test_table1_section(self):
        # The block (porosity 0) at F1 = 5: the jump's 45.0 % and the basin's 47.0 % beside the seed's
        # 53.49 % (experiment) and 46.97 % (SPS); no block case at F1 = 4; the study does not vary the
        # turbulence model, so its cases stand in the SPS column and the AV column is not run.
        self.assertIn("table1", self.parser.ids)
        r = self.parser.rows.get("table1-F5", "")
        for text in ("53.49", "46.97", "jump 45 %", "basin 47 %", "not run"):
            self.assertIn(text, r)
        self.assertIn("not run", self.parser.rows.get("table1-F4", ""))

    def test_time(self):
        self.assertLess(self.seconds, 60.0, "froude_plot.py study took too long")


class RunCommandTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="froude_plot_run_")
        self.root = Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def test_run_one_case(self):
        case = self.root / "run"
        write_case(case, "phi0.68_F5", 0.68, 5.0, 5.28, 0.6, True)
        out = self.root / "figs"
        p = subprocess.run([PY, str(SCRIPT), "run", str(case), "--out", str(out)], capture_output=True,
                           text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        for name in ["depth_profile.png", "snapshot.png", "bed_shear.png", "velocity_profiles.png"]:
            self.assertTrue(is_png(out / name), name)
            self.assertIn(str(out / name), p.stdout.split())

    def test_run_default_out_and_missing_optional_files(self):
        case = self.root / "run"
        write_case(case, "bare", 1.0, 3.0, 3.8, 0.3, False)
        for name in ("summary.json", "resolved.toml", "velocity_profiles.csv", "bed_shear.csv"):
            (case / name).unlink()
        p = subprocess.run([PY, str(SCRIPT), "run", str(case)], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertTrue(is_png(case / "figures" / "depth_profile.png"))
        self.assertFalse((case / "figures" / "snapshot.png").exists())

    def test_exit_2_without_jump_profile_snapshot_still_made(self):
        # A run stopped before its averaging window (interrupted, unstable) has frames but no profile:
        # the snapshot, which shows where it stood, is still drawn; the message names the missing file.
        case = self.root / "run"
        write_case(case, "x", 1.0, 3.0, 3.8, 0.3, True)
        (case / "jump_profile.csv").unlink()
        p = subprocess.run([PY, str(SCRIPT), "run", str(case)], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 2)
        self.assertIn("jump_profile.csv", p.stderr)
        self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
        self.assertTrue(is_png(case / "figures" / "snapshot.png"))
        self.assertTrue(is_png(case / "figures" / "velocity_profiles.png"))
        self.assertFalse((case / "figures" / "depth_profile.png").exists())

    def test_exit_2_missing_frame_other_figures_made(self):
        case = self.root / "run"
        write_case(case, "x", 1.0, 3.0, 3.8, 0.3, True)
        (case / "frames" / "frame_00001.vtp").unlink()
        p = subprocess.run([PY, str(SCRIPT), "run", str(case)], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 2)
        self.assertIn("frame_00001.vtp", p.stderr)
        self.assertTrue(is_png(case / "figures" / "depth_profile.png"))
        self.assertTrue(is_png(case / "figures" / "bed_shear.png"))

    def test_exit_2_missing_column(self):
        case = self.root / "run"
        write_case(case, "x", 1.0, 3.0, 3.8, 0.3, False)
        write_csv(case / "jump_profile.csv", ["x", "depth_std"], [[0.0, 0.1]])
        p = subprocess.run([PY, str(SCRIPT), "run", str(case)], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 2)
        self.assertIn("depth_mean", p.stderr)

    def test_exit_2_study_without_csv(self):
        (self.root / "empty_study").mkdir()
        p = subprocess.run([PY, str(SCRIPT), "study", str(self.root / "empty_study")], capture_output=True,
                           text=True, timeout=60)
        self.assertEqual(p.returncode, 2)
        self.assertIn("study.csv", p.stderr)


class ReaderTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.mod = load_module()

    def test_vtp_round_trip(self):
        with tempfile.TemporaryDirectory() as d:
            pts = [(0.125, -0.5), (1.0e-3, 2.75), (3.0, 4.0)]
            vel = [(1.5, -0.25), (0.0, 3.0), (-2.0, 0.125)]
            kind = [1, 0, 0]
            write_vtp(Path(d) / "f.vtp", pts, vel, kind)
            f = self.mod.read_vtp(Path(d) / "f.vtp")
            self.assertEqual(f["points"].shape, (3, 3))
            for i, (x, z) in enumerate(pts):
                self.assertEqual(f["points"][i, 0], x)
                self.assertEqual(f["points"][i, 1], z)
                self.assertEqual(f["points"][i, 2], 0.0)
            v = f["point_data"]["velocity"]
            self.assertEqual(v.shape, (3, 3))
            for i, (u, w) in enumerate(vel):
                self.assertEqual(float(v[i, 0]), u)
                self.assertEqual(float(v[i, 1]), w)
            self.assertEqual(list(f["point_data"]["kind"]), kind)
            self.assertEqual(list(f["point_data"]["id"]), [0, 1, 2])

    def test_vtp_separately_encoded_header(self):
        # VTK's own writer encodes the byte count and the data as two base64 blocks
        with tempfile.TemporaryDirectory() as d:
            data = struct.pack("<6d", 1.0, 2.0, 0.0, 3.0, 4.0, 0.0)
            block = base64.b64encode(struct.pack("<I", len(data))).decode() + base64.b64encode(data).decode()
            (Path(d) / "g.vtp").write_text(
                '<VTKFile type="PolyData" byte_order="LittleEndian" header_type="UInt32"><PolyData>'
                '<Piece NumberOfPoints="2"><Points><DataArray type="Float64" NumberOfComponents="3" '
                f'format="binary">{block}</DataArray></Points></Piece></PolyData></VTKFile>')
            f = self.mod.read_vtp(Path(d) / "g.vtp")
            self.assertEqual(f["points"].tolist(), [[1.0, 2.0, 0.0], [3.0, 4.0, 0.0]])

    def test_last_pvd_entry(self):
        with tempfile.TemporaryDirectory() as d:
            (Path(d) / "frames.pvd").write_text(
                '<VTKFile type="Collection"><Collection><DataSet timestep="0" file="frames/a.vtp"/>'
                '<DataSet timestep="2.5" file="frames/b.vtp"/></Collection></VTKFile>')
            t, p = self.mod.last_pvd_frame(Path(d) / "frames.pvd")
            self.assertEqual(t, 2.5)
            self.assertEqual(p, Path(d) / "frames" / "b.vtp")

    def test_belanger_formulas(self):
        import numpy as np
        F = np.array([2.0, 5.0])
        Y = self.mod.belanger_ratio(F)
        self.assertAlmostEqual(float(Y[1]), (math.sqrt(201) - 1) / 2, places=12)
        # E_L/E1 from the energies at the conjugate depths of a free jump (y1 = 1)
        for f, y in zip(F, Y):
            e1 = 1 + f * f / 2
            e2 = y + f * f / (2 * y * y)
            self.assertAlmostEqual(float(self.mod.belanger_loss(np.array([f]))[0]), (e1 - e2) / e1, places=12)


if __name__ == "__main__":
    t0 = time.time()
    prog = unittest.main(exit=False, verbosity=2)
    print(f"test_plots.py: {time.time() - t0:.1f} s")
    sys.exit(0 if prog.result.wasSuccessful() else 1)
