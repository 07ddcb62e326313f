"""The closing line of ``make test``: the tests of both pytest runs, counted from their JUnit XML reports.

``make test`` runs pytest twice (the tests and notebooks, then the browser tests on the book built from that
run's executions); this prints one line for the whole, ``pendpaper: N passed, M failed`` (and ``, K skipped``
when any were), and exits 1 if a report is missing or counts a failure or an error.
"""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ET
from pathlib import Path


def totals(folder: Path) -> tuple[int, int, int]:
    """(passed, failed, skipped) over every ``*.xml`` report in ``folder``; failures include errors."""
    passed = failed = skipped = 0
    reports = sorted(folder.glob("*.xml"))
    if not reports:
        raise SystemExit(f"no JUnit report in {folder}")
    for report in reports:
        for suite in ET.parse(report).getroot().iter("testsuite"):
            tests, bad = int(suite.get("tests", 0)), int(suite.get("failures", 0)) + int(suite.get("errors", 0))
            skip = int(suite.get("skipped", 0))
            passed, failed, skipped = passed + tests - bad - skip, failed + bad, skipped + skip
    return passed, failed, skipped


def main(argv: list[str]) -> int:
    passed, failed, skipped = totals(Path(argv[1]))
    print(f"pendpaper: {passed} passed, {failed} failed" + (f", {skipped} skipped" if skipped else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
