"""docs/report/REPORT.md, the committed full run of the paper's studies, against what the FMU gives
now: the fast studies whose rows do not depend on --quick (Tables 1-2, TR06), the vertical
study's --quick rows (its 218 km/h rows at c = 1000 m/s and their convergence, a subset of the
full run's) and section 6.5's --quick rows (the demo row and the pulse from the entry, each
controller, the predictive layer with held and linear inputs at two steps) are regenerated
through the FMU, and every table row they print must stand in the committed report's section as
it is, digit for digit. A change to the model that moves a printed
digit fails here: regenerate the report as its last section says (`maglev-bridge study all`, then
`maglev-bridge study report --export docs/report`)."""

import os
import re

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
COMMITTED = os.path.join(ROOT, "docs", "report", "REPORT.md")
# Sections whose every table row the fast studies regenerate exactly.
SECTIONS = ("Tables 1 and 2", "Section 6.1", "Vertical ground motion", "Section 6.5 against the physical limit")
IMAGE = re.compile(r"!\[[^\]]*\]\(([^)\s]+)\)")


def sections(text):
    """Section title (after '## ') -> its table rows (header and separator lines left out)."""
    found, title = {}, None
    for line in text.splitlines():
        if line.startswith("## "):
            title = line[3:].strip()
            found[title] = []
        elif title is not None and line.startswith("|") and not line.startswith("|---"):
            found[title].append(line.strip())
    return found


def section(found, prefix):
    """The rows of the one section whose title starts with `prefix`."""
    titles = [t for t in found if t.startswith(prefix)]
    assert len(titles) == 1, f"section {prefix!r}: {titles}"
    return found[titles[0]]


def iter_equal(a, b):
    """The leading items that `a` and `b` share."""
    for x, y in zip(a, b):
        if x != y:
            return
        yield x


@pytest.fixture(scope="module")
def regenerated(fmu, tmp_path_factory):
    from maglev_tools.paper_studies import report, section_6_5, tables, tr06, vertical

    out = tmp_path_factory.mktemp("report")
    common = ["--out", str(out), "--no-progress", "--fmu", fmu]
    tables.main(common)
    tr06.main(common)
    vertical.main(common + ["--quick"])
    section_6_5.main(common + ["--quick"])
    with open(report.write_report(str(out)), encoding="utf-8") as f:
        return sections(f.read())


@pytest.fixture(scope="module")
def committed():
    with open(COMMITTED, encoding="utf-8") as f:
        return f.read()


@pytest.mark.parametrize("prefix", SECTIONS)
def test_the_committed_report_prints_what_the_fmu_gives(regenerated, committed, prefix):
    now, then = section(regenerated, prefix), section(sections(committed), prefix)
    assert now, prefix
    drift = []
    for row in (row for row in now if row not in then):
        # Beside it the committed row that shares the most leading cells: the same case.
        cells = row.split("|")
        shared = [sum(1 for _ in iter_equal(cells, old.split("|"))) for old in then]
        nearest = then[shared.index(max(shared))] if then else "(no rows)"
        drift.append(f"FMU now:   {row}\ncommitted: {nearest}")
    assert not drift, f"docs/report/REPORT.md, section {prefix!r}, drifted from the FMU:\n" + "\n".join(drift)


def test_the_committed_report_is_a_full_run_with_its_figures(committed):
    assert "This is a --quick run" not in committed
    for title in ("Tables 1 and 2", "Section 6.4", "Section 6.5", "Vertical ground motion"):
        assert f"## {title}" in committed
    images = IMAGE.findall(committed)
    assert images and all(link.endswith(".png") for link in images)
    for link in images:
        assert os.path.getsize(os.path.join(ROOT, "docs", "report", link)) > 0, link
