#!/usr/bin/env python3
"""scripts/validation_block.py on a synthetic ctest log and page: the tests the log ran replace their
rows, a test it did not run keeps its row marked with its commit, a test that no longer exists (not in
the TESTS list) loses its row, and the lines outside the block stay as they were."""
import subprocess
import sys
import tempfile
from pathlib import Path

script = Path(__file__).resolve().parents[2] / "scripts" / "validation_block.py"
BEGIN = "<!-- scripts/validate.sh writes this block; do not edit it by hand -->"
END = "<!-- end of the block scripts/validate.sh writes -->"
page = f"""# Validation
text before
{BEGIN}
Commit `old1234`, 2026-01-01, M, 2 cores.

| test | result | wall time |
| --- | --- | --- |
| HydraulicJump.A | Failed | 10.00 s |
| HydraulicJump.B | Passed | 20.00 s |
| HydraulicJump.Gone | Failed | 5.00 s |

Measured (value, then the test's tolerance):

- A: x = 1 (within 2)

- B: y = 2 (within 3)

- Gone: z = 9 (within 1)
{END}
text after
"""
log = """1: measured: A: x = 0.5 (within 2)
1/1 Test #1: HydraulicJump.A ..........   Passed   12.34 sec
"""
failures = []
with tempfile.TemporaryDirectory() as d:
    d = Path(d)
    (d / "page.md").write_text(page)
    (d / "log").write_text(log)
    (d / "tests").write_text("HydraulicJump.A\nHydraulicJump.B\n")
    r = subprocess.run([sys.executable, str(script), str(d / "log"), str(d / "page.md"), "new5678", "M", "2",
                        str(d / "tests")], capture_output=True, text=True)
    out = (d / "page.md").read_text()
    checks = [
        (r.returncode == 0, f"exit {r.returncode}: {r.stderr}"),
        ("| HydraulicJump.A | Passed | 12.34 s |" in out, "A's new row"),
        ("- A: x = 0.5 (within 2)" in out and "x = 1 (within 2)" not in out, "A's new measured line only"),
        ("| HydraulicJump.B (commit old1234) | Passed | 20.00 s |" in out, "B kept with its commit"),
        ("- B (commit old1234): y = 2 (within 3)" in out, "B's measured line kept"),
        ("Gone" not in out, "the row of a test that no longer exists dropped"),
        ("dropped the row of HydraulicJump.Gone" in r.stdout, "the drop reported"),
        (out.startswith("# Validation\ntext before\n") and out.endswith(f"{END}\ntext after\n"), "lines outside kept"),
        ("Commit `new5678`" in out, "the new commit"),
    ]
    failures = [what for ok, what in checks if not ok]
for f in failures:
    print("FAIL:", f)
print("validation_block: %d of %d checks passed" % (9 - len(failures), 9))
sys.exit(1 if failures else 0)
